// Every scene loads in MuJoCo 2.2.2, has the documented names, and steps
// from its `home` keyframe without warnings or NaN.
#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "gift/core/error.h"
#include "sim/world/mjcf_model.h"

namespace {

std::string source(const std::string& rel) { return std::string(GIFT_SOURCE_DIR) + "/" + rel; }
using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

class SceneTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneTest, LoadsHasNamesAndStepsCleanly) {
  const sim::ModelPtr model = sim::load_mjcf_file(source("scenes/" + GetParam()));
  const mjModel* m = model.get();
  for (const char* a : {"iiwa_torque1", "iiwa_torque7", "pg70_left", "pg70_right"})
    EXPECT_GE(mj_name2id(m, mjOBJ_ACTUATOR, a), 0) << a;
  for (const char* s : {"tcp", "iiwa_flange", "wrist_camera_optical"})
    EXPECT_GE(mj_name2id(m, mjOBJ_SITE, s), 0) << s;
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "wrist_camera"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "overview"), 0);
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  ASSERT_GE(key, 0);

  DataPtr d(mj_makeData(m), mj_deleteData);
  mj_resetDataKeyframe(m, d.get(), key);
  mj_forward(m, d.get());
  // At home the robot touches nothing: no contact involves a robot geom.
  for (int i = 0; i < d->ncon; ++i) {
    for (int g : {d->contact[i].geom1, d->contact[i].geom2}) {
      const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
      EXPECT_TRUE(body.rfind("iiwa_", 0) != 0 && body.rfind("pg70_", 0) != 0)
          << GetParam() << ": robot body " << body << " in contact at home";
    }
  }
  // Free objects start at rest on the table (their contacts are shallow).
  for (int i = 0; i < d->ncon; ++i) EXPECT_GT(d->contact[i].dist, -0.002) << GetParam();

  // Hold the arm with a joint PD (the backend's job; here only to keep it still).
  for (int step = 0; step < 100; ++step) {
    for (int j = 0; j < 7; ++j) {
      const int adr = m->jnt_qposadr[j], dof = m->jnt_dofadr[j];
      d->ctrl[j] = 400.0 * (m->key_qpos[key * m->nq + adr] - d->qpos[adr]) - 40.0 * d->qvel[dof] +
                   d->qfrc_bias[dof];
    }
    mj_step(m, d.get());
  }
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << GetParam() << " warning " << w;
  // Held by PD + gravity compensation the TCP stays put (well-conditioned arm dynamics).
  const int tcp = mj_name2id(m, mjOBJ_SITE, "tcp");
  EXPECT_NEAR(d->site_xpos[3 * tcp + 0], 0.55, 1e-3) << GetParam();
  EXPECT_NEAR(d->site_xpos[3 * tcp + 1], 0.0, 1e-3) << GetParam();
  EXPECT_NEAR(d->site_xpos[3 * tcp + 2], 0.41, 1e-3) << GetParam();  // home TCP with the 100 mm jaws (models/README.md)
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << GetParam();
  // Nothing fell through the table or flew off.
  for (int b = 1; b < m->nbody; ++b) {
    EXPECT_GT(d->xpos[3 * b + 2], -0.05) << mj_id2name(m, mjOBJ_BODY, b);
    EXPECT_LT(std::abs(d->xpos[3 * b]), 1.5) << mj_id2name(m, mjOBJ_BODY, b);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneTest,
                         ::testing::Values("table.xml", "wiping.xml", "drawing.xml",
                                           "button_box.xml", "clutter.xml"));

TEST(Scenes, StandaloneModelsLoad) {
  for (const char* f : {"models/iiwa14/iiwa14.xml", "models/pg70/pg70.xml", "models/iiwa14_pg70.xml"}) {
    const sim::ModelPtr m = sim::load_mjcf_file(source(f));
    EXPECT_TRUE(m) << f;
  }
}

TEST(Scenes, MassesAreThePublishedOnes) {
  const sim::ModelPtr model = sim::load_mjcf_file(source("models/iiwa14_pg70.xml"));
  const mjModel* m = model.get();
  const double link_kg[7] = {5.8, 6.4, 3.5, 3.5, 3.5, 1.8, 1.2};
  for (int i = 0; i < 7; ++i) {
    const std::string name = "iiwa_link" + std::to_string(i + 1);
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    ASSERT_GE(b, 0) << name;
    EXPECT_NEAR(m->body_mass[b], link_kg[i], 1e-9) << name;
  }
  // The PG70 is about 1 kg: palm + two fingers.
  double gripper = 0;
  for (const char* b : {"pg70_palm", "pg70_finger_left", "pg70_finger_right"})
    gripper += m->body_mass[mj_name2id(m, mjOBJ_BODY, b)];
  EXPECT_NEAR(gripper, 1.0, 1e-9);
}

TEST(Scenes, ClutterHasFourOrMoreFreeObjects) {
  const sim::ModelPtr model = sim::load_mjcf_file(source("scenes/clutter.xml"));
  int free = 0;
  for (int j = 0; j < model->njnt; ++j) free += model->jnt_type[j] == mjJNT_FREE;
  EXPECT_GE(free, 4);
}

TEST(Scenes, WipingAreaDoesNotCollide) {
  const sim::ModelPtr model = sim::load_mjcf_file(source("scenes/wiping.xml"));
  const int g = mj_name2id(model.get(), mjOBJ_GEOM, "wiping_area");
  ASSERT_GE(g, 0);
  EXPECT_EQ(model->geom_contype[g], 0);
  EXPECT_EQ(model->geom_conaffinity[g], 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_SITE, "wiping_area"), 0);
}

TEST(Scenes, ButtonSpringsBackAndSwitchesWhenPressed) {
  const sim::ModelPtr model = sim::load_mjcf_file(source("scenes/button_box.xml"));
  const mjModel* m = model.get();
  DataPtr d(mj_makeData(m), mj_deleteData);
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  const int j = mj_name2id(m, mjOBJ_JOINT, "button_joint");
  ASSERT_GE(j, 0);
  const int adr = m->jnt_qposadr[j], dof = m->jnt_dofadr[j];
  // Pressing with 5 N drives it past the switching point (-6 mm) ...
  for (int i = 0; i < 500; ++i) {
    d->qfrc_applied[dof] = -5.0;
    mj_step(m, d.get());
  }
  EXPECT_LT(d->qpos[adr], -0.006);
  // ... and releasing lets the spring return it to the top stop.
  for (int i = 0; i < 500; ++i) {
    d->qfrc_applied[dof] = 0.0;
    mj_step(m, d.get());
  }
  EXPECT_GT(d->qpos[adr], -0.001);
}

TEST(Scenes, BadMjcfGivesMujocoTextAndFileName) {
  const std::string path = ::testing::TempDir() + "/bad_scene.xml";
  std::ofstream(path) << "<mujoco><worldbody><geom type='box' size='0.1'/><body><joint type='warp'/>"
                         "</body></worldbody></mujoco>";
  try {
    sim::load_mjcf_file(path);
    FAIL() << "accepted a bad scene";
  } catch (const gift::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_scene.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("MuJoCo:"), std::string::npos) << what;
  }
}

}  // namespace
