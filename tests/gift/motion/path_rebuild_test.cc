#include "gift/motion/path_rebuild.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

PoseTrajectory random_path(std::mt19937_64& rng, int n) {
  PoseTrajectory p(n);
  for (int i = 0; i < n; ++i) p[i] = {0.01 * i, testing::random_pose(rng)};
  return p;
}

TEST(PathRebuild, EndsAtTheGoalWithTheSameTimes) {
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 50; ++trial) {
    const PoseTrajectory demo = random_path(rng, 30);
    const DualQuaternion goal = testing::random_pose(rng);
    const PoseTrajectory out = rebuild_path(demo, goal);
    ASSERT_EQ(out.size(), demo.size());
    EXPECT_EQ(out.back().X_WG.coeffs(), goal.coeffs());
    for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].t_s, demo[i].t_s);
  }
}

TEST(PathRebuild, KeepsEveryRelativeTransform) {
  std::mt19937_64 rng(52);
  for (int trial = 0; trial < 20; ++trial) {
    const PoseTrajectory demo = random_path(rng, 25);
    const PoseTrajectory out = rebuild_path(demo, testing::random_pose(rng));
    for (size_t i = 0; i < demo.size(); ++i) {
      for (size_t j = 0; j < demo.size(); ++j) {
        EXPECT_POSE_NEAR(out[i].X_WG.conjugate() * out[j].X_WG,
                         demo[i].X_WG.conjugate() * demo[j].X_WG, 1e-10);
      }
    }
  }
}

TEST(PathRebuild, CorrectedRecursionEqualsRigidMotion) {
  std::mt19937_64 rng(53);
  for (int trial = 0; trial < 20; ++trial) {
    const PoseTrajectory demo = random_path(rng, 200);
    const DualQuaternion goal = testing::random_pose(rng);
    const PoseTrajectory rigid = rebuild_path(demo, goal);
    const PoseTrajectory recursive = rebuild_path_recursive(demo, goal);
    for (size_t i = 0; i < demo.size(); ++i) {
      EXPECT_POSE_NEAR(rigid[i].X_WG, recursive[i].X_WG, 1e-9);
    }
  }
}

TEST(PathRebuild, PrintedRecursionIsWrong) {
  // NOTES.md: x'_{i-1} = x'_n delta_i* puts pose i-1 one step from the goal,
  // so it differs from the rigid rebuild on any non-trivial path.
  std::mt19937_64 rng(54);
  const PoseTrajectory demo = random_path(rng, 10);
  const DualQuaternion goal = testing::random_pose(rng);
  const PoseTrajectory rigid = rebuild_path(demo, goal);
  const DualQuaternion delta_2 = demo[1].X_WG.conjugate() * demo[2].X_WG;
  const DualQuaternion printed_x1 = goal * delta_2.conjugate();
  EXPECT_FALSE(same_pose(printed_x1, rigid[1].X_WG, 1e-3));
}

TEST(PathRebuild, GoalAtTheDemoEndReproducesTheDemo) {
  std::mt19937_64 rng(55);
  const PoseTrajectory demo = random_path(rng, 40);
  const PoseTrajectory out = rebuild_path(demo, demo.back().X_WG);
  for (size_t i = 0; i < demo.size(); ++i) EXPECT_POSE_NEAR(out[i].X_WG, demo[i].X_WG, 1e-12);
}

TEST(PathRebuild, RejectsBadInput) {
  std::mt19937_64 rng(56);
  const PoseTrajectory demo = random_path(rng, 5);
  const DualQuaternion nan_goal(Eigen::Quaterniond(NAN, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0));
  EXPECT_THROW(rebuild_path(demo, nan_goal), InputError);
  EXPECT_THROW(rebuild_path({}, DualQuaternion::identity()), InputError);
  PoseTrajectory unordered = demo;
  unordered[3].t_s = 0.0;
  EXPECT_THROW(rebuild_path(unordered, DualQuaternion::identity()), InputError);
}

}  // namespace
}  // namespace gift
