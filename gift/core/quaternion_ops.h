// Quaternion arithmetic Eigen leaves out (sum, scaling, pure quaternions).
// Eigen::Quaterniond multiplies in the Hamilton convention.
#pragma once

#include <Eigen/Geometry>

namespace gift {

inline Eigen::Quaterniond qadd(const Eigen::Quaterniond& a,
                               const Eigen::Quaterniond& b) {
  return Eigen::Quaterniond(a.coeffs() + b.coeffs());
}

inline Eigen::Quaterniond qscale(const Eigen::Quaterniond& a, double s) {
  return Eigen::Quaterniond(a.coeffs() * s);
}

// The pure quaternion (0, v).
inline Eigen::Quaterniond pure(const Eigen::Vector3d& v) {
  return Eigen::Quaterniond(0.0, v.x(), v.y(), v.z());
}

}  // namespace gift
