// The profile warp of two elongated bodies: the identity for the same
// profile; a step (shoulder) at a different place moves with the warp while
// the constant stretches on either side map linearly; bad input throws.
#include <gtest/gtest.h>

#include <cmath>

#include "gift/core/error.h"
#include "gift/pipeline/profile_warp.h"

namespace {

// Points on a stepped cylinder along x: radius r_wide up to x_step, r_thin
// after, length 1; rings of 24 points every 2.5 mm, unit areas.
Eigen::MatrixX3d stepped(double x_step, double r_wide, double r_thin, double length) {
  const int rings = int(length / 0.0025) + 1, per = 24;
  Eigen::MatrixX3d U(rings * per, 3);
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < per; ++k) {
      const double x = length * i / (rings - 1), a = 2 * M_PI * k / per;
      const double r = x < x_step ? r_wide : r_thin;
      U.row(i * per + k) << x, r * std::cos(a), r * std::sin(a);
    }
  return U;
}

TEST(ProfileWarp, TheSameProfileIsTheIdentity) {
  const Eigen::MatrixX3d U = stepped(0.12, 0.03, 0.012, 0.25);
  const Eigen::VectorXd a = Eigen::VectorXd::Ones(U.rows());
  const gift::AxisProfile p = gift::axis_profile(U, a, 0, 40);
  const Eigen::VectorXd w = gift::profile_warp(p, p);
  for (int i = 0; i < w.size(); ++i) EXPECT_NEAR(w[i], i, 1e-9);
  const Eigen::MatrixX3d M = gift::map_along_profile(U, p, p, w, Eigen::Vector3d::Ones());
  EXPECT_LT((M - U).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ProfileWarp, TheStepMovesAndTheStretchesMapLinearly) {
  // SRC: step at 40 % of 250 mm; DST: step at 70 % of 200 mm, both girths differ.
  const Eigen::MatrixX3d S = stepped(0.10, 0.030, 0.012, 0.25), D = stepped(0.14, 0.035, 0.014, 0.20);
  const gift::AxisProfile ps = gift::axis_profile(S, Eigen::VectorXd::Ones(S.rows()), 0, 40);
  const gift::AxisProfile pd = gift::axis_profile(D, Eigen::VectorXd::Ones(D.rows()), 0, 40);
  const Eigen::VectorXd w = gift::profile_warp(ps, pd);
  const Eigen::MatrixX3d M = gift::map_along_profile(S, ps, pd, w, Eigen::Vector3d(1, 35.0 / 30, 35.0 / 30));
  // Probe points: the middle of the wide part (SRC 50 mm -> DST 70 mm),
  // the middle of the thin part (SRC 175 -> DST 170), and their radii.
  for (Eigen::Index v = 0; v < S.rows(); ++v) {
    const double x = S(v, 0);
    if (std::abs(x - 0.05) < 1e-4) {
      EXPECT_NEAR(M(v, 0), 0.07, 0.006);
      EXPECT_NEAR(M.row(v).tail<2>().norm(), 0.035, 0.002);
    }
    if (std::abs(x - 0.175) < 1e-4) {
      EXPECT_NEAR(M(v, 0), 0.17, 0.006);
      EXPECT_NEAR(M.row(v).tail<2>().norm(), 0.014, 0.002);
    }
  }
  for (int i = 1; i < w.size(); ++i) EXPECT_GE(w[i], w[i - 1]);
  EXPECT_DOUBLE_EQ(w[0], 0.0);
  EXPECT_DOUBLE_EQ(w[w.size() - 1], double(w.size() - 1));
}

TEST(ProfileWarp, BadInputIsAnInputError) {
  const Eigen::MatrixX3d U = stepped(0.12, 0.03, 0.012, 0.25);
  const Eigen::VectorXd a = Eigen::VectorXd::Ones(U.rows());
  EXPECT_THROW(gift::axis_profile(U, Eigen::VectorXd::Ones(3), 0, 40), gift::InputError);
  EXPECT_THROW(gift::axis_profile(U, a, 3, 40), gift::InputError);
  EXPECT_THROW(gift::axis_profile(U, a, 0, 2), gift::InputError);
  Eigen::MatrixX3d flat = U;
  flat.col(0).setZero();
  EXPECT_THROW(gift::axis_profile(flat, a, 0, 40), gift::InputError);
  const gift::AxisProfile p40 = gift::axis_profile(U, a, 0, 40), p30 = gift::axis_profile(U, a, 0, 30);
  EXPECT_THROW(gift::profile_warp(p40, p30), gift::InputError);
}

}  // namespace
