#include "gift/spectral/eigenbasis.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/spectral/laplacian.h"
#include "tests/support/errors.h"

namespace gift {
namespace {

// A sphere with smooth, asymmetric bumps: no repeated eigenvalues.
TriangleMesh bumpy_sphere(int subdivisions) {
  TriangleMesh m = make_icosphere(subdivisions);
  for (int i = 0; i < m.num_vertices(); ++i) {
    const Eigen::Vector3d p = m.V.row(i);
    const double r = 1.0 + 0.15 * std::sin(2 * p.x() + 0.3) * std::cos(3 * p.y() + 0.5) +
                     0.1 * p.z() * p.z() + 0.08 * p.y() * p.z() + 0.05 * p.x() * p.y() * p.z();
    m.V.row(i) = (r * Eigen::Vector3d(1.3 * p.x(), p.y(), 0.8 * p.z())).transpose();
  }
  m.name = "bumpy";
  return m;
}

TEST(Eigenbasis, MOrthonormalAndSolvesGeneralisedProblem) {
  const TriangleMesh mesh = bumpy_sphere(3);
  const LaplaceBeltramiSolver solver(mesh);
  const LaplaceBasis b = solver.compute(20);
  ASSERT_EQ(b.size(), 20);
  ASSERT_EQ(b.num_vertices(), mesh.num_vertices());
  EXPECT_NEAR(b.mass.sum(), 1.0, 1e-12);
  const Eigen::MatrixXd gram = b.eigenvectors.transpose() * b.mass.asDiagonal() * b.eigenvectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(20, 20)).cwiseAbs().maxCoeff(), 1e-8);
  // W Φ = M Φ Λ (unit-area mass).
  const Eigen::MatrixXd residual = solver.stiffness() * b.eigenvectors -
                                   b.mass.asDiagonal() * b.eigenvectors * b.eigenvalues.asDiagonal();
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-5 * b.eigenvalues.maxCoeff());
  EXPECT_NEAR(b.eigenvalues[0], 0.0, 1e-8);
  for (int i = 1; i < 20; ++i) EXPECT_GE(b.eigenvalues[i], b.eigenvalues[i - 1]);
  // The constant eigenvector, made positive by the sign rule: 1 / sqrt(unit area) = 1.
  EXPECT_LT((b.eigenvectors.col(0).array() - 1.0).abs().maxCoeff(), 1e-6);
}

TEST(Eigenbasis, UnitSphereMatchesSphericalHarmonics) {
  // λ_l = l(l+1) with multiplicity 2l+1, l = 0..4 (25 eigenpairs). At 2562
  // vertices the cotangent Laplacian is within ~1 % for l <= 4.
  const TriangleMesh sphere = make_icosphere(4);
  const LaplaceBasis b = compute_laplace_basis(sphere, 25);
  const Eigen::VectorXd lambda = b.physical_eigenvalues();
  EXPECT_NEAR(b.area, 4 * M_PI, 0.01 * 4 * M_PI);
  int index = 0;
  for (int l = 0; l <= 4; ++l)
    for (int m = 0; m < 2 * l + 1; ++m, ++index)
      EXPECT_NEAR(lambda[index], l * (l + 1), 0.01 * l * (l + 1) + 1e-8) << "l=" << l;
}

TEST(Eigenbasis, FlatSquareMatchesNeumannSpectrum) {
  // Square of side 2, free boundary: λ = π² (m² + n²) / side², m, n >= 0.
  const double side = 2.0;
  const TriangleMesh square = make_grid_square(40, side);  // 1681 vertices
  const LaplaceBasis b = compute_laplace_basis(square, 12);
  std::vector<double> expected;
  for (int m = 0; m < 6; ++m)
    for (int n = 0; n < 6; ++n) expected.push_back(M_PI * M_PI * (m * m + n * n) / (side * side));
  std::sort(expected.begin(), expected.end());
  const Eigen::VectorXd lambda = b.physical_eigenvalues();
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(lambda[i], expected[i], 0.015 * expected[i] + 1e-8) << i;
}

TEST(Eigenbasis, AreaNormalisedSoScaleDoesNotMatter) {
  TriangleMesh mesh = bumpy_sphere(2);
  const LaplaceBasis a = compute_laplace_basis(mesh, 10);
  mesh.V *= 3.0;
  const LaplaceBasis b = compute_laplace_basis(mesh, 10);
  EXPECT_NEAR(b.area, 9.0 * a.area, 1e-9 * b.area);
  EXPECT_LT((a.eigenvalues - b.eigenvalues).cwiseAbs().maxCoeff(), 1e-6 * a.eigenvalues.maxCoeff());
  EXPECT_LT((a.eigenvectors - b.eigenvectors).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Eigenbasis, SignsAreDeterministicUnderVertexReordering) {
  const TriangleMesh mesh = bumpy_sphere(3);
  const int n = mesh.num_vertices();
  std::vector<int> perm(n);  // new index -> old index
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  std::vector<int> inverse(n);
  for (int i = 0; i < n; ++i) inverse[perm[i]] = i;
  TriangleMesh shuffled = mesh;
  for (int i = 0; i < n; ++i) shuffled.V.row(i) = mesh.V.row(perm[i]);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) shuffled.F(f, c) = inverse[mesh.F(f, c)];
  const LaplaceBasis a = compute_laplace_basis(mesh, 12);
  const LaplaceBasis b = compute_laplace_basis(shuffled, 12);
  for (int k = 0; k < 12; ++k) {
    double diff = 0.0;
    for (int i = 0; i < n; ++i) diff = std::max(diff, std::abs(b.eigenvectors(i, k) - a.eigenvectors(perm[i], k)));
    EXPECT_LT(diff, 1e-5) << "eigenvector " << k;
  }
}

TEST(Eigenbasis, StatefulSolverReusesFactorisation) {
  const LaplaceBeltramiSolver solver(bumpy_sphere(2));
  const LaplaceBasis small = solver.compute(8);
  const LaplaceBasis large = solver.compute(16);
  EXPECT_LT((small.eigenvalues - large.eigenvalues.head(8)).cwiseAbs().maxCoeff(),
            1e-6 * large.eigenvalues[7]);
  const LaplaceBasis cut = large.truncated(8);
  EXPECT_EQ(cut.size(), 8);
  EXPECT_THROW(large.truncated(17), InputError);
  const Eigen::MatrixXd coeffs = large.project(large.eigenvectors.col(3));
  EXPECT_NEAR(coeffs(3, 0), 1.0, 1e-8);
  EXPECT_NEAR(coeffs.norm(), 1.0, 1e-8);
  EXPECT_THROW(large.project(Eigen::MatrixXd::Ones(5, 1)), InputError);
}

// Spectrum slicing (inertia counts + one shift-invert run per slice) must give
// the same eigenpairs as one run at a negative shift, for any thread count.
TEST(Eigenbasis, SlicedSolveMatchesSingleShift) {
  const TriangleMesh mesh = bumpy_sphere(3);  // 642 vertices
  EigenbasisOptions single;
  single.slices = 1;
  EigenbasisOptions sliced;
  sliced.slices = 4;
  sliced.threads = 1;
  const LaplaceBasis a = compute_laplace_basis(mesh, 60, single);
  const LaplaceBasis b = compute_laplace_basis(mesh, 60, sliced);
  EXPECT_LT((a.eigenvalues - b.eigenvalues).cwiseAbs().maxCoeff(), 1e-7 * a.eigenvalues[59]);
  // Same subspace and, with simple eigenvalues and the sign rule, the same vectors.
  const Eigen::MatrixXd overlap = a.eigenvectors.transpose() * a.mass.asDiagonal() * b.eigenvectors;
  EXPECT_LT((overlap - Eigen::MatrixXd::Identity(60, 60)).cwiseAbs().maxCoeff(), 1e-5);
  sliced.threads = 3;
  const LaplaceBasis c = compute_laplace_basis(mesh, 60, sliced);
  EXPECT_EQ((b.eigenvectors - c.eigenvectors).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Eigenbasis, SlicedSolveRecoversRepeatedEigenvalues) {
  // Unit sphere, l = 0..7: 64 eigenpairs in groups of 2l + 1 equal values;
  // every copy must be found (inertia counts tell how many) and Φ M-orthonormal.
  const TriangleMesh sphere = make_icosphere(4);
  EigenbasisOptions o;
  o.slices = 5;
  const LaplaceBasis b = compute_laplace_basis(sphere, 64, o);
  const Eigen::VectorXd lambda = b.physical_eigenvalues();
  int index = 0;
  for (int l = 0; l <= 7; ++l)
    for (int m = 0; m < 2 * l + 1; ++m, ++index)
      EXPECT_NEAR(lambda[index], l * (l + 1), 0.03 * l * (l + 1) + 1e-8) << "l=" << l;
  EigenbasisOptions single;
  single.slices = 1;
  const LaplaceBasis a = compute_laplace_basis(sphere, 64, single);
  EXPECT_LT((a.eigenvalues - b.eigenvalues).cwiseAbs().maxCoeff(), 1e-7 * a.eigenvalues[63]);
  const Eigen::MatrixXd gram = b.eigenvectors.transpose() * b.mass.asDiagonal() * b.eigenvectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(64, 64)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Eigenbasis, BadInputIsAnInputErrorNamingTheMesh) {
  TriangleMesh tiny = make_icosphere(0);  // 12 vertices
  tiny.name = "tiny.off";
  const std::string small = testing::input_error_message([&] { compute_laplace_basis(tiny, 12); });
  EXPECT_NE(small.find("tiny.off"), std::string::npos);
  EXPECT_NE(small.find("too small"), std::string::npos);
  EXPECT_NO_THROW(compute_laplace_basis(tiny, 11));

  TriangleMesh a = make_icosphere(1);
  TriangleMesh two;
  two.name = "two.off";
  const int n = a.num_vertices();
  two.V.resize(2 * n, 3);
  two.V << a.V, (a.V.array() + 3.0).matrix();
  two.F.resize(2 * a.num_faces(), 3);
  two.F << a.F, (a.F.array() + n).matrix();
  const std::string disconnected = testing::input_error_message([&] { compute_laplace_basis(two, 5); });
  EXPECT_NE(disconnected.find("two.off"), std::string::npos);
  EXPECT_NE(disconnected.find("disconnected"), std::string::npos);

  TriangleMesh nan_mesh = a;
  nan_mesh.name = "nan.off";
  nan_mesh.V(4, 0) = std::nan("");
  EXPECT_NE(testing::input_error_message([&] { compute_laplace_basis(nan_mesh, 5); }).find("nan.off"), std::string::npos);

  EXPECT_THROW(compute_laplace_basis(a, 0), InputError);
  EXPECT_THROW(LaplaceBeltramiSolver(a, EigenbasisOptions{1e-6, 60, +1.0}), InputError);

  const LaplaceBasis b = compute_laplace_basis(a, 5);
  EXPECT_NO_THROW(check_basis_matches(b, a.num_vertices(), "a"));
  EXPECT_NE(testing::input_error_message([&] { check_basis_matches(b, 7, "other.off"); }).find("other.off"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
