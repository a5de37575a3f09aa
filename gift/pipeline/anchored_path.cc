#include "gift/pipeline/anchored_path.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gift/core/error.h"
#include "gift/core/screw.h"

namespace gift {

int contact_phase_start(const PoseTrajectory& demo, int ref_index, const Eigen::Vector3d& normal_W,
                        double contact_band_m) {
  if (demo.empty()) throw InputError("task path", "is empty");
  if (ref_index < 0) throw InputError("anchored path reference index", "must be >= 0");
  if (!(normal_W.norm() > 0.0) || !normal_W.allFinite())
    throw InputError("anchored path plane normal", "must be finite and non-zero");
  if (!(contact_band_m >= 0.0)) throw InputError("anchored path contact band", "must be >= 0 (m)");
  const Eigen::Vector3d n = normal_W.normalized();
  const int ref = std::min(ref_index, int(demo.size()) - 1);
  const double h_ref = n.dot(demo[size_t(ref)].X_WG.translation());
  int c = ref;
  while (c > 0 && std::abs(n.dot(demo[size_t(c - 1)].X_WG.translation()) - h_ref) <= contact_band_m) --c;
  return c;
}

PoseTrajectory anchored_path(const PoseTrajectory& demo, const DualQuaternion& X_start, const DualQuaternion& x_goal,
                             int ref_index, const Eigen::Vector3d& normal_W, double contact_band_m,
                             double rotation_weight_m_per_rad) {
  check_pose_trajectory(demo, "task path");
  if (!(rotation_weight_m_per_rad >= 0.0)) throw InputError("anchored path rotation weight", "must be >= 0 (m/rad)");
  const size_t ref = size_t(std::min(ref_index < 0 ? 0 : ref_index, int(demo.size()) - 1));
  const size_t c = size_t(contact_phase_start(demo, ref_index, normal_W, contact_band_m));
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
    if (i < c && L[c] > 0.0) {
      const double u = std::clamp(L[i] / L[c], 0.0, 1.0);
      s = u * u * (3.0 - 2.0 * u);
    }
    const DualQuaternion g = s <= 0.0 ? g_start : (s >= 1.0 ? g_goal : sclerp(g_start, g_goal, s));
    out[i].X_WG = (g * demo[i].X_WG).normalized();
  }
  return out;
}

}  // namespace gift
