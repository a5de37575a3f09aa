#include "sim/backend/diff_ik.h"

#include <random>

#include <gtest/gtest.h>

namespace sim {
namespace {

struct Problem {
  Eigen::MatrixXd J;
  Eigen::VectorXd V, q, posture, lo, hi, vmax;
};

Problem random_problem(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Problem p;
  p.J = Eigen::MatrixXd::NullaryExpr(6, 7, [&] { return n(rng); });
  p.V = 0.05 * Eigen::VectorXd::NullaryExpr(6, [&] { return n(rng); });
  p.q = 0.5 * Eigen::VectorXd::NullaryExpr(7, [&] { return n(rng); });
  p.posture = 0.5 * Eigen::VectorXd::NullaryExpr(7, [&] { return n(rng); });
  p.lo = Eigen::VectorXd::Constant(7, -2.0);
  p.hi = Eigen::VectorXd::Constant(7, 2.0);
  p.vmax = Eigen::VectorXd::Constant(7, 100.0);
  return p;
}

TEST(DiffIk, ProducesTheTwistAwayFromLimitsAndSingularities) {
  std::mt19937_64 rng(1);
  DiffIkOptions o;
  o.damping = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Problem p = random_problem(rng);
    const DiffIkResult r = solve_diff_ik(p.J, p.V, p.q, p.posture, p.lo, p.hi, p.vmax, 0.002, o);
    EXPECT_LT((p.J * r.qd - p.V).norm(), 1e-6 * (1.0 + p.V.norm()));
    EXPECT_EQ(r.at_limit.sum(), 0);
    EXPECT_DOUBLE_EQ(r.velocity_scale, 1.0);
  }
}

TEST(DiffIk, PostureLivesInTheNullSpace) {
  std::mt19937_64 rng(2);
  DiffIkOptions with, without;
  with.damping = without.damping = 1e-6;
  with.posture_gain_per_s = 5.0;
  without.posture_gain_per_s = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Problem p = random_problem(rng);
    const DiffIkResult a = solve_diff_ik(p.J, p.V, p.q, p.posture, p.lo, p.hi, p.vmax, 0.002, with);
    const DiffIkResult b = solve_diff_ik(p.J, p.V, p.q, p.posture, p.lo, p.hi, p.vmax, 0.002, without);
    EXPECT_LT((p.J * (a.qd - b.qd)).norm(), 1e-6);  // same twist
    // and the posture term moves towards the posture
    EXPECT_GT((a.qd - b.qd).dot(p.posture - p.q), 0.0);
  }
}

TEST(DiffIk, RespectsVelocityLimitsKeepingDirection) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Problem p = random_problem(rng);
    p.V *= 100.0;
    p.vmax = Eigen::VectorXd::Constant(7, 0.5);
    DiffIkOptions o;
    o.posture_gain_per_s = 0.0;
    const DiffIkResult free = solve_diff_ik(p.J, p.V, p.q, p.posture, p.lo, p.hi,
                                            Eigen::VectorXd::Constant(7, 1e9), 0.002, o);
    const DiffIkResult r = solve_diff_ik(p.J, p.V, p.q, p.posture, p.lo, p.hi, p.vmax, 0.002, o);
    EXPECT_LE(r.qd.cwiseAbs().maxCoeff(), 0.5 + 1e-12);
    EXPECT_LT(r.velocity_scale, 1.0);
    EXPECT_LT((r.qd - r.velocity_scale * free.qd).norm(), 1e-9);
  }
}

TEST(DiffIk, FreezesJointsAtTheirLimits) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    Problem p = random_problem(rng);
    p.V *= 20.0;
    const double dt = 0.01;
    DiffIkOptions o;
    // Joint 3 right at its upper margin.
    p.q[3] = p.hi[3] - o.limit_margin_rad;
    const DiffIkResult r = solve_diff_ik(p.J, p.V, p.q, p.posture, p.lo, p.hi, p.vmax, dt, o);
    for (int i = 0; i < 7; ++i) {
      EXPECT_LE(p.q[i] + r.qd[i] * dt, p.hi[i] - o.limit_margin_rad + 1e-12);
      EXPECT_GE(p.q[i] + r.qd[i] * dt, p.lo[i] + o.limit_margin_rad - 1e-12);
    }
  }
}

}  // namespace
}  // namespace sim
