// Test helpers: random poses and pose comparisons.
#pragma once

#include <random>

#include <gtest/gtest.h>

#include "gift/core/dual_quaternion.h"

namespace gift::testing {

// Uniform random rotation and a translation with N(0, scale_m^2) components.
inline DualQuaternion random_pose(std::mt19937_64& rng, double scale_m = 1.0) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  const Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
  return DualQuaternion::from_position_quaternion(scale_m * p, q);
}

// A random pose whose rotation angle is exactly angle_rad.
inline DualQuaternion random_pose_with_angle(std::mt19937_64& rng, double angle_rad,
                                             double scale_m = 1.0) {
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  const Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
  return DualQuaternion::from_position_quaternion(
      scale_m * p, Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, axis)));
}

inline ::testing::AssertionResult PoseNear(const DualQuaternion& a, const DualQuaternion& b,
                                           double tol) {
  if (same_pose(a, b, tol)) return ::testing::AssertionSuccess();
  const auto ca = a.coeffs();
  const auto cb = b.coeffs();
  return ::testing::AssertionFailure()
         << "poses differ by " << std::min((ca - cb).norm(), (ca + cb).norm()) << " > " << tol
         << "\n  a = " << ca.transpose() << "\n  b = " << cb.transpose();
}

}  // namespace gift::testing

#define EXPECT_POSE_NEAR(a, b, tol) EXPECT_TRUE(::gift::testing::PoseNear((a), (b), (tol)))
