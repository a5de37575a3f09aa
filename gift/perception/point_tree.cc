#include "gift/perception/point_tree.h"

#include <nanoflann.hpp>

namespace gift {
namespace {

// nanoflann's dataset adaptor over the columns of a 3 x n matrix.
struct ColumnCloud {
  Eigen::Matrix3Xd points;
  size_t kdtree_get_point_count() const { return size_t(points.cols()); }
  double kdtree_get_pt(size_t i, size_t d) const { return points(Eigen::Index(d), Eigen::Index(i)); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, ColumnCloud>,
                                                 ColumnCloud, 3, uint32_t>;

}  // namespace

struct PointTree::Impl {
  ColumnCloud cloud;
  std::unique_ptr<Tree> tree;
};

PointTree::PointTree(Eigen::Matrix3Xd points) : impl_(std::make_unique<Impl>()) {
  impl_->cloud.points = std::move(points);
  impl_->tree = std::make_unique<Tree>(3, impl_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(12));
  if (impl_->cloud.points.cols() > 0) impl_->tree->buildIndex();
}

PointTree::~PointTree() = default;
PointTree::PointTree(PointTree&&) noexcept = default;
PointTree& PointTree::operator=(PointTree&&) noexcept = default;

int PointTree::size() const { return int(impl_->cloud.points.cols()); }
const Eigen::Matrix3Xd& PointTree::points() const { return impl_->cloud.points; }

void PointTree::nearest(const Eigen::Vector3d& p, int k, std::vector<int>& index,
                        std::vector<double>& distance_sq) const {
  index.clear();
  distance_sq.clear();
  const int n = size();
  if (n == 0 || k <= 0) return;
  k = std::min(k, n);
  std::vector<uint32_t> idx(static_cast<size_t>(k));
  std::vector<double> d2(static_cast<size_t>(k));
  const size_t found = impl_->tree->knnSearch(p.data(), size_t(k), idx.data(), d2.data());
  index.assign(idx.begin(), idx.begin() + long(found));
  distance_sq.assign(d2.begin(), d2.begin() + long(found));
}

void PointTree::within(const Eigen::Vector3d& p, double radius_m, std::vector<int>& index) const {
  index.clear();
  if (size() == 0) return;
  std::vector<std::pair<uint32_t, double>> matches;
  nanoflann::SearchParams params;
  params.sorted = false;
  impl_->tree->radiusSearch(p.data(), radius_m * radius_m, matches, params);
  index.reserve(matches.size());
  for (const auto& m : matches) index.push_back(int(m.first));
}

}  // namespace gift
