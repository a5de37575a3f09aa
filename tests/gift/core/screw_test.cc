#include "gift/core/screw.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/poses.h"

namespace gift {
namespace {

using testing::random_pose;
using testing::random_pose_with_angle;

// The closed-form screw power printed in NOTES.md, as an independent
// reference: x^tau = [cos(tau th/2) + sin(tau th/2) l]
//   + eps [-(tau d/2) sin(tau th/2) + (tau d/2) cos(tau th/2) l + sin(tau th/2) m],
// with th, l, d, m computed from t and r directly (not through log()).
DualQuaternion notes_power(const DualQuaternion& x, double tau) {
  const Eigen::Quaterniond& r = x.real();
  const Eigen::Vector3d t = x.translation();
  const double theta = 2.0 * std::atan2(r.vec().norm(), r.w());
  const Eigen::Vector3d l = r.vec().normalized();
  const double d = t.dot(l);
  const Eigen::Vector3d m = 0.5 * (t.cross(l) + (t - d * l) / std::tan(theta / 2.0));
  const double c = std::cos(tau * theta / 2.0), s = std::sin(tau * theta / 2.0);
  const Eigen::Vector3d real_v = s * l;
  const Eigen::Vector3d dual_v = (tau * d / 2.0) * c * l + s * m;
  return DualQuaternion(Eigen::Quaterniond(c, real_v.x(), real_v.y(), real_v.z()),
                        Eigen::Quaterniond(-(tau * d / 2.0) * s, dual_v.x(), dual_v.y(), dual_v.z()));
}

TEST(Screw, ExpOfLogIsIdentityMap) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 1000; ++i) {
    const DualQuaternion x = shortest(random_pose(rng));
    EXPECT_POSE_NEAR(exp(log(x)), x, 1e-12);
  }
}

TEST(Screw, LogOfExpIsIdentityMap) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 1000; ++i) {
    DualVector v;
    v.real = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    if (v.real.norm() > 1.5) v.real *= 1.5 / v.real.norm();  // half angle < pi/2
    v.dual = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    const DualVector w = log(exp(v));
    EXPECT_TRUE(w.real.isApprox(v.real, 1e-10)) << i;
    EXPECT_TRUE(w.dual.isApprox(v.dual, 1e-10)) << i;
  }
}

TEST(Screw, ExpIsUnit) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 500; ++i) {
    DualVector v;
    v.real = 3.0 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    v.dual = 3.0 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    EXPECT_TRUE(exp(v).is_unit(1e-12));
  }
}

TEST(Screw, PowerMatchesNotesClosedForm) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const DualQuaternion x = shortest(random_pose_with_angle(rng, 0.05 + 3.0 * unit(rng)));
    const double tau = -0.5 + 2.0 * unit(rng);
    EXPECT_POSE_NEAR(pow(x, tau), notes_power(x, tau), 1e-9);
  }
}

TEST(Screw, PowersAdd) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const DualQuaternion x = shortest(random_pose(rng));
    const double alpha = 2.0 * unit(rng) - 0.5, beta = 2.0 * unit(rng) - 0.5;
    EXPECT_POSE_NEAR(pow(x, alpha) * pow(x, beta), pow(x, alpha + beta), 1e-10);
  }
}

TEST(Screw, SquareOfSquareRootIsTheOriginal) {
  // The decoupled power of DQ Robotics fails this; a screw power cannot.
  std::mt19937_64 rng(16);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion x = shortest(random_pose(rng));
    const DualQuaternion h = pow(x, 0.5);
    EXPECT_POSE_NEAR(h * h, x, 1e-11);
  }
}

TEST(Screw, SclerpEndpoints) {
  std::mt19937_64 rng(17);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion a = random_pose(rng), b = random_pose(rng);
    EXPECT_POSE_NEAR(sclerp(a, b, 0.0), a, 1e-12);
    EXPECT_POSE_NEAR(sclerp(a, b, 1.0), b, 1e-11);
  }
}

TEST(Screw, SclerpIsBiInvariant) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const DualQuaternion a = random_pose(rng), b = random_pose(rng);
    const DualQuaternion g = random_pose(rng), h = random_pose(rng);
    const double tau = unit(rng);
    EXPECT_POSE_NEAR(sclerp(g * a * h, g * b * h, tau), g * sclerp(a, b, tau) * h, 1e-10);
  }
}

TEST(Screw, SclerpHasConstantScrewSpeed) {
  // Consecutive relative steps s_k* s_{k+1} of an evenly sampled ScLERP are
  // all the same screw (a* b)^(1/N).
  std::mt19937_64 rng(19);
  constexpr int kSteps = 20;
  for (int i = 0; i < 100; ++i) {
    const DualQuaternion a = random_pose(rng), b = random_pose(rng);
    const DualQuaternion step0 = sclerp(a, b, 0.0).conjugate() * sclerp(a, b, 1.0 / kSteps);
    for (int k = 1; k < kSteps; ++k) {
      const DualQuaternion s0 = sclerp(a, b, double(k) / kSteps);
      const DualQuaternion s1 = sclerp(a, b, double(k + 1) / kSteps);
      EXPECT_POSE_NEAR(s0.conjugate() * s1, step0, 1e-11);
    }
  }
}

TEST(Screw, SclerpTakesTheShortestPath) {
  // b given with the opposite sign must not turn the long way.
  std::mt19937_64 rng(20);
  for (int i = 0; i < 200; ++i) {
    const DualQuaternion a = random_pose(rng), b = random_pose(rng);
    EXPECT_POSE_NEAR(sclerp(a, -b, 0.5), sclerp(a, b, 0.5), 1e-11);
    const ScrewParameters s = screw_parameters(shortest(a.conjugate() * b));
    EXPECT_LE(s.angle_rad, M_PI + 1e-12);
  }
}

TEST(Screw, PureTranslationIsLinear) {
  const DualQuaternion a = DualQuaternion::from_translation({0, 0, 0});
  const DualQuaternion b = DualQuaternion::from_translation({1, -2, 3});
  for (double tau : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const DualQuaternion x = sclerp(a, b, tau);
    EXPECT_TRUE(x.translation().isApprox(tau * Eigen::Vector3d(1, -2, 3), 1e-14) || tau == 0.0);
    EXPECT_NEAR(x.rotation().angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-14);
  }
  const ScrewParameters s = screw_parameters(a.conjugate() * b);
  EXPECT_DOUBLE_EQ(s.angle_rad, 0.0);
  EXPECT_NEAR(s.pitch_distance_m, std::sqrt(14.0), 1e-14);
  EXPECT_TRUE(s.axis.isApprox(Eigen::Vector3d(1, -2, 3).normalized()));
}

TEST(Screw, NearIdentityIsStable) {
  // Angles from 1e-12 to 1e-3 rad: no cancellation blow-up, and the
  // interpolated pose stays on the screw.
  std::mt19937_64 rng(21);
  for (double angle : {1e-12, 1e-9, 1e-6, 1e-5, 1e-4, 2e-4, 1e-3}) {
    for (int i = 0; i < 50; ++i) {
      const DualQuaternion a = random_pose(rng);
      const DualQuaternion b = a * random_pose_with_angle(rng, angle, 0.1);
      const DualQuaternion m = sclerp(a, b, 0.5);
      EXPECT_TRUE(m.all_finite());
      EXPECT_TRUE(m.is_unit(1e-12));
      EXPECT_POSE_NEAR(m * (a.conjugate() * m), b, 1e-12) << angle;  // half + half = whole
      EXPECT_POSE_NEAR(exp(log(shortest(a.conjugate() * b))), shortest(a.conjugate() * b), 1e-13);
    }
  }
}

TEST(Screw, NearHalfTurnIsStable) {
  std::mt19937_64 rng(22);
  for (double angle : {M_PI - 1e-3, M_PI - 1e-7, M_PI - 1e-10, M_PI}) {
    for (int i = 0; i < 50; ++i) {
      const DualQuaternion a = random_pose(rng);
      const DualQuaternion b = a * random_pose_with_angle(rng, angle);
      for (double tau : {0.0, 0.3, 0.5, 1.0}) {
        const DualQuaternion m = sclerp(a, b, tau);
        EXPECT_TRUE(m.all_finite() && m.is_unit(1e-10)) << angle;
      }
      EXPECT_POSE_NEAR(sclerp(a, b, 1.0), b, 1e-9) << angle;
      const DualQuaternion h = sclerp(a, b, 0.5);
      EXPECT_POSE_NEAR(h * (a.conjugate() * h), b, 1e-9) << angle;
    }
  }
}

TEST(Screw, ScrewParametersDescribeTheMotion) {
  // Rotation by theta about the line through c along l, slid by d along l.
  const Eigen::Vector3d l = Eigen::Vector3d(1, 2, 2).normalized();
  const Eigen::Vector3d c(0.5, -1.0, 0.25);
  const double theta = 1.2, d = 0.3;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, l));
  const Eigen::Vector3d t = c - (q * c) + d * l;  // p -> q (p - c) + c + d l
  const DualQuaternion x = DualQuaternion::from_position_quaternion(t, q);
  const ScrewParameters s = screw_parameters(x);
  EXPECT_NEAR(s.angle_rad, theta, 1e-12);
  EXPECT_TRUE(s.axis.isApprox(l, 1e-12));
  EXPECT_NEAR(s.pitch_distance_m, d, 1e-12);
  EXPECT_TRUE(s.moment.isApprox(c.cross(l), 1e-12));  // Plücker moment p x l
}

TEST(Screw, PowerOfIdentityIsIdentity) {
  for (double tau : {-1.0, 0.0, 0.5, 3.0}) {
    EXPECT_POSE_NEAR(pow(DualQuaternion::identity(), tau), DualQuaternion::identity(), 0.0);
  }
}

}  // namespace
}  // namespace gift
