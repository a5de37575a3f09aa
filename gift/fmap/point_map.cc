#include "gift/fmap/point_map.h"

#include <algorithm>
#include <limits>
#include <string>
#include <thread>
#include <utility>

#include <nanoflann.hpp>

#include "gift/core/error.h"

namespace gift {
namespace {

// Row-major copy of the data points, as nanoflann wants them.
struct RowCloud {
  std::vector<double> xyz;  // n * dim
  int n = 0;
  int dim = 0;
  size_t kdtree_get_point_count() const { return size_t(n); }
  double kdtree_get_pt(size_t i, size_t d) const { return xyz[i * size_t(dim) + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, RowCloud>,
                                                 RowCloud, -1, uint32_t>;

int thread_count(int threads, int work_items) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, work_items / 256));
}

// Runs work(begin, end) over [0, m) split among `threads` threads.
template <class Work>
void parallel_ranges(int m, int threads, const Work& work) {
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, int(int64_t(m) * t / threads), int(int64_t(m) * (t + 1) / threads));
  work(0, int(int64_t(m) / threads));
  for (auto& th : pool) th.join();
}

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<int> brute_force_nearest(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries,
                                     int threads) {
  const int m = int(queries.rows());
  const Eigen::VectorXd data_sq = data.rowwise().squaredNorm();
  std::vector<int> out(m);
  constexpr int kBlock = 256;
  auto work = [&](int begin, int end) {
    Eigen::MatrixXd dist;
    for (int b = begin; b < end; b += kBlock) {
      const int rows = std::min(kBlock, end - b);
      // n x rows: |x|² - 2 x·q (|q|² is the same for every x).
      dist.noalias() = data * queries.middleRows(b, rows).transpose();
      dist = (-2.0 * dist).colwise() + data_sq;
      for (int r = 0; r < rows; ++r) {
        Eigen::Index best = 0;
        dist.col(r).minCoeff(&best);
        out[b + r] = int(best);
      }
    }
  };
  parallel_ranges(m, thread_count(threads, m), work);
  return out;
}

}  // namespace

std::vector<int> nearest_rows(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries,
                              int threads) {
  if (data.rows() == 0 || data.cols() != queries.cols())
    throw InputError("nearest neighbour search", "data is empty or dimensions differ");
  if (data.cols() > 8) return brute_force_nearest(data, queries, threads);
  RowCloud cloud;
  cloud.n = int(data.rows());
  cloud.dim = int(data.cols());
  cloud.xyz.resize(size_t(cloud.n) * cloud.dim);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      cloud.xyz.data(), cloud.n, cloud.dim) = data;
  Tree tree(cloud.dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const int m = int(queries.rows());
  std::vector<int> out(m);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q = queries;
  auto work = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      uint32_t idx = 0;
      double d2 = 0.0;
      nanoflann::KNNResultSet<double, uint32_t> result(1);
      result.init(&idx, &d2);
      tree.findNeighbors(result, q.row(i).data(), nanoflann::SearchParams(32, 0.0f));
      out[i] = int(idx);
    }
  };
  parallel_ranges(m, thread_count(threads, m), work);
  return out;
}

VertexGraph VertexGraph::from_adjacency(std::vector<std::vector<int>> adj) {
  VertexGraph g;
  g.offsets.assign(1, 0);
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    g.neighbours.insert(g.neighbours.end(), a.begin(), a.end());
    g.offsets.push_back(int(g.neighbours.size()));
  }
  return g;
}

VertexGraph VertexGraph::of(const TriangleMesh& mesh) {
  const int n = mesh.num_vertices();
  std::vector<std::vector<int>> adj(n);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      if (a < 0 || b < 0 || a >= n || b >= n) continue;
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
  return VertexGraph::from_adjacency(std::move(adj));
}

std::vector<int> nearest_rows_by_descent(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries,
                                         const VertexGraph& data_graph,
                                         const VertexGraph& query_graph,
                                         const std::vector<int>& seed, int threads) {
  if (queries.cols() != data.cols())
    throw InputError("nearest neighbour search", "graphs, seeds and embeddings differ in size");
  const RowMatrixXd X = data, Q = queries;  // contiguous rows
  return nearest_rows_by_descent_rowmajor(X, Q, data_graph, query_graph, seed, threads);
}

std::vector<int> nearest_rows_by_descent_rowmajor(const RowMatrixRef& data, const RowMatrixRef& queries,
                                                  const VertexGraph& data_graph,
                                                  const VertexGraph& query_graph,
                                                  const std::vector<int>& seed, int threads) {
  const int n = int(data.rows()), m = int(queries.rows()), d = int(data.cols());
  if (data_graph.num_vertices() != n || query_graph.num_vertices() != m ||
      int(seed.size()) != m || queries.cols() != d)
    throw InputError("nearest neighbour search", "graphs, seeds and embeddings differ in size");
  const double* X = data.data();
  const double* Q = queries.data();
  const Eigen::Index x_stride = data.outerStride(), q_stride = queries.outerStride();
  std::vector<int> out(m);
  auto work = [&](int begin, int end) {
    std::vector<int> seeds;
    // Distances of the current query to the data rows already visited (the
    // descents of its seeds share most of their paths): stamp[j] == query.
    std::vector<int> stamp(n, -1);
    std::vector<double> known(n);
    for (int i = begin; i < end; ++i) {
      const Eigen::Map<const Eigen::RowVectorXd> q(Q + size_t(i) * q_stride, d);
      auto dist2 = [&](int j) {
        if (stamp[j] == i) return known[j];
        stamp[j] = i;
        return known[j] = (q - Eigen::Map<const Eigen::RowVectorXd>(X + size_t(j) * x_stride, d))
                              .squaredNorm();
      };
      seeds.clear();
      seeds.push_back(seed[i]);
      for (int e = query_graph.offsets[i]; e < query_graph.offsets[i + 1]; ++e)
        seeds.push_back(seed[query_graph.neighbours[e]]);
      std::sort(seeds.begin(), seeds.end());
      seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int s : seeds) {
        if (s < 0 || s >= n) continue;
        int j = s;
        double dj = dist2(j);
        for (bool moved = true; moved;) {
          moved = false;
          int next = j;
          double dn = dj;
          for (int e = data_graph.offsets[j]; e < data_graph.offsets[j + 1]; ++e) {
            const int v = data_graph.neighbours[e];
            const double dv = dist2(v);
            if (dv < dn || (dv == dn && v < next)) {
              next = v;
              dn = dv;
            }
          }
          if (next != j && dn < dj) {
            j = next;
            dj = dn;
            moved = true;
          }
        }
        if (dj < best_d || (dj == best_d && j < best)) {
          best = j;
          best_d = dj;
        }
      }
      out[i] = best < 0 ? 0 : best;
    }
  };
  parallel_ranges(m, thread_count(threads, m), work);
  return out;
}

VertexGraph knn_graph(const Eigen::MatrixXd& points, int neighbours) {
  const int m = int(points.rows());
  if (points.cols() != 3) throw InputError("knn_graph", "needs 3D points");
  RowCloud cloud;
  cloud.n = m;
  cloud.dim = 3;
  cloud.xyz.resize(size_t(m) * 3);
  Eigen::Map<RowMat>(cloud.xyz.data(), m, 3) = points;
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const int want = std::min(m, neighbours + 1);  // + the point itself
  std::vector<std::vector<int>> adj(m);
  std::vector<uint32_t> idx(want);
  std::vector<double> d2(want);
  for (int i = 0; i < m; ++i) {
    nanoflann::KNNResultSet<double, uint32_t> result(want);
    result.init(idx.data(), d2.data());
    tree.findNeighbors(result, &cloud.xyz[size_t(i) * 3], nanoflann::SearchParams(32, 0.0f));
    for (size_t j = 0; j < result.size(); ++j) {
      const int v = int(idx[j]);
      if (v == i) continue;
      adj[i].push_back(v);
      adj[v].push_back(i);
    }
  }
  return VertexGraph::from_adjacency(std::move(adj));
}

std::vector<int> farthest_point_sample(const TriangleMesh& mesh, int count) {
  const int n = mesh.num_vertices();
  count = std::max(1, std::min(count, n));
  std::vector<int> out;
  Eigen::VectorXd d = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  int next = 0;
  for (int s = 0; s < count; ++s) {
    out.push_back(next);
    d = d.cwiseMin((mesh.V.rowwise() - mesh.V.row(next)).rowwise().squaredNorm());
    Eigen::Index far = 0;
    d.maxCoeff(&far);
    next = int(far);
  }
  return out;
}

void check_map_shapes(const Eigen::MatrixXd& C, const LaplaceBasis& src, const LaplaceBasis& dst) {
  if (C.cols() < 1 || C.cols() > src.size() || C.rows() < 1 || C.rows() > dst.size())
    throw InputError("functional map",
                     "is " + std::to_string(C.rows()) + " x " + std::to_string(C.cols()) +
                         " but the bases have " + std::to_string(dst.size()) + " (DST '" +
                         dst.name + "') and " + std::to_string(src.size()) + " (SRC '" +
                         src.name + "') eigenpairs",
                     "use a map estimated with these bases");
  if (!C.allFinite()) throw InputError("functional map", "contains NaN/Inf");
}

std::vector<int> point_map_dst_to_src(const Eigen::MatrixXd& C, const LaplaceBasis& src,
                                      const LaplaceBasis& dst, int threads) {
  check_map_shapes(C, src, dst);
  const Eigen::MatrixXd data = src.eigenvectors.leftCols(C.cols()) * C.transpose();  // n1 x k2
  return nearest_rows(data, dst.eigenvectors.leftCols(C.rows()), threads);
}

std::vector<int> point_map_src_to_dst(const Eigen::MatrixXd& C, const LaplaceBasis& src,
                                      const LaplaceBasis& dst, int threads) {
  check_map_shapes(C, src, dst);
  const Eigen::MatrixXd data = dst.eigenvectors.leftCols(C.rows()) * C;  // n2 x k1
  return nearest_rows(data, src.eigenvectors.leftCols(C.cols()), threads);
}

Eigen::MatrixXd functional_map_from_point_map(const std::vector<int>& dst_to_src,
                                              const LaplaceBasis& src, const LaplaceBasis& dst,
                                              int k1, int k2) {
  if (int(dst_to_src.size()) != dst.num_vertices())
    throw InputError("point map", "has " + std::to_string(dst_to_src.size()) +
                                      " entries, DST mesh '" + dst.name + "' has " +
                                      std::to_string(dst.num_vertices()) + " vertices");
  if (k1 < 1 || k1 > src.size() || k2 < 1 || k2 > dst.size())
    throw InputError("functional map size", "exceeds the bases", "compute larger bases");
  const int n2 = dst.num_vertices();
  for (int i = 0; i < n2; ++i) {
    const int j = dst_to_src[i];
    if (j < 0 || j >= src.num_vertices())
      throw InputError("point map", "entry " + std::to_string(i) + " = " + std::to_string(j) +
                                        " is not a vertex of SRC mesh '" + src.name + "'");
  }
  Eigen::MatrixXd pulled(n2, k1);  // M2 Π Φ1, gathered column by column
  for (int c = 0; c < k1; ++c) {
    const auto phi = src.eigenvectors.col(c);
    for (int i = 0; i < n2; ++i) pulled(i, c) = dst.mass[i] * phi[dst_to_src[i]];
  }
  return dst.eigenvectors.leftCols(k2).transpose() * pulled;
}

}  // namespace gift
