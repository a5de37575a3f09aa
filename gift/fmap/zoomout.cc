#include "gift/fmap/zoomout.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include <Eigen/Cholesky>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"

namespace gift {
namespace {

// Runs first() here and second() on another thread if `two_threads`, else
// both here: callers give each a fixed half of the work, so the result does
// not depend on the thread count.
template <class First, class Second>
void run_halves(bool two_threads, const First& first, const Second& second) {
  if (!two_threads) {
    first();
    second();
    return;
  }
  std::thread worker(second);
  first();
  worker.join();
}

// out (rows x k2, row-major) = phi.leftCols(k1) * Cᵀ, rows split in two fixed halves.
void embed(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& C, bool two_threads, RowMatrixXd& out) {
  const int rows = int(phi.rows()), k1 = int(C.cols()), half = rows / 2;
  out.resize(rows, C.rows());
  run_halves(
      two_threads,
      [&] { out.topRows(half).noalias() = phi.topRows(half).leftCols(k1) * C.transpose(); },
      [&] {
        out.bottomRows(rows - half).noalias() =
            phi.bottomRows(rows - half).leftCols(k1) * C.transpose();
      });
}

}  // namespace

ZoomOutResult zoomout(const Eigen::MatrixXd& C0, const LaplaceBasis& src, const LaplaceBasis& dst,
                      const TriangleMesh& src_mesh, const TriangleMesh& dst_mesh,
                      const ZoomOutOptions& o) {
  check_map_shapes(C0, src, dst);
  check_basis_matches(src, src_mesh.num_vertices(), src_mesh.name);
  check_basis_matches(dst, dst_mesh.num_vertices(), dst_mesh.name);
  if (o.step < 1) throw InputError("ZoomOut option 'step'", "must be at least 1");
  if (o.k_final > src.size() || o.k_final > dst.size())
    throw InputError("ZoomOut of meshes '" + src.name + "' -> '" + dst.name + "'",
                     "k_final = " + std::to_string(o.k_final) + " exceeds the bases (" +
                         std::to_string(src.size()) + ", " + std::to_string(dst.size()) +
                         " eigenpairs)",
                     "compute bases with at least k_final eigenpairs");
  if (o.samples < 0) throw InputError("ZoomOut option 'samples'", "must be >= 0", "0 = every vertex");
  const VertexGraph src_graph = VertexGraph::of(src_mesh);
  const VertexGraph dst_graph = VertexGraph::of(dst_mesh);
  const int n1 = src_mesh.num_vertices(), n2 = dst_mesh.num_vertices();
  const bool sampled = o.samples > 0 && (o.samples < n1 || o.samples < n2);
  const int threads = o.threads > 0 ? o.threads : int(std::thread::hardware_concurrency());
  const bool two_threads = threads > 1;
  // Columns used: the final size, or C0's if larger on one side.
  const int k_max = std::max({o.k_final, int(C0.rows()), int(C0.cols())});

  // The iteration's point set on each side: samples or every vertex.
  struct Side {
    std::vector<int> index;  // sample -> vertex
    VertexGraph graph;
    Eigen::MatrixXd phi;     // s x k_max, rows of Φ at the samples
  };
  auto make_side = [&](const TriangleMesh& mesh, const LaplaceBasis& basis, const VertexGraph& full) {
    Side side;
    const int n = mesh.num_vertices();
    if (sampled && o.samples < n) {
      side.index = farthest_point_sample(mesh, o.samples);
      Eigen::MatrixXd points(side.index.size(), 3);
      for (size_t i = 0; i < side.index.size(); ++i) points.row(i) = mesh.V.row(side.index[i]);
      side.graph = knn_graph(points, 8);
      side.phi = basis.eigenvectors(side.index, Eigen::seqN(0, k_max));
    } else {
      side.index.resize(n);
      for (int i = 0; i < n; ++i) side.index[i] = i;
      side.graph = full;
      side.phi = basis.eigenvectors.leftCols(k_max);
    }
    return side;
  };
  const Side s1 = make_side(src_mesh, src, src_graph);
  const Side s2 = make_side(dst_mesh, dst, dst_graph);
  const int m1 = int(s1.index.size()), m2 = int(s2.index.size());
  // Weights of the DST samples: the DST mass of their Voronoi cells (3D).
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(m2);
  std::vector<int> cell;  // DST vertex -> its sample
  if (m2 < n2) {
    Eigen::MatrixXd points(m2, 3);
    for (int i = 0; i < m2; ++i) points.row(i) = dst_mesh.V.row(s2.index[i]);
    cell = nearest_rows(points, dst_mesh.V, o.threads);
    for (int i = 0; i < n2; ++i) weight[cell[i]] += dst.mass[i];
  } else {
    weight = dst.mass;
  }
  // Weighted least squares of every iteration, (AᵀWA) C = AᵀW B with
  // A = Φ2[S2, :k2], B = Φ1[p(S2), :k1]: AᵀWA is the leading k2 x k2 block of
  // one Gram matrix G, and W A the leading columns of one matrix.
  Eigen::MatrixXd WA, G;  // m2 x k_max, k_max x k_max
  if (sampled) {
    WA = weight.asDiagonal() * s2.phi;
    G = Eigen::MatrixXd::Zero(k_max, k_max);
    G.triangularView<Eigen::Lower>() = s2.phi.transpose() * WA;
    G = G.selfadjointView<Eigen::Lower>();
  }
  const RowMatrixXd queries = s2.phi;  // m2 x k_max, row-major for the search

  std::vector<int> p;  // current S2 -> S1 map (sample indices)
  RowMatrixXd data;    // m1 x k2: Φ1[S1] Cᵀ
  auto point_map = [&](const Eigen::MatrixXd& C) {
    embed(s1.phi, C, two_threads, data);
    const auto q = queries.leftCols(C.rows());
    if (o.exact_search) return nearest_rows(Eigen::MatrixXd(data), Eigen::MatrixXd(q), o.threads);
    if (p.empty()) {
      // Seeds: nearest among farthest-point samples of SRC (brute force).
      std::vector<int> coarse;
      if (m1 < n1) {
        coarse.resize(std::min<size_t>(o.coarse_samples, s1.index.size()));  // FPS prefix
        for (size_t i = 0; i < coarse.size(); ++i) coarse[i] = int(i);
      } else {
        coarse = farthest_point_sample(src_mesh, o.coarse_samples);
      }
      Eigen::MatrixXd sub(coarse.size(), data.cols());
      for (size_t c = 0; c < coarse.size(); ++c) sub.row(c) = data.row(coarse[c]);
      std::vector<int> seed = nearest_rows(sub, Eigen::MatrixXd(q), o.threads);
      for (int& c : seed) c = coarse[c];
      return nearest_rows_by_descent_rowmajor(data, q, s1.graph, s2.graph, seed, o.threads);
    }
    return nearest_rows_by_descent_rowmajor(data, q, s1.graph, s2.graph, p, o.threads);
  };
  ZoomOutResult r;
  r.C = C0;
  int k1 = int(C0.cols()), k2 = int(C0.rows());
  Eigen::MatrixXd B, rhs;
  while (k1 < o.k_final || k2 < o.k_final) {
    p = point_map(r.C);
    k1 = std::max(k1, std::min(o.k_final, k1 + o.step));
    k2 = std::max(k2, std::min(o.k_final, k2 + o.step));
    if (!sampled) {
      r.C = functional_map_from_point_map(p, src, dst, k1, k2);
    } else {
      // B = Φ1[p(S2), :k1], gathered column by column; AᵀW B in two fixed
      // halves of its rows.
      B.resize(m2, k1);
      for (int c = 0; c < k1; ++c)
        for (int i = 0; i < m2; ++i) B(i, c) = s1.phi(p[i], c);
      rhs.resize(k2, k1);
      const int half = k2 / 2;
      run_halves(
          two_threads, [&] { rhs.topRows(half).noalias() = WA.leftCols(half).transpose() * B; },
          [&] {
            rhs.bottomRows(k2 - half).noalias() = WA.middleCols(half, k2 - half).transpose() * B;
          });
      r.C = G.topLeftCorner(k2, k2).ldlt().solve(rhs);
    }
    ++r.iterations;
  }
  if (!sampled) {
    r.dst_to_src = point_map(r.C);
  } else {
    // Full-resolution point map of the final C, every DST vertex against
    // every SRC vertex, seeded by the match of its nearest DST sample.
    p = point_map(r.C);
    std::vector<int> seed(n2);
    for (int i = 0; i < n2; ++i) {
      const int sample = m2 < n2 ? cell[i] : i;
      seed[i] = s1.index[p[sample]];
    }
    RowMatrixXd full_data;
    embed(src.eigenvectors, r.C, two_threads, full_data);
    const RowMatrixXd full_queries = dst.eigenvectors.leftCols(r.C.rows());
    r.dst_to_src = o.exact_search ? nearest_rows(Eigen::MatrixXd(full_data),
                                                 Eigen::MatrixXd(full_queries), o.threads)
                                  : nearest_rows_by_descent_rowmajor(full_data, full_queries,
                                                                     src_graph, dst_graph, seed,
                                                                     o.threads);
  }
  return r;
}

}  // namespace gift
