// The grasp moved back along its approach to the demonstrated depth
// (grasp_depth.h): properties, not examples.
#include "gift/pipeline/grasp_depth.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/errors.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

// Translation components N(0, spread^2) (m).
DualQuaternion random_pose(std::mt19937_64& rng, double spread = 0.5) { return testing::random_pose(rng, spread); }

Eigen::Vector3d approach_of(const DualQuaternion& X) { return X.transform_vector(Eigen::Vector3d::UnitZ()); }

// A reference grasp near X: X moved by up to +-3 cm per axis of G and turned a little.
DualQuaternion near(std::mt19937_64& rng, const DualQuaternion& X) {
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(10 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()));
  return X * DualQuaternion::from_position_quaternion(Eigen::Vector3d(u(rng), u(rng), u(rng)), q);
}

TEST(DemoDepthGrasp, MovesOnlyBackAlongItsOwnApproachAndAtMostTheBound) {
  std::mt19937_64 rng(5);
  const double max_shift = 0.015;
  int shifted = 0, clamped = 0, kept = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const DualQuaternion X = random_pose(rng), ref = near(rng, X);
    const GraspDepthShift r = demo_depth_grasp(X, ref, max_shift);
    const Eigen::Vector3d z = approach_of(X), d = r.X_WG.translation() - X.translation();
    // The rotation is kept; the TCP moves along z_G only, outward, within the bound.
    EXPECT_LT(Eigen::AngleAxisd(r.X_WG.rotation().inverse() * X.rotation()).angle(), 1e-9);
    EXPECT_NEAR((d - d.dot(z) * z).norm(), 0.0, 1e-12);
    EXPECT_NEAR(d.dot(z), r.shift_m, 1e-12);
    EXPECT_LE(r.shift_m, 0.0);
    EXPECT_GE(r.shift_m, -max_shift - 1e-15);
    // wanted is the reference's depth along z_G; the shift reaches it when allowed.
    EXPECT_NEAR(r.wanted_m, z.dot(ref.translation() - X.translation()), 1e-12);
    if (r.wanted_m >= 0.0) {
      EXPECT_EQ(r.shift_m, 0.0);  // never deeper than planned
      ++kept;
    } else if (r.wanted_m >= -max_shift) {
      EXPECT_NEAR(z.dot(ref.translation() - r.X_WG.translation()), 0.0, 1e-12);  // at the demonstrated depth
      ++shifted;
    } else {
      EXPECT_DOUBLE_EQ(r.shift_m, -max_shift);
      ++clamped;
    }
  }
  // The random references exercise all three cases.
  EXPECT_GT(kept, 10);
  EXPECT_GT(shifted, 10);
  EXPECT_GT(clamped, 10);
}

TEST(DemoDepthGrasp, IsInvariantToARigidMotionAndIdempotent) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    const DualQuaternion X = random_pose(rng), ref = near(rng, X), h = random_pose(rng);
    const GraspDepthShift a = demo_depth_grasp(X, ref, 0.015);
    const GraspDepthShift b = demo_depth_grasp(h * X, h * ref, 0.015);
    EXPECT_TRUE(same_pose(h * a.X_WG, b.X_WG, 1e-9));
    EXPECT_NEAR(a.shift_m, b.shift_m, 1e-12);
    // Shifting again towards the same reference moves no further unless the bound cut the first shift.
    const GraspDepthShift again = demo_depth_grasp(a.X_WG, ref, 0.015);
    if (a.shift_m > -0.015 + 1e-12) EXPECT_NEAR(again.shift_m, 0.0, 1e-12);
  }
}

TEST(DemoDepthGrasp, ZeroBoundKeepsTheGraspAndBadBoundsThrow) {
  std::mt19937_64 rng(2);
  const DualQuaternion X = random_pose(rng);
  const DualQuaternion ref = DualQuaternion::from_translation(-0.01 * approach_of(X)) * X;
  EXPECT_NEAR(demo_depth_grasp(X, ref, 0.015).shift_m, -0.01, 1e-12);
  EXPECT_TRUE(same_pose(demo_depth_grasp(X, ref, 0.0).X_WG, X, 1e-15));
  EXPECT_NE(testing::input_error_message([&] { demo_depth_grasp(X, ref, -0.001); }).find("max_shift_m"),
            std::string::npos);
  EXPECT_NE(testing::input_error_message([&] { demo_depth_grasp(X, ref, std::nan("")); }).find("max_shift_m"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
