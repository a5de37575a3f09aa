// Joining the robot's actual start pose to a rebuilt path with ScLERP
// (paper eq. x_r(tau) = x_eff (x_eff* x'_i)^tau).
#pragma once

#include "gift/core/dual_quaternion.h"
#include "gift/motion/pose_trajectory.h"
#include "gift/motion/time_scaling.h"

namespace gift {

struct BlendOptions {
  double duration_s = 1.0;  // time over which the start offset fades out, s
};

// Blends from X_WG_start into `path` over the first duration_s seconds:
//   y(t) = ScLERP(x'(t) D, x'(t); w(t)),  D = x'_0* X_WG_start,
// i.e. y(t) = x'(t) D^(1 - w(t)), with w the smoothstep 3s^2 - 2s^3 of
// s = (t - t_0) / duration_s clamped to [0, 1]. y(t_0) = X_WG_start, and
// after duration_s the path is followed exactly. Each y is a ScLERP between
// the path pose carried by the start offset and the path pose itself, so the
// result is invariant to the choice of world and tool frames. Same times as
// the path. Throws InputError for a malformed path, start or duration.
PoseTrajectory blend_from_start(const PoseTrajectory& path, const DualQuaternion& X_WG_start,
                                const BlendOptions& options = {});

// A ScLERP segment from X_WG_from to X_WG_to starting at t0_s, sampled every
// sample_period_s, timed with the smoothstep s(t) so that it starts and
// ends at rest, and as short as the speed limits allow (never shorter than
// one sample). Throws InputError for bad poses, limits or period.
PoseTrajectory screw_segment(const DualQuaternion& X_WG_from, const DualQuaternion& X_WG_to,
                             double t0_s, const SpeedLimits& limits,
                             double sample_period_s = 0.01);

}  // namespace gift
