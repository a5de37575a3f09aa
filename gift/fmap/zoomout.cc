#include "gift/fmap/zoomout.h"

#include <algorithm>
#include <string>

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
  std::vector<int> p;  // current DST -> SRC map
  auto point_map = [&](const Eigen::MatrixXd& C) {
    if (o.exact_search) return point_map_dst_to_src(C, src, dst, o.threads);
    const Eigen::MatrixXd data = src.eigenvectors.leftCols(C.cols()) * C.transpose();  // n1 x k2
    const Eigen::MatrixXd queries = dst.eigenvectors.leftCols(C.rows());             // n2 x k2
    if (p.empty()) {
      const std::vector<int> sample = farthest_point_sample(src_mesh, o.coarse_samples);
      Eigen::MatrixXd sampled(sample.size(), data.cols());
      for (size_t s = 0; s < sample.size(); ++s) sampled.row(s) = data.row(sample[s]);
      std::vector<int> seed = nearest_rows(sampled, queries, o.threads);
      for (int& s : seed) s = sample[s];
      return nearest_rows_by_descent(data, queries, src_graph, dst_graph, seed, o.threads);
    }
    return nearest_rows_by_descent(data, queries, src_graph, dst_graph, p, o.threads);
  };
  ZoomOutResult r;
  r.C = C0;
  int k1 = int(C0.cols()), k2 = int(C0.rows());
  while (k1 < o.k_final || k2 < o.k_final) {
    p = point_map(r.C);
    k1 = std::max(k1, std::min(o.k_final, k1 + o.step));
    k2 = std::max(k2, std::min(o.k_final, k2 + o.step));
    r.C = functional_map_from_point_map(p, src, dst, k1, k2);
    ++r.iterations;
  }
  r.dst_to_src = point_map(r.C);
  return r;
}

}  // namespace gift
