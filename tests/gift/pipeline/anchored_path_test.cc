// The task path anchored at the actual grasp: it starts at the robot's pose,
// holds still while the demonstration holds, follows the paper's rebuild
// g_goal x_i from the start of the contact phase on, and is invariant to the
// world frame.
#include "gift/pipeline/anchored_path.h"

#include <random>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

// Hold at the grasp (z = 0.02), lift to 0.15, carry, go down to 0.05 and
// slide there (the contact phase), 10 ms apart.
PoseTrajectory demo_task() {
  PoseTrajectory p;
  const Eigen::Quaterniond q(0, 0.7071068, 0.7071068, 0);
  auto add = [&](double x, double y, double z) {
    p.push_back({0.01 * double(p.size()), DualQuaternion::from_position_quaternion(Eigen::Vector3d(x, y, z), q.normalized())});
  };
  for (int i = 0; i < 20; ++i) add(0.45, 0.2, 0.02);
  for (int i = 1; i <= 30; ++i) add(0.45, 0.2, 0.02 + 0.13 * i / 30.0);
  for (int i = 1; i <= 40; ++i) add(0.45 + 0.1 * i / 40.0, 0.2 - 0.3 * i / 40.0, 0.15);
  for (int i = 1; i <= 20; ++i) add(0.55, -0.1, 0.15 - 0.1 * i / 20.0);
  for (int i = 1; i <= 30; ++i) add(0.55 + 0.06 * i / 30.0, -0.1, 0.05);
  return p;
}

TEST(AnchoredPath, StartsAtTheHandHoldsThenEndsOnThePapersRebuild) {
  const PoseTrajectory demo = demo_task();
  const int ref = int(demo.size()) - 1;
  EXPECT_EQ(contact_phase_start(demo, ref, Eigen::Vector3d::UnitZ(), 0.012), 20 + 30 + 40 + 17);  // the descent from 6 cm
  std::mt19937_64 rng(3);
  const DualQuaternion X_start = testing::random_pose_with_angle(rng, 0.3, 0.1) * demo.front().X_WG;
  const DualQuaternion x_goal = testing::random_pose_with_angle(rng, 0.2, 0.1) * demo.back().X_WG;
  const PoseTrajectory y = anchored_path(demo, X_start, x_goal, ref, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(y.size(), demo.size());
  EXPECT_TRUE(testing::PoseNear(y.front().X_WG, X_start, 1e-9));
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(testing::PoseNear(y[size_t(i)].X_WG, X_start, 1e-9)) << i;  // the hold
  const DualQuaternion g_goal = (x_goal * demo.back().X_WG.conjugate()).normalized();
  for (size_t i = size_t(contact_phase_start(demo, ref, Eigen::Vector3d::UnitZ(), 0.01)); i < demo.size(); ++i)
    EXPECT_TRUE(testing::PoseNear(y[i].X_WG, g_goal * demo[i].X_WG, 1e-9)) << i;
  EXPECT_TRUE(testing::PoseNear(y.back().X_WG, x_goal, 1e-9));
  for (size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i].t_s, demo[i].t_s);
  // No jumps: neighbouring poses stay close (the demo's steps are <= 7.9 mm).
  for (size_t i = 1; i < y.size(); ++i) EXPECT_LT(translation_distance(y[i - 1].X_WG, y[i].X_WG), 0.015) << i;
}

TEST(AnchoredPath, StartOnTheRebuildGivesTheRebuildAndAWorldChangeMovesIt) {
  const PoseTrajectory demo = demo_task();
  const int ref = int(demo.size()) - 1;
  std::mt19937_64 rng(9);
  const DualQuaternion g = testing::random_pose(rng, 0.2);
  const PoseTrajectory y = anchored_path(demo, g * demo.front().X_WG, g * demo.back().X_WG, ref, Eigen::Vector3d::UnitZ());
  for (size_t i = 0; i < y.size(); ++i) EXPECT_TRUE(testing::PoseNear(y[i].X_WG, g * demo[i].X_WG, 1e-9)) << i;
  // World change A: every pose and the normal moved by A -> every result moved by A.
  const DualQuaternion A = testing::random_pose(rng, 0.5);
  const DualQuaternion X_start = testing::random_pose_with_angle(rng, 0.3, 0.1) * demo.front().X_WG;
  const DualQuaternion x_goal = testing::random_pose_with_angle(rng, 0.2, 0.1) * demo.back().X_WG;
  PoseTrajectory demo_A = demo;
  for (TimedPose& p : demo_A) p.X_WG = A * p.X_WG;
  const PoseTrajectory a = anchored_path(demo, X_start, x_goal, ref, Eigen::Vector3d::UnitZ());
  const PoseTrajectory b = anchored_path(demo_A, A * X_start, A * x_goal, ref, A.transform_vector(Eigen::Vector3d::UnitZ()));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(testing::PoseNear(A * a[i].X_WG, b[i].X_WG, 1e-8)) << i;
}

TEST(AnchoredPath, BadInputIsAnInputError) {
  const PoseTrajectory demo = demo_task();
  EXPECT_THROW(anchored_path({}, DualQuaternion(), DualQuaternion(), 0, Eigen::Vector3d::UnitZ()), InputError);
  EXPECT_THROW(anchored_path(demo, DualQuaternion(), DualQuaternion(), 0, Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(contact_phase_start(demo, -1, Eigen::Vector3d::UnitZ(), 0.01), InputError);
  EXPECT_THROW(anchored_path(demo, DualQuaternion(), DualQuaternion(), 0, Eigen::Vector3d::UnitZ(), -1.0), InputError);
}

}  // namespace
}  // namespace gift
