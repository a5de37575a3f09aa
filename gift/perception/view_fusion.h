// Depth views -> one fused world-frame cloud (steps 1-2 of scene_scan.h):
// back-projection with the intrinsics and X_WC, workspace crop, voxel
// filter. Plain Eigen; PCL-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/robot/depth_image.h"

namespace gift {

struct FusionOptions {
  double min_depth_m = 0.15;
  double max_depth_m = 1.5;
  int pixel_stride = 1;
  Eigen::Vector3d workspace_min_W{0.15, -0.45, -0.05};
  Eigen::Vector3d workspace_max_W{0.95, 0.45, 0.40};
  int border_margin_px = 3;
  double voxel_m = 0.002;
};

// One point per occupied voxel (at most 64 views: bit v of a mask = view v).
struct FusedCloud {
  Eigen::Matrix3Xd points_W;          // 3 x n, centroid of the voxel's samples
  Eigen::Matrix3Xd viewpoints_W;      // 3 x n, mean camera centre of those samples
  std::vector<std::uint64_t> seen_by;    // n, views that put a sample in the voxel
  std::vector<std::uint64_t> on_border;  // n, views whose sample here was within the border margin
  Eigen::Matrix3Xd camera_centres_W;  // 3 x views, p_WC of each view
  std::vector<int> valid_pixels;      // per view: pixels with a depth in range
  std::vector<int> kept_pixels;       // per view: ... also inside the workspace
  int size() const { return int(points_W.cols()); }
};

// Throws InputError ("depth view <i>") if an image's size does not match
// its intrinsics, the intrinsics are not positive/finite, X_WC is not a
// finite unit pose, there are more than 64 views, or the options are bad.
// Pixels with depth 0, NaN or out of range are skipped (invalid).
FusedCloud fuse_views(const std::vector<DepthImage>& views, const FusionOptions& options);

// The same checks for one image (index for the message).
void check_depth_image(const DepthImage& image, int index);

}  // namespace gift
