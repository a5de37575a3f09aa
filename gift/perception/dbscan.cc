#include "gift/perception/dbscan.h"

#include <cmath>

#include "gift/core/error.h"
#include "gift/perception/point_tree.h"

namespace gift {

std::vector<int> dbscan(const Eigen::Matrix3Xd& points, const DbscanOptions& options, int* num_clusters) {
  if (!(options.eps_m > 0) || !std::isfinite(options.eps_m))
    throw InputError("DBSCAN eps", "must be positive and finite");
  if (options.min_points < 1) throw InputError("DBSCAN min_points", "must be >= 1");
  const int n = int(points.cols());
  constexpr int kUnvisited = -2, kNoise = -1;
  std::vector<int> label(size_t(n), kUnvisited);
  const PointTree tree(points);
  std::vector<int> neighbours, frontier, more;
  int clusters = 0;
  for (int i = 0; i < n; ++i) {
    if (label[size_t(i)] != kUnvisited) continue;
    tree.within(points.col(i), options.eps_m, neighbours);
    if (int(neighbours.size()) < options.min_points) {
      label[size_t(i)] = kNoise;
      continue;
    }
    const int c = clusters++;
    label[size_t(i)] = c;
    frontier = neighbours;
    while (!frontier.empty()) {
      const int j = frontier.back();
      frontier.pop_back();
      if (label[size_t(j)] == kNoise) label[size_t(j)] = c;  // border point
      if (label[size_t(j)] != kUnvisited) continue;
      label[size_t(j)] = c;
      tree.within(points.col(j), options.eps_m, more);
      if (int(more.size()) >= options.min_points) {
        for (int k : more)
          if (label[size_t(k)] < 0) frontier.push_back(k);
      }
    }
  }
  if (num_clusters) *num_clusters = clusters;
  return label;
}

}  // namespace gift
