// The task part of a grasp skill rebuilt between two anchors.
//
// The paper rebuilds the task path at its goal, x'_i = g x_i with
// g = x_goal x_ref* (NOTES.md), and blends in from the robot's actual pose
// over the first seconds. After a grasp that is not where the demonstration
// grasped, that blend slides the held object along the table to where the
// demonstrated lift began (the demo path holds, then lifts): a marker or a
// block dragged on the table slips in the hand. Here the anchor itself moves
// along the path: y_i = g(s_i) x_i with
//   g(s) = ScLERP(g_start, g_goal; s),  g_start = X_start x_0*  (y_0 = X_start),
// and s_i the smoothstep of the path's progress from x_0 towards x_c
// (translation plus rotation_weight_m_per_rad x angle, summed along the
// demonstrated poses), 1 from x_c on (there y_i = g_goal x_i, the paper's
// rebuild: the skill's contact part is exact). x_c starts the contact phase
// that ends at x_ref (the EIF pose is the phase's last pose: the end of a
// wipe, of a drawn square, a put-down): going back from x_ref, the poses
// whose TCP height along normal_W stays within contact_band_m of x_ref's. While the demonstration holds
// still after the grasp, s stays 0 and the hand stays on the object; the
// lift starts as demonstrated, and the change of anchor is spread over the
// transfer. Frame-invariant: a change of world frame A (every pose A x)
// gives A y_i (ScLERP is bi-invariant); of tool frame B (x B) gives y_i B.
#pragma once

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/motion/pose_trajectory.h"

namespace gift {

// demo: the demonstrated task poses (W), at least one; ref_index: the pose
// that must land on x_goal (clamped to the last). Same times as demo.
// Throws InputError for a malformed path, a negative ref_index or weight.
// normal_W: the EIF plane's normal (any length > 0).
PoseTrajectory anchored_path(const PoseTrajectory& demo, const DualQuaternion& X_start, const DualQuaternion& x_goal,
                             int ref_index, const Eigen::Vector3d& normal_W, double contact_band_m = 0.01,
                             double rotation_weight_m_per_rad = 0.05);

// The index of x_c above (0 <= x_c <= ref, ref clamped to the last pose).
int contact_phase_start(const PoseTrajectory& demo, int ref_index, const Eigen::Vector3d& normal_W,
                        double contact_band_m);

}  // namespace gift
