#include "gift/pipeline/axial_symmetry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"

namespace gift {
namespace {

// Rows: the points turned by angle about the axis (n x 3, for nearest_rows).
Eigen::MatrixXd turned_rows(const Eigen::Matrix3Xd& points_W, const Eigen::Vector3d& c, const Eigen::Vector3d& axis,
                            double angle_rad) {
  if (!(axis.norm() > 0) || !axis.allFinite() || !c.allFinite())
    throw InputError("symmetry axis", "must be finite with a non-zero direction");
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  return ((R * (points_W.colwise() - c)).colwise() + c).transpose();
}

}  // namespace

double axial_asymmetry_m(const Eigen::Matrix3Xd& points_W, const Eigen::Vector3d& axis_point_W,
                         const Eigen::Vector3d& axis_W, double angle_rad) {
  if (points_W.cols() == 0) throw InputError("points for the symmetry test", "are empty");
  const Eigen::MatrixXd q = turned_rows(points_W, axis_point_W, axis_W, angle_rad);
  const Eigen::MatrixXd data = points_W.transpose();
  const std::vector<int> nn = nearest_rows(data, q, 1);
  double sum = 0.0;
  for (size_t i = 0; i < nn.size(); ++i) sum += (q.row(Eigen::Index(i)) - data.row(nn[i])).norm();
  return sum / double(nn.size());
}

Eigen::VectorXd turned_about_axis(const Eigen::Matrix3Xd& points_W, const Eigen::VectorXd& values,
                                  const Eigen::Vector3d& axis_point_W, const Eigen::Vector3d& axis_W,
                                  double angle_rad) {
  if (values.size() != points_W.cols())
    throw InputError("function to turn", "has " + std::to_string(values.size()) + " values for " +
                                             std::to_string(points_W.cols()) + " points");
  // p takes the value of R(-angle) p.
  const std::vector<int> nn =
      nearest_rows(points_W.transpose(), turned_rows(points_W, axis_point_W, axis_W, -angle_rad), 1);
  Eigen::VectorXd out(values.size());
  for (size_t i = 0; i < nn.size(); ++i) out[Eigen::Index(i)] = values[nn[i]];
  return out;
}

SymmetryAxis find_symmetry_axis(const Eigen::Matrix3Xd& points_W, const std::vector<double>& test_angles_rad) {
  if (points_W.cols() < 4) throw InputError("points for the symmetry axis", "need at least 4 points");
  if (!points_W.allFinite()) throw InputError("points for the symmetry axis", "contain NaN or Inf");
  if (test_angles_rad.empty()) throw InputError("symmetry test angles", "are empty", "give e.g. 45, 90, 135, 180 deg");
  SymmetryAxis best;
  best.point_W = points_W.rowwise().mean();
  const Eigen::Matrix3Xd d = points_W.colwise() - best.point_W;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(d * d.transpose());
  best.asymmetry_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = pca.eigenvectors().col(k).normalized();
    double worst = 0.0;
    for (double t : test_angles_rad) worst = std::max(worst, axial_asymmetry_m(points_W, best.point_W, a, t));
    if (worst < best.asymmetry_m) best.asymmetry_m = worst, best.axis_W = a;
  }
  return best;
}

AxialEndPose axial_end_pose(const SymmetryAxis& demo_axis, const Eigen::Vector3d& demo_eif_centroid_W,
                            const DualQuaternion& M_e, const SymmetryAxis& new_axis,
                            const Eigen::Vector3d& new_eif_centroid_W, const DualQuaternion& X_WG_grasp,
                            const DualQuaternion& x_e, double end_cone_ratio) {
  AxialEndPose out;
  // Each axis pointed at its EIF centroid; the centroid's foot on the axis.
  const auto toward = [&](const SymmetryAxis& ax, const Eigen::Vector3d& c, Eigen::Vector3d& a, Eigen::Vector3d& foot,
                          const char* which) {
    a = ax.axis_W.normalized();
    const double along = (c - ax.point_W).dot(a);
    const double off = (c - ax.point_W - along * a).norm();
    if (along < 0) a = -a;
    foot = ax.point_W + along * ax.axis_W.normalized();
    if (!(off <= end_cone_ratio * std::abs(along))) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s EIF centroid %.1f mm off the axis, %.1f mm along it: not at an end", which,
                    1e3 * off, 1e3 * std::abs(along));
      out.note = buf;
      return false;
    }
    return true;
  };
  Eigen::Vector3d a_d, foot_d, a_n, foot_n;
  if (!toward(demo_axis, demo_eif_centroid_W, a_d, foot_d, "demo") ||
      !toward(new_axis, new_eif_centroid_W, a_n, foot_n, "new"))
    return out;
  const Eigen::Vector3d a_end = M_e.rotation() * a_d;  // the demo axis at its end pose
  const Eigen::Vector3d foot_end = M_e.transform_point(foot_d);
  // R1: the smallest turn of a_n onto a_end (half turn about any normal when opposite).
  Eigen::Matrix3d R1;
  const double c = std::clamp(a_n.dot(a_end), -1.0, 1.0);
  if (c < -1.0 + 1e-12) R1 = Eigen::AngleAxisd(M_PI, a_n.unitOrthogonal()).toRotationMatrix();
  else R1 = Eigen::Quaterniond::FromTwoVectors(a_n, a_end).toRotationMatrix();
  out.tilt_rad = std::acos(c);
  // Azimuth about a_end: tr(N R_alpha) = tr(N) + sin(alpha) tr(N K) + (1 - cos(alpha)) tr(N K^2),
  // N = M R_e^T with M = R1 R_G; its maximum at alpha = atan2(tr(N K), -tr(N K^2)).
  const Eigen::Matrix3d M = R1 * X_WG_grasp.rotation().toRotationMatrix();
  const Eigen::Matrix3d R_e = x_e.rotation().toRotationMatrix();
  const Eigen::Matrix3d N = M * R_e.transpose();
  Eigen::Matrix3d K;
  K << 0, -a_end.z(), a_end.y(), a_end.z(), 0, -a_end.x(), -a_end.y(), a_end.x(), 0;
  out.azimuth_rad = std::atan2((N * K).trace(), -(N * K * K).trace());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(out.azimuth_rad, a_end).toRotationMatrix() * R1;
  const Eigen::Vector3d t = foot_end - R * foot_n;
  out.T = DualQuaternion::from_position_quaternion(t, Eigen::Quaterniond(R).normalized());
  out.residual_rad = Eigen::AngleAxisd(R_e.transpose() * R * X_WG_grasp.rotation().toRotationMatrix()).angle();
  out.used = true;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "axial end pose: axis turned %.1f deg onto the demo's end axis, %.1f deg about it; the task goal %.1f deg "
                "from the demo's",
                out.tilt_rad * 180 / M_PI, out.azimuth_rad * 180 / M_PI, out.residual_rad * 180 / M_PI);
  out.note = buf;
  return out;
}

AxialEndPose symmetric_end_pose(const Eigen::Matrix3Xd& demo_points_W, const Eigen::Vector3d& demo_eif_centroid_W,
                                const DualQuaternion& M_e, const Eigen::Matrix3Xd& new_points_W,
                                const Eigen::Vector3d& new_eif_centroid_W, const DualQuaternion& X_WG_grasp,
                                const DualQuaternion& x_e, double tolerance_m) {
  const SymmetryAxis demo = find_symmetry_axis(demo_points_W);
  const SymmetryAxis obj = find_symmetry_axis(new_points_W);
  AxialEndPose out;
  char buf[160];
  std::snprintf(buf, sizeof buf, "; axial asymmetry demo %.2f mm, object %.2f mm (tolerance %.2f mm)", 1e3 * demo.asymmetry_m,
                1e3 * obj.asymmetry_m, 1e3 * tolerance_m);
  if (demo.asymmetry_m <= tolerance_m && obj.asymmetry_m <= tolerance_m)
    out = axial_end_pose(demo, demo_eif_centroid_W, M_e, obj, new_eif_centroid_W, X_WG_grasp, x_e);
  else
    out.note = "not a body of revolution";
  out.note += buf;
  return out;
}

}  // namespace gift
