// Rebuilding a demonstrated path at a new goal (paper Sec. "Path
// generation", with the correction checked in NOTES.md).
//
// The paper prints x'_{i-1} = x'_n delta_i*, delta_i = x_{i-1}* x_i, which
// puts every pose one step from the goal. The correct recursion is
//   x'_n = goal,  x'_{i-1} = x'_i delta_i*,
// and it equals moving the whole demonstration rigidly:
//   x'_i = g x_i,  g = x'_n x_n*.
// Either way every relative transform x_i* x_j of the demonstration is kept.
#pragma once

#include "gift/core/dual_quaternion.h"
#include "gift/motion/pose_trajectory.h"

namespace gift {

// x'_i = g x_i with g = X_WG_goal x_n*; same times; the last pose is
// exactly X_WG_goal. Throws InputError if demo fails check_pose_trajectory
// or the goal is not a finite unit dual quaternion.
PoseTrajectory rebuild_path(const PoseTrajectory& demo, const DualQuaternion& X_WG_goal);

// The corrected recursion x'_{i-1} = x'_i delta_i*, walked back from the
// goal. Same result as rebuild_path up to rounding (which accumulates over
// the steps); kept as the paper's formulation and as a test reference.
PoseTrajectory rebuild_path_recursive(const PoseTrajectory& demo,
                                      const DualQuaternion& X_WG_goal);

}  // namespace gift
