#include "gift/perception/object_frame.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "gift/core/error.h"

namespace gift {

ObjectFrame object_frame(const TriangleMesh& mesh_W, const Eigen::Vector3d& up_W) {
  double area = 0.0, volume = 0.0;
  Eigen::Vector3d area_moment = Eigen::Vector3d::Zero();    // sum A_f * centroid_f
  Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero();  // sum V_tet * centroid_tet
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();         // integral of x x^T dA
  for (int f = 0; f < mesh_W.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh_W.V.row(mesh_W.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh_W.V.row(mesh_W.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh_W.V.row(mesh_W.F(f, 2)).transpose();
    const double A = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    area += A;
    area_moment += A * s / 3.0;
    // Exact over the triangle (mid-edge quadrature): (A/12)(a a^T + b b^T + c c^T + s s^T).
    second += (A / 12.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    // Tetrahedron (origin, a, b, c): volume det[a b c] / 6, centroid s / 4.
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    volume_moment += v * s / 4.0;
  }
  if (!(area > 0) || !std::isfinite(area)) {
    throw InputError("mesh '" + mesh_W.name + "'", "has no faces of positive area",
                     "an object frame needs a surface");
  }
  const Eigen::Vector3d surface_centroid = area_moment / area;
  const bool closed_volume = volume > 1e-12 * std::pow(area, 1.5);
  const Eigen::Vector3d origin = closed_volume ? Eigen::Vector3d(volume_moment / volume) : surface_centroid;
  const Eigen::Matrix3d cov = second / area - surface_centroid * surface_centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Matrix3d E = eig.eigenvectors();  // columns, ascending eigenvalues
  const Eigen::Vector3d up = up_W.normalized();

  int iz = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(E.col(i).dot(up)) > std::abs(E.col(iz).dot(up))) iz = i;
  Eigen::Vector3d z = E.col(iz);
  if (z.dot(up) < 0) z = -z;
  const int i1 = (iz + 1) % 3, i2 = (iz + 2) % 3;
  auto extent = [&](const Eigen::Vector3d& axis) {
    const Eigen::VectorXd t = mesh_W.V * axis;
    return t.maxCoeff() - t.minCoeff();
  };
  Eigen::Vector3d x = extent(E.col(i1)) >= extent(E.col(i2)) ? E.col(i1) : E.col(i2);
  // Sign of x: its first coordinate of magnitude > 1e-6 is positive.
  for (int k = 0; k < 3; ++k) {
    if (std::abs(x[k]) > 1e-6) {
      if (x[k] < 0) x = -x;
      break;
    }
  }
  x = (x - x.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R << x, y, z;

  ObjectFrame out;
  out.X_WO = DualQuaternion::from_position_quaternion(origin, Eigen::Quaterniond(R).normalized());
  out.size_m = Eigen::Vector3d(extent(x), extent(y), extent(z));
  return out;
}

}  // namespace gift
