#include "gift/core/screw.h"

#include <cmath>

#include "gift/core/quaternion_ops.h"

namespace gift {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Below this half angle the series are used (their truncation error is
// alpha^6 ~ 1e-24 there, far below double precision).
constexpr double kSeriesBelow = 1e-4;

// f(alpha) = sin(alpha) / alpha.
double sinc(double alpha) {
  if (std::abs(alpha) < kSeriesBelow) return 1.0 - alpha * alpha / 6.0;
  return std::sin(alpha) / alpha;
}

// g(alpha) = (cos(alpha) - sin(alpha)/alpha) / alpha^2, the derivative term
// of the dual sinc: d/dalpha (sin(alpha)/alpha) = alpha g(alpha).
double sinc_derivative_term(double alpha) {
  const double a2 = alpha * alpha;
  if (std::abs(alpha) < kSeriesBelow) return -1.0 / 3.0 + a2 / 30.0;
  return (std::cos(alpha) - std::sin(alpha) / alpha) / a2;
}

}  // namespace

DualQuaternion shortest(const DualQuaternion& x) {
  return x.real().w() < 0.0 ? -x : x;
}

// exp(A), A = a + eps b, |A| = alpha + eps beta with alpha = |a|,
// beta = a.b / alpha. exp(A) = cos|A| + (sin|A|/|A|) A, expanded in eps:
//   real = cos(alpha) + f a
//   dual = -(a.b) f + f b + (a.b) g a
// with f = sin(alpha)/alpha and g as above (beta sin(alpha) = (a.b) f).
DualQuaternion exp(const DualVector& v) {
  const Vector3d& a = v.real;
  const Vector3d& b = v.dual;
  const double alpha = a.norm();
  const double f = sinc(alpha);
  const double g = sinc_derivative_term(alpha);
  const double ab = a.dot(b);
  const Vector3d real_vec = f * a;
  const Vector3d dual_vec = f * b + (ab * g) * a;
  return DualQuaternion(
      Quaterniond(std::cos(alpha), real_vec.x(), real_vec.y(), real_vec.z()),
      Quaterniond(-ab * f, dual_vec.x(), dual_vec.y(), dual_vec.z()));
}

// Inverse of exp above: alpha = atan2(|r_v|, r_w), a = r_v / f,
// a.b = -d_w / f, b = (d_v - (a.b) g a) / f.
DualVector log(const DualQuaternion& x) {
  const Quaterniond& r = x.real();
  const Quaterniond& d = x.dual();
  const double alpha = std::atan2(r.vec().norm(), r.w());
  const double f = sinc(alpha);
  const double g = sinc_derivative_term(alpha);
  DualVector out;
  out.real = r.vec() / f;
  const double ab = -d.w() / f;
  out.dual = (d.vec() - (ab * g) * out.real) / f;
  return out;
}

DualQuaternion pow(const DualQuaternion& x, double tau) {
  DualVector v = log(x);
  v.real *= tau;
  v.dual *= tau;
  return exp(v);
}

DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double tau) {
  const DualQuaternion relative = shortest(a.conjugate() * b);
  return a * pow(relative, tau);
}

// From log x = (theta/2) l + eps ((theta/2) m + (d/2) l) with m perpendicular
// to l: theta = 2|a|, l = a/|a|, d = 2 l.b, m = (2 b - d l) / theta.
ScrewParameters screw_parameters(const DualQuaternion& x) {
  const DualVector v = log(x);
  ScrewParameters s;
  const double half_angle = v.real.norm();
  if (half_angle < 1e-12) {
    // Pure translation t = 2 b: the screw is a slide along t.
    const Vector3d t = 2.0 * v.dual;
    const double distance = t.norm();
    s.angle_rad = 0.0;
    s.pitch_distance_m = distance;
    s.axis = distance > 0.0 ? Vector3d(t / distance) : Vector3d::UnitZ();
    s.moment = Vector3d::Zero();
    return s;
  }
  s.axis = v.real / half_angle;
  s.angle_rad = 2.0 * half_angle;
  s.pitch_distance_m = 2.0 * s.axis.dot(v.dual);
  s.moment = (2.0 * v.dual - s.pitch_distance_m * s.axis) / s.angle_rad;
  return s;
}

}  // namespace gift
