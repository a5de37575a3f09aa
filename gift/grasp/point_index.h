// A kd-tree over a 3 x n point set (nanoflann behind a small interface, so
// callers do not compile nanoflann). The points are referenced, not copied:
// they must outlive the index.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace gift {

class PointIndex {
 public:
  explicit PointIndex(const Eigen::Matrix3Xd& points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  // Indices of the points within radius (m) of q; sorted = in increasing
  // index order (so the order does not depend on the tree's layout).
  void radius(const Eigen::Vector3d& q, double radius, std::vector<int>& out, bool sorted = true) const;
  // Index of the nearest point and its squared distance; -1 when empty.
  int nearest(const Eigen::Vector3d& q, double* dist_sq = nullptr) const;
  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gift
