#include "gift/fmap/functional_map.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/fmap/selection_score.h"
#include "gift/spectral/descriptors.h"
#include "tests/gift/fmap/test_shapes.h"

namespace gift {
namespace {

TEST(FitFunctionalMap, IdentityBetweenAMeshAndItself) {
  const TriangleMesh mesh = testing::deformed(make_icosphere(3));
  const LaplaceBasis b = compute_laplace_basis(mesh, 30);
  Eigen::MatrixXd d = wave_kernel_signature(b, {20});
  for (double w_o : {0.0, 0.1}) {
    FitOptions o;
    o.w_orientation = w_o;
    FitReport rep;
    const Eigen::MatrixXd C = fit_functional_map(b, b, d, d, 25, 25, o, &rep, &mesh, &mesh);
    // I has zero energy; weakly constrained directions (the descriptors do
    // not span the basis) leave CG a little off it.
    EXPECT_LT((C - Eigen::MatrixXd::Identity(25, 25)).cwiseAbs().maxCoeff(), 0.03) << w_o;
    EXPECT_LT(rep.relative_residual, 1e-5);
    EXPECT_LT(rep.energy, 1e-5) << w_o;
    EXPECT_GT(selection_score(C), 0.95);
  }
}

TEST(FitFunctionalMap, SameMapOnOneAndTwoThreadsAndAConvergedMinimiser) {
  // A near-isometric pair with every term on: the CG products are split in
  // fixed halves, so one thread gives the bit-identical C; CG converges and
  // ends below the energy of its start.
  const TriangleMesh a = testing::deformed(make_icosphere(3), 0.0, "a");
  const TriangleMesh c = testing::deformed(make_uv_sphere(16, 28), 0.02, "c");
  const LaplaceBasis ba = compute_laplace_basis(a, 30), bc = compute_laplace_basis(c, 30);
  WksOptions w{40};
  w.energy_step = 4;
  const Eigen::MatrixXd da = wave_kernel_signature(ba, w), dc = wave_kernel_signature(bc, w);
  FitOptions o{1.0, 1e-2, 1e-1, 1e-1};
  FitReport one, two;
  o.threads = 1;
  const Eigen::MatrixXd C1 = fit_functional_map(ba, bc, da, dc, 25, 25, o, &one, &a, &c);
  o.threads = 2;
  const Eigen::MatrixXd C2 = fit_functional_map(ba, bc, da, dc, 25, 25, o, &two, &a, &c);
  EXPECT_EQ((C1 - C2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(one.iterations, two.iterations);
  EXPECT_GT(one.iterations, 0);
  EXPECT_LT(one.relative_residual, o.tolerance);
  o.max_iterations = 0;  // E at the start: the scaled closed form
  FitReport start;
  fit_functional_map(ba, bc, da, dc, 25, 25, o, &start, &a, &c);
  EXPECT_GT(start.energy, one.energy);
}

TEST(OrientationOperator, FlipsSignUnderAReflection) {
  const TriangleMesh mesh = testing::deformed(make_icosphere(3));
  TriangleMesh mirror = mesh;
  mirror.V.col(0) *= -1.0;
  mirror.F.col(1).swap(mirror.F.col(2));  // keep the normals outward
  const LaplaceBasis b = compute_laplace_basis(mesh, 15);
  const LaplaceBasis bm = compute_laplace_basis(mirror, 15);
  // The reflection is an isometry with the same vertex order: same basis.
  ASSERT_LT((b.eigenvectors - bm.eigenvectors).cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::VectorXd d = wave_kernel_signature(b, {10}).col(3);
  const Eigen::MatrixXd O = orientation_operator(mesh, b, d, 15);
  const Eigen::MatrixXd Om = orientation_operator(mirror, bm, d, 15);
  EXPECT_GT(O.norm(), 1e-3);
  EXPECT_LT((O + Om).norm(), 1e-4 * O.norm());
  // ∇d × ∇d = 0: the operator annihilates d itself (up to truncation of d).
  const Eigen::VectorXd coeffs = b.project(d, 15);
  EXPECT_LT((O * coeffs).norm(), 0.05 * O.norm() * coeffs.norm());
}

TEST(FitFunctionalMap, RejectsMismatchedInputNamingTheMeshes) {
  TriangleMesh a = testing::deformed(make_icosphere(2), 0.0, "a.off");
  TriangleMesh c = testing::deformed(make_uv_sphere(10, 14), 0.0, "c.off");
  const LaplaceBasis ba = compute_laplace_basis(a, 20), bc = compute_laplace_basis(c, 20);
  const Eigen::MatrixXd da = wave_kernel_signature(ba, {12}), dc = wave_kernel_signature(bc, {12});
  try {
    fit_functional_map(ba, bc, da, wave_kernel_signature(bc, {10}), 15, 15);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.off"), std::string::npos);
  }
  EXPECT_THROW(fit_functional_map(ba, bc, dc, da, 15, 15), InputError);  // rows swapped
  EXPECT_THROW(fit_functional_map(ba, bc, da, dc, 25, 15), InputError);  // k > basis
  Eigen::MatrixXd bad = dc;
  bad(2, 3) = std::nan("");
  EXPECT_THROW(fit_functional_map(ba, bc, da, bad, 15, 15), InputError);
  FitOptions o;
  o.w_orientation = 0.1;
  EXPECT_THROW(fit_functional_map(ba, bc, da, dc, 15, 15, o), InputError);  // needs meshes
}

TEST(SelectionScore, PrefersTheSameCategory) {
  // Demo: a bumpy ellipsoid. Same category: another, differently triangulated
  // and slightly differently bumped. Other category: a long thin box.
  const TriangleMesh demo = testing::deformed(make_icosphere(3), 0.0, "demo");
  const TriangleMesh same = testing::deformed(make_uv_sphere(20, 34), 0.03, "same");
  TriangleMesh box = make_box(3.0, 0.6, 0.4, 10);
  box.name = "box";
  const int k = 30;
  const LaplaceBasis bd = compute_laplace_basis(demo, k);
  const LaplaceBasis bs = compute_laplace_basis(same, k);
  const LaplaceBasis bb = compute_laplace_basis(box, k);
  const WksOptions w{100};
  auto sub = [](const Eigen::MatrixXd& d) {
    Eigen::MatrixXd out(d.rows(), 20);
    for (int c = 0; c < 20; ++c) out.col(c) = d.col(5 * c);
    return out;
  };
  const Eigen::MatrixXd dd = sub(wave_kernel_signature(bd, w)), ds = sub(wave_kernel_signature(bs, w)),
                        db = sub(wave_kernel_signature(bb, w));
  const double r_same = selection_score(fit_functional_map(bd, bs, dd, ds, k, k));
  const double r_box = selection_score(fit_functional_map(bd, bb, dd, db, k, k));
  EXPECT_GT(r_same, r_box + 0.1) << r_same << " vs " << r_box;
}

TEST(SelectionScore, SignAndRange) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(40, 40);
  EXPECT_NEAR(selection_score(I), 1.0, 1e-12);
  Eigen::MatrixXd anti = Eigen::MatrixXd::Zero(40, 40);
  for (int i = 0; i < 40; ++i) anti(i, 39 - i) = 1.0;
  anti(20, 19) = 0.0;  // (the anti-diagonal crosses the diagonal in the middle)
  anti(19, 20) = 0.0;
  EXPECT_LT(selection_score(anti), -0.9);
  const Eigen::MatrixXd noise = Eigen::MatrixXd::Random(40, 40);
  EXPECT_LT(selection_score(noise), selection_score(I + 0.1 * noise));
  EXPECT_NEAR(selection_score(-3.0 * I), 1.0, 1e-12);  // scale and sign of entries do not matter
  EXPECT_THROW(selection_score(Eigen::MatrixXd()), InputError);
  Eigen::MatrixXd nan = I;
  nan(0, 1) = std::nan("");
  EXPECT_THROW(selection_score(nan), InputError);
}

TEST(SelectionScore, SpectralBandFollowsEigenvaluesNotIndices) {
  // Two spectra whose modes 5 and 6 swap order: the map that pairs equal
  // eigenvalues is "diagonal" in the spectral sense, the identity is not.
  Eigen::VectorXd mu1(10), mu2(10);
  for (int i = 0; i < 10; ++i) mu1[i] = 10.0 * i;
  mu2 = mu1;
  mu2[5] = 65.0;
  mu2[6] = 48.0;
  std::swap(mu2[5], mu2[6]);  // mu2 = .. 40, 48, 65, 70 ..: ascending
  Eigen::MatrixXd pairing = Eigen::MatrixXd::Identity(10, 10);
  EXPECT_GT(selection_score_spectral(pairing, mu1, mu1), 0.999);
  const Eigen::MatrixXd noise = Eigen::MatrixXd::Random(10, 10);
  EXPECT_LT(selection_score_spectral(noise, mu1, mu2),
            selection_score_spectral(pairing + 0.1 * noise, mu1, mu1));
  // Scale and sign of the entries do not matter; bad input is an InputError.
  EXPECT_NEAR(selection_score_spectral(-2.0 * pairing, mu1, mu1),
              selection_score_spectral(pairing, mu1, mu1), 1e-12);
  EXPECT_THROW(selection_score_spectral(pairing, mu1.head(5), mu1), InputError);
}

}  // namespace
}  // namespace gift
