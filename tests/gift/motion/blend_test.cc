#include "gift/motion/blend.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/core/screw.h"
#include "gift/motion/path_rebuild.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

PoseTrajectory smooth_path(std::mt19937_64& rng, int n) {
  const DualQuaternion a = testing::random_pose(rng), b = testing::random_pose(rng);
  PoseTrajectory p(n);
  for (int i = 0; i < n; ++i) p[i] = {0.01 * i, sclerp(a, b, double(i) / (n - 1))};
  return p;
}

TEST(Blend, StartsAtStartAndJoinsThePath) {
  std::mt19937_64 rng(71);
  for (int trial = 0; trial < 20; ++trial) {
    const PoseTrajectory path = smooth_path(rng, 300);  // 2.99 s
    const DualQuaternion start = testing::random_pose(rng);
    const PoseTrajectory y = blend_from_start(path, start, {1.0});
    ASSERT_EQ(y.size(), path.size());
    EXPECT_POSE_NEAR(y.front().X_WG, start, 1e-12);
    for (size_t i = 0; i < path.size(); ++i) {
      EXPECT_EQ(y[i].t_s, path[i].t_s);
      if (path[i].t_s >= 1.0) {
        EXPECT_POSE_NEAR(y[i].X_WG, path[i].X_WG, 1e-12);
      }
    }
  }
}

TEST(Blend, IsContinuous) {
  std::mt19937_64 rng(72);
  const PoseTrajectory path = smooth_path(rng, 300);
  const PoseTrajectory y = blend_from_start(path, testing::random_pose(rng), {1.0});
  double max_path_step = 0.0, max_blend_step = 0.0;
  for (size_t i = 1; i < y.size(); ++i) {
    max_path_step = std::max(max_path_step, translation_distance(path[i - 1].X_WG, path[i].X_WG));
    max_blend_step = std::max(max_blend_step, translation_distance(y[i - 1].X_WG, y[i].X_WG));
  }
  // The offset fades over 100 steps: no jump, only a bounded extra step.
  EXPECT_LT(max_blend_step, max_path_step + 0.2);
}

TEST(Blend, IsInvariantToWorldAndToolFrames) {
  std::mt19937_64 rng(73);
  for (int trial = 0; trial < 20; ++trial) {
    const PoseTrajectory path = smooth_path(rng, 120);
    const DualQuaternion start = testing::random_pose(rng);
    const DualQuaternion g = testing::random_pose(rng), h = testing::random_pose(rng);
    PoseTrajectory moved = path;
    for (auto& p : moved) p.X_WG = g * p.X_WG * h;
    const PoseTrajectory y = blend_from_start(path, start, {0.8});
    const PoseTrajectory y_moved = blend_from_start(moved, g * start * h, {0.8});
    for (size_t i = 0; i < y.size(); ++i) {
      EXPECT_POSE_NEAR(y_moved[i].X_WG, g * y[i].X_WG * h, 1e-10);
    }
  }
}

TEST(Blend, ScrewSegmentRespectsLimitsAndEnds) {
  std::mt19937_64 rng(74);
  SpeedLimits limits;
  limits.linear_mps = {0.2, 0.1, 0.3};
  limits.angular_radps = {0.5, 0.5, 1.0};
  for (int trial = 0; trial < 20; ++trial) {
    const DualQuaternion a = testing::random_pose(rng, 0.3), b = testing::random_pose(rng, 0.3);
    const PoseTrajectory s = screw_segment(a, b, 2.0, limits, 0.01);
    EXPECT_EQ(s.front().t_s, 2.0);
    EXPECT_POSE_NEAR(s.front().X_WG, a, 1e-12);
    EXPECT_POSE_NEAR(s.back().X_WG, b, 1e-10);
    const AxisSpeeds peak = peak_axis_speeds(s);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(peak.linear_mps[k], limits.linear_mps[k] * (1 + 1e-9));
      EXPECT_LE(peak.angular_radps[k], limits.angular_radps[k] * (1 + 1e-9));
    }
    // Every sample lies on the screw from a to b.
    const DualQuaternion relative = shortest(a.conjugate() * b);
    const ScrewParameters screw = screw_parameters(relative);
    for (const TimedPose& p : s) {
      const ScrewParameters part = screw_parameters(shortest(a.conjugate() * p.X_WG));
      if (part.angle_rad > 1e-6) {
        EXPECT_TRUE(part.axis.isApprox(screw.axis, 1e-6));
      }
    }
  }
}

TEST(Blend, RejectsBadInput) {
  std::mt19937_64 rng(75);
  const PoseTrajectory path = smooth_path(rng, 10);
  EXPECT_THROW(blend_from_start(path, DualQuaternion::identity(), {0.0}), InputError);
  const DualQuaternion nan_pose(Eigen::Quaterniond(1, 0, 0, 0), Eigen::Quaterniond(0, NAN, 0, 0));
  EXPECT_THROW(blend_from_start(path, nan_pose, {}), InputError);
  EXPECT_THROW(screw_segment(nan_pose, DualQuaternion::identity(), 0.0, {}), InputError);
  EXPECT_THROW(screw_segment(DualQuaternion::identity(), DualQuaternion::identity(), 0.0, {}, 0.0),
               InputError);
}

}  // namespace
}  // namespace gift
