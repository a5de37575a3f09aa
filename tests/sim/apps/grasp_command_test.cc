// `gift grasp CLOUD --json OUT`: output format, ranking, messages, errors.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/core/pose_text.h"
#include "gift/grasp/oriented_cloud.h"
#include "gift/mesh/mesh_generators.h"
#include "tests/support/run_command.h"

namespace gift {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/grasp_cli_" + name; }

TEST(GraspCommand, WritesRankedGraspsAsJson) {
  const std::string cloud = temp("box.xyz"), out = temp("box.json");
  write_oriented_cloud(sample_oriented_cloud(make_box(0.05, 0.04, 0.09, 3), 2500, 2), cloud);
  const testing::CommandResult r = testing::run_gift("grasp '" + cloud + "' --json '" + out + "' --max-grasps 8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rank  score"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(out));
  ASSERT_EQ(j.size(), 2u);  // exactly time_s and grasps
  EXPECT_GE(j.at("time_s").get<double>(), 0.0);
  const nlohmann::json& g = j.at("grasps");
  ASSERT_GE(g.size(), 1u);
  ASSERT_LE(g.size(), 8u);
  double last = 2.0;
  for (const nlohmann::json& e : g) {
    ASSERT_EQ(e.size(), 4u);
    parse_pose(e.at("pose").get<std::string>(), "pose");  // the pose text format
    EXPECT_LT(e.at("opening").get<double>(), 0.07);
    EXPECT_LE(e.at("score").get<double>(), last);
    last = e.at("score").get<double>();
    ASSERT_EQ(e.at("contacts").size(), 2u);
    ASSERT_EQ(e.at("contacts")[0].size(), 3u);
    const double dx = e["contacts"][0][0].get<double>() - e["contacts"][1][0].get<double>();
    const double dy = e["contacts"][0][1].get<double>() - e["contacts"][1][1].get<double>();
    const double dz = e["contacts"][0][2].get<double>() - e["contacts"][1][2].get<double>();
    EXPECT_NEAR(std::sqrt(dx * dx + dy * dy + dz * dz), e.at("opening").get<double>(), 0.003);
  }
  std::remove(cloud.c_str());
  std::remove(out.c_str());
}

TEST(GraspCommand, WideObjectGivesAClearMessage) {
  const std::string cloud = temp("wide.ply"), out = temp("wide.json");
  write_oriented_cloud(sample_oriented_cloud(make_box(0.15, 0.12, 0.1, 3), 2000, 2), cloud);
  const testing::CommandResult r = testing::run_gift("grasp '" + cloud + "' --json '" + out + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no grasp: no antipodal contact pair"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(out));
  EXPECT_TRUE(j.at("grasps").empty());
  std::remove(cloud.c_str());
  std::remove(out.c_str());
}

TEST(GraspCommand, BadInputExitsTwoNamingTheFile) {
  const std::string cloud = temp("xyz_only.txt");
  {
    std::ofstream f(cloud);
    f << "0 0 0\n0.01 0 0\n";
  }
  testing::CommandResult r = testing::run_gift("grasp '" + cloud + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("xyz_only.txt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("normals missing"), std::string::npos) << r.err;
  {
    std::ofstream f(cloud);
    f << "0 0 0 0 0 1\n";
  }
  r = testing::run_gift("grasp '" + cloud + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has 1 point"), std::string::npos) << r.err;
  r = testing::run_gift("grasp '" + cloud + "' --friction -1");
  EXPECT_EQ(r.exit_code, 2);
  std::remove(cloud.c_str());
  r = testing::run_gift("grasp --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--friction"), std::string::npos);
}

}  // namespace
}  // namespace gift
