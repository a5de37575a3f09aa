// Unit dual quaternions as rigid poses.
//
// x = r + eps d, with r the rotation (Hamilton quaternion, w first when
// printed) and d = 1/2 t r, t the translation as a pure quaternion. A pose
// X_AB maps points of frame B into frame A: p_A = r p_B r* + t.
// Composition reads like cancellation: X_AC = X_AB * X_BC.
// x and -x are the same pose; functions that care (ScLERP, comparisons)
// say how they choose.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gift {

class DualQuaternion {
 public:
  // Identity pose.
  DualQuaternion();
  // Raw parts; no normalisation. Use normalized() or the factories for poses.
  DualQuaternion(const Eigen::Quaterniond& real, const Eigen::Quaterniond& dual);

  static DualQuaternion identity() { return DualQuaternion(); }
  // p: translation (m); q: rotation, must be unit (asserted, not normalised).
  static DualQuaternion from_position_quaternion(const Eigen::Vector3d& p,
                                                 const Eigen::Quaterniond& q);
  static DualQuaternion from_translation(const Eigen::Vector3d& p);
  static DualQuaternion from_rotation(const Eigen::Quaterniond& q);
  // T: 4x4 homogeneous transform with an orthonormal rotation block.
  static DualQuaternion from_matrix(const Eigen::Matrix4d& T);
  static DualQuaternion from_isometry(const Eigen::Isometry3d& T);

  const Eigen::Quaterniond& real() const { return real_; }
  const Eigen::Quaterniond& dual() const { return dual_; }

  // Rotation part (the real quaternion) and translation t = 2 (d r*)_vec.
  const Eigen::Quaterniond& rotation() const { return real_; }
  Eigen::Vector3d translation() const;
  Eigen::Matrix4d matrix() const;
  Eigen::Isometry3d isometry() const;

  // 8 coefficients (rw rx ry rz dw dx dy dz).
  Eigen::Matrix<double, 8, 1> coeffs() const;

  DualQuaternion operator*(const DualQuaternion& other) const;
  DualQuaternion operator-() const;  // same pose, other sign
  // x* = r* + eps d*; for a unit x this is the inverse pose.
  DualQuaternion conjugate() const;
  // General inverse (r^-1 + eps (-r^-1 d r^-1)); equals conjugate() when unit.
  DualQuaternion inverse() const;

  // |r| = 1 and r.d = 0 (the Study condition), both within tol.
  bool is_unit(double tol = 1e-9) const;
  // Nearest unit dual quaternion: r/|r|, and d with its component along r
  // removed. Requires |r| > 0 (asserted).
  DualQuaternion normalized() const;

  // p_A = X_AB.transform_point(p_B); vectors are only rotated.
  Eigen::Vector3d transform_point(const Eigen::Vector3d& p) const;
  Eigen::Vector3d transform_vector(const Eigen::Vector3d& v) const;

  bool all_finite() const;

 private:
  Eigen::Quaterniond real_;
  Eigen::Quaterniond dual_;
};

// Same pose up to the sign ambiguity: min(|a - b|, |a + b|) <= tol on the
// 8 coefficients.
bool same_pose(const DualQuaternion& a, const DualQuaternion& b, double tol);
// Position distance (m) and rotation angle (rad) between two poses.
double translation_distance(const DualQuaternion& a, const DualQuaternion& b);
double rotation_angle_between(const DualQuaternion& a, const DualQuaternion& b);

}  // namespace gift
