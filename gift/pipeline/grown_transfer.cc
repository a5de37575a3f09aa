#include "gift/pipeline/grown_transfer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gift/core/error.h"
#include "gift/perception/point_tree.h"

namespace gift {

Eigen::VectorXd dilated_region(const Eigen::Matrix3Xd& demo_vertices, const Eigen::VectorXd& f, double delta,
                               double radius_m) {
  if (f.size() != demo_vertices.cols())
    throw InputError("region function", "has " + std::to_string(f.size()) + " values for " +
                                            std::to_string(demo_vertices.cols()) + " demo vertices");
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m))
    throw InputError("dilation radius " + std::to_string(radius_m) + " m", "is not finite and >= 0");
  Eigen::VectorXd out = f;
  if (radius_m == 0.0) return out;
  const PointTree tree(demo_vertices);
  std::vector<int> near;
  for (Eigen::Index j = 0; j < f.size(); ++j) {
    if (!(f[j] >= delta)) continue;
    tree.within(demo_vertices.col(j), radius_m, near);
    for (const int k : near) out[k] = std::max(out[k], f[j]);
  }
  return out;
}

GrownTransfer grown_point_map_transfer(const Eigen::Matrix3Xd& demo_vertices, const Eigen::VectorXd& f,
                                       const std::vector<int>& dst_to_src, double delta, int min_vertices,
                                       const std::vector<double>& radii_m) {
  for (size_t k = 0; k < radii_m.size(); ++k)
    if (!std::isfinite(radii_m[k]) || !(radii_m[k] > (k == 0 ? 0.0 : radii_m[k - 1])))
      throw InputError("EIF growth radius " + std::to_string(radii_m[k]) + " m", "is not finite, > 0 and ascending");
  for (const int j : dst_to_src)
    if (j < 0 || j >= demo_vertices.cols())
      throw InputError("point map index " + std::to_string(j), "is outside the " +
                                                                  std::to_string(demo_vertices.cols()) + " demo vertices");
  GrownTransfer g;
  for (size_t k = 0; k <= radii_m.size(); ++k) {
    g.radius_m = k == 0 ? 0.0 : radii_m[k - 1];
    g.demo_values = dilated_region(demo_vertices, f, delta, g.radius_m);
    g.values.resize(Eigen::Index(dst_to_src.size()));
    g.vertices = 0;
    for (size_t i = 0; i < dst_to_src.size(); ++i) {
      g.values[Eigen::Index(i)] = g.demo_values[dst_to_src[i]];
      if (g.values[Eigen::Index(i)] >= delta) ++g.vertices;
    }
    g.demo_vertices = int((g.demo_values.array() >= delta).count());
    if (g.vertices >= min_vertices) break;
  }
  return g;
}

}  // namespace gift
