// The `gift` command-line contract: output formats and exit codes.
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gift/core/pose_text.h"
#include "gift/core/screw.h"
#include "gift/motion/pose_trajectory.h"
#include "tests/support/poses.h"
#include "tests/support/run_command.h"

namespace gift {
namespace {

using testing::run_gift;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

TEST(Cli, HelpListsSubcommandsAndExitsZero) {
  const auto r = run_gift("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("sclerp"), std::string::npos);
  EXPECT_NE(r.out.find("path"), std::string::npos);
  EXPECT_NE(r.out.find("bench"), std::string::npos);
  for (const char* sub : {"sclerp --help", "path rebuild --help", "bench motion --help"}) {
    EXPECT_EQ(run_gift(sub).exit_code, 0) << sub;
  }
}

TEST(Cli, NoSubcommandIsBadInput) {
  const auto r = run_gift("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
}

TEST(Cli, SclerpPrintsStepsPlusOneLines) {
  const auto r = run_gift("sclerp --from '0 0 0 1 0 0 0' --to '1 0 0 0 0 0 1' --steps 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 5u);
  const DualQuaternion a = parse_pose("0 0 0 1 0 0 0", "a");
  const DualQuaternion b = parse_pose("1 0 0 0 0 0 1", "b");
  for (int i = 0; i <= 4; ++i) {
    EXPECT_POSE_NEAR(parse_pose(out[i], "line"), sclerp(a, b, i / 4.0), 1e-8) << out[i];
  }
}

TEST(Cli, SclerpRejectsBadPoses) {
  for (const char* bad : {"'0 0 0 1 0 0'", "'0 0 0 2 0 0 0'", "'0 0 nan 1 0 0 0'",
                          "'a b c d e f g'", "'0 0 0 0 0 0 0'"}) {
    const auto r = run_gift(std::string("sclerp --from ") + bad + " --to '0 0 0 1 0 0 0'");
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("error: pose '--from'"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_EQ(run_gift("sclerp --from '0 0 0 1 0 0 0' --to '0 0 0 1 0 0 0' --steps 0").exit_code, 2);
  EXPECT_EQ(run_gift("sclerp --to '0 0 0 1 0 0 0'").exit_code, 2);
}

TEST(Cli, PathRebuildEndsAtGoalWithSameTimes) {
  const std::string demo = ::testing::TempDir() + "/cli_demo.txt";
  {
    std::ofstream f(demo);
    f << "# demo\n0 0.5 0 0.3 0 1 0 0\n0.5 0.5 0.1 0.25 0 1 0 0\n1.0 0.5 0.2 0.2 0 0.7071067811865476 "
         "0.7071067811865476 0\n";
  }
  const auto r = run_gift("path rebuild --demo " + demo + " --goal '0.4 -0.2 0.1 0 0 1 0'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  const PoseTrajectory out = read_pose_trajectory(in, "output");
  const PoseTrajectory in_demo = read_pose_trajectory(demo);
  ASSERT_EQ(out.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out[i].t_s, in_demo[i].t_s, 1e-12);
  EXPECT_POSE_NEAR(out.back().X_WG, parse_pose("0.4 -0.2 0.1 0 0 1 0", "goal"), 1e-8);
  for (int i = 0; i < 2; ++i) {
    EXPECT_POSE_NEAR(out[i].X_WG.conjugate() * out[i + 1].X_WG,
                     in_demo[i].X_WG.conjugate() * in_demo[i + 1].X_WG, 1e-7);
  }
  std::remove(demo.c_str());
}

TEST(Cli, PathRebuildRejectsBadFiles) {
  const std::string demo = ::testing::TempDir() + "/cli_bad_demo.txt";
  {
    std::ofstream f(demo);
    f << "0 0 0 0 1 0 0 0\n0.1 0 0 0 1 0 0\n";
  }
  auto r = run_gift("path rebuild --demo " + demo + " --goal '0 0 0 1 0 0 0'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  r = run_gift("path rebuild --demo /nonexistent.txt --goal '0 0 0 1 0 0 0'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.txt"), std::string::npos) << r.err;
  std::remove(demo.c_str());
}

TEST(Cli, BenchMotionPrintsFigures) {
  const std::string json = ::testing::TempDir() + "/bench_motion.json";
  const auto r = run_gift("bench motion --repeats 1 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sclerp_ns"), std::string::npos);
  EXPECT_NE(r.out.find("rebuild_10k_ms"), std::string::npos);
  EXPECT_NE(testing::read_file(json).find("\"rebuild_10k_ms\""), std::string::npos);
  std::remove(json.c_str());
}

}  // namespace
}  // namespace gift
