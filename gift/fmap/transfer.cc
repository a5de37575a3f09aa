#include "gift/fmap/transfer.h"

#include <string>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"

namespace gift {

Eigen::MatrixXd transfer_by_functional_map(const Eigen::MatrixXd& C, const LaplaceBasis& src,
                                           const LaplaceBasis& dst, const Eigen::MatrixXd& f) {
  check_map_shapes(C, src, dst);
  if (!f.allFinite())
    throw InputError("function on mesh '" + src.name + "'", "contains NaN/Inf");
  return dst.eigenvectors.leftCols(C.rows()) * (C * src.project(f, int(C.cols())));
}

Eigen::MatrixXd transfer_by_point_map(const std::vector<int>& p, const Eigen::MatrixXd& f) {
  Eigen::MatrixXd g(p.size(), f.cols());
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] < 0 || p[i] >= f.rows())
      throw InputError("point map", "entry " + std::to_string(i) + " = " + std::to_string(p[i]) +
                                        " is outside the function's " + std::to_string(f.rows()) +
                                        " values",
                       "the map and the function belong to different meshes");
    g.row(i) = f.row(p[i]);
  }
  return g;
}

}  // namespace gift
