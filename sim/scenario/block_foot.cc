#include "sim/scenario/block_foot.h"

#include <cstdio>

#include "gift/objects/object_category.h"

namespace sim {

std::string block_foot_geom(const gift::GeneratedObject& o, const std::string& contact_attrs,
                            const BlockFootOptions& opt) {
  if (o.category != gift::ObjectCategory::kBlocks || o.mesh.num_vertices() == 0) return "";
  const Eigen::MatrixXd& V = o.mesh.V;  // nV x 3, O (upright: z up, the bottom near z = 0)
  const double z0 = V.col(2).minCoeff();
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  int n = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (V(i, 2) <= z0 + opt.flat_tol_m) {
      lo = lo.cwiseMin(V.row(i).head<2>().transpose());
      hi = hi.cwiseMax(V.row(i).head<2>().transpose());
      ++n;
    }
  if (n < opt.min_vertices || (hi - lo).minCoeff() <= 0.0) return "";
  const gift::CategoryInfo& info = gift::category_info(o.category);
  const Eigen::Vector2d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  <geom name=\"%s_foot\" type=\"box\" pos=\"%.6g %.6g %.6g\" size=\"%.6g %.6g %.6g\" density=\"0\"%s "
                "friction=\"%.6g %.6g %.6g\" rgba=\"0 0 0 0\" group=\"3\"/>\n",
                o.name.c_str(), c.x(), c.y(), z0 + 0.5 * opt.thickness_m, h.x(), h.y(), 0.5 * opt.thickness_m,
                contact_attrs.c_str(), info.friction_slide, info.friction_torsion, info.friction_roll);
  return buf;
}

}  // namespace sim
