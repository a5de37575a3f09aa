// Screw motion of unit dual quaternions: log, exp, power, ScLERP.
//
// A unit dual quaternion is cos(T/2) + sin(T/2) L with the dual angle
// T = theta + eps d and the dual axis L = l + eps m (Plücker line: l the
// direction, m the moment). Its logarithm is the half twist
//   log x = (T/2) L = (theta/2) l + eps ((theta/2) m + (d/2) l),
// and x^tau = exp(tau log x) turns by tau*theta about the same line while
// sliding tau*d along it: a true screw motion (NOTES.md, "ScLERP"), not the
// decoupled rotation/translation power of DQ Robotics.
//
// The closed forms used here are written in the dual vector A = a + eps b
// (a = theta/2 l, b the dual part) with series near theta -> 0, so pure
// translations and near-identity poses are exact and stable.
#pragma once

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"

namespace gift {

// A pure dual vector a + eps b (both 3-vectors).
struct DualVector {
  Eigen::Vector3d real = Eigen::Vector3d::Zero();
  Eigen::Vector3d dual = Eigen::Vector3d::Zero();
};

// Screw parameters of a unit dual quaternion (the representative as given).
struct ScrewParameters {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // l, unit
  double angle_rad = 0.0;                           // theta in [0, 2 pi)
  double pitch_distance_m = 0.0;                    // d = t . l
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // m = p x l, p on the axis
};

// x or -x, whichever has a non-negative real scalar part: the same pose,
// and the representative whose screw angle is at most pi (shortest path).
DualQuaternion shortest(const DualQuaternion& x);

// Logarithm of a unit dual quaternion, for the representative as given.
// Defined while theta < 2 pi (real scalar part > -1); call shortest() first
// when the sign of x is arbitrary.
DualVector log(const DualQuaternion& x);
// Exponential of a pure dual vector: a unit dual quaternion.
DualQuaternion exp(const DualVector& v);

// x^tau = exp(tau log x), for the representative as given.
DualQuaternion pow(const DualQuaternion& x, double tau);

// ScLERP(a, b; tau) = a (a* b)^tau along the shortest screw (a* b is
// replaced by -(a* b) when its real scalar part is negative).
// tau = 0 gives a, tau = 1 gives b (up to sign).
DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double tau);

// Screw parameters of x as given. For a pure translation (theta = 0) the
// axis is the direction of travel (UnitZ when x is the identity), m = 0.
ScrewParameters screw_parameters(const DualQuaternion& x);

}  // namespace gift
