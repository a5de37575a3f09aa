// Point-to-point maps from a functional map, by nearest neighbours in the
// spectral embedding.
//
// Convention throughout gift/fmap: C (k2 x k1) maps functions on mesh 1 (SRC)
// to functions on mesh 2 (DST) in the reduced bases: Φ2 C ≈ Π Φ1, where Π
// (n2 x n1) is the pull-back of the point map p: DST -> SRC (Π[i, p(i)] = 1).
// So row i of Φ2 C should equal row p(i) of Φ1; both point maps below solve
// that least squares model for one side.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

// For each row of `queries` (m x d), the index of the nearest row of `data`
// (n x d), exact Euclidean nearest neighbour: a kd-tree (nanoflann) for
// d <= 8, blocked brute force (|q|² - 2 q·x + |x|², matrix products) above,
// where kd-trees degenerate. Uses up to `threads` threads (0 = all cores).
std::vector<int> nearest_rows(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries,
                              int threads = 0);

// Vertex adjacency of a mesh in compressed form (neighbours of vertex v are
// neighbours[offsets[v] .. offsets[v+1])).
struct VertexGraph {
  std::vector<int> offsets;     // nV + 1
  std::vector<int> neighbours;  // 2 * nE
  static VertexGraph of(const TriangleMesh& mesh);
  // From per-vertex neighbour lists (any order, repeats allowed): sorted, unique.
  static VertexGraph from_adjacency(std::vector<std::vector<int>> adjacency);
  int num_vertices() const { return int(offsets.size()) - 1; }
};

// Nearest row of `data` for each row of `queries`, by greedy descent on the
// data mesh's vertex graph: from each seed, move to the neighbour that is
// nearer to the query until none is; keep the best end point. Seeds of query
// i: seed[i] and seed[i'] for the query-mesh neighbours i' of i. Exact when
// the distance to the query has no spurious local minimum on the graph (the
// spectral embedding is smooth, so in practice most vertices); cost
// O(m · seeds · degree · d) instead of O(m · n · d).
std::vector<int> nearest_rows_by_descent(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries,
                                         const VertexGraph& data_graph,
                                         const VertexGraph& query_graph,
                                         const std::vector<int>& seed, int threads = 0);

// The same on row-major embeddings (rows contiguous; a leftCols() block of a
// wider row-major matrix is used in place, without a copy).
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixRef = Eigen::Ref<const RowMatrixXd, 0, Eigen::OuterStride<>>;
std::vector<int> nearest_rows_by_descent_rowmajor(const RowMatrixRef& data, const RowMatrixRef& queries,
                                                  const VertexGraph& data_graph,
                                                  const VertexGraph& query_graph,
                                                  const std::vector<int>& seed, int threads = 0);

// Graph joining every row of `points` (m x 3) to its `neighbours` nearest
// other rows (Euclidean, kd-tree), symmetrised: the vertex graph of a point
// sample, for nearest_rows_by_descent on sampled meshes.
VertexGraph knn_graph(const Eigen::MatrixXd& points, int neighbours);

// Farthest point sampling (Euclidean, in 3D) of `count` vertices, starting at
// vertex 0: a deterministic, evenly spread subset.
std::vector<int> farthest_point_sample(const TriangleMesh& mesh, int count);

// DST -> SRC: for every vertex i of mesh 2, the vertex j of mesh 1 minimising
// |Φ2[i] - (Φ1 Cᵀ)[j]| (equivalently ZoomOut's rule). C is k2 x k1; the first
// k1 / k2 eigenvectors of the bases are used. n2 entries in [0, n1).
std::vector<int> point_map_dst_to_src(const Eigen::MatrixXd& C, const LaplaceBasis& src,
                                      const LaplaceBasis& dst, int threads = 0);

// SRC -> DST: for every vertex j of mesh 1, the vertex i of mesh 2 minimising
// |(Φ2 C)[i] - Φ1[j]|. n1 entries in [0, n2).
std::vector<int> point_map_src_to_dst(const Eigen::MatrixXd& C, const LaplaceBasis& src,
                                      const LaplaceBasis& dst, int threads = 0);

// The functional map of a point map p: DST -> SRC in the first k1/k2
// eigenvectors: C = Φ2ᵀ M2 Φ1[p] (k2 x k1), the M2-least-squares solution of
// Φ2 C = Π Φ1.
Eigen::MatrixXd functional_map_from_point_map(const std::vector<int>& dst_to_src,
                                              const LaplaceBasis& src, const LaplaceBasis& dst,
                                              int k1, int k2);

// Throws InputError unless C's shape fits the two bases and p (if given) is a
// valid DST -> SRC map.
void check_map_shapes(const Eigen::MatrixXd& C, const LaplaceBasis& src, const LaplaceBasis& dst);

}  // namespace gift
