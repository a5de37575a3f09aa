#include "gift/spectral/descriptors.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"

namespace gift {
namespace {

TriangleMesh bumpy() {
  TriangleMesh m = make_icosphere(3);
  for (int i = 0; i < m.num_vertices(); ++i) {
    const Eigen::Vector3d u = m.V.row(i);
    m.V.row(i) *= 1.0 + 0.15 * std::sin(2 * u.x() + 0.3) * std::cos(3 * u.y() + 0.5) + 0.08 * u.y() * u.z();
  }
  return m;
}

TEST(Descriptors, ShapesPositivityAndInvarianceToRigidMotionAndScale) {
  TriangleMesh m = bumpy();
  const LaplaceBasis b = compute_laplace_basis(m, 40);
  const Eigen::MatrixXd wks = wave_kernel_signature(b, {30});
  const Eigen::MatrixXd hks = heat_kernel_signature(b, {16});
  ASSERT_EQ(wks.rows(), m.num_vertices());
  ASSERT_EQ(wks.cols(), 30);
  ASSERT_EQ(hks.cols(), 16);
  EXPECT_GE(wks.minCoeff(), 0.0);
  EXPECT_GE(hks.minCoeff(), 0.0);
  EXPECT_TRUE(wks.allFinite() && hks.allFinite());
  // Intrinsic and area-normalised: a rotated, scaled copy has the same descriptors.
  m.V = 2.5 * m.V * Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).matrix();
  const LaplaceBasis b2 = compute_laplace_basis(m, 40);
  EXPECT_LT((wave_kernel_signature(b2, {30}) - wks).cwiseAbs().maxCoeff(), 1e-5 * wks.maxCoeff());
  EXPECT_LT((heat_kernel_signature(b2, {16}) - hks).cwiseAbs().maxCoeff(), 1e-5 * hks.maxCoeff());
}

TEST(Descriptors, ScaledHksOfASphereIsConstant) {
  // All points of a round sphere are alike (up to the icosphere's small irregularity).
  const LaplaceBasis b = compute_laplace_basis(make_icosphere(3), 25);
  const Eigen::MatrixXd hks = heat_kernel_signature(b, {8});
  for (int t = 0; t < 8; ++t) {
    const double spread = hks.col(t).maxCoeff() - hks.col(t).minCoeff();
    EXPECT_LT(spread, 0.05 * hks.col(t).mean()) << t;
  }
}

TEST(Descriptors, WksEnergyStepComputesEveryStepthColumnOfTheFullSignature) {
  const LaplaceBasis b = compute_laplace_basis(bumpy(), 40);
  const Eigen::MatrixXd full = wave_kernel_signature(b, {30});
  for (int step : {1, 4, 7, 30, 31}) {
    WksOptions o{30};
    o.energy_step = step;
    const Eigen::MatrixXd kept = wave_kernel_signature(b, o);
    ASSERT_EQ(kept.rows(), full.rows());
    ASSERT_EQ(kept.cols(), (30 + step - 1) / step) << step;
    for (int c = 0; c < kept.cols(); ++c)
      EXPECT_LT((kept.col(c) - full.col(c * step)).cwiseAbs().maxCoeff(), 1e-12 * full.maxCoeff())
          << step << " " << c;
  }
  WksOptions bad{30};
  bad.energy_step = 0;
  EXPECT_THROW(wave_kernel_signature(b, bad), InputError);
}

TEST(Descriptors, RejectBadOptionsAndTooSmallBases) {
  const LaplaceBasis b = compute_laplace_basis(bumpy(), 10);
  EXPECT_THROW(wave_kernel_signature(b, {0}), InputError);
  EXPECT_THROW(wave_kernel_signature(b, {10, -1.0}), InputError);
  EXPECT_THROW(heat_kernel_signature(b, {0}), InputError);
  EXPECT_THROW(wave_kernel_signature(b.truncated(2)), InputError);
}

}  // namespace
}  // namespace gift
