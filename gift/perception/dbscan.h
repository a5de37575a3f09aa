// DBSCAN (Ester et al. 1996) over a 3-D cloud with a kd-tree radius search.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gift {

struct DbscanOptions {
  double eps_m = 0.005;  // neighbourhood radius
  int min_points = 6;    // neighbours within eps (the point itself included) of a core point
};

// Cluster label per point (0, 1, ... in order of the first point of each
// cluster), -1 for noise. A core point has >= min_points points within
// eps; clusters are the core points connected through eps-neighbourhoods,
// plus the border points within eps of one of them (first come, first
// served). Deterministic. Throws InputError on eps <= 0 or min_points < 1.
std::vector<int> dbscan(const Eigen::Matrix3Xd& points, const DbscanOptions& options,
                        int* num_clusters = nullptr);

}  // namespace gift
