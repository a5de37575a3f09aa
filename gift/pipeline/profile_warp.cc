#include "gift/pipeline/profile_warp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "gift/core/error.h"

namespace gift {
namespace {

// Linear interpolation of v at fractional index x, clamped to the ends.
double interp(const Eigen::VectorXd& v, double x) {
  const int n = int(v.size());
  if (x <= 0) return v[0];
  if (x >= n - 1) return v[n - 1];
  const int i = int(std::floor(x));
  const double f = x - i;
  return (1 - f) * v[i] + f * v[i + 1];
}

// Scalar profile: the half-width across the long axis (root sum of squares
// of the other axes), normalised by its maximum so bodies of different
// girth compare by shape.
Eigen::VectorXd normalised_profile(const AxisProfile& p) {
  Eigen::VectorXd s(p.bins());
  for (int i = 0; i < p.bins(); ++i) {
    double q = 0;
    for (int b = 0; b < 3; ++b)
      if (b != p.axis) q += p.half_width(i, b) * p.half_width(i, b);
    s[i] = std::sqrt(q);
  }
  const double m = s.maxCoeff();
  return m > 0 ? Eigen::VectorXd(s / m) : s;
}

// |central difference| of v at (fractional) index x.
double slope_at(const Eigen::VectorXd& v, double x) {
  return 0.5 * std::abs(interp(v, x + 1) - interp(v, x - 1));
}

}  // namespace

AxisProfile axis_profile(const Eigen::MatrixX3d& U, const Eigen::VectorXd& a, int axis, int bins) {
  if (U.rows() == 0 || a.size() != U.rows())
    throw InputError("axis profile", "needs one area per vertex and at least one vertex");
  if (axis < 0 || axis > 2) throw InputError("axis profile axis " + std::to_string(axis), "is not 0, 1 or 2");
  if (bins < 4) throw InputError("axis profile bins " + std::to_string(bins), "must be >= 4");
  AxisProfile p;
  p.axis = axis;
  p.lo = U.col(axis).minCoeff();
  p.hi = U.col(axis).maxCoeff();
  if (!(p.hi - p.lo > 1e-9)) throw InputError("axis profile", "the mesh has no extent along the axis");
  Eigen::VectorXd w = Eigen::VectorXd::Zero(bins);
  Eigen::MatrixX3d s1 = Eigen::MatrixX3d::Zero(bins, 3), s2 = Eigen::MatrixX3d::Zero(bins, 3);
  for (Eigen::Index v = 0; v < U.rows(); ++v) {
    const int b = std::min(bins - 1, int((U(v, axis) - p.lo) / (p.hi - p.lo) * bins));
    w[b] += a[v];
    s1.row(b) += a[v] * U.row(v);
    s2.row(b) += a[v] * U.row(v).cwiseAbs2();
  }
  p.centre = Eigen::MatrixX3d::Zero(bins, 3);
  p.half_width = Eigen::MatrixX3d::Zero(bins, 3);
  std::vector<int> filled;
  for (int b = 0; b < bins; ++b) {
    if (!(w[b] > 0)) continue;
    filled.push_back(b);
    p.centre.row(b) = s1.row(b) / w[b];
    p.half_width.row(b) = (s2.row(b) / w[b] - p.centre.row(b).cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  }
  if (filled.empty()) throw InputError("axis profile", "the vertex areas are all zero");
  // Empty slices (coarse meshes, long straight stretches): linear between
  // the nearest filled ones, constant beyond the first/last.
  for (int b = 0; b < bins; ++b) {
    if (w[b] > 0) continue;
    const auto hi = std::lower_bound(filled.begin(), filled.end(), b);
    if (hi == filled.begin()) {
      p.centre.row(b) = p.centre.row(*hi), p.half_width.row(b) = p.half_width.row(*hi);
    } else if (hi == filled.end()) {
      p.centre.row(b) = p.centre.row(filled.back()), p.half_width.row(b) = p.half_width.row(filled.back());
    } else {
      const int l = *(hi - 1), r = *hi;
      const double f = double(b - l) / double(r - l);
      p.centre.row(b) = (1 - f) * p.centre.row(l) + f * p.centre.row(r);
      p.half_width.row(b) = (1 - f) * p.half_width.row(l) + f * p.half_width.row(r);
    }
  }
  // The slice centre along the axis itself is the slice's middle.
  for (int b = 0; b < bins; ++b) p.centre(b, axis) = p.lo + (b + 0.5) / bins * (p.hi - p.lo), p.half_width(b, axis) = 0;
  return p;
}

Eigen::VectorXd profile_warp(const AxisProfile& src, const AxisProfile& dst, const ProfileWarpOptions& o) {
  if (src.axis != dst.axis || src.bins() != dst.bins() || src.bins() < 4)
    throw InputError("profile warp", "needs two profiles along the same axis with the same number (>= 4) of slices");
  if (!(o.max_stretch >= 1.0)) throw InputError("profile warp max_stretch", "must be >= 1 (1: the affine map)");
  const int n = src.bins();
  const Eigen::VectorXd ps = normalised_profile(src), pd = normalised_profile(dst);
  // 1. DTW: D(i,j) = |ps_i - pd_j| + min(D(i-1,j-1), D(i-1,j) + c, D(i,j-1) + c).
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n, n, inf);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double best = (i == 0 && j == 0) ? 0.0 : inf;
      if (i > 0 && j > 0) best = std::min(best, D(i - 1, j - 1));
      if (i > 0) best = std::min(best, D(i - 1, j) + o.off_diagonal_cost);
      if (j > 0) best = std::min(best, D(i, j - 1) + o.off_diagonal_cost);
      D(i, j) = std::abs(ps[i] - pd[j]) + best;
    }
  Eigen::VectorXd sum_j = Eigen::VectorXd::Zero(n), count = Eigen::VectorXd::Zero(n);
  for (int i = n - 1, j = n - 1;;) {
    sum_j[i] += j, count[i] += 1;
    if (i == 0 && j == 0) break;
    const double dg = (i > 0 && j > 0) ? D(i - 1, j - 1) : inf;
    const double up = i > 0 ? D(i - 1, j) + o.off_diagonal_cost : inf;
    const double lf = j > 0 ? D(i, j - 1) + o.off_diagonal_cost : inf;
    if (dg <= up && dg <= lf) --i, --j;
    else if (up <= lf) --i;
    else --j;
  }
  const Eigen::VectorXd f = sum_j.cwiseQuotient(count);  // every i is on the path
  // 2. Refit: min sum_i g_i (w_i - f_i)^2 + mu sum_i (w_{i+1} - w_i)^2, ends
  // pinned. g_i = the smaller of the two profiles' slopes at the matched
  // slices, above 20 % of the largest (features only: on constant stretches
  // DTW's match is arbitrary, and it parks its off-diagonal steps next to a
  // feature, where one profile is flat and the other steep). The
  // first-difference term alone is minimised by the identity (the affine
  // map), and between features by a linear map.
  Eigen::VectorXd g(n);
  for (int i = 0; i < n; ++i) g[i] = std::min(slope_at(ps, i), slope_at(pd, f[i]));
  const double g_max = g.maxCoeff();
  g = (g.array() - 0.2 * g_max).cwiseMax(0.0);
  const double mu = std::max(o.smoothness * g.sum(), 1e-12);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) A(i, i) += g[i], rhs[i] += g[i] * f[i];
  for (int i = 0; i + 1 < n; ++i) {
    A(i, i) += mu, A(i + 1, i + 1) += mu;
    A(i, i + 1) -= mu, A(i + 1, i) -= mu;
  }
  for (int e : {0, n - 1}) {  // pins
    A.row(e).setZero();
    A(e, e) = 1.0;
    rhs[e] = e;
  }
  const Eigen::VectorXd w0 = A.partialPivLu().solve(rhs);
  // 3. Bounded stretch: each step of the warp within [1/max_stretch,
  // max_stretch] slices per slice (the identity is 1), rescaled to keep the
  // ends pinned. A demo's 8 mm nib warped onto a 60 mm screwdriver shaft
  // (markers_05, 7x) gave a map ZoomOut could not follow (the shaft's end
  // came back to the demo's body).
  Eigen::VectorXd d = w0.tail(n - 1) - w0.head(n - 1);
  const double lo = 1.0 / o.max_stretch, hi = o.max_stretch;
  for (int it = 0; it < 20; ++it) {
    d = d.cwiseMax(lo).cwiseMin(hi);
    d *= double(n - 1) / d.sum();
  }
  Eigen::VectorXd w(n);
  w[0] = 0.0;
  for (int i = 1; i < n; ++i) w[i] = w[i - 1] + d[i - 1];
  w[n - 1] = double(n - 1);
  return w;
}

Eigen::MatrixX3d map_along_profile(const Eigen::MatrixX3d& U_src, const AxisProfile& src, const AxisProfile& dst,
                                   const Eigen::VectorXd& warp, const Eigen::Vector3d& global_ratio) {
  if (src.axis != dst.axis || src.bins() != dst.bins() || warp.size() != src.bins() || src.bins() < 4)
    throw InputError("profile map", "needs two profiles along the same axis and a warp with one entry per slice");
  const int n = src.bins(), ax = src.axis;
  std::vector<Eigen::VectorXd> cs(3), hs(3), cd(3), hd(3);
  for (int b = 0; b < 3; ++b) cs[b] = src.centre.col(b), hs[b] = src.half_width.col(b), cd[b] = dst.centre.col(b), hd[b] = dst.half_width.col(b);
  Eigen::MatrixX3d out(U_src.rows(), 3);
  for (Eigen::Index v = 0; v < U_src.rows(); ++v) {
    // Slice coordinate: x = i at the middle of slice i.
    const double x = (U_src(v, ax) - src.lo) / (src.hi - src.lo) * n - 0.5;
    double xd;
    if (x < 0) xd = warp[0] + x * (warp[1] - warp[0]);
    else if (x > n - 1) xd = warp[n - 1] + (x - (n - 1)) * (warp[n - 1] - warp[n - 2]);
    else xd = interp(warp, x);
    out(v, ax) = dst.lo + (xd + 0.5) / n * (dst.hi - dst.lo);
    for (int b = 0; b < 3; ++b) {
      if (b == ax) continue;
      const double h_s = interp(hs[b], x), h_d = interp(hd[b], xd);
      const double g = global_ratio[b];
      const double ratio = h_s > 1e-9 ? std::clamp(h_d / h_s, g / 3.0, g * 3.0) : g;
      out(v, b) = interp(cd[b], xd) + (U_src(v, b) - interp(cs[b], x)) * ratio;
    }
  }
  return out;
}

}  // namespace gift
