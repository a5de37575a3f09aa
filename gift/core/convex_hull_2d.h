// Convex hulls of planar point sets (footprints on the table, object outlines).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gift {

// z of (a - o) x (b - o): > 0 when o -> a -> b turns counter-clockwise.
inline double cross_2d(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Counter-clockwise convex hull (Andrew's monotone chain), no repeated end
// point; collinear and duplicate points are dropped. Fewer than 3 distinct
// points come back as they are (sorted, distinct).
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points);

}  // namespace gift
