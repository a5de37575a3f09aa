#include "gift/core/dual_quaternion.h"

#include <gtest/gtest.h>

#include "tests/support/poses.h"

namespace gift {
namespace {

using testing::random_pose;

TEST(DualQuaternion, IdentityLeavesPointsAlone) {
  const Eigen::Vector3d p(0.3, -1.0, 2.0);
  EXPECT_TRUE(DualQuaternion::identity().transform_point(p).isApprox(p));
  EXPECT_TRUE(DualQuaternion::identity().is_unit());
}

TEST(DualQuaternion, PositionQuaternionRoundTrip) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion x = random_pose(rng);
    const DualQuaternion y = DualQuaternion::from_position_quaternion(x.translation(), x.rotation());
    EXPECT_POSE_NEAR(x, y, 1e-12);
    EXPECT_TRUE(x.is_unit(1e-12));
  }
}

TEST(DualQuaternion, MatrixRoundTripAndAgreement) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion x = random_pose(rng);
    const Eigen::Matrix4d T = x.matrix();
    EXPECT_POSE_NEAR(DualQuaternion::from_matrix(T), x, 1e-12);
    const Eigen::Vector3d p(0.1 * i, -0.5, 1.5);
    EXPECT_TRUE((T * p.homogeneous()).head<3>().isApprox(x.transform_point(p), 1e-12));
    EXPECT_TRUE(x.transform_vector(p).isApprox(T.topLeftCorner<3, 3>() * p, 1e-12));
  }
}

TEST(DualQuaternion, ProductIsCompositionOfTransforms) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion X_AB = random_pose(rng);
    const DualQuaternion X_BC = random_pose(rng);
    const Eigen::Matrix4d T = X_AB.matrix() * X_BC.matrix();
    EXPECT_TRUE((X_AB * X_BC).matrix().isApprox(T, 1e-12));
  }
}

TEST(DualQuaternion, ConjugateIsInverseForUnit) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion x = random_pose(rng);
    EXPECT_POSE_NEAR(x * x.conjugate(), DualQuaternion::identity(), 1e-12);
    EXPECT_POSE_NEAR(x.conjugate() * x, DualQuaternion::identity(), 1e-12);
    EXPECT_POSE_NEAR(x.inverse(), x.conjugate(), 1e-12);
  }
}

TEST(DualQuaternion, GeneralInverseOfNonUnit) {
  std::mt19937_64 rng(5);
  const DualQuaternion x = random_pose(rng);
  const DualQuaternion scaled(Eigen::Quaterniond(x.real().coeffs() * 3.0),
                              Eigen::Quaterniond(x.dual().coeffs() * 3.0));
  EXPECT_POSE_NEAR(scaled * scaled.inverse(), DualQuaternion::identity(), 1e-12);
}

TEST(DualQuaternion, NormalizeRestoresStudyCondition) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 200; ++i) {
    const DualQuaternion x = random_pose(rng);
    // Scale and add a dual component along r: both are removed.
    Eigen::Quaterniond r(x.real().coeffs() * 2.5);
    Eigen::Quaterniond d(x.dual().coeffs() * 2.5 + x.real().coeffs() * 0.3);
    const DualQuaternion n = DualQuaternion(r, d).normalized();
    EXPECT_TRUE(n.is_unit(1e-12));
    EXPECT_POSE_NEAR(n, x, 1e-12);
  }
}

TEST(DualQuaternion, NegationIsTheSamePose) {
  std::mt19937_64 rng(7);
  const DualQuaternion x = random_pose(rng);
  EXPECT_TRUE((-x).matrix().isApprox(x.matrix(), 1e-12));
  EXPECT_TRUE(same_pose(x, -x, 1e-15));
  EXPECT_NEAR(translation_distance(x, -x), 0.0, 1e-12);
  EXPECT_NEAR(rotation_angle_between(x, -x), 0.0, 1e-7);
}

TEST(DualQuaternion, TranslationDistanceAndAngle) {
  const DualQuaternion a = DualQuaternion::from_translation({1, 2, 3});
  const DualQuaternion b = DualQuaternion::from_position_quaternion(
      {1, 2, 4}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX())));
  EXPECT_NEAR(translation_distance(a, b), 1.0, 1e-12);
  EXPECT_NEAR(rotation_angle_between(a, b), 0.5, 1e-12);
}

TEST(DualQuaternion, NonFiniteIsDetected) {
  DualQuaternion x(Eigen::Quaterniond(1, 0, 0, 0), Eigen::Quaterniond(0, NAN, 0, 0));
  EXPECT_FALSE(x.all_finite());
  EXPECT_TRUE(DualQuaternion::identity().all_finite());
}

}  // namespace
}  // namespace gift
