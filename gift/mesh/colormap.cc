#include "gift/mesh/colormap.h"

#include <algorithm>
#include <cmath>

namespace gift {

Eigen::Matrix<std::uint8_t, 3, 1> viridis(double t) {
  static const int kStops[9][3] = {{0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b},
                                   {0x2c, 0x72, 0x8e}, {0x21, 0x91, 0x8c}, {0x28, 0xae, 0x80},
                                   {0x5e, 0xc9, 0x62}, {0xad, 0xdc, 0x30}, {0xfd, 0xe7, 0x25}};
  Eigen::Matrix<std::uint8_t, 3, 1> rgb;
  if (!std::isfinite(t)) {
    rgb.setConstant(128);
    return rgb;
  }
  const double s = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(int(s), 7);
  const double w = s - i;
  for (int c = 0; c < 3; ++c)
    rgb[c] = std::uint8_t(std::lround((1 - w) * kStops[i][c] + w * kStops[i + 1][c]));
  return rgb;
}

VertexColors colormap(const Eigen::VectorXd& f, const ColormapOptions& options) {
  double lo = options.lo, hi = options.hi;
  if (std::isnan(lo) || std::isnan(hi)) {
    double mn = INFINITY, mx = -INFINITY;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      if (!std::isfinite(f[i])) continue;
      mn = std::min(mn, f[i]);
      mx = std::max(mx, f[i]);
    }
    if (std::isnan(lo)) lo = mn;
    if (std::isnan(hi)) hi = mx;
  }
  VertexColors out(f.size(), 3);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    double t;
    if (!std::isfinite(f[i])) t = NAN;
    else if (!(hi > lo)) t = 0.5;
    else t = (f[i] - lo) / (hi - lo);
    out.row(i) = viridis(t).transpose();
  }
  return out;
}

}  // namespace gift
