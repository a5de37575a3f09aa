#include "gift/robot/move_to.h"

#include <algorithm>
#include <cmath>

#include "gift/core/screw.h"

namespace gift {

PoseTrajectory screw_motion(const DualQuaternion& X_WG_start, const DualQuaternion& X_WG_goal,
                            double duration_s, double rate_hz) {
  const int n = std::max(1, int(std::ceil(duration_s * rate_hz)));
  PoseTrajectory out(size_t(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double u = double(i) / n;
    const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    out[i].t_s = u * duration_s;
    out[i].X_WG = sclerp(X_WG_start, X_WG_goal, s).normalized();
  }
  return out;
}

Status move_to_pose(RobotInterface& robot, const DualQuaternion& X_WG_goal, double duration_s,
                    TrackingReport* report) {
  if (!X_WG_goal.all_finite() || !X_WG_goal.is_unit(1e-6)) {
    return Status::Error(StatusCode::kInvalidArgument, "goal pose is not a finite unit dual quaternion");
  }
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) {
    return Status::Error(StatusCode::kInvalidArgument, "duration must be positive and finite");
  }
  RobotState state;
  Status s = robot.read_state(state);
  if (!s.ok()) return s;
  return robot.follow_pose_trajectory(screw_motion(state.X_WG, X_WG_goal, duration_s), report);
}

}  // namespace gift
