// MujocoRobot::follow_pose_trajectory_in_contact on the test arm: the pads
// (fingertips 30 mm beyond the TCP) pressed on the table top (z = 0.1 m).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gift/robot/move_to.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/world/mjcf_model.h"
#include "tests/sim/backend/test_arm.h"

namespace sim {
namespace {

using gift::DualQuaternion;
using gift::StatusCode;

ModelPtr arm_model() {
  static ModelPtr m = load_mjcf_string(testing::test_arm_mjcf(false), "test_arm_noblock.xml");
  return m;
}

constexpr double kTableZ = 0.1, kTipBelowTcp = 0.03;

// The TCP pointing down (z_G = -z_W) with the fingertips `tip_z` above the table.
DualQuaternion down_at(double x, double y, double tip_z) {
  return DualQuaternion::from_position_quaternion(Eigen::Vector3d(x, y, kTableZ + kTipBelowTcp + tip_z),
                                                  Eigen::Quaterniond(0, 1, 0, 0));
}

// Down to tip_z_end (negative: into the table), then a 4 cm stroke along x.
gift::PoseTrajectory press_path(double tip_z_end) {
  return {{0.0, down_at(0.55, 0.0, 0.02)}, {1.0, down_at(0.55, 0.0, tip_z_end)}, {3.0, down_at(0.59, 0.0, tip_z_end)}};
}

MujocoRobot* started_above_table(MujocoRobot& robot) {
  EXPECT_TRUE(robot.start().ok());
  EXPECT_TRUE(robot.move_gripper(0.0).ok());  // closed: the pads side by side
  const gift::Status s = gift::move_to_pose(robot, down_at(0.55, 0.0, 0.02), 3.0);
  EXPECT_TRUE(s.ok()) << s.message();
  return &robot;
}

TEST(ForceLimitedTracking, TooDeepPathYieldsToTheForceLimit) {
  MujocoRobot robot(arm_model());
  started_above_table(robot);
  gift::ContactForceSpec spec;
  spec.force_n = 8.0;
  spec.admittance_m_s_per_n = 4e-3;
  spec.max_speed_m_s = 0.08;
  gift::ContactForceReport c;
  gift::TrackingReport r;
  const gift::Status s = robot.follow_pose_trajectory_in_contact(press_path(-0.01), spec, &r, &c);
  ASSERT_TRUE(s.ok()) << s.message();
  const double F = -spec.direction_W.dot(robot.environment_force_W());
  std::printf("limit: final push %.2f N, max %.1f N, mean %.2f N, contact %.0f %%, offset %.1f..%.1f mm\n", F,
              c.max_force_n, c.mean_force_n, 100 * c.contact_fraction, 1e3 * c.min_offset_m, 1e3 * c.max_offset_m);
  EXPECT_NEAR(F, 8.0, 1.5);
  EXPECT_LT(c.mean_force_n, 20.0);  // incl. the touchdown transient (plain tracking: > 40 N at the end)
  EXPECT_NEAR(c.min_offset_m, -0.01, 0.004);  // yielded by the path's depth into the table
  EXPECT_EQ(c.max_offset_m, 0.0);             // a limit never goes beyond the path
  // The stroke still ran along x.
  EXPECT_NEAR(robot.tcp_pose().translation().x(), 0.59, 0.002);
}

TEST(ForceLimitedTracking, ShallowPathSearchesForTheSurface) {
  MujocoRobot robot(arm_model());
  started_above_table(robot);
  gift::ContactForceSpec spec;
  spec.force_n = 8.0;
  spec.max_advance_m = 0.012;
  spec.admittance_m_s_per_n = 4e-3;
  spec.max_speed_m_s = 0.08;
  gift::ContactForceReport c;
  const gift::Status s = robot.follow_pose_trajectory_in_contact(press_path(0.006), spec, nullptr, &c);
  ASSERT_TRUE(s.ok()) << s.message();
  const double F = -spec.direction_W.dot(robot.environment_force_W());
  std::printf("search: final push %.2f N, max %.1f N, offset %.1f..%.1f mm, final %.1f mm\n", F, c.max_force_n,
              1e3 * c.min_offset_m, 1e3 * c.max_offset_m, 1e3 * c.final_offset_m);
  EXPECT_NEAR(F, 8.0, 1.5);
  EXPECT_NEAR(c.final_offset_m, 0.006, 0.003);  // advanced by the gap to the table
  EXPECT_LE(c.max_offset_m, spec.max_advance_m + 1e-12);
}

TEST(ForceLimitedTracking, PlainTrackingPressesFarHarder) {
  // The reason for the mode: the same too-deep path tracked stiffly.
  MujocoRobot robot(arm_model());
  started_above_table(robot);
  const gift::Status s = robot.follow_pose_trajectory(press_path(-0.01));
  const double F = robot.environment_force_W().z();
  std::printf("plain: %s, push %.1f N\n", s.message().c_str(), F);
  EXPECT_GT(F, 40.0);
}

TEST(ForceLimitedTracking, BadSpecIsInvalidArgument) {
  MujocoRobot robot(arm_model());
  started_above_table(robot);
  gift::ContactForceSpec spec;
  spec.force_n = -1.0;
  EXPECT_EQ(robot.follow_pose_trajectory_in_contact(press_path(0.0), spec).code, StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sim
