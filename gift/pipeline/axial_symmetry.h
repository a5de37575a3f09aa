// Rotational symmetry about an object's axis, and functions turned about it.
//
// A functional map between two bottles cannot fix the azimuth about their
// axis (every azimuth is an isometry of the shape), so a transferred RIF
// lands at an arbitrary side of the new bottle, often not one the
// demonstrated approach can reach. For such objects the imitation turns
// the transferred RIF about the axis (imitation.cc): every turned copy is
// as true to the geometry as the first.
#pragma once

#include <Eigen/Core>

namespace gift {

// Mean distance (m) from the points turned by angle_rad about the axis
// (through axis_point_W along axis_W, any length > 0) to their nearest
// original point: ~ the point spacing for a body of revolution, larger
// otherwise. points_W: 3 x n, n >= 1.
double axial_asymmetry_m(const Eigen::Matrix3Xd& points_W, const Eigen::Vector3d& axis_point_W,
                         const Eigen::Vector3d& axis_W, double angle_rad);

// The function turned by angle_rad about the axis: value at point p =
// values at the original point nearest to R(-angle) p. values: n, one per
// column of points_W.
Eigen::VectorXd turned_about_axis(const Eigen::Matrix3Xd& points_W, const Eigen::VectorXd& values,
                                  const Eigen::Vector3d& axis_point_W, const Eigen::Vector3d& axis_W,
                                  double angle_rad);

}  // namespace gift
