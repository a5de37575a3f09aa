#include "gift/fmap/zoomout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"

namespace gift {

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
  const VertexGraph src_graph = VertexGraph::of(src_mesh);
  const VertexGraph dst_graph = VertexGraph::of(dst_mesh);
  const int n1 = src_mesh.num_vertices(), n2 = dst_mesh.num_vertices();
  if (o.samples < 0) throw InputError("ZoomOut option 'samples'", "must be >= 0", "0 = every vertex");
  const bool sampled = o.samples > 0 && (o.samples < n1 || o.samples < n2);

  // The iteration's point set on each side: samples or every vertex.
  struct Side {
    std::vector<int> index;  // sample -> vertex
    VertexGraph graph;
    Eigen::MatrixXd phi;     // s x k_final rows of Φ at the samples
  };
  auto make_side = [&](const TriangleMesh& mesh, const LaplaceBasis& basis, const VertexGraph& full) {
    Side side;
    const int n = mesh.num_vertices();
    if (sampled && o.samples < n) {
      side.index = farthest_point_sample(mesh, o.samples);
      Eigen::MatrixXd points(side.index.size(), 3);
      for (size_t i = 0; i < side.index.size(); ++i) points.row(i) = mesh.V.row(side.index[i]);
      side.graph = knn_graph(points, 8);
    } else {
      // Every vertex, in farthest-point order for the first 'coarse_samples'
      // (they seed the first search) and the mesh graph.
      side.index.resize(n);
      for (int i = 0; i < n; ++i) side.index[i] = i;
      side.graph = full;
    }
    side.phi.resize(side.index.size(), basis.size());
    for (size_t i = 0; i < side.index.size(); ++i) side.phi.row(i) = basis.eigenvectors.row(side.index[i]);
    return side;
  };
  const Side s1 = make_side(src_mesh, src, src_graph);
  const Side s2 = make_side(dst_mesh, dst, dst_graph);
  // Weights of the DST samples: the DST mass of their Voronoi cells (3D).
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(s2.index.size());
  std::vector<int> cell;  // DST vertex -> its sample
  if (int(s2.index.size()) < n2) {
    Eigen::MatrixXd points(s2.index.size(), 3);
    for (size_t i = 0; i < s2.index.size(); ++i) points.row(i) = dst_mesh.V.row(s2.index[i]);
    cell = nearest_rows(points, dst_mesh.V, o.threads);
    for (int i = 0; i < n2; ++i) weight[cell[i]] += dst.mass[i];
  } else {
    weight = dst.mass;
  }

  std::vector<int> p;  // current S2 -> S1 map (sample indices)
  auto point_map = [&](const Eigen::MatrixXd& C) {
    const Eigen::MatrixXd data = s1.phi.leftCols(C.cols()) * C.transpose();  // s1 x k2
    const Eigen::MatrixXd queries = s2.phi.leftCols(C.rows());              // s2 x k2
    if (o.exact_search) return nearest_rows(data, queries, o.threads);
    if (p.empty()) {
      // Seeds: nearest among farthest-point samples of SRC (brute force).
      std::vector<int> coarse;
      if (int(s1.index.size()) < n1) {
        coarse.resize(std::min<size_t>(o.coarse_samples, s1.index.size()));  // FPS prefix
        for (size_t i = 0; i < coarse.size(); ++i) coarse[i] = int(i);
      } else {
        coarse = farthest_point_sample(src_mesh, o.coarse_samples);
      }
      Eigen::MatrixXd sub(coarse.size(), data.cols());
      for (size_t c = 0; c < coarse.size(); ++c) sub.row(c) = data.row(coarse[c]);
      std::vector<int> seed = nearest_rows(sub, queries, o.threads);
      for (int& c : seed) c = coarse[c];
      return nearest_rows_by_descent(data, queries, s1.graph, s2.graph, seed, o.threads);
    }
    return nearest_rows_by_descent(data, queries, s1.graph, s2.graph, p, o.threads);
  };
  ZoomOutResult r;
  r.C = C0;
  int k1 = int(C0.cols()), k2 = int(C0.rows());
  while (k1 < o.k_final || k2 < o.k_final) {
    p = point_map(r.C);
    k1 = std::max(k1, std::min(o.k_final, k1 + o.step));
    k2 = std::max(k2, std::min(o.k_final, k2 + o.step));
    if (!sampled) {
      r.C = functional_map_from_point_map(p, src, dst, k1, k2);
    } else {
      // Weighted least squares on the samples: (AᵀWA) C = AᵀW B.
      const int m = int(s2.index.size());
      Eigen::MatrixXd A(m, k2), B(m, k1);
      for (int i = 0; i < m; ++i) {
        const double w = std::sqrt(weight[i]);
        A.row(i) = w * s2.phi.row(i).head(k2);
        B.row(i) = w * s1.phi.row(p[i]).head(k1);
      }
      r.C = (A.transpose() * A).ldlt().solve(A.transpose() * B);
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
      const int sample = int(s2.index.size()) < n2 ? cell[i] : i;
      seed[i] = s1.index[p[sample]];
    }
    const Eigen::MatrixXd data = src.eigenvectors.leftCols(r.C.cols()) * r.C.transpose();
    r.dst_to_src = o.exact_search
                       ? nearest_rows(data, dst.eigenvectors.leftCols(r.C.rows()), o.threads)
                       : nearest_rows_by_descent(data, dst.eigenvectors.leftCols(r.C.rows()),
                                                 src_graph, dst_graph, seed, o.threads);
  }
  return r;
}

}  // namespace gift
