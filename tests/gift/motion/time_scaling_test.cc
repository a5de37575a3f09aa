#include "gift/motion/time_scaling.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

PoseTrajectory fast_path(std::mt19937_64& rng, int n) {
  PoseTrajectory p(n);
  p[0] = {0.0, testing::random_pose(rng)};
  for (int i = 1; i < n; ++i) {
    p[i] = {0.01 * i, p[i - 1].X_WG * testing::random_pose_with_angle(rng, 0.1, 0.02)};
  }
  return p;
}

TEST(TimeScaling, SegmentSpeedsOfKnownMotion) {
  const DualQuaternion a = DualQuaternion::identity();
  const DualQuaternion b = DualQuaternion::from_position_quaternion(
      {0.1, -0.2, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  const AxisSpeeds s = segment_axis_speeds(a, b, 0.5);
  EXPECT_TRUE(s.linear_mps.isApprox(Eigen::Vector3d(0.2, 0.4, 0.0)));
  EXPECT_TRUE(s.angular_radps.isApprox(Eigen::Vector3d(0.0, 0.0, 1.0)));
}

TEST(TimeScaling, RespectsEveryAxisLimit) {
  std::mt19937_64 rng(61);
  for (auto scaling : {TimeScaling::kPerSegment, TimeScaling::kUniform}) {
    const PoseTrajectory p = fast_path(rng, 100);
    SpeedLimits limits;
    limits.linear_mps = {0.05, 0.1, 0.2};
    limits.angular_radps = {0.3, 0.5, 0.7};
    const PoseTrajectory q = respect_speed_limits(p, limits, scaling);
    const AxisSpeeds peak = peak_axis_speeds(q);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(peak.linear_mps[k], limits.linear_mps[k] * (1 + 1e-9));
      EXPECT_LE(peak.angular_radps[k], limits.angular_radps[k] * (1 + 1e-9));
    }
    EXPECT_EQ(q.front().t_s, p.front().t_s);
    for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(q[i].X_WG.coeffs(), p[i].X_WG.coeffs());
    for (size_t i = 1; i < p.size(); ++i) {
      EXPECT_GE(q[i].t_s - q[i - 1].t_s, p[i].t_s - p[i - 1].t_s - 1e-15);
    }
  }
}

TEST(TimeScaling, UniformKeepsTheSpeedProfile) {
  std::mt19937_64 rng(62);
  const PoseTrajectory p = fast_path(rng, 50);
  SpeedLimits limits;
  limits.linear_mps = Eigen::Vector3d::Constant(0.01);
  const PoseTrajectory q = respect_speed_limits(p, limits, TimeScaling::kUniform);
  const double factor = (q[1].t_s - q[0].t_s) / (p[1].t_s - p[0].t_s);
  EXPECT_GT(factor, 1.0);
  for (size_t i = 1; i < p.size(); ++i) {
    EXPECT_NEAR((q[i].t_s - q[i - 1].t_s) / (p[i].t_s - p[i - 1].t_s), factor, 1e-9);
  }
}

TEST(TimeScaling, SlowPathIsUnchanged) {
  PoseTrajectory p = {{0.0, DualQuaternion::identity()},
                      {10.0, DualQuaternion::from_translation({0.01, 0, 0})}};
  const PoseTrajectory q = respect_speed_limits(p, SpeedLimits{});
  EXPECT_EQ(q[1].t_s, 10.0);
}

TEST(TimeScaling, RejectsBadLimits) {
  PoseTrajectory p = {{0.0, DualQuaternion::identity()}};
  SpeedLimits limits;
  limits.linear_mps.x() = 0.0;
  EXPECT_THROW(respect_speed_limits(p, limits), InputError);
  limits = SpeedLimits{};
  limits.angular_radps.z() = NAN;
  EXPECT_THROW(respect_speed_limits(p, limits), InputError);
}

}  // namespace
}  // namespace gift
