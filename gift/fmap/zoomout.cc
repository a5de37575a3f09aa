#include "gift/fmap/zoomout.h"

#include <algorithm>
#include <string>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"

namespace gift {

ZoomOutResult zoomout(const Eigen::MatrixXd& C0, const LaplaceBasis& src, const LaplaceBasis& dst,
                      const ZoomOutOptions& o) {
  check_map_shapes(C0, src, dst);
  if (o.step < 1) throw InputError("ZoomOut option 'step'", "must be at least 1");
  if (o.k_final > src.size() || o.k_final > dst.size())
    throw InputError("ZoomOut of meshes '" + src.name + "' -> '" + dst.name + "'",
                     "k_final = " + std::to_string(o.k_final) + " exceeds the bases (" +
                         std::to_string(src.size()) + ", " + std::to_string(dst.size()) +
                         " eigenpairs)",
                     "compute bases with at least k_final eigenpairs");
  ZoomOutResult r;
  r.C = C0;
  int k1 = int(C0.cols()), k2 = int(C0.rows());
  while (k1 < o.k_final || k2 < o.k_final) {
    const std::vector<int> p = point_map_dst_to_src(r.C, src, dst, o.threads);
    k1 = std::max(k1, std::min(o.k_final, k1 + o.step));
    k2 = std::max(k2, std::min(o.k_final, k2 + o.step));
    r.C = functional_map_from_point_map(p, src, dst, k1, k2);
    ++r.iterations;
  }
  r.dst_to_src = point_map_dst_to_src(r.C, src, dst, o.threads);
  return r;
}

}  // namespace gift
