#include "sim/backend/mujoco_robot.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/robot/move_to.h"
#include "sim/world/mjcf_compose.h"
#include "sim/world/mjcf_model.h"
#include "tests/sim/backend/test_arm.h"

namespace sim {
namespace {

using gift::StatusCode;

ModelPtr arm_model(bool with_block = true) {
  static ModelPtr with = load_mjcf_string(testing::test_arm_mjcf(true), "test_arm.xml");
  static ModelPtr without = load_mjcf_string(testing::test_arm_mjcf(false), "test_arm_noblock.xml");
  return with_block ? with : without;
}

gift::DualQuaternion shifted(const gift::DualQuaternion& X, const Eigen::Vector3d& dp_W,
                             const Eigen::Vector3d& rotvec_W) {
  const double a = rotvec_W.norm();
  const Eigen::Quaterniond dq =
      a > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(a, rotvec_W / a)) : Eigen::Quaterniond::Identity();
  return gift::DualQuaternion::from_position_quaternion(X.translation() + dp_W,
                                                        (dq * X.rotation()).normalized());
}

TEST(MujocoRobot, NotStartedIsNotReady) {
  MujocoRobot robot(arm_model(false));
  gift::RobotState s;
  EXPECT_EQ(robot.read_state(s).code, StatusCode::kNotReady);
  EXPECT_EQ(robot.wait(0.1).code, StatusCode::kNotReady);
}

TEST(MujocoRobot, HoldsHomeStill) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  const gift::DualQuaternion X0 = robot.tcp_pose();
  const gift::Status s = robot.wait(1.0);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_LT(gift::translation_distance(X0, robot.tcp_pose()), 1e-4);
}

TEST(MujocoRobot, TrackingConvergesToReachablePoses) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  const gift::DualQuaternion X0 = robot.tcp_pose();
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> moves = {
      {{0.1, 0.1, 0.1}, {0.0, 0.0, 0.5}},
      {{-0.1, -0.15, 0.05}, {0.3, 0.0, 0.0}},
      {{0.05, 0.2, -0.05}, {0.0, -0.3, 0.2}},
  };
  for (const auto& [dp, dr] : moves) {
    const gift::DualQuaternion goal = shifted(X0, dp, dr);
    gift::TrackingReport report;
    const gift::Status s = gift::move_to_pose(robot, goal, 2.0, &report);
    ASSERT_TRUE(s.ok()) << s.message();
    EXPECT_LT(gift::translation_distance(robot.tcp_pose(), goal), 0.002);
    EXPECT_LT(gift::rotation_angle_between(robot.tcp_pose(), goal), 0.5 * M_PI / 180.0);
    EXPECT_LT(report.final_position_error_m, 0.001);
    std::printf("max err %.2f mm %.3f deg, mean %.2f mm, duration %.2f s\n",
                1e3 * report.max_position_error_m, report.max_rotation_error_rad * 180 / M_PI,
                1e3 * report.mean_position_error_m, report.duration_s);
  }
}

TEST(MujocoRobot, UnreachableGoalReturnsStatusNotHang) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  const gift::DualQuaternion X0 = robot.tcp_pose();
  const gift::DualQuaternion goal = gift::DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(1.6, 0.0, 0.4), X0.rotation());
  const double t0 = robot.time_s();
  const gift::Status s = gift::move_to_pose(robot, goal, 2.0);
  EXPECT_EQ(s.code, StatusCode::kUnreachable) << s.message();
  EXPECT_NE(s.reason.find("mm"), std::string::npos) << s.reason;
  EXPECT_LT(robot.time_s() - t0, 2.0 + 2.1);  // trajectory + settle timeout
  // Still healthy: it can come back.
  EXPECT_TRUE(gift::move_to_pose(robot, X0, 3.0).ok());
}

TEST(MujocoRobot, ArmHittingAnObstacleIsACollision) {
  // A post next to the elbow; swinging the arm sideways drives link 4 into it.
  const ModelPtr m = load_mjcf_string(
      insert_into_mjcf(testing::test_arm_mjcf(false),
                       "<worldbody><geom name='post' type='box' pos='0.15 0.2 0.7' size='0.03 0.03 0.3'/>"
                       "</worldbody>",
                       "post"),
      "test_arm_post.xml");
  MujocoRobot robot(m);
  ASSERT_TRUE(robot.start().ok());
  const gift::DualQuaternion X0 = robot.tcp_pose();
  const gift::Status s =
      gift::move_to_pose(robot, shifted(X0, Eigen::Vector3d(-0.1, 0.45, 0.0), Eigen::Vector3d::Zero()), 2.0);
  EXPECT_EQ(s.code, StatusCode::kCollision) << s.message();
  EXPECT_NE(s.reason.find("link"), std::string::npos) << s.reason;
  // It stops there and holds (after bouncing off the post a little).
  const gift::DualQuaternion X_stop = robot.tcp_pose();
  ASSERT_TRUE(robot.wait(0.5).ok());
  EXPECT_LT(gift::translation_distance(X_stop, robot.tcp_pose()), 0.03);
}

TEST(MujocoRobot, JointLimitsRespectedWhileTracking) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  const Eigen::VectorXd lo = robot.lower_limits(), hi = robot.upper_limits();
  double worst_violation = 0.0;
  robot.set_observer([&](const mjModel*, mjData* d) {
    for (int i = 0; i < 7; ++i) {
      worst_violation = std::max({worst_violation, lo[i] - d->qpos[i], d->qpos[i] - hi[i]});
    }
  });
  // Rolling the tool about its own axis by 3 x 110 deg needs joint 7 past +-175 deg.
  gift::Status s;
  for (int k = 0; k < 3 && s.ok(); ++k) {
    const gift::DualQuaternion X = robot.tcp_pose();
    const Eigen::Vector3d z_W = X.rotation() * Eigen::Vector3d::UnitZ();
    s = gift::move_to_pose(robot, shifted(X, Eigen::Vector3d::Zero(), 1.92 * z_W), 2.0);
  }
  EXPECT_EQ(s.code, StatusCode::kJointLimit) << s.message();
  EXPECT_NE(s.reason.find("joint"), std::string::npos) << s.reason;
  EXPECT_LE(worst_violation, 0.0) << "a joint left its range";
}

TEST(MujocoRobot, JointTrajectoryBeyondLimitIsRejected) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  gift::RobotState st;
  ASSERT_TRUE(robot.read_state(st).ok());
  gift::JointTrajectory traj = {{0.0, st.joints.q}, {1.0, st.joints.q}};
  traj[1].q[3] = 2.5;  // beyond +-120 deg
  const gift::Status s = robot.follow_joint_trajectory(traj);
  EXPECT_EQ(s.code, StatusCode::kJointLimit) << s.message();
  EXPECT_NE(s.reason.find("joint 4"), std::string::npos) << s.reason;

  traj[1].q = st.joints.q;
  traj[1].q[6] += 2.5;  // 2.5 rad in 1 s: above joint 7 135 deg/s x 0.9 = 2.12 rad/s
  const gift::Status fast = robot.follow_joint_trajectory(traj);
  EXPECT_EQ(fast.code, StatusCode::kInvalidArgument) << fast.message();
  EXPECT_NE(fast.reason.find("joint 7"), std::string::npos) << fast.reason;

  traj[1].q = st.joints.q;
  traj[1].q[0] += 0.5;
  traj[1].q[5] -= 0.3;
  const gift::Status ok = robot.follow_joint_trajectory(traj);
  ASSERT_TRUE(ok.ok()) << ok.message();
  ASSERT_TRUE(robot.read_state(st).ok());
  EXPECT_LT((st.joints.q - traj[1].q).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(MujocoRobot, NanInCommandsIsAStatusWithReason) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  const gift::DualQuaternion X0 = robot.tcp_pose();
  gift::PoseTrajectory traj = gift::screw_motion(X0, X0, 1.0, 10.0);
  traj[5].X_WG = gift::DualQuaternion(Eigen::Quaterniond(NAN, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0));
  gift::Status s = robot.follow_pose_trajectory(traj);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.reason.find("pose 5"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("not finite"), std::string::npos) << s.reason;

  gift::RobotState st;
  ASSERT_TRUE(robot.read_state(st).ok());
  gift::JointTrajectory jt = {{0.0, st.joints.q}, {1.0, st.joints.q}};
  jt[1].q[2] = NAN;
  s = robot.follow_joint_trajectory(jt);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.reason.find("not finite"), std::string::npos) << s.reason;
  EXPECT_EQ(robot.move_gripper(NAN).code, StatusCode::kInvalidArgument);
  EXPECT_EQ(robot.grasp(NAN).code, StatusCode::kInvalidArgument);
  // Times that do not increase, a start far from the TCP.
  gift::PoseTrajectory back = gift::screw_motion(X0, X0, 1.0, 10.0);
  back[3].t_s = back[2].t_s;
  EXPECT_EQ(robot.follow_pose_trajectory(back).code, StatusCode::kInvalidArgument);
  const gift::DualQuaternion far = shifted(X0, Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d::Zero());
  s = robot.follow_pose_trajectory(gift::screw_motion(far, far, 1.0));
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.reason.find("blend"), std::string::npos) << s.reason;
  // Nothing of that moved the robot.
  EXPECT_LT(gift::translation_distance(robot.tcp_pose(), X0), 1e-6);
}

// Puts the block between the open pads and holds it there (zero velocity)
// until `pinned` turns false.
void pin_block_in_gripper(MujocoRobot& robot, const bool& pinned) {
  const mjModel* m = robot.model();
  const int j = mj_name2id(m, mjOBJ_JOINT, "block_free");
  const int qa = m->jnt_qposadr[j], va = m->jnt_dofadr[j];
  const int site = robot.tcp_site_id();
  robot.set_pre_step([=, &pinned](const mjModel*, mjData* d) {
    if (!pinned) return;
    Eigen::Matrix3d R;
    const mjtNum* x = d->site_xmat + 9 * site;
    R << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
    const Eigen::Quaterniond q(R);
    for (int k = 0; k < 3; ++k) d->qpos[qa + k] = d->site_xpos[3 * site + k];
    d->qpos[qa + 3] = q.w(), d->qpos[qa + 4] = q.x(), d->qpos[qa + 5] = q.y(), d->qpos[qa + 6] = q.z();
    for (int k = 0; k < 6; ++k) d->qvel[va + k] = 0.0;
  });
}

// With grasp_closing_speed_m_s the fingers close no faster than that until
// they stall on the block, which is then held (unlimited they reach 1-2 m/s).
TEST(MujocoRobot, GraspClosingSpeedIsLimited) {
  for (const double v : {0.0, 0.05}) {
    MujocoRobotOptions o;
    o.grasp_closing_speed_m_s = v;
    MujocoRobot robot(arm_model(true), o);
    ASSERT_TRUE(robot.start().ok());
    ASSERT_TRUE(robot.move_gripper(0.06).ok());
    bool pinned = true;
    pin_block_in_gripper(robot, pinned);
    ASSERT_TRUE(robot.wait(0.05).ok());
    double fastest = 0.0;
    const mjModel* m = robot.model();
    const int dof[2] = {m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_left")],
                        m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_right")]};
    robot.set_observer([&](const mjModel*, mjData* d) {
      for (int k : dof) fastest = std::max(fastest, std::abs(d->qvel[k]));
    });
    const gift::Status g = robot.grasp(40.0);
    ASSERT_TRUE(g.ok()) << g.message();
    EXPECT_TRUE(robot.object_held());
    EXPECT_NEAR(robot.gripper_width_m(), 0.04, 0.002);
    if (v > 0) EXPECT_LT(fastest, 1.2 * v) << "m/s";
    else EXPECT_GT(fastest, 0.1) << "m/s: the unlimited close is fast";
  }
}

TEST(MujocoRobot, GripperClosesOnBlockAndReportsHeld) {
  MujocoRobot robot(arm_model(true));
  ASSERT_TRUE(robot.start().ok());
  EXPECT_FALSE(robot.object_held());
  ASSERT_TRUE(robot.move_gripper(0.06).ok());
  EXPECT_NEAR(robot.gripper_width_m(), 0.06, 0.001);
  bool pinned = true;
  pin_block_in_gripper(robot, pinned);
  ASSERT_TRUE(robot.wait(0.05).ok());
  const gift::Status g = robot.grasp(40.0);
  ASSERT_TRUE(g.ok()) << g.message();
  pinned = false;
  gift::RobotState st;
  ASSERT_TRUE(robot.read_state(st).ok());
  EXPECT_TRUE(st.object_held);
  EXPECT_NEAR(st.gripper_width_m, 0.04, 0.002);  // the 40 mm block
  // Lift: the block comes along.
  const int block = mj_name2id(robot.model(), mjOBJ_BODY, "block");
  const double z0 = robot.data()->xpos[3 * block + 2];
  const gift::DualQuaternion X = robot.tcp_pose();
  ASSERT_TRUE(gift::move_to_pose(robot, shifted(X, Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::Zero()), 1.0)
                  .ok());
  mj_kinematics(robot.model(), robot.data());
  EXPECT_NEAR(robot.data()->xpos[3 * block + 2] - z0, 0.1, 0.005);
  EXPECT_TRUE(robot.object_held());
  // Opening releases it.
  ASSERT_TRUE(robot.move_gripper(0.07).ok());
  ASSERT_TRUE(robot.wait(0.2).ok());
  EXPECT_FALSE(robot.object_held());
}

TEST(MujocoRobot, SqueezingAStaticBodyIsNotHolding) {
  // A fixed plate (a body without joints, welded to the world) between the pads.
  MujocoRobot probe(arm_model(false));
  ASSERT_TRUE(probe.start().ok());
  const Eigen::Vector3d p = probe.tcp_pose().translation();
  char plate[256];
  std::snprintf(plate, sizeof plate,
                "<worldbody><body name='plate' pos='%.6f %.6f %.6f'><geom type='box' size='0.01 0.01 0.01'/>"
                "</body></worldbody>",
                p.x(), p.y(), p.z());
  const ModelPtr m = load_mjcf_string(insert_into_mjcf(testing::test_arm_mjcf(false), plate, "plate"),
                                      "test_arm_plate.xml");
  MujocoRobot robot(m);
  ASSERT_TRUE(robot.start().ok());
  const gift::Status s = robot.grasp(30.0);
  EXPECT_EQ(s.code, StatusCode::kGraspFailed) << s.message();
  EXPECT_NEAR(robot.gripper_width_m(), 0.02, 0.002);  // stopped on the 20 mm plate
  EXPECT_FALSE(robot.object_held());
}

// A 10 mm object, narrower than the servo can squeeze with the asked force
// (its target stops at the closed stop: kp q = 3000 N/m x 5 mm = 15 N per
// finger), still gets the full grasp force on each pad, with the closing
// speed limited and without (the rest is applied on the finger joint while
// the finger touches the object); without that, the servo's 15 N.
TEST(MujocoRobot, NarrowObjectGetsTheFullGraspForce) {
  for (const auto& [v, full] : {std::pair<double, bool>{0.0, true}, {0.05, true}, {0.0, false}}) {
    // The test arm's 40 mm block made 10 mm thin across the jaws (y), with the
    // scenes' stiff object contacts (scene_builder.cc).
    std::string xml = testing::test_arm_mjcf(true);
    const std::string block_size = "name=\"block\" type=\"box\" size=\"0.02 0.02 0.02\"";
    ASSERT_NE(xml.find(block_size), std::string::npos);
    xml.replace(xml.find(block_size), block_size.size(), "name=\"block\" type=\"box\" size=\"0.01 0.005 0.01\" priority=\"1\" solref=\"0.005 1\" solimp=\"0.95 0.99 0.001\"");
    const ModelPtr m = load_mjcf_string(xml, "test_arm_thin.xml");
    MujocoRobotOptions o;
    o.grasp_closing_speed_m_s = v;
    o.grasp_full_force_below_stop = full;
    MujocoRobot robot(m, o);
    ASSERT_TRUE(robot.start().ok());
    ASSERT_TRUE(robot.move_gripper(0.03).ok());
    bool pinned = true;
    pin_block_in_gripper(robot, pinned);
    const gift::Status g = robot.grasp(40.0);
    ASSERT_TRUE(g.ok()) << g.message();
    ASSERT_TRUE(robot.wait(0.2).ok());
    EXPECT_NEAR(robot.gripper_width_m(), 0.01, 0.001);
    const mjModel* mm = robot.model();
    const mjData* d = robot.data();
    const int block = mj_name2id(mm, mjOBJ_GEOM, "block");
    const int pad[2] = {mj_name2id(mm, mjOBJ_GEOM, "pad_left"), mj_name2id(mm, mjOBJ_GEOM, "pad_right")};
    double normal[2] = {0.0, 0.0};
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      for (int k = 0; k < 2; ++k)
        if ((con.geom1 == pad[k] && con.geom2 == block) || (con.geom2 == pad[k] && con.geom1 == block)) {
          mjtNum f[6];
          mj_contactForce(mm, d, c, f);
          normal[k] += f[0];
        }
    }
    for (int k = 0; k < 2; ++k) {
      if (full) EXPECT_NEAR(normal[k], 40.0, 4.0) << "pad " << k << " N, closing speed " << v;
      else EXPECT_LT(normal[k], 25.0) << "pad " << k << " N: the servo alone, at its closed stop";
    }
    pinned = false;
  }
}

TEST(MujocoRobot, GraspOnNothingFails) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  const gift::Status s = robot.grasp(30.0);
  EXPECT_EQ(s.code, StatusCode::kGraspFailed) << s.message();
  EXPECT_LT(robot.gripper_width_m(), 0.002);
}

// Everything MuJoCo integrates, compared bit for bit.
bool same_state(const mjModel* m, const mjData* a, const mjData* b) {
  return a->time == b->time && std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * m->nq) == 0 &&
         std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * m->nv) == 0 &&
         std::memcmp(a->act, b->act, sizeof(mjtNum) * m->na) == 0 &&
         std::memcmp(a->ctrl, b->ctrl, sizeof(mjtNum) * m->nu) == 0 &&
         std::memcmp(a->qacc_warmstart, b->qacc_warmstart, sizeof(mjtNum) * m->nv) == 0;
}

void scripted_run(MujocoRobot& robot, unsigned seed) {
  ASSERT_TRUE(robot.start(seed, 0.05).ok());
  ASSERT_TRUE(robot.move_gripper(0.06).ok());
  bool pinned = true;
  pin_block_in_gripper(robot, pinned);
  ASSERT_TRUE(robot.grasp(40.0).ok());
  pinned = false;
  const gift::DualQuaternion X = robot.tcp_pose();
  ASSERT_TRUE(gift::move_to_pose(robot, shifted(X, Eigen::Vector3d(0.1, -0.1, 0.1), Eigen::Vector3d(0, 0, 0.4)), 1.0)
                  .ok());
  robot.set_pre_step({});
}

TEST(MujocoRobot, DeterministicBitwise) {
  const ModelPtr m = arm_model(true);
  MujocoRobot a(m), b(m);
  scripted_run(a, 3);
  scripted_run(b, 3);
  EXPECT_TRUE(same_state(m.get(), a.data(), b.data()));
  // A reset trial on a used robot equals a fresh one.
  scripted_run(a, 3);
  EXPECT_TRUE(same_state(m.get(), a.data(), b.data()));
  // Another seed: another start, so another state (the test can fail).
  scripted_run(b, 4);
  EXPECT_FALSE(same_state(m.get(), a.data(), b.data()));
}

TEST(MujocoRobot, ObservingDoesNotChangeThePhysics) {
  const ModelPtr m = arm_model(false);
  MujocoRobot a(m), b(m);
  ASSERT_TRUE(a.start().ok());
  ASSERT_TRUE(b.start().ok());
  const gift::DualQuaternion X = a.tcp_pose();
  const gift::DualQuaternion goal = shifted(X, Eigen::Vector3d(0.05, 0.1, 0.0), Eigen::Vector3d(0, 0, 0.3));
  gift::RobotState st;
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE(a.wait(0.05).ok());
    ASSERT_TRUE(a.read_state(st).ok());  // forward kinematics in between steps
  }
  ASSERT_TRUE(b.wait(0.5).ok());
  ASSERT_TRUE(gift::move_to_pose(a, goal, 1.0).ok());
  ASSERT_TRUE(gift::move_to_pose(b, goal, 1.0).ok());
  EXPECT_TRUE(same_state(m.get(), a.data(), b.data()));
}

TEST(MujocoRobot, DivergenceEndsTheRunWithReason) {
  // A blow-up injected into the state (what an unstable controller or a
  // bad contact produces): MuJoCo flags it, the run ends with the reason.
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  robot.set_pre_step([](const mjModel*, mjData* d) {
    if (d->time > 0.1) d->qvel[2] = NAN;
  });
  const gift::DualQuaternion X = robot.tcp_pose();
  const gift::Status s =
      gift::move_to_pose(robot, shifted(X, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::Zero()), 0.5);
  EXPECT_EQ(s.code, StatusCode::kDiverged) << s.message();
  EXPECT_NE(s.reason.find("MuJoCo warning"), std::string::npos) << s.reason;
  gift::RobotState st;
  EXPECT_EQ(robot.read_state(st).code, StatusCode::kNotReady);  // stopped until start()
  robot.set_pre_step({});
  EXPECT_TRUE(robot.start().ok());
}

TEST(MujocoRobot, RunawayJointSpeedIsDivergence) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  robot.set_pre_step([](const mjModel*, mjData* d) {
    if (d->time > 0.1) d->qvel[6] = 50.0;  // rad/s, far beyond any iiwa joint
  });
  const gift::Status s = robot.wait(0.5);
  EXPECT_EQ(s.code, StatusCode::kDiverged) << s.message();
  EXPECT_NE(s.reason.find("speed"), std::string::npos) << s.reason;
}

TEST(MujocoRobot, MissingNamesAreInputErrors) {
  MujocoRobotOptions o;
  o.tcp_site = "no_such_site";
  try {
    MujocoRobot robot(arm_model(false), o);
    FAIL() << "accepted a missing site";
  } catch (const gift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_site"), std::string::npos) << e.what();
  }
}

TEST(MujocoRobot, DepthRendererHookReplacesTheSensor) {
  MujocoRobot robot(arm_model(false));
  ASSERT_TRUE(robot.start().ok());
  robot.set_depth_renderer([](const mjModel*, mjData*, gift::DepthImage&) {
    return gift::Status::Error(StatusCode::kFailed, "sensor unplugged");
  });
  gift::DepthImage image;
  const gift::Status s = robot.capture_depth(image);
  EXPECT_EQ(s.code, StatusCode::kFailed);
  EXPECT_EQ(s.reason, "sensor unplugged");
}

}  // namespace
}  // namespace sim
