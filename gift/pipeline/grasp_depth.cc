#include "gift/pipeline/grasp_depth.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"

namespace gift {

GraspDepthShift demo_depth_grasp(const DualQuaternion& X_WG, const DualQuaternion& X_WG_ref, double max_shift_m) {
  if (!std::isfinite(max_shift_m) || max_shift_m < 0.0)
    throw InputError("grasp depth max_shift_m", "must be finite and >= 0 m", "0 turns the depth shift off");
  GraspDepthShift r;
  const Eigen::Vector3d z_G = X_WG.transform_vector(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d p = X_WG.translation();
  r.wanted_m = z_G.dot(X_WG_ref.translation() - p);
  r.shift_m = std::clamp(r.wanted_m, -max_shift_m, 0.0);
  r.X_WG = r.shift_m == 0.0 ? X_WG
                            : DualQuaternion::from_position_quaternion(p + r.shift_m * z_G, X_WG.rotation().normalized());
  return r;
}

}  // namespace gift
