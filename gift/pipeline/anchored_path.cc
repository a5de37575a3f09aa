#include "gift/pipeline/anchored_path.h"

#include <algorithm>
#include <vector>

#include "gift/core/error.h"
#include "gift/core/screw.h"

namespace gift {

PoseTrajectory anchored_path(const PoseTrajectory& demo, const DualQuaternion& X_start, const DualQuaternion& x_goal,
                             int ref_index, double rotation_weight_m_per_rad) {
  check_pose_trajectory(demo, "task path");
  if (ref_index < 0) throw InputError("anchored path reference index", "must be >= 0");
  if (!(rotation_weight_m_per_rad >= 0.0)) throw InputError("anchored path rotation weight", "must be >= 0 (m/rad)");
  const size_t ref = std::min(size_t(ref_index), demo.size() - 1);
  // Progress along the demonstrated path (m).
  std::vector<double> L(demo.size(), 0.0);
  for (size_t i = 1; i < demo.size(); ++i)
    L[i] = L[i - 1] + translation_distance(demo[i - 1].X_WG, demo[i].X_WG) +
           rotation_weight_m_per_rad * rotation_angle_between(demo[i - 1].X_WG, demo[i].X_WG);
  const DualQuaternion g_start = (X_start * demo.front().X_WG.conjugate()).normalized();
  const DualQuaternion g_goal = (x_goal * demo[ref].X_WG.conjugate()).normalized();
  PoseTrajectory out = demo;
  for (size_t i = 0; i < demo.size(); ++i) {
    double s = 1.0;
    if (i < ref && L[ref] > 0.0) {
      const double u = std::clamp(L[i] / L[ref], 0.0, 1.0);
      s = u * u * (3.0 - 2.0 * u);
    }
    const DualQuaternion g = s <= 0.0 ? g_start : (s >= 1.0 ? g_goal : sclerp(g_start, g_goal, s));
    out[i].X_WG = (g * demo[i].X_WG).normalized();
  }
  return out;
}

}  // namespace gift
