#include "gift/perception/object_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/convex_hull_2d.h"
#include "gift/core/error.h"

namespace gift {

ObjectFrame object_frame(const TriangleMesh& mesh_W, const Eigen::Vector3d& up_W) {
  if (!(up_W.norm() > 0)) throw InputError("object frame 'up' direction", "must be non-zero");
  double area = 0.0, volume = 0.0;
  Eigen::Vector3d area_moment = Eigen::Vector3d::Zero();    // sum A_f * centroid_f
  Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero();  // sum V_tet * centroid_tet
  for (int f = 0; f < mesh_W.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh_W.V.row(mesh_W.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh_W.V.row(mesh_W.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh_W.V.row(mesh_W.F(f, 2)).transpose();
    const double A = 0.5 * (b - a).cross(c - a).norm();
    area += A;
    area_moment += A * (a + b + c) / 3.0;
    // Tetrahedron (origin, a, b, c): volume det[a b c] / 6, centroid (a + b + c) / 4.
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    volume_moment += v * (a + b + c) / 4.0;
  }
  if (!(area > 0) || !std::isfinite(area)) {
    throw InputError("mesh '" + mesh_W.name + "'", "has no faces of positive area",
                     "an object frame needs a surface");
  }
  const bool closed_volume = volume > 1e-12 * std::pow(area, 1.5);
  const Eigen::Vector3d origin =
      closed_volume ? Eigen::Vector3d(volume_moment / volume) : Eigen::Vector3d(area_moment / area);

  // z = up; the footprint (vertices projected along z) in a plane basis e1, e2.
  const Eigen::Vector3d z = up_W.normalized();
  const Eigen::Vector3d e1 =
      (std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(z).normalized();
  const Eigen::Vector3d e2 = z.cross(e1);
  std::vector<Eigen::Vector2d> footprint;
  footprint.reserve(size_t(mesh_W.num_vertices()));
  for (int i = 0; i < mesh_W.num_vertices(); ++i) {
    const Eigen::Vector3d p = mesh_W.V.row(i).transpose();
    footprint.emplace_back(p.dot(e1), p.dot(e2));
  }
  // Minimum-area bounding rectangle (its sides lie along a hull edge):
  // x along its longer side.
  const std::vector<Eigen::Vector2d> hull = convex_hull_2d(footprint);
  Eigen::Vector2d best_dir(1, 0);
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
    if (edge.norm() < 1e-15) continue;
    const Eigen::Vector2d u = edge.normalized(), v(-u.y(), u.x());
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    for (const auto& q : hull) {
      u0 = std::min(u0, q.dot(u)), u1 = std::max(u1, q.dot(u));
      v0 = std::min(v0, q.dot(v)), v1 = std::max(v1, q.dot(v));
    }
    const double a = (u1 - u0) * (v1 - v0);
    if (a < best_area * (1 - 1e-9)) {
      best_area = a;
      best_dir = (u1 - u0) >= (v1 - v0) ? u : v;
    }
  }
  Eigen::Vector3d x = best_dir.x() * e1 + best_dir.y() * e2;
  // Sign of x: its first coordinate of magnitude > 1e-6 is positive.
  for (int k = 0; k < 3; ++k) {
    if (std::abs(x[k]) > 1e-6) {
      if (x[k] < 0) x = -x;
      break;
    }
  }
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R << x, y, z;
  auto extent = [&](const Eigen::Vector3d& axis) {
    const Eigen::VectorXd t = mesh_W.V * axis;
    return t.maxCoeff() - t.minCoeff();
  };
  ObjectFrame out;
  out.X_WO = DualQuaternion::from_position_quaternion(origin, Eigen::Quaterniond(R).normalized());
  out.size_m = Eigen::Vector3d(extent(x), extent(y), extent(z));
  return out;
}

}  // namespace gift
