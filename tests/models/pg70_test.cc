// The PG70 model: jaws reach their stroke, and the pads hold a block against
// gravity (the gripper hangs approach-down from its stand in models/pg70/pg70.xml).
#include <cmath>
#include <sstream>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/world/mjcf_model.h"

namespace {

using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

// The gripper plus, optionally, a free 4 x 4 x 6 cm block centred on the TCP
// (the TCP is at z = 0.5 - 0.17 = 0.33 m). MuJoCo 2.2.2 prefixes includes with
// the main file's directory: an in-memory main file (no directory) can include
// the model by its absolute path.
sim::ModelPtr gripper_world(bool with_block) {
  std::ostringstream xml;
  xml << "<mujoco><option timestep='0.002' integrator='implicit' cone='elliptic' "
         "impratio='10'/><include file='"
      << GIFT_SOURCE_DIR << "/models/pg70/pg70.xml'/>"
      << (with_block ? "<worldbody><body name='block' pos='0 0 0.33'><freejoint/>"
                       "<geom type='box' size='0.02 0.02 0.03' mass='0.3' "
                       "friction='0.8 0.005 0.0001'/></body></worldbody>"
                     : "")
      << "</mujoco>";
  return sim::load_mjcf_string(xml.str(), "pg70_world.xml");
}

TEST(Pg70, JawsTravelTheirStroke) {
  const sim::ModelPtr model = gripper_world(false);
  const mjModel* m = model.get();
  DataPtr d(mj_makeData(m), mj_deleteData);
  const int left = mj_name2id(m, mjOBJ_ACTUATOR, "pg70_left");
  const int right = mj_name2id(m, mjOBJ_ACTUATOR, "pg70_right");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  for (double target : {0.035, 0.0, 0.02}) {
    d->ctrl[left] = d->ctrl[right] = target;
    for (int i = 0; i < 500; ++i) mj_step(m, d.get());
    EXPECT_NEAR(d->qpos[0], target, 5e-4) << target;
    EXPECT_NEAR(d->qpos[1], target, 5e-4) << target;
  }
  // The TCP lies midway between the pads' inner faces (width = q_left + q_right).
  mj_forward(m, d.get());
  const int tcp = mj_name2id(m, mjOBJ_SITE, "tcp");
  const int pad_l = mj_name2id(m, mjOBJ_GEOM, "pg70_pad_left");
  const int pad_r = mj_name2id(m, mjOBJ_GEOM, "pg70_pad_right");
  ASSERT_GE(tcp, 0);
  const Eigen::Vector3d p_tcp(d->site_xpos + 3 * tcp);
  const Eigen::Vector3d mid = 0.5 * (Eigen::Vector3d(d->geom_xpos + 3 * pad_l) +
                                     Eigen::Vector3d(d->geom_xpos + 3 * pad_r));
  EXPECT_NEAR((p_tcp - mid).norm(), 0.0, 1e-9);
  const double gap = (Eigen::Vector3d(d->geom_xpos + 3 * pad_l) - Eigen::Vector3d(d->geom_xpos + 3 * pad_r)).norm() -
                     2 * m->geom_size[3 * pad_l + 1];
  EXPECT_NEAR(gap, d->qpos[0] + d->qpos[1], 1e-9);
}

TEST(Pg70, PadsHoldABlockAgainstGravity) {
  const sim::ModelPtr model = gripper_world(true);
  const mjModel* m = model.get();
  DataPtr d(mj_makeData(m), mj_deleteData);
  d->qpos[0] = d->qpos[1] = 0.035;  // open, block hanging between the pads
  d->ctrl[0] = d->ctrl[1] = 0.0;    // close: 3000 N/m x 20 mm = 60 N per jaw
  for (int i = 0; i < 250; ++i) mj_step(m, d.get());
  const double z_grasped = d->qpos[2 + 2];  // block z after closing
  EXPECT_NEAR(d->qpos[0], 0.02, 1e-3);    // the pads rest on the 40 mm block
  for (int i = 0; i < 1000; ++i) mj_step(m, d.get());
  EXPECT_NEAR(d->qpos[2 + 2], z_grasped, 5e-4);  // 2 s later: no slip (< 0.5 mm)
  EXPECT_NEAR(d->qpos[2 + 2], 0.33, 3e-3);
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0);
}

}  // namespace
