#include "gift/motion/path_rebuild.h"

#include "gift/core/error.h"

namespace gift {
namespace {

void check_inputs(const PoseTrajectory& demo, const DualQuaternion& X_WG_goal) {
  check_pose_trajectory(demo, "demonstrated path");
  if (!X_WG_goal.all_finite() || !X_WG_goal.is_unit(1e-6)) {
    throw InputError("goal pose", "is not a finite unit dual quaternion");
  }
}

}  // namespace

PoseTrajectory rebuild_path(const PoseTrajectory& demo, const DualQuaternion& X_WG_goal) {
  check_inputs(demo, X_WG_goal);
  const DualQuaternion g = X_WG_goal * demo.back().X_WG.conjugate();
  PoseTrajectory out(demo.size());
  for (size_t i = 0; i < demo.size(); ++i) {
    out[i].t_s = demo[i].t_s;
    out[i].X_WG = (g * demo[i].X_WG).normalized();
  }
  out.back().X_WG = X_WG_goal;
  return out;
}

PoseTrajectory rebuild_path_recursive(const PoseTrajectory& demo,
                                      const DualQuaternion& X_WG_goal) {
  check_inputs(demo, X_WG_goal);
  PoseTrajectory out(demo.size());
  out.back() = {demo.back().t_s, X_WG_goal};
  for (size_t i = demo.size() - 1; i > 0; --i) {
    const DualQuaternion delta_i = demo[i - 1].X_WG.conjugate() * demo[i].X_WG;
    out[i - 1].t_s = demo[i - 1].t_s;
    out[i - 1].X_WG = (out[i].X_WG * delta_i.conjugate()).normalized();
  }
  return out;
}

}  // namespace gift
