#include "gift/perception/revolution_completion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <unordered_set>

#include <Eigen/Dense>

#include "gift/core/error.h"
#include "gift/core/format_number.h"
#include "gift/perception/mirror_completion.h"
#include "gift/perception/point_tree.h"

namespace gift {
namespace {

// Largest angular gap (rad) between the points' directions from centre.
double largest_gap(const Eigen::Matrix2Xd& P, const Eigen::Vector2d& c) {
  std::vector<double> ang(size_t(P.cols()));
  for (Eigen::Index i = 0; i < P.cols(); ++i) ang[size_t(i)] = std::atan2(P(1, i) - c.y(), P(0, i) - c.x());
  std::sort(ang.begin(), ang.end());
  double gap = ang.front() + 2 * M_PI - ang.back();
  for (size_t i = 1; i < ang.size(); ++i) gap = std::max(gap, ang[i] - ang[i - 1]);
  return gap;
}

// Weighted least-squares line y = b0 + b1 x.
Eigen::Vector2d fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w) {
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector2d r(1.0, x[i]);
    A += w[i] * r * r.transpose();
    b += w[i] * y[i] * r;
  }
  if (std::abs(A.determinant()) < 1e-18) {  // one slice (or all at one x): a constant
    double sw = 0, sy = 0;
    for (size_t i = 0; i < x.size(); ++i) sw += w[i], sy += w[i] * y[i];
    return Eigen::Vector2d(sw > 0 ? sy / sw : 0.0, 0.0);
  }
  return A.ldlt().solve(b);
}

}  // namespace

bool fit_circle_2d(const Eigen::Matrix2Xd& P, Eigen::Vector2d* centre, double* radius, double* rms) {
  const Eigen::Index n = P.cols();
  if (n < 3) return false;
  // Algebraic (Kasa) fit about the mean: x^2 + y^2 + D x + E y + F = 0.
  const Eigen::Vector2d mean = P.rowwise().mean();
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d q = P.col(i) - mean;
    A(i, 0) = q.x();
    A(i, 1) = q.y();
    A(i, 2) = 1.0;
    b(i) = -q.squaredNorm();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-9);
  if (qr.rank() < 3) return false;  // collinear (or coincident) points: no circle
  const Eigen::Vector3d s = qr.solve(b);
  Eigen::Vector2d c(-0.5 * s(0), -0.5 * s(1));
  double r2 = c.squaredNorm() - s(2);
  if (!std::isfinite(r2) || r2 <= 0) return false;
  double r = std::sqrt(r2);
  // Gauss-Newton on the geometric residuals |q - c| - r.
  for (int it = 0; it < 20; ++it) {
    Eigen::MatrixXd J(n, 3);
    Eigen::VectorXd res(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d d = P.col(i) - mean - c;
      const double len = std::max(d.norm(), 1e-12);
      res(i) = len - r;
      J(i, 0) = -d.x() / len;
      J(i, 1) = -d.y() / len;
      J(i, 2) = -1.0;
    }
    const Eigen::Vector3d step = (J.transpose() * J).ldlt().solve(-J.transpose() * res);
    if (!step.allFinite()) return false;
    c += step.head<2>();
    r += step(2);
    if (step.norm() < 1e-9) break;
  }
  if (!(r > 0) || !c.allFinite()) return false;
  double ss = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e = (P.col(i) - mean - c).norm() - r;
    ss += e * e;
  }
  *centre = c + mean;
  *radius = r;
  *rms = std::sqrt(ss / double(n));
  return true;
}

RevolutionCompletion revolution_completion(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                                           const Eigen::Vector4d& plane_W, const std::vector<DepthImage>& views,
                                           const RevolutionCompletionOptions& o) {
  if (normals_W.cols() != points_W.cols())
    throw InputError("revolution completion input", "points and normals differ in count (" +
                                                        std::to_string(points_W.cols()) + ", " +
                                                        std::to_string(normals_W.cols()) + ")");
  if (!(plane_W.head<3>().norm() > 0.5))
    throw InputError("revolution completion table plane", "needs a unit normal (got a zero plane)",
                     "pass the scan's table plane; without one the underside is unknown");
  RevolutionCompletion out;
  out.points_W.resize(3, 0);
  out.normals_W.resize(3, 0);
  const Eigen::Index n = points_W.cols();
  if (n < 3 * o.min_slice_points) {
    out.note = "revolution completion: too few points (" + std::to_string(n) + ")";
    return out;
  }
  const Eigen::Vector3d up = plane_W.head<3>().normalized();
  const double d0 = plane_W[3] / plane_W.head<3>().norm();
  const Eigen::VectorXd h = (up.transpose() * points_W).transpose().array() + d0;  // n, height above the table
  if (h.maxCoeff() > o.max_height_m) {
    out.note = format_numbers("revolution completion: not applied, the object is %.1f mm tall (> %.1f mm)", 1e3 * h.maxCoeff(),
                   1e3 * o.max_height_m);
    return out;
  }
  // 1. Principal horizontal axis.
  const Eigen::Vector3d mean = points_W.rowwise().mean();
  const Eigen::Vector3d u1 = (std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
                                 .cross(up)
                                 .normalized();
  const Eigen::Vector3d u2 = up.cross(u1);
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = points_W.col(i) - mean;
    const Eigen::Vector2d x(q.dot(u1), q.dot(u2));
    C += x * x.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  const Eigen::Vector2d a2 = es.eigenvectors().col(1);  // largest eigenvalue
  Eigen::Vector3d a = (a2.x() * u1 + a2.y() * u2).normalized();
  // Deterministic sign: the larger of |a_x|, |a_y| positive.
  if ((std::abs(a.x()) >= std::abs(a.y()) ? a.x() : a.y()) < 0) a = -a;
  const Eigen::Vector3d e = up.cross(a);
  Eigen::VectorXd s(n), t(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    s(i) = a.dot(points_W.col(i));
    t(i) = e.dot(points_W.col(i));
  }
  const double length = s.maxCoeff() - s.minCoeff(), width = t.maxCoeff() - t.minCoeff();
  out.axis_dir_W = a;
  if (!(length >= o.min_elongation * width)) {
    out.note = format_numbers("revolution completion: not applied, %.1f x %.1f mm is not elongated (< %.1f : 1)", 1e3 * length,
                   1e3 * width, o.min_elongation);
    return out;
  }
  // 2. Slices; a circle per slice (algebraic + geometric fit) starts the
  // joint fit below.
  const double s0 = s.minCoeff();
  const int n_slices = std::max(1, int(std::ceil(length / o.slice_m)));
  std::vector<std::vector<Eigen::Index>> slice(static_cast<size_t>(n_slices));
  for (Eigen::Index i = 0; i < n; ++i)
    slice[size_t(std::min(n_slices - 1, int((s(i) - s0) / o.slice_m)))].push_back(i);
  std::vector<double> cs, ct, ch, cw, radii;
  std::vector<const std::vector<Eigen::Index>*> members;  // the fitted slices' points
  int fitted_points = 0;
  for (const auto& idx : slice) {
    if (int(idx.size()) < o.min_slice_points) continue;
    ++out.slices_fitted;
    fitted_points += int(idx.size());
    Eigen::Matrix2Xd P(2, Eigen::Index(idx.size()));
    double smean = 0;
    for (size_t k = 0; k < idx.size(); ++k) {
      P.col(Eigen::Index(k)) = Eigen::Vector2d(t(idx[k]), h(idx[k]));
      smean += s(idx[k]);
    }
    smean /= double(idx.size());
    Eigen::Vector2d c;
    double r = 0, rms = 0;
    if (!fit_circle_2d(P, &c, &r, &rms) || r < o.min_radius_m || r > o.max_radius_m) continue;
    cs.push_back(smean);
    ct.push_back(c.x());
    ch.push_back(c.y());
    cw.push_back(double(idx.size()));
    radii.push_back(r);
    members.push_back(&idx);
  }
  if (int(cs.size()) < o.min_accepted_slices) {
    out.note = "revolution completion: not applied, " + std::to_string(cs.size()) + " of " +
               std::to_string(out.slices_fitted) + " slices fit a circle at all";
    return out;
  }
  // 3. The axis: straight lines t_c(s), h_c(s) through the slices' centres
  // (weighted by their points), then the joint fit: one straight axis, a
  // radius per slice, Gauss-Newton on every point's geometric residual
  // |(t, h) - axis(s)| - r_k, and the body resting on the table: the
  // lowest slice's circle touches it (h_c - r = 0 there, a heavily
  // weighted residual). A 140 deg arc of noisy points fits its own circle
  // loosely (a fluted 15 mm handle: r 4.7-6.0, its bottom 5 mm above the
  // table); the shared axis and the table hold it.
  const double s_ref = 0.5 * (s.minCoeff() + s.maxCoeff());
  const Eigen::Vector2d lt0 = fit_line(cs, ct, cw), lh0 = fit_line(cs, ch, cw);
  const auto joint_fit = [&](const std::vector<const std::vector<Eigen::Index>*>& mem, Eigen::VectorXd x) {
    const int K = int(mem.size());
    for (int it = 0; it < 20; ++it) {
      Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(4 + K, 4 + K);
      Eigen::VectorXd Jtr = Eigen::VectorXd::Zero(4 + K);
      Eigen::VectorXd j(4 + K);
      int lowest = 0;
      double lowest_bottom = std::numeric_limits<double>::infinity(), lowest_ds = 0.0;
      for (int k = 0; k < K; ++k) {
        double sk = 0;
        for (const Eigen::Index i : *mem[size_t(k)]) sk += s(i);
        const double ds_k = sk / double(mem[size_t(k)]->size()) - s_ref;
        const double bottom = x(2) + x(3) * ds_k - x(4 + k);
        if (bottom < lowest_bottom) lowest_bottom = bottom, lowest = k, lowest_ds = ds_k;
        for (const Eigen::Index i : *mem[size_t(k)]) {
          const double ds = s(i) - s_ref;
          const double dt = t(i) - (x(0) + x(1) * ds), dh = h(i) - (x(2) + x(3) * ds);
          const double len = std::max(std::hypot(dt, dh), 1e-12);
          j.setZero();
          j(0) = -dt / len, j(1) = -dt / len * ds, j(2) = -dh / len, j(3) = -dh / len * ds, j(4 + k) = -1.0;
          JtJ += j * j.transpose();
          Jtr += j * (len - x(4 + k));
        }
      }
      // Rest on the table: w (h_c(s_low) - r_low) = 0, w^2 = 10 x the slice's points.
      const double w2 = 10.0 * double(mem[size_t(lowest)]->size());
      j.setZero();
      j(2) = 1.0, j(3) = lowest_ds, j(4 + lowest) = -1.0;
      JtJ += w2 * j * j.transpose();
      Jtr += w2 * j * lowest_bottom;
      const Eigen::VectorXd step = JtJ.ldlt().solve(-Jtr);
      if (!step.allFinite()) return Eigen::VectorXd();
      x += step;
      if (step.norm() < 1e-9) break;
    }
    return x;
  };
  Eigen::VectorXd x(4 + Eigen::Index(members.size()));
  x << lt0(0) + lt0(1) * s_ref, lt0(1), lh0(0) + lh0(1) * s_ref, lh0(1),
      Eigen::Map<const Eigen::VectorXd>(radii.data(), Eigen::Index(radii.size()));
  x = joint_fit(members, x);
  // 4. Slices the fitted body explains: RMS residual <= max(max_rms_m,
  // max_rms_fraction r), >= min_arc_deg of the round seen, radius in range;
  // the fit is redone on those.
  int why[3] = {0, 0, 0};  // rejected: radius, residual, arc
  std::vector<const std::vector<Eigen::Index>*> kept;
  std::vector<double> r_kept;
  int accepted_points = 0;
  if (x.size() > 0) {
    for (size_t k = 0; k < members.size(); ++k) {
      const double r = x(4 + Eigen::Index(k));
      Eigen::Matrix2Xd P(2, Eigen::Index(members[k]->size()));
      double ss = 0;
      for (size_t q = 0; q < members[k]->size(); ++q) {
        const Eigen::Index i = (*members[k])[q];
        const double ds = s(i) - s_ref;
        P.col(Eigen::Index(q)) = Eigen::Vector2d(t(i) - (x(0) + x(1) * ds), h(i) - (x(2) + x(3) * ds));
        const double e_i = P.col(Eigen::Index(q)).norm() - r;
        ss += e_i * e_i;
      }
      const double rms = std::sqrt(ss / double(members[k]->size()));
      if (r < o.min_radius_m || r > o.max_radius_m) {
        ++why[0];
        continue;
      }
      if (rms > std::max(o.max_rms_m, o.max_rms_fraction * r)) {
        ++why[1];
        continue;
      }
      if (2 * M_PI - largest_gap(P, Eigen::Vector2d::Zero()) < o.min_arc_deg * M_PI / 180.0) {
        ++why[2];
        continue;
      }
      kept.push_back(members[k]);
      r_kept.push_back(r);
      accepted_points += int(members[k]->size());
    }
  }
  out.slices_accepted = int(kept.size());
  if (out.slices_accepted < o.min_accepted_slices || accepted_points < o.min_accepted_fraction * fitted_points) {
    out.note = "revolution completion: not applied, " + std::to_string(out.slices_accepted) + " of " +
               std::to_string(out.slices_fitted) + " slices fit a body of revolution lying on the table (" +
               std::to_string(accepted_points) + " of " + std::to_string(fitted_points) + " points; rejected: " +
               std::to_string(why[0]) + " radius, " + std::to_string(why[1]) + " residual, " +
               std::to_string(why[2]) + " arc" + (x.size() > 0 ? "" : "; the joint fit diverged") + ")";
    return out;
  }
  {
    Eigen::VectorXd y(4 + Eigen::Index(kept.size()));
    y << x.head<4>(), Eigen::Map<const Eigen::VectorXd>(r_kept.data(), Eigen::Index(r_kept.size()));
    y = joint_fit(kept, y);
    if (y.size() == 0 || !(y.tail(y.size() - 4).minCoeff() > 0)) {
      out.note = "revolution completion: not applied, the joint fit diverged";
      return out;
    }
    x = y;
    radii.assign(x.data() + 4, x.data() + x.size());
  }
  const Eigen::Vector2d lt(x(0) - x(1) * s_ref, x(1)), lh(x(2) - x(3) * s_ref, x(3));
  std::vector<double> rs = radii;
  std::nth_element(rs.begin(), rs.begin() + long(rs.size() / 2), rs.end());
  out.radius_m = rs[rs.size() / 2];
  const double s_mid = 0.5 * (s.minCoeff() + s.maxCoeff());
  // World point of (s, t, h): s a + t e + (h - d0) up (a, e, up orthonormal).
  const auto world = [&](double ss, double tt, double hh) -> Eigen::Vector3d {
    return ss * a + tt * e + (hh - d0) * up;
  };
  out.axis_point_W = world(s_mid, lt(0) + lt(1) * s_mid, lh(0) + lh(1) * s_mid);
  // 4. Reflections about the planes through the axis.
  const PointTree tree(points_W);
  std::unordered_set<std::uint64_t> taken;  // added points, one per min_distance_m voxel
  const auto key = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = (p / o.min_distance_m).array().floor();
    return (std::uint64_t(std::int64_t(c.x()) & 0x1FFFFF) << 42) |
           (std::uint64_t(std::int64_t(c.y()) & 0x1FFFFF) << 21) | std::uint64_t(std::int64_t(c.z()) & 0x1FFFFF);
  };
  std::vector<Eigen::Vector3d> add_p, add_n;
  std::vector<int> idx;
  std::vector<double> d2;
  int below = 0, empty = 0;
  const double sign_t[3] = {-1, 1, -1}, sign_h[3] = {1, -1, -1};
  for (Eigen::Index i = 0; i < n; ++i) {
    const double tc = lt(0) + lt(1) * s(i), hc = lh(0) + lh(1) * s(i);
    const double vt = t(i) - tc, vh = h(i) - hc;
    const Eigen::Vector3d nr = normals_W.col(i);
    const double na = nr.dot(a), nt = nr.dot(e), nh = nr.dot(up);
    for (int k = 0; k < 3; ++k) {
      const double hq = hc + sign_h[k] * vh;
      if (hq < 0.0) {
        ++below;
        continue;
      }
      const Eigen::Vector3d q = world(s(i), tc + sign_t[k] * vt, hq);
      tree.nearest(q, 1, idx, d2);
      if (!d2.empty() && d2[0] < o.min_distance_m * o.min_distance_m) continue;
      if (taken.count(key(q))) continue;
      if (!views.empty() && seen_empty(q, views, o.free_space_margin_m)) {
        ++empty;
        continue;
      }
      taken.insert(key(q));
      add_p.push_back(q);
      add_n.push_back((na * a + sign_t[k] * nt * e + sign_h[k] * nh * up).normalized());
    }
  }
  out.points_W.resize(3, Eigen::Index(add_p.size()));
  out.normals_W.resize(3, Eigen::Index(add_p.size()));
  for (size_t k = 0; k < add_p.size(); ++k) {
    out.points_W.col(Eigen::Index(k)) = add_p[k];
    out.normals_W.col(Eigen::Index(k)) = add_n[k];
  }
  out.applied = !add_p.empty();
  out.note = format_numbers("revolution completion: %.0f of %.0f slices fit a circle (median r %.1f mm, axis %.1f mm above the "
                 "table), ",
                 out.slices_accepted, out.slices_fitted, 1e3 * out.radius_m, lh(0) + lh(1) * s_mid > 0
                                                                                  ? 1e3 * (lh(0) + lh(1) * s_mid)
                                                                                  : 0.0) +
             std::to_string(add_p.size()) + " reflected points added (" + std::to_string(below) +
             " below the table, " + std::to_string(empty) + " in space seen empty)";
  return out;
}

}  // namespace gift
