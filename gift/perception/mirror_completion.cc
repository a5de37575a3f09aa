#include "gift/perception/mirror_completion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/core/format_number.h"
#include "gift/perception/point_tree.h"

namespace gift {
namespace {

// One view's pose inverted once: p_C = R_CW p_W + t_CW.
struct ViewProjector {
  const DepthImage* image;
  Eigen::Matrix3d R_CW;
  Eigen::Vector3d t_CW;
};

bool seen_empty_in(const Eigen::Vector3d& p_W, const ViewProjector& v, double margin_m) {
  const Eigen::Vector3d p_C = v.R_CW * p_W + v.t_CW;
  if (!(p_C.z() > 0.05)) return false;  // behind or at the camera: not in this view
  const CameraIntrinsics& K = v.image->intrinsics;
  const double u = K.fx * p_C.x() / p_C.z() + K.cx, w = K.fy * p_C.y() / p_C.z() + K.cy;
  const int iu = int(std::lround(u)), iv = int(std::lround(w));
  if (iu < 1 || iv < 1 || iu >= K.width - 1 || iv >= K.height - 1) return false;
  // The nearest valid depth of the 3 x 3 pixels: the point is seen empty
  // only if even that lies beyond it (depth along z_C).
  float nearest = std::numeric_limits<float>::infinity();
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) {
      const float z = v.image->at(iu + du, iv + dv);
      if (z > 0.0f) nearest = std::min(nearest, z);
    }
  return std::isfinite(nearest) && double(nearest) > p_C.z() + margin_m;
}

std::vector<ViewProjector> projectors(const std::vector<DepthImage>& views) {
  std::vector<ViewProjector> out;
  for (const DepthImage& im : views) {
    if (im.width() <= 2 || im.height() <= 2 || im.depth_m.size() != size_t(im.width()) * size_t(im.height())) continue;
    ViewProjector v;
    v.image = &im;
    const Eigen::Matrix3d R_WC = im.X_WC.rotation().toRotationMatrix();
    v.R_CW = R_WC.transpose();
    v.t_CW = -(v.R_CW * im.X_WC.translation());
    out.push_back(v);
  }
  return out;
}

bool seen_empty_any(const Eigen::Vector3d& p_W, const std::vector<ViewProjector>& views, double margin_m) {
  for (const ViewProjector& v : views)
    if (seen_empty_in(p_W, v, margin_m)) return true;
  return false;
}

}  // namespace

ViewDirection mean_view_direction(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& viewpoints_W,
                                  const Eigen::Vector3d& up_W) {
  const Eigen::Vector3d z = up_W.normalized();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int counted = 0;
  for (Eigen::Index i = 0; i < points_W.cols(); ++i) {
    Eigen::Vector3d h = points_W.col(i) - viewpoints_W.col(i);
    h -= h.dot(z) * z;
    if (h.norm() > 1e-6) sum += h.normalized(), ++counted;
  }
  ViewDirection out;
  if (counted == 0) return out;
  out.agreement = sum.norm() / counted;
  if (sum.norm() > 0) out.d_W = sum.normalized();
  return out;
}

bool seen_empty(const Eigen::Vector3d& p_W, const std::vector<DepthImage>& views, double margin_m) {
  return seen_empty_any(p_W, projectors(views), margin_m);
}

MirrorCompletion mirror_completion(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                                   const Eigen::Matrix3Xd& viewpoints_W, const Eigen::Vector3d& up_W,
                                   const std::vector<DepthImage>& views, const MirrorCompletionOptions& o) {
  if (normals_W.cols() != points_W.cols() || viewpoints_W.cols() != points_W.cols())
    throw InputError("mirror completion input", "points, normals and viewpoints differ in count (" +
                                                    std::to_string(points_W.cols()) + ", " +
                                                    std::to_string(normals_W.cols()) + ", " +
                                                    std::to_string(viewpoints_W.cols()) + ")");
  if (!(up_W.norm() > 0)) throw InputError("mirror completion 'up' direction", "must be non-zero");
  MirrorCompletion out;
  out.points_W.resize(3, 0);
  out.normals_W.resize(3, 0);
  const Eigen::Index n = points_W.cols();
  if (n < o.min_points) {
    out.note = "mirror completion: too few points (" + std::to_string(n) + ")";
    return out;
  }
  const std::vector<ViewProjector> proj = projectors(views);
  if (proj.empty()) {
    out.note = "mirror completion: no depth views";
    return out;
  }
  // d: the mean horizontal unit direction from the cameras to the points.
  const Eigen::Vector3d z = up_W.normalized();
  const Eigen::VectorXd height = z.transpose() * points_W;  // n
  if (height.maxCoeff() - height.minCoeff() < o.min_height_m) {
    out.note = format_numbers("mirror completion: not applied, the object is %.1f mm tall (< %.1f mm: too flat to check a plane)",
                   1e3 * (height.maxCoeff() - height.minCoeff()), 1e3 * o.min_height_m);
    return out;
  }
  const ViewDirection view = mean_view_direction(points_W, viewpoints_W, z);
  if (view.agreement < o.min_view_agreement) {
    out.note = format_numbers("mirror completion: not applied, the views surround the object (agreement %.2f < %.2f)",
                   view.agreement, o.min_view_agreement);
    return out;
  }
  const Eigen::Vector3d d = view.d_W;
  out.d_W = d;
  // Extent along d and across it (horizontal).
  const Eigen::Vector3d e = z.cross(d);
  double front = std::numeric_limits<double>::infinity(), back = -front, lo_e = front, hi_e = -front;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = d.dot(points_W.col(i)), t = e.dot(points_W.col(i));
    front = std::min(front, s), back = std::max(back, s), lo_e = std::min(lo_e, t), hi_e = std::max(hi_e, t);
  }
  const double width = hi_e - lo_e;
  // The subsample, evenly through the point order.
  const int m = int(std::min<Eigen::Index>(n, o.subsample));
  std::vector<Eigen::Index> sub(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) sub[size_t(k)] = Eigen::Index((double(k) + 0.5) * double(n) / double(m));
  const auto mirrored = [&](const Eigen::Vector3d& p, double s) -> Eigen::Vector3d { return p - 2.0 * (d.dot(p) - s) * d; };
  // Offsets from the front to the farthest point plus the width (a plane
  // beyond that would put the whole object behind itself).
  const int steps = int(std::ceil((back + width - front) / o.step_m));
  std::vector<int> bad(size_t(steps + 1), 0);
  for (int k = 0; k <= steps; ++k) {
    const double s = front + k * o.step_m;
    for (Eigen::Index i : sub) bad[size_t(k)] += seen_empty_any(mirrored(points_W.col(i), s), proj, o.free_space_margin_m) ? 1 : 0;
  }
  // The farthest plane within max_contradicted_fraction of the fewest
  // contradictions (sensor noise and silhouettes give a floor).
  const int fewest = *std::min_element(bad.begin(), bad.end());
  if (fewest > o.max_contradicted_fraction * m * 5) {
    out.note = "mirror completion: not applied, every mirror plane puts >= " + std::to_string(fewest) + " of " +
               std::to_string(m) + " points where the views saw empty space";
    return out;
  }
  int best_k = 0;
  for (int k = 0; k <= steps; ++k)
    if (bad[size_t(k)] <= fewest + o.max_contradicted_fraction * m) best_k = k;
  const double best_s = front + best_k * o.step_m;
  const int best_bad = bad[size_t(best_k)];
  out.offset_m = best_s;
  // Mirror everything about it; keep what no view contradicts and what adds surface.
  const PointTree tree(points_W);
  std::vector<int> idx;
  std::vector<double> d2;
  std::vector<Eigen::Index> keep;
  std::vector<Eigen::Vector3d> kept_p;
  double new_back = back;
  int contradicted = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = mirrored(points_W.col(i), best_s);
    if (seen_empty_any(q, proj, o.free_space_margin_m)) {
      ++contradicted;
      continue;
    }
    tree.nearest(q, 1, idx, d2);
    if (!d2.empty() && d2[0] < o.min_distance_m * o.min_distance_m) continue;
    keep.push_back(i);
    kept_p.push_back(q);
    new_back = std::max(new_back, d.dot(q));
  }
  if (new_back - back > o.max_depth_gain_m) {
    out.far_side_open = true;
    out.note = format_numbers("mirror completion: not applied, the plane %.1f mm behind the front would add %.1f mm of depth "
                   "(more than %.1f mm: not a hidden far side)",
                   1e3 * (best_s - front), 1e3 * (new_back - back), 1e3 * o.max_depth_gain_m);
    return out;
  }
  if (new_back - back < o.min_depth_gain_m) {
    out.note = format_numbers("mirror completion: not applied, the plane %.1f mm behind the front adds only %.1f mm of depth "
                   "(the views saw the far side)",
                   1e3 * (best_s - front), 1e3 * (new_back - back));
    return out;
  }
  out.points_W.resize(3, Eigen::Index(keep.size()));
  out.normals_W.resize(3, Eigen::Index(keep.size()));
  for (size_t k = 0; k < keep.size(); ++k) {
    out.points_W.col(Eigen::Index(k)) = kept_p[k];
    const Eigen::Vector3d nr = normals_W.col(keep[k]);
    out.normals_W.col(Eigen::Index(k)) = nr - 2.0 * nr.dot(d) * d;
  }
  out.applied = !keep.empty();
  out.depth_gain_m = new_back - back;
  out.note = format_numbers("mirror completion: plane %.1f mm behind the front (seen depth %.1f mm, width %.1f mm), ",
                 1e3 * (best_s - front), 1e3 * (back - front), 1e3 * width) +
             std::to_string(keep.size()) + " points added (" + std::to_string(contradicted) +
             " seen empty, subsample " + std::to_string(best_bad) + "/" + std::to_string(m) + ")" +
             format_numbers(", depth +%.1f mm", 1e3 * out.depth_gain_m);
  return out;
}

}  // namespace gift
