#include "gift/perception/far_side_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gift/core/error.h"
#include "gift/core/format_number.h"
#include "gift/perception/mirror_completion.h"

namespace gift {

FarSideCheck check_far_side(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& viewpoints_W,
                            const Eigen::Vector3d& up_W, const std::vector<DepthImage>& views,
                            const FarSideCheckOptions& o) {
  if (viewpoints_W.cols() != points_W.cols())
    throw InputError("far-side check input", "points and viewpoints differ in count (" +
                                                 std::to_string(points_W.cols()) + ", " +
                                                 std::to_string(viewpoints_W.cols()) + ")");
  if (!(up_W.norm() > 0)) throw InputError("far-side check 'up' direction", "must be non-zero");
  if (o.probe_behind_m.empty() || o.subsample < 1)
    throw InputError("far-side check options", "need at least one probe distance and a subsample >= 1");
  for (const double b : o.probe_behind_m)
    if (!(b > 0) || !std::isfinite(b)) throw InputError("far-side check probe distance", "must be positive and finite");
  FarSideCheck out;
  const Eigen::Index n = points_W.cols();
  if (n < o.min_points || views.empty()) {
    out.note = "far side: not checked (" + std::to_string(n) + " points, " + std::to_string(views.size()) + " views)";
    return out;
  }
  const ViewDirection view = mean_view_direction(points_W, viewpoints_W, up_W);
  if (view.agreement < o.min_view_agreement) {
    out.note = format_numbers("far side: seen, the views surround the object (agreement %.2f < %.2f)", view.agreement,
                              o.min_view_agreement);
    return out;
  }
  const Eigen::Vector3d d = view.d_W;
  out.d_W = d;
  double back = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) back = std::max(back, d.dot(points_W.col(i)));
  const int m = int(std::min<Eigen::Index>(n, o.subsample));
  int probes = 0, empty = 0;
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d p = points_W.col(Eigen::Index((double(k) + 0.5) * double(n) / double(m)));
    for (const double behind : o.probe_behind_m) {
      const Eigen::Vector3d q = p + (back - d.dot(p) + behind) * d;
      ++probes;
      empty += seen_empty(q, views, o.free_space_margin_m) ? 1 : 0;
    }
  }
  out.seen_fraction = double(empty) / double(probes);
  out.open = out.seen_fraction < o.min_seen_fraction;
  out.note = format_numbers(out.open ? "far side: open, %.0f %% of the probes behind the object seen empty (< %.0f %%)"
                                     : "far side: seen, %.0f %% of the probes behind the object seen empty (>= %.0f %%)",
                            100.0 * out.seen_fraction, 100.0 * o.min_seen_fraction);
  return out;
}

}  // namespace gift
