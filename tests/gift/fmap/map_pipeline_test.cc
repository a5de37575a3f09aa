#include "gift/fmap/map_pipeline.h"

#include <string>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"
#include "gift/fmap/transfer.h"
#include "tests/gift/fmap/test_shapes.h"
#include "tests/support/errors.h"

namespace gift {
namespace {

MapPipelineOptions small_options() {
  MapPipelineOptions o;
  o.k0 = 20;
  o.k_final = 40;
  return o;
}

TEST(MapPipeline, RecoversThePermutationOfAMovedShuffledCopy) {
  const TriangleMesh src = testing::deformed(make_icosphere(3));  // 642 vertices
  std::vector<int> perm;
  const TriangleMesh dst = testing::moved_and_shuffled(src, &perm);
  const MapPipelineResult r = estimate_map(src, dst, small_options());
  ASSERT_EQ(int(r.dst_to_src.size()), dst.num_vertices());
  int exact = 0;
  for (int i = 0; i < dst.num_vertices(); ++i) exact += r.dst_to_src[i] == perm[i];
  EXPECT_GT(exact, 0.9 * dst.num_vertices()) << exact << " of " << dst.num_vertices();
  EXPECT_EQ(r.C_fit.rows(), 20);
  EXPECT_EQ(r.C.rows(), 40);
  EXPECT_GT(r.score, 0.5);  // an isometry: nearly diagonal
  // The point map SRC -> DST is the inverse permutation.
  const std::vector<int> back = point_map_src_to_dst(r.C, r.src_basis, r.dst_basis);
  int exact_back = 0;
  for (int i = 0; i < dst.num_vertices(); ++i) exact_back += back[perm[i]] == i;
  EXPECT_GT(exact_back, 0.9 * dst.num_vertices());
  EXPECT_GE(r.timings.total_s, r.timings.basis_s);
}

TEST(MapPipeline, SampledZoomOutRecoversThePermutationToo) {
  // ZoomOut iterating on 1000 farthest-point samples of each 2562-vertex mesh,
  // then one full-resolution point map: still the permutation.
  const TriangleMesh src = testing::deformed(make_icosphere(4));
  std::vector<int> perm;
  const TriangleMesh dst = testing::moved_and_shuffled(src, &perm);
  MapPipelineOptions o = small_options();
  o.zoomout.samples = 1000;
  const MapPipelineResult r = estimate_map(src, dst, o);
  int exact = 0;
  for (int i = 0; i < dst.num_vertices(); ++i) exact += r.dst_to_src[i] == perm[i];
  EXPECT_GT(exact, 0.9 * dst.num_vertices()) << exact << " of " << dst.num_vertices();
  EXPECT_EQ(r.C.rows(), 40);
  EXPECT_GT(selection_score(r.C), 0.5);
}

TEST(MapPipeline, SameMapOnOneAndTwoThreads) {
  // Fit and sampled ZoomOut split their products in fixed halves, the
  // searches are per query: the thread count must not change a bit.
  const TriangleMesh src = testing::deformed(make_icosphere(3), 0.0, "src");
  const TriangleMesh dst = testing::deformed(make_uv_sphere(18, 30), 0.03, "dst");
  MapPipelineOptions o = small_options();
  o.zoomout.samples = 300;
  o.fit.threads = 1;
  o.zoomout.threads = 1;
  const MapPipelineResult one = estimate_map(src, dst, o);
  o.fit.threads = 2;
  o.zoomout.threads = 2;
  const MapPipelineResult two = estimate_map(src, dst, o);
  EXPECT_EQ((one.C_fit - two.C_fit).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((one.C - two.C).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(one.dst_to_src, two.dst_to_src);
  EXPECT_GT(one.timings.total_cpu_s, 0.0);
}

TEST(PointMap, DescentOnRowMajorBlocksMatchesTheCopyAndMostlyTheExactSearch) {
  // Spectral embeddings of a mesh and a moved, shuffled copy: descent seeded
  // by the nearest of 60 farthest-point samples, on the row-major leftCols()
  // views, gives what it gives on copies, and the exact nearest rows for
  // nearly every query.
  const TriangleMesh src = testing::deformed(make_icosphere(3));
  std::vector<int> perm;
  const TriangleMesh dst = testing::moved_and_shuffled(src, &perm);
  const LaplaceBasis bs = compute_laplace_basis(src, 20), bd = compute_laplace_basis(dst, 20);
  const RowMatrixXd data = bs.eigenvectors, queries = bd.eigenvectors;  // n x 20
  const int d = 12;
  const std::vector<int> coarse = farthest_point_sample(src, 60);
  Eigen::MatrixXd sub(coarse.size(), d);
  for (size_t c = 0; c < coarse.size(); ++c) sub.row(c) = bs.eigenvectors.row(coarse[c]).head(d);
  std::vector<int> seed = nearest_rows(sub, bd.eigenvectors.leftCols(d));
  for (int& c : seed) c = coarse[c];
  const VertexGraph gs = VertexGraph::of(src), gd = VertexGraph::of(dst);
  const std::vector<int> on_views = nearest_rows_by_descent_rowmajor(
      data.leftCols(d), queries.leftCols(d), gs, gd, seed, 2);
  const std::vector<int> on_copies = nearest_rows_by_descent(
      bs.eigenvectors.leftCols(d), bd.eigenvectors.leftCols(d), gs, gd, seed, 1);
  EXPECT_EQ(on_views, on_copies);
  const std::vector<int> exact = nearest_rows(bs.eigenvectors.leftCols(d), bd.eigenvectors.leftCols(d));
  int same = 0;
  for (size_t i = 0; i < exact.size(); ++i) same += on_views[i] == exact[i];
  EXPECT_GT(same, 0.95 * exact.size()) << same;
  EXPECT_THROW(nearest_rows_by_descent_rowmajor(data.leftCols(d), queries.leftCols(d + 1), gs, gd,
                                                seed),
               InputError);
}

TEST(PointMap, FunctionalMapOfThePermutationIsItsSpectralImage) {
  // C of the true point map between a mesh and its shuffled copy: Φ2ᵀ M2 Φ1[p]
  // is diagonal ±1 (same eigenfunctions up to sign; distinct eigenvalues).
  const TriangleMesh src = testing::deformed(make_icosphere(3));
  std::vector<int> perm;
  const TriangleMesh dst = testing::moved_and_shuffled(src, &perm);
  const LaplaceBasis bs = compute_laplace_basis(src, 12), bd = compute_laplace_basis(dst, 12);
  const Eigen::MatrixXd C = functional_map_from_point_map(perm, bs, bd, 12, 10);
  ASSERT_EQ(C.rows(), 10);
  ASSERT_EQ(C.cols(), 12);
  EXPECT_LT((C.leftCols(10).cwiseAbs() - Eigen::MatrixXd::Identity(10, 10)).cwiseAbs().maxCoeff(),
            1e-6);
  std::vector<int> bad = perm;
  bad[3] = src.num_vertices();
  EXPECT_THROW(functional_map_from_point_map(bad, bs, bd, 12, 10), InputError);
}

TEST(MapPipeline, TransfersFunctionsOntoADifferentlyTriangulatedCopy) {
  const TriangleMesh src = testing::deformed(make_icosphere(3));              // 642 vertices
  const TriangleMesh dst = testing::deformed(make_uv_sphere(22, 36), 0.0, "uv");  // 758 vertices
  const MapPipelineResult r = estimate_map(src, dst, small_options());
  // A smooth function of the sphere direction, known on both meshes.
  auto f_of = [](const TriangleMesh& m) {
    Eigen::VectorXd f(m.num_vertices());
    for (int i = 0; i < m.num_vertices(); ++i) {
      const Eigen::Vector3d u = m.V.row(i).transpose().normalized();
      f[i] = std::exp(-3.0 * (u - Eigen::Vector3d(0.6, 0.6, 0.5).normalized()).squaredNorm());
    }
    return f;
  };
  const Eigen::VectorXd f = f_of(src), expected = f_of(dst);
  const Eigen::VectorXd by_c = transfer_by_functional_map(r.C, r.src_basis, r.dst_basis, f);
  const Eigen::VectorXd by_p = transfer_by_point_map(r.dst_to_src, f);
  const double scale = expected.norm();
  EXPECT_LT((by_c - expected).norm() / scale, 0.1);
  EXPECT_LT((by_p - expected).norm() / scale, 0.1);
  EXPECT_LT((by_p - expected).cwiseAbs().maxCoeff(), 0.2);
}

TEST(MapPipeline, BadInputIsAnInputErrorNamingTheMesh) {
  const TriangleMesh good = testing::deformed(make_icosphere(2), 0.0, "good.off");  // 162
  TriangleMesh tiny = make_icosphere(0);  // 12 vertices < k
  tiny.name = "tiny.off";
  EXPECT_NE(testing::input_error_message([&] { estimate_map(good, tiny, small_options()); }).find("tiny.off"),
            std::string::npos);

  TriangleMesh two = good;
  two.name = "two.off";
  const int n = good.num_vertices();
  two.V.resize(2 * n, 3);
  two.V << good.V, (good.V.array() + 5.0).matrix();
  two.F.resize(2 * good.num_faces(), 3);
  two.F << good.F, (good.F.array() + n).matrix();
  EXPECT_NE(testing::input_error_message([&] { estimate_map(two, good, small_options()); }).find("disconnected"),
            std::string::npos);

  TriangleMesh nan = good;
  nan.name = "nan.off";
  nan.V(3, 2) = std::nan("");
  EXPECT_NE(testing::input_error_message([&] { estimate_map(good, nan, small_options()); }).find("nan.off"),
            std::string::npos);

  // Bases that do not belong to the meshes.
  const LaplaceBasis b_good = compute_laplace_basis(good, 40);
  const TriangleMesh other = testing::deformed(make_uv_sphere(10, 16), 0.0, "other.off");
  EXPECT_NE(testing::input_error_message([&] { estimate_map_from_bases(b_good, b_good, small_options(), &good, &other); })
                .find("other.off"),
            std::string::npos);
  // Too few eigenpairs in a cached basis.
  EXPECT_THROW(estimate_map_from_bases(b_good.truncated(30), b_good, small_options(), &good, &good),
               InputError);
  MapPipelineOptions bad = small_options();
  bad.k0 = 1;
  EXPECT_THROW(estimate_map(good, good, bad), InputError);
}

}  // namespace
}  // namespace gift
