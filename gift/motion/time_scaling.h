// Time parameterisation under per-axis speed limits.
//
// Speeds are those of the gripper frame's origin (linear, m/s) and of its
// rotation (angular, rad/s), both along the world axes, estimated per
// segment between consecutive poses: linear = (p_b - p_a) / dt, angular =
// rotation vector of q_b q_a* over dt.
#pragma once

#include <Eigen/Core>

#include "gift/motion/pose_trajectory.h"

namespace gift {

struct SpeedLimits {
  Eigen::Vector3d linear_mps{0.25, 0.25, 0.25};  // |v_x|, |v_y|, |v_z| limits, m/s
  Eigen::Vector3d angular_radps{1.0, 1.0, 1.0};  // |w_x|, |w_y|, |w_z| limits, rad/s
};

struct AxisSpeeds {
  Eigen::Vector3d linear_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_radps = Eigen::Vector3d::Zero();
};

enum class TimeScaling {
  kPerSegment,  // stretch only the segments that are too fast
  kUniform,     // stretch the whole path by one factor (keeps the speed profile)
};

// Absolute per-axis speeds of the segment a -> b taken in dt seconds.
AxisSpeeds segment_axis_speeds(const DualQuaternion& X_a, const DualQuaternion& X_b, double dt_s);
// Per-axis maxima over all segments (zero for a single pose).
AxisSpeeds peak_axis_speeds(const PoseTrajectory& trajectory);

// New times so that no axis exceeds its limit; segments are only ever made
// longer, the first time is kept, poses are unchanged. Throws InputError
// if a limit is not positive and finite or the trajectory is malformed.
PoseTrajectory respect_speed_limits(const PoseTrajectory& trajectory, const SpeedLimits& limits,
                                    TimeScaling scaling = TimeScaling::kPerSegment);

void check_speed_limits(const SpeedLimits& limits);

}  // namespace gift
