#include "gift/robot/move_to.h"

#include <cmath>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "gift/core/screw.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

// A robot without physics: it records what it is asked to follow and
// jumps there. Shows the interface needs nothing from a simulator.
class RecordingRobot : public RobotInterface {
 public:
  Status start() override { started = true; return Status::Ok(); }
  Status stop() override { started = false; return Status::Ok(); }
  int num_joints() const override { return 7; }
  Eigen::VectorXd lower_limits() const override { return Eigen::VectorXd::Constant(7, -1); }
  Eigen::VectorXd upper_limits() const override { return Eigen::VectorXd::Constant(7, 1); }
  Status read_state(RobotState& s) override {
    if (!started) return Status::Error(StatusCode::kNotReady, "not started");
    s.X_WG = X;
    return Status::Ok();
  }
  Status follow_pose_trajectory(const PoseTrajectory& t, TrackingReport* r) override {
    followed = t;
    X = t.back().X_WG;
    if (r) r->samples = int(t.size());
    return Status::Ok();
  }
  Status follow_joint_trajectory(const JointTrajectory&) override { return Status::Ok(); }
  Status wait(double) override { return Status::Ok(); }
  Status move_gripper(double) override { return Status::Ok(); }
  Status grasp(double) override { return Status::Ok(); }
  Status capture_depth(DepthImage&) override {
    return Status::Error(StatusCode::kNotReady, "no camera");
  }
  bool started = false;
  DualQuaternion X;
  PoseTrajectory followed;
};

TEST(ScrewMotion, EndsAtTheGoalAtRestAlongOneScrew) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const DualQuaternion a = testing::random_pose(rng, 0.5);
    const DualQuaternion b = testing::random_pose(rng, 0.5);
    const PoseTrajectory p = screw_motion(a, b, 2.0, 50.0);
    ASSERT_EQ(p.size(), 101u);
    EXPECT_POSE_NEAR(p.front().X_WG, a, 1e-9);
    EXPECT_POSE_NEAR(p.back().X_WG, b, 1e-9);
    EXPECT_DOUBLE_EQ(p.back().t_s, 2.0);
    for (size_t i = 1; i < p.size(); ++i) EXPECT_GT(p[i].t_s, p[i - 1].t_s);
    // At rest at both ends: the first and last steps are much shorter than the middle one.
    const double first = translation_distance(p[0].X_WG, p[1].X_WG) + rotation_angle_between(p[0].X_WG, p[1].X_WG);
    const double mid = translation_distance(p[50].X_WG, p[51].X_WG) + rotation_angle_between(p[50].X_WG, p[51].X_WG);
    const double last = translation_distance(p[99].X_WG, p[100].X_WG) + rotation_angle_between(p[99].X_WG, p[100].X_WG);
    EXPECT_LT(first, 0.01 * mid + 1e-12);
    EXPECT_LT(last, 0.01 * mid + 1e-12);
    // Every pose lies on the screw from a to b: a* p_i is a power of a* b.
    const DualQuaternion rel = a.conjugate() * b;
    const ScrewParameters sp = screw_parameters(shortest(rel));
    const ScrewParameters si = screw_parameters(shortest(a.conjugate() * p[30].X_WG));
    if (sp.angle_rad > 1e-3) {
      EXPECT_NEAR(std::abs(si.axis.dot(sp.axis)), 1.0, 1e-6);
    }
  }
}

TEST(MoveToPose, FollowsScrewMotionFromTheCurrentPose) {
  RecordingRobot robot;
  const DualQuaternion goal =
      DualQuaternion::from_position_quaternion(Eigen::Vector3d(0.5, 0.1, 0.3), Eigen::Quaterniond(0, 1, 0, 0));
  EXPECT_EQ(move_to_pose(robot, goal, 1.0).code, StatusCode::kNotReady);
  ASSERT_TRUE(robot.start().ok());
  TrackingReport r;
  ASSERT_TRUE(move_to_pose(robot, goal, 1.0, &r).ok());
  EXPECT_POSE_NEAR(robot.followed.front().X_WG, DualQuaternion::identity(), 1e-12);
  EXPECT_POSE_NEAR(robot.X, goal, 1e-9);
  EXPECT_EQ(r.samples, 101);
  const DualQuaternion bad(Eigen::Quaterniond(NAN, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0));
  const Status s = move_to_pose(robot, bad, 1.0);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_FALSE(s.reason.empty());
  EXPECT_EQ(move_to_pose(robot, goal, -1.0).code, StatusCode::kInvalidArgument);
}

TEST(Status, CodesHaveDistinctNamesAndMessages) {
  std::set<std::string> names;
  for (int c = int(StatusCode::kOk); c <= int(StatusCode::kFailed); ++c) {
    names.insert(to_string(StatusCode(c)));
  }
  EXPECT_EQ(names.size(), size_t(int(StatusCode::kFailed) + 1));
  EXPECT_EQ(Status::Ok().message(), "ok");
  EXPECT_EQ(Status::Error(StatusCode::kJointLimit, "joint 4").message(), "joint_limit: joint 4");
  EXPECT_FALSE(Status::Error(StatusCode::kTimeout, "x").ok());
}

}  // namespace
}  // namespace gift
