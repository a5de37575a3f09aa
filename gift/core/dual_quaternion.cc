#include "gift/core/dual_quaternion.h"

#include <cassert>
#include <cmath>

#include "gift/core/quaternion_ops.h"

namespace gift {

using Eigen::Quaterniond;
using Eigen::Vector3d;

DualQuaternion::DualQuaternion()
    : real_(Quaterniond::Identity()), dual_(0.0, 0.0, 0.0, 0.0) {}

DualQuaternion::DualQuaternion(const Quaterniond& real, const Quaterniond& dual)
    : real_(real), dual_(dual) {}

DualQuaternion DualQuaternion::from_position_quaternion(const Vector3d& p,
                                                        const Quaterniond& q) {
  assert(std::abs(q.norm() - 1.0) < 1e-6 && "rotation must be a unit quaternion");
  return DualQuaternion(q, qscale(pure(p) * q, 0.5));
}

DualQuaternion DualQuaternion::from_translation(const Vector3d& p) {
  return from_position_quaternion(p, Quaterniond::Identity());
}

DualQuaternion DualQuaternion::from_rotation(const Quaterniond& q) {
  return from_position_quaternion(Vector3d::Zero(), q);
}

DualQuaternion DualQuaternion::from_matrix(const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  Quaterniond q(R);
  q.normalize();
  return from_position_quaternion(T.topRightCorner<3, 1>(), q);
}

DualQuaternion DualQuaternion::from_isometry(const Eigen::Isometry3d& T) {
  return from_matrix(T.matrix());
}

Vector3d DualQuaternion::translation() const {
  return qscale(dual_ * real_.conjugate(), 2.0).vec();
}

Eigen::Matrix4d DualQuaternion::matrix() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = real_.toRotationMatrix();
  T.topRightCorner<3, 1>() = translation();
  return T;
}

Eigen::Isometry3d DualQuaternion::isometry() const {
  return Eigen::Isometry3d(matrix());
}

Eigen::Matrix<double, 8, 1> DualQuaternion::coeffs() const {
  Eigen::Matrix<double, 8, 1> c;
  c << real_.w(), real_.x(), real_.y(), real_.z(), dual_.w(), dual_.x(),
      dual_.y(), dual_.z();
  return c;
}

DualQuaternion DualQuaternion::operator*(const DualQuaternion& o) const {
  // (r1 + eps d1)(r2 + eps d2) = r1 r2 + eps (r1 d2 + d1 r2), eps^2 = 0.
  return DualQuaternion(real_ * o.real_, qadd(real_ * o.dual_, dual_ * o.real_));
}

DualQuaternion DualQuaternion::operator-() const {
  return DualQuaternion(qscale(real_, -1.0), qscale(dual_, -1.0));
}

DualQuaternion DualQuaternion::conjugate() const {
  return DualQuaternion(real_.conjugate(), dual_.conjugate());
}

DualQuaternion DualQuaternion::inverse() const {
  const Quaterniond r_inv = real_.inverse();
  return DualQuaternion(r_inv, qscale(r_inv * dual_ * r_inv, -1.0));
}

bool DualQuaternion::is_unit(double tol) const {
  return std::abs(real_.norm() - 1.0) <= tol &&
         std::abs(real_.coeffs().dot(dual_.coeffs())) <= tol;
}

DualQuaternion DualQuaternion::normalized() const {
  const double n = real_.norm();
  assert(n > 0.0 && "cannot normalise a dual quaternion with zero real part");
  const Quaterniond r = qscale(real_, 1.0 / n);
  const Quaterniond d = qscale(dual_, 1.0 / n);
  // Remove the component of d along r so that r.d = 0.
  return DualQuaternion(r, qadd(d, qscale(r, -r.coeffs().dot(d.coeffs()))));
}

Vector3d DualQuaternion::transform_point(const Vector3d& p) const {
  return real_ * p + translation();
}

Vector3d DualQuaternion::transform_vector(const Vector3d& v) const {
  return real_ * v;
}

bool DualQuaternion::all_finite() const {
  return coeffs().allFinite();
}

bool same_pose(const DualQuaternion& a, const DualQuaternion& b, double tol) {
  const auto ca = a.coeffs();
  const auto cb = b.coeffs();
  return std::min((ca - cb).norm(), (ca + cb).norm()) <= tol;
}

double translation_distance(const DualQuaternion& a, const DualQuaternion& b) {
  return (a.translation() - b.translation()).norm();
}

double rotation_angle_between(const DualQuaternion& a, const DualQuaternion& b) {
  return a.rotation().angularDistance(b.rotation());
}

}  // namespace gift
