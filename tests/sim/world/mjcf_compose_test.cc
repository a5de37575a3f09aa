#include "sim/world/mjcf_compose.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace sim {
namespace {

TEST(MjcfCompose, AddsElementsAndKeepsRelativeIncludes) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream part(dir + "/compose_part.xml");
    part << "<mujoco><worldbody><body name='a'><freejoint/><geom size='0.1' mass='1'/></body></worldbody></mujoco>";
    std::ofstream main(dir + "/compose_main.xml");
    main << "<mujoco><include file='compose_part.xml'/></mujoco>";
  }
  const ModelPtr m = load_mjcf_file_with(
      dir + "/compose_main.xml", "<worldbody><body name='hand' mocap='true'/></worldbody>");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "a"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "hand"), 0);
  EXPECT_EQ(m->nmocap, 1);
  std::remove((dir + "/compose_part.xml").c_str());
  std::remove((dir + "/compose_main.xml").c_str());
}

TEST(MjcfCompose, BadFileGivesMujocoTextAndFileName) {
  const std::string path = ::testing::TempDir() + "/compose_bad.xml";
  {
    std::ofstream f(path);
    f << "<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>";
  }
  for (int with_extra = 0; with_extra < 2; ++with_extra) {
    try {
      if (with_extra) {
        load_mjcf_file_with(path, "<worldbody/>");
      } else {
        load_mjcf_file(path);
      }
      FAIL() << "accepted a broken model";
    } catch (const gift::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("MuJoCo:"), std::string::npos) << what;
      EXPECT_NE(what.find("nonsense"), std::string::npos) << what;
    }
  }
  EXPECT_THROW(insert_into_mjcf("<mujoco>", "<worldbody/>", "x"), gift::InputError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace sim
