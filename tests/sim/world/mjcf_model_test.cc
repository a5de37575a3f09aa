#include "sim/world/mjcf_model.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace sim {
namespace {

TEST(MjcfModel, LoadsInlineModel) {
  const ModelPtr m = load_mjcf_string(R"(
    <mujoco>
      <worldbody>
        <body name="box" pos="0 0 1">
          <freejoint/>
          <geom type="box" size="0.1 0.1 0.1" mass="1"/>
        </body>
      </worldbody>
    </mujoco>)");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nbody, 2);
  EXPECT_EQ(m->nq, 7);
}

TEST(MjcfModel, BadXmlGivesMujocoTextAndName) {
  try {
    load_mjcf_string("<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>",
                     "broken.xml");
    FAIL() << "accepted a broken model";
  } catch (const gift::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("MuJoCo:"), std::string::npos) << what;
    EXPECT_NE(what.find("nonsense"), std::string::npos) << what;
  }
}

TEST(MjcfModel, MissingFileNamesIt) {
  try {
    load_mjcf_file("/nonexistent/scene.xml");
    FAIL();
  } catch (const gift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml"), std::string::npos);
  }
}

TEST(MjcfModel, VersionIs222) { EXPECT_EQ(mujoco_version(), "2.2.2"); }

}  // namespace
}  // namespace sim
