#include "gift/fmap/point_map.h"

#include <algorithm>
#include <string>
#include <thread>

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

}  // namespace

std::vector<int> nearest_rows(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries,
                              int threads) {
  if (data.rows() == 0 || data.cols() != queries.cols())
    throw InputError("nearest neighbour search", "data is empty or dimensions differ");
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
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(1, m / 256));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, int(int64_t(m) * t / threads), int(int64_t(m) * (t + 1) / threads));
  work(0, int(int64_t(m) / threads));
  for (auto& th : pool) th.join();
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
  Eigen::MatrixXd pulled(n2, k1);  // Π Φ1, weighted by M2
  for (int i = 0; i < n2; ++i) {
    const int j = dst_to_src[i];
    if (j < 0 || j >= src.num_vertices())
      throw InputError("point map", "entry " + std::to_string(i) + " = " + std::to_string(j) +
                                        " is not a vertex of SRC mesh '" + src.name + "'");
    pulled.row(i) = dst.mass[i] * src.eigenvectors.row(j).head(k1);
  }
  return dst.eigenvectors.leftCols(k2).transpose() * pulled;
}

}  // namespace gift
