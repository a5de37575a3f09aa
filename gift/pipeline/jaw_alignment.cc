#include "gift/pipeline/jaw_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/pipeline/goal_pose.h"

namespace gift {

double normal_spread_deg(const TriangleMesh& mesh_W, const Eigen::VectorXd& f, double delta) {
  if (f.size() != mesh_W.num_vertices())
    throw InputError("region function", "has " + std::to_string(f.size()) + " values for " +
                                            std::to_string(mesh_W.num_vertices()) + " vertices");
  const Eigen::MatrixX3d N = vertex_normals(mesh_W);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double w = 0.0;
  for (int i = 0; i < mesh_W.num_vertices(); ++i)
    if (f[i] >= delta && N.row(i).norm() > 0) mean += f[i] * N.row(i).normalized().transpose(), w += f[i];
  if (w <= 0.0 || mean.norm() < 1e-12) return 0.0;
  mean.normalize();
  double sum = 0.0;
  for (int i = 0; i < mesh_W.num_vertices(); ++i)
    if (f[i] >= delta && N.row(i).norm() > 0) {
      const double a = std::acos(std::clamp(N.row(i).normalized().dot(mean.transpose()), -1.0, 1.0));
      sum += f[i] * a * a;
    }
  return std::sqrt(sum / w) * 180.0 / M_PI;
}

JawAlignment align_jaw_with_faces(const DualQuaternion& X_WG, const Eigen::Vector3d& n_left_W,
                                  const Eigen::Vector3d& n_right_W, double spread_deg, const JawAlignOptions& o) {
  if (!(spread_deg >= 0.0)) throw InputError("jaw alignment: normal spread", "must be >= 0 deg");
  for (const auto& [name, n] : {std::pair<const char*, const Eigen::Vector3d*>{"left", &n_left_W}, {"right", &n_right_W}})
    if (!n->allFinite() || n->norm() < 1e-12)
      throw InputError(std::string("jaw alignment: ") + name + " face normal", "must be finite and non-zero",
                       "the mean normal of a non-empty finger region");
  if (!std::isfinite(o.parallel_max_deg) || o.parallel_max_deg < 0.0 || !std::isfinite(o.max_turn_deg) ||
      o.max_turn_deg < 0.0 || !std::isfinite(o.flat_max_deg) || o.flat_max_deg < 0.0)
    throw InputError("jaw alignment options", "parallel_max_deg, max_turn_deg and flat_max_deg must be finite and >= 0 deg");
  constexpr double kDeg = M_PI / 180.0;
  JawAlignment r;
  r.X_WG = X_WG;
  const Eigen::Vector3d nl = n_left_W.normalized(), nr = n_right_W.normalized();
  const Eigen::Vector3d y_G = X_WG.transform_vector(Eigen::Vector3d::UnitY()).normalized();
  const double opening_deg = std::acos(std::clamp(-nl.dot(nr), -1.0, 1.0)) / kDeg;  // 0 for parallel faces
  Eigen::Vector3d n = nl - nr;
  if (n.norm() < 1e-9) {  // the two normals equal: no common jaw direction
    r.note = "the faces' normals point the same way";
    return r;
  }
  n.normalize();
  if (n.dot(y_G) < 0.0) n = -n;
  r.turn_deg = std::acos(std::clamp(n.dot(y_G), -1.0, 1.0)) / kDeg;
  char buf[160];
  if (spread_deg > o.flat_max_deg) {
    std::snprintf(buf, sizeof buf, "the finger faces are curved (normals spread %.1f deg > %.1f)", spread_deg, o.flat_max_deg);
    r.note = buf;
    return r;
  }
  if (opening_deg > o.parallel_max_deg) {
    std::snprintf(buf, sizeof buf, "the faces are %.1f deg from parallel (> %.1f)", opening_deg, o.parallel_max_deg);
    r.note = buf;
    return r;
  }
  if (r.turn_deg > o.max_turn_deg) {
    std::snprintf(buf, sizeof buf, "the jaw axis is %.1f deg off the faces' normal (> %.1f)", r.turn_deg, o.max_turn_deg);
    r.note = buf;
    return r;
  }
  const Eigen::Matrix3d R_fix = minimal_rotation(y_G, n);
  const Eigen::Quaterniond q(R_fix * X_WG.rotation().normalized().toRotationMatrix());
  r.X_WG = DualQuaternion::from_position_quaternion(X_WG.translation(), q.normalized());
  r.applied = true;
  return r;
}

}  // namespace gift
