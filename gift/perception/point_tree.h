// A kd-tree over a 3 x n point matrix (nanoflann behind this header):
// nearest neighbours and radius searches for the perception pipeline.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace gift {

class PointTree {
 public:
  // Keeps its own copy of the points (3 x n, n >= 0).
  explicit PointTree(Eigen::Matrix3Xd points);
  ~PointTree();
  PointTree(PointTree&&) noexcept;
  PointTree& operator=(PointTree&&) noexcept;

  int size() const;
  const Eigen::Matrix3Xd& points() const;
  // Up to k nearest points, closest first: indices and squared distances.
  void nearest(const Eigen::Vector3d& p, int k, std::vector<int>& index,
               std::vector<double>& distance_sq) const;
  // Every point within radius_m (unordered).
  void within(const Eigen::Vector3d& p, double radius_m, std::vector<int>& index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gift
