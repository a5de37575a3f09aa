// gift sim render: the command-line contract.
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/camera/point_cloud.h"
#include "tests/support/run_command.h"

namespace {

using gift::testing::run_gift;

std::string source(const std::string& rel) { return std::string(GIFT_SOURCE_DIR) + "/" + rel; }

int ply_vertex_count(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("element vertex ", 0) == 0) return std::stoi(line.substr(15));
  }
  return -1;
}

TEST(SimRenderCommand, WritesDepthPngAndCloud) {
  const std::string dir = ::testing::TempDir();
  const auto r = run_gift("sim render '" + source("scenes/table.xml") + "' --depth " + dir +
                          "/d.png --cloud " + dir + "/c.ply --noise off --json " + dir + "/r.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int w = 0, h = 0;
  const std::vector<float> z = sim::read_depth_png_m(dir + "/d.png", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  int valid = 0;
  for (float v : z) valid += v > 0;
  EXPECT_EQ(ply_vertex_count(dir + "/c.ply"), valid);
  // The home view: the table about 0.49 m below the camera.
  EXPECT_NEAR(z[size_t(240) * 640 + 100], 0.488, 0.003);
  EXPECT_NE(r.out.find("fx 579.411"), std::string::npos) << r.out;
}

TEST(SimRenderCommand, SameSeedSameImage) {
  const std::string dir = ::testing::TempDir();
  const std::string scene = "'" + source("scenes/clutter.xml") + "'";
  for (const char* run : {"a", "b"}) {
    const auto r = run_gift("sim render " + scene + " --width 320 --height 240 --seed 5 --depth " +
                            dir + "/seed5" + run + ".png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto r = run_gift("sim render " + scene + " --width 320 --height 240 --seed 6 --depth " +
                          dir + "/seed6.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int w, h;
  const std::vector<float> a = sim::read_depth_png_m(dir + "/seed5a.png", &w, &h);
  EXPECT_EQ(a, sim::read_depth_png_m(dir + "/seed5b.png", &w, &h));
  EXPECT_NE(a, sim::read_depth_png_m(dir + "/seed6.png", &w, &h));
}

TEST(SimRenderCommand, BadInputExitsTwoAndNamesIt) {
  const std::string dir = ::testing::TempDir();
  auto r = run_gift("sim render '" + source("scenes/table.xml") + "' --camera nope --depth " + dir +
                    "/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("camera 'nope'"), std::string::npos) << r.err;
  {
    std::ofstream(dir + "/broken_scene.xml") << "<mujoco><worldbody><bogus/></worldbody></mujoco>";
  }
  r = run_gift("sim render " + dir + "/broken_scene.xml --depth " + dir + "/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken_scene.xml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("MuJoCo:"), std::string::npos) << r.err;
  r = run_gift("sim render '" + source("scenes/table.xml") + "'");  // no --depth
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--depth"), std::string::npos) << r.err;
}

}  // namespace
