#include "gift/pipeline/axial_symmetry.h"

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

}  // namespace gift
