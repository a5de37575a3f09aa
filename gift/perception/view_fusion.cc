#include "gift/perception/view_fusion.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "gift/core/error.h"

namespace gift {
namespace {

struct VoxelSum {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  int n = 0;
  std::uint64_t seen = 0, border = 0;
};

// 21 bits per axis (voxel indices within +-2^20: +-2 km at 2 mm).
std::int64_t voxel_key(const Eigen::Vector3d& p, double inv_voxel) {
  const std::int64_t bias = std::int64_t(1) << 20;
  const std::int64_t ix = std::int64_t(std::floor(p.x() * inv_voxel)) + bias;
  const std::int64_t iy = std::int64_t(std::floor(p.y() * inv_voxel)) + bias;
  const std::int64_t iz = std::int64_t(std::floor(p.z() * inv_voxel)) + bias;
  return (ix << 42) | (iy << 21) | iz;
}

}  // namespace

void check_depth_image(const DepthImage& image, int index) {
  const std::string what = "depth view " + std::to_string(index);
  const CameraIntrinsics& K = image.intrinsics;
  if (K.width <= 0 || K.height <= 0) {
    throw InputError(what, "has no pixels (" + std::to_string(K.width) + " x " +
                               std::to_string(K.height) + ")", "give the camera's intrinsics");
  }
  if (image.depth_m.size() != size_t(K.width) * size_t(K.height)) {
    throw InputError(what, "holds " + std::to_string(image.depth_m.size()) + " depths for " +
                               std::to_string(K.width) + " x " + std::to_string(K.height) + " pixels",
                     "depth_m must be height x width, row-major");
  }
  if (!(K.fx > 0) || !(K.fy > 0) || !std::isfinite(K.fx) || !std::isfinite(K.fy) ||
      !std::isfinite(K.cx) || !std::isfinite(K.cy)) {
    throw InputError(what, "has bad intrinsics (fx, fy must be positive, all finite)");
  }
  if (!image.X_WC.all_finite() || !image.X_WC.is_unit(1e-6)) {
    throw InputError(what, "has a camera pose X_WC that is not a finite unit dual quaternion");
  }
}

FusedCloud fuse_views(const std::vector<DepthImage>& views, const FusionOptions& o) {
  if (!(o.voxel_m > 0) || !std::isfinite(o.voxel_m))
    throw InputError("voxel_m", "must be positive and finite");
  if (o.pixel_stride < 1) throw InputError("pixel_stride", "must be >= 1");
  if (!(o.min_depth_m >= 0) || !(o.max_depth_m > o.min_depth_m))
    throw InputError("min_depth_m / max_depth_m", "need 0 <= min < max");
  if ((o.workspace_max_W - o.workspace_min_W).minCoeff() <= 0)
    throw InputError("workspace box", "max must exceed min on every axis");
  if (views.size() > 64) {
    throw InputError("depth views", std::to_string(views.size()) + " given, at most 64 supported");
  }
  for (size_t i = 0; i < views.size(); ++i) check_depth_image(views[i], int(i));

  FusedCloud out;
  out.camera_centres_W.resize(3, Eigen::Index(views.size()));
  const double inv_voxel = 1.0 / o.voxel_m;
  std::unordered_map<std::int64_t, VoxelSum> grid;
  grid.reserve(1 << 16);
  for (size_t v = 0; v < views.size(); ++v) {
    const DepthImage& im = views[v];
    const CameraIntrinsics& K = im.intrinsics;
    const Eigen::Matrix3d R = im.X_WC.rotation().toRotationMatrix();
    const Eigen::Vector3d t = im.X_WC.translation();
    out.camera_centres_W.col(Eigen::Index(v)) = t;
    const std::uint64_t bit = std::uint64_t(1) << v;
    int valid = 0, kept = 0;
    for (int r = 0; r < K.height; r += o.pixel_stride) {
      for (int u = 0; u < K.width; u += o.pixel_stride) {
        const double z = im.depth_m[size_t(r) * size_t(K.width) + size_t(u)];
        if (!(z > o.min_depth_m) || !(z < o.max_depth_m)) continue;  // also NaN, 0
        ++valid;
        // p_C = z ((u - cx) / fx, (v - cy) / fy, 1), p_W = R p_C + t.
        const Eigen::Vector3d p_C(z * (u - K.cx) / K.fx, z * (r - K.cy) / K.fy, z);
        const Eigen::Vector3d p_W = R * p_C + t;
        if ((p_W.array() < o.workspace_min_W.array()).any() ||
            (p_W.array() > o.workspace_max_W.array()).any())
          continue;
        ++kept;
        VoxelSum& s = grid[voxel_key(p_W, inv_voxel)];
        s.p += p_W;
        s.c += t;
        ++s.n;
        s.seen |= bit;
        const int m = o.border_margin_px;
        if (u < m || r < m || u >= K.width - m || r >= K.height - m) s.border |= bit;
      }
    }
    out.valid_pixels.push_back(valid);
    out.kept_pixels.push_back(kept);
  }
  // Deterministic order: sort the voxel keys.
  std::vector<std::int64_t> keys;
  keys.reserve(grid.size());
  for (const auto& kv : grid) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  const Eigen::Index n = Eigen::Index(keys.size());
  out.points_W.resize(3, n);
  out.viewpoints_W.resize(3, n);
  out.seen_by.resize(size_t(n));
  out.on_border.resize(size_t(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const VoxelSum& s = grid[keys[size_t(i)]];
    out.points_W.col(i) = s.p / s.n;
    out.viewpoints_W.col(i) = s.c / s.n;
    out.seen_by[size_t(i)] = s.seen;
    out.on_border[size_t(i)] = s.border;
  }
  return out;
}

}  // namespace gift
