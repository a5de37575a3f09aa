#include "gift/spectral/laplacian.h"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"

namespace gift {
namespace {

TEST(CotangentLaplacian, AnnihilatesConstantsIsSymmetricAndPsd) {
  for (const TriangleMesh& mesh : {make_icosphere(2), make_grid_square(8), make_uv_sphere(8, 11)}) {
    const Eigen::SparseMatrix<double> W = cotangent_laplacian(mesh);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(mesh.num_vertices());
    EXPECT_LT((W * ones).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::MatrixXd Wd(W);
    EXPECT_LT((Wd - Wd.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Wd);
    EXPECT_GT(es.eigenvalues().minCoeff(), -1e-10);
    // Exactly one zero eigenvalue: the meshes are connected.
    EXPECT_GT(es.eigenvalues()[1], 1e-6);
  }
}

TEST(CotangentLaplacian, DirichletEnergyOfLinearFunctionIsArea) {
  // ∫|∇f|² of f = x on the flat square of side 2 is its area (4): the
  // cotangent Laplacian reproduces it exactly for linear functions.
  const TriangleMesh mesh = make_grid_square(7, 2.0);
  const Eigen::SparseMatrix<double> W = cotangent_laplacian(mesh);
  const Eigen::VectorXd x = mesh.V.col(0);
  EXPECT_NEAR(x.dot(W * x), 4.0, 1e-10);
}

TEST(CotangentLaplacian, InvariantToScaleAndRigidMotion) {
  TriangleMesh mesh = make_icosphere(2);
  const Eigen::SparseMatrix<double> W0 = cotangent_laplacian(mesh);
  const Eigen::VectorXd m0 = lumped_mass(mesh);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  mesh.V = (2.5 * mesh.V * R.transpose()).rowwise() + Eigen::RowVector3d(1, -2, 3);
  EXPECT_LT((Eigen::MatrixXd(cotangent_laplacian(mesh)) - Eigen::MatrixXd(W0)).cwiseAbs().maxCoeff(),
            1e-10);
  EXPECT_LT((lumped_mass(mesh) - 6.25 * m0).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LumpedMass, SumsToAreaAndIsPositive) {
  const TriangleMesh square = make_grid_square(5, 3.0);
  EXPECT_NEAR(lumped_mass(square).sum(), 9.0, 1e-12);
  EXPECT_GT(lumped_mass(square).minCoeff(), 0.0);
  EXPECT_NEAR(surface_area(make_icosphere(4)), 4 * M_PI, 0.01 * 4 * M_PI);
}

TEST(CotangentLaplacian, RejectsBadInputNamingTheMesh) {
  TriangleMesh mesh = make_grid_square(3);
  mesh.name = "bad.obj";
  TriangleMesh nan_mesh = mesh;
  nan_mesh.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    cotangent_laplacian(nan_mesh);
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
  }
  TriangleMesh degenerate = mesh;
  degenerate.F(0, 1) = degenerate.F(0, 0);
  EXPECT_THROW(cotangent_laplacian(degenerate), InputError);
  TriangleMesh out_of_range = mesh;
  out_of_range.F(1, 2) = 1000;
  EXPECT_THROW(cotangent_laplacian(out_of_range), InputError);
}

TEST(ConnectedComponents, CountsPiecesAndIsolatedVertices) {
  TriangleMesh a = make_icosphere(1);
  EXPECT_EQ(count_connected_components(a), 1);
  TriangleMesh two = a;
  const int n = a.num_vertices();
  two.V.resize(2 * n, 3);
  two.V << a.V, (a.V.array() + 3.0).matrix();
  two.F.resize(2 * a.num_faces(), 3);
  two.F << a.F, (a.F.array() + n).matrix();
  EXPECT_EQ(count_connected_components(two), 2);
  TriangleMesh isolated = a;
  isolated.V.conservativeResize(n + 1, 3);
  isolated.V.row(n) << 5, 5, 5;
  EXPECT_EQ(count_connected_components(isolated), 2);
}

}  // namespace
}  // namespace gift
