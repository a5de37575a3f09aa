#include "gift/grasp/point_index.h"

#include <algorithm>
#include <cstdint>
#include <utility>

#include <nanoflann.hpp>

namespace gift {
namespace {

// nanoflann's dataset interface over a column-major 3 x n matrix.
struct Cloud3 {
  const Eigen::Matrix3Xd* points;
  size_t kdtree_get_point_count() const { return size_t(points->cols()); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*points)(int(d), int(i)); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud3>,
                                                 Cloud3, 3, uint32_t>;

}  // namespace

struct PointIndex::Impl {
  Cloud3 cloud;
  Tree tree;
  explicit Impl(const Eigen::Matrix3Xd& points)
      : cloud{&points}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {
    tree.buildIndex();
  }
};

PointIndex::PointIndex(const Eigen::Matrix3Xd& points) : impl_(std::make_unique<Impl>(points)) {}
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

int PointIndex::size() const { return int(impl_->cloud.points->cols()); }

void PointIndex::radius(const Eigen::Vector3d& q, double radius, std::vector<int>& out, bool sorted) const {
  out.clear();
  if (size() == 0) return;
  thread_local std::vector<std::pair<uint32_t, double>> matches;
  matches.clear();
  nanoflann::SearchParams params(32, 0.0f, false);
  impl_->tree.radiusSearch(q.data(), radius * radius, matches, params);
  out.reserve(matches.size());
  for (const auto& m : matches) out.push_back(int(m.first));
  if (sorted) std::sort(out.begin(), out.end());
}

int PointIndex::nearest(const Eigen::Vector3d& q, double* dist_sq) const {
  if (size() == 0) return -1;
  uint32_t idx = 0;
  double d2 = 0.0;
  nanoflann::KNNResultSet<double, uint32_t> result(1);
  result.init(&idx, &d2);
  impl_->tree.findNeighbors(result, q.data(), nanoflann::SearchParams(32, 0.0f));
  if (dist_sq) *dist_sq = d2;
  return int(idx);
}

}  // namespace gift
