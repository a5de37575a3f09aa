// The URDF (gift's kinematics, urdfdom) and the MJCF (MuJoCo) describe the
// same robot: forward kinematics agree over random configurations.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "gift/robot/urdf_kinematics.h"
#include "sim/world/mjcf_model.h"

namespace {

std::string source(const std::string& rel) { return std::string(GIFT_SOURCE_DIR) + "/" + rel; }

Eigen::Isometry3d site_pose(const mjModel* m, const mjData* d, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SITE, name);
  EXPECT_GE(id, 0) << name;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = d->site_xpos[3 * id + r];
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d->site_xmat[9 * id + 3 * r + c];
  }
  return X;
}

double angle_between(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

struct Agreement {
  double max_pos_m = 0, max_rot_rad = 0;
};

// Compares URDF chain base -> tip with MJCF site `site` over n random configurations
// within the joint limits (the arm joints are the model's first 7 qpos entries).
Agreement compare(const std::string& urdf, const std::string& tip, const std::string& mjcf,
                  const char* site, int n) {
  const gift::UrdfKinematics k = gift::UrdfKinematics::from_file(source(urdf), "iiwa_link0", tip);
  const sim::ModelPtr model = sim::load_mjcf_file(source(mjcf));
  const mjModel* m = model.get();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  EXPECT_EQ(k.dof(), 7);
  std::mt19937 rng(11);
  Agreement a;
  for (int trial = 0; trial < n; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) {
      std::uniform_real_distribution<double> U(k.lower_limits()[i], k.upper_limits()[i]);
      q[i] = U(rng);
      const int jid = mj_name2id(m, mjOBJ_JOINT, k.joints()[i].name.c_str());
      EXPECT_GE(jid, 0) << k.joints()[i].name;
      d->qpos[m->jnt_qposadr[jid]] = q[i];
    }
    mj_kinematics(m, d.get());
    const Eigen::Isometry3d X_urdf = k.forward(q);
    const Eigen::Isometry3d X_mjcf = site_pose(m, d.get(), site);
    a.max_pos_m = std::max(a.max_pos_m, (X_urdf.translation() - X_mjcf.translation()).norm());
    a.max_rot_rad = std::max(a.max_rot_rad, angle_between(X_urdf.linear(), X_mjcf.linear()));
  }
  std::printf("%s -> %s vs %s site %s: max |dp| %.3g m, max angle %.3g rad over %d configurations\n",
              urdf.c_str(), tip.c_str(), mjcf.c_str(), site, a.max_pos_m, a.max_rot_rad, n);
  return a;
}

TEST(FkAgreement, ArmFlange) {
  const Agreement a =
      compare("models/iiwa14/iiwa14.urdf", "iiwa_flange", "models/iiwa14/iiwa14.xml", "iiwa_flange", 500);
  EXPECT_LT(a.max_pos_m, 1e-6);
  EXPECT_LT(a.max_rot_rad, 1e-6);
}

TEST(FkAgreement, CombinedRobotFlangeTcpAndCamera) {
  for (const auto& [tip, site] : {std::pair<const char*, const char*>{"iiwa_flange", "iiwa_flange"},
                                  {"pg70_tcp", "tcp"},
                                  {"wrist_camera_optical", "wrist_camera_optical"}}) {
    const Agreement a = compare("models/iiwa14_pg70.urdf", tip, "models/iiwa14_pg70.xml", site, 300);
    EXPECT_LT(a.max_pos_m, 1e-6) << tip;
    EXPECT_LT(a.max_rot_rad, 1e-6) << tip;
  }
}

TEST(FkAgreement, JawFramesAgree) {
  // Chains to the finger links: 7 arm joints + the jaw's prismatic joint; compared with
  // the MJCF finger bodies' frames, over random arm and jaw positions.
  const sim::ModelPtr model = sim::load_mjcf_file(source("models/iiwa14_pg70.xml"));
  const mjModel* m = model.get();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  std::mt19937 rng(13);
  for (const char* finger : {"pg70_finger_left", "pg70_finger_right"}) {
    const gift::UrdfKinematics k =
        gift::UrdfKinematics::from_file(source("models/iiwa14_pg70.urdf"), "iiwa_link0", finger);
    ASSERT_EQ(k.dof(), 8);
    EXPECT_EQ(k.joints()[7].name, finger);
    EXPECT_EQ(k.joints()[7].type, gift::UrdfJointInfo::Type::kPrismatic);
    const int body = mj_name2id(m, mjOBJ_BODY, finger);
    ASSERT_GE(body, 0);
    double worst_m = 0, worst_rad = 0;
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::VectorXd q(8);
      for (int i = 0; i < 8; ++i) {
        std::uniform_real_distribution<double> U(k.lower_limits()[i], k.upper_limits()[i]);
        q[i] = U(rng);
        const int jid = mj_name2id(m, mjOBJ_JOINT, k.joints()[i].name.c_str());
        ASSERT_GE(jid, 0);
        d->qpos[m->jnt_qposadr[jid]] = q[i];
      }
      mj_kinematics(m, d.get());
      const Eigen::Isometry3d X = k.forward(q);
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = d->xmat[9 * body + 3 * r + c];
      worst_m = std::max(worst_m, (X.translation() - Eigen::Vector3d(d->xpos + 3 * body)).norm());
      worst_rad = std::max(worst_rad, angle_between(X.linear(), R));
    }
    EXPECT_LT(worst_m, 1e-6) << finger;
    EXPECT_LT(worst_rad, 1e-6) << finger;
    // Jaw limits agree.
    const int jid = mj_name2id(m, mjOBJ_JOINT, finger);
    EXPECT_NEAR(m->jnt_range[2 * jid], k.lower_limits()[7], 1e-12);
    EXPECT_NEAR(m->jnt_range[2 * jid + 1], k.upper_limits()[7], 1e-12);
  }
}

TEST(FkAgreement, LimitsAndTorquesAgree) {
  const gift::UrdfKinematics k = gift::UrdfKinematics::from_file(
      source("models/iiwa14/iiwa14.urdf"), "iiwa_link0", "iiwa_flange");
  const sim::ModelPtr model = sim::load_mjcf_file(source("models/iiwa14_pg70.xml"));
  const mjModel* m = model.get();
  for (int i = 0; i < 7; ++i) {
    const int jid = mj_name2id(m, mjOBJ_JOINT, k.joints()[i].name.c_str());
    ASSERT_GE(jid, 0);
    EXPECT_TRUE(m->jnt_limited[jid]);
    EXPECT_NEAR(m->jnt_range[2 * jid], k.lower_limits()[i], 1e-9);
    EXPECT_NEAR(m->jnt_range[2 * jid + 1], k.upper_limits()[i], 1e-9);
    const std::string act = "iiwa_torque" + std::to_string(i + 1);
    const int aid = mj_name2id(m, mjOBJ_ACTUATOR, act.c_str());
    ASSERT_GE(aid, 0) << act;
    EXPECT_EQ(m->actuator_trnid[2 * aid], jid);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * aid + 1], k.joints()[i].effort, 1e-9);
    EXPECT_NEAR(m->actuator_forcerange[2 * aid + 1], k.joints()[i].effort, 1e-9);
  }
}

TEST(FkAgreement, HomeKeyframeLooksDownAtTheTable) {
  // scenes/table.xml's `home`: TCP 0.41 m above the table at x = 0.55 (flange 0.62), approach -z_W.
  const sim::ModelPtr model = sim::load_mjcf_file(source("scenes/table.xml"));
  const mjModel* m = model.get();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  ASSERT_GE(key, 0);
  mj_resetDataKeyframe(m, d.get(), key);
  mj_kinematics(m, d.get());
  const Eigen::Isometry3d X_WG = site_pose(m, d.get(), "tcp");
  EXPECT_NEAR((X_WG.translation() - Eigen::Vector3d(0.55, 0, 0.41)).norm(), 0.0, 1e-3);  // flange 0.62 up, TCP 0.17 ahead
  EXPECT_NEAR(X_WG.linear().col(2).dot(-Eigen::Vector3d::UnitZ()), 1.0, 1e-6);
  // The camera's optical z is the approach axis.
  const Eigen::Isometry3d X_WC = site_pose(m, d.get(), "wrist_camera_optical");
  EXPECT_NEAR(X_WC.linear().col(2).dot(X_WG.linear().col(2)), 1.0, 1e-9);
}

}  // namespace
