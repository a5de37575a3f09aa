// `gift sim teach` and `gift sim replay`: the command-line contract.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/motion/pose_trajectory.h"
#include "sim/demo/demonstration.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

using gift::testing::read_file;
using gift::testing::run_gift;

const std::string kSource = GIFT_SOURCE_DIR;

TEST(SimTeachCli, TeachThenReplayTheShippedPickAndPlace) {
  const std::string demo = ::testing::TempDir() + "/cli_pick_place_demo.txt";
  const std::string json = ::testing::TempDir() + "/cli_replay.json";
  auto r = run_gift("sim teach " + kSource + "/scenes/table.xml --waypoints " + kSource +
                    "/scenarios/teach/table_pick_place.txt --out " + demo);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("gripper events    2"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("sim teach:"), std::string::npos) << "progress goes to stderr";
  // The demonstration's pose lines are a plain pose trajectory.
  const gift::PoseTrajectory poses = gift::read_pose_trajectory(demo);
  EXPECT_EQ(poses.size(), 1200u);  // 0 .. 11.99 s at 100 Hz (last waypoint 11.5 s + 0.5 s)
  EXPECT_NE(read_file(demo).find("# scene: " + kSource + "/scenes/table.xml"), std::string::npos);

  r = run_gift("sim replay " + demo + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("position error"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_LT(j["max_mm"].get<double>(), 5.0);
  EXPECT_LT(j["mean_mm"].get<double>(), 2.0);
  EXPECT_LT(j["max_deg"].get<double>(), 1.0);
  std::remove(demo.c_str());
  std::remove(json.c_str());
}

TEST(SimTeachCli, BadInputsExitTwoNamingThem) {
  const std::string wp = ::testing::TempDir() + "/cli_bad_waypoints.txt";
  {
    std::ofstream f(wp);
    f << "1 0.5 0 0.3 0 1 0 0\n2 0.5 0 0.3 0 1 0 0 gripper squeeze\n";
  }
  auto r = run_gift("sim teach " + kSource + "/scenes/table.xml --waypoints " + wp + " --out /tmp/x.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  r = run_gift("sim teach /nonexistent/scene.xml --waypoints " + kSource +
               "/scenarios/teach/table_pick_place.txt --out /tmp/x.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scene.xml"), std::string::npos) << r.err;
  r = run_gift("sim replay /nonexistent/demo.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/demo.txt"), std::string::npos) << r.err;
  std::remove(wp.c_str());
}

}  // namespace
}  // namespace sim
