// Depth image -> point cloud, and the files the bench writes (PLY, 16-bit PNG).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/robot/depth_image.h"
#include "sim/camera/depth_camera.h"

namespace sim {

// Valid pixels back-projected into the optical frame C:
//   p_C = z ((u - cx) / fx, (v - cy) / fy, 1).   3 x n, n = number of valid pixels.
Eigen::Matrix3Xd depth_to_points_C(const gift::DepthImage& image);
// The same points in the world: p_W = X_WC p_C.   3 x n.
Eigen::Matrix3Xd depth_to_points_W(const gift::DepthImage& image);

// ASCII PLY with float x y z per vertex. Throws gift::InputError if `path`
// cannot be written.
void write_ply(const std::string& path, const Eigen::Matrix3Xd& points);
// 16-bit PNG, depth in millimetres rounded (0 = invalid, clamped at 65535).
void write_depth_png_mm(const std::string& path, const gift::DepthImage& image);
// 8-bit RGB PNG.
void write_rgb_png(const std::string& path, const RgbImage& image);
// Reads a 16-bit millimetre PNG back into metres (row 0 at the top); tests, tools.
std::vector<float> read_depth_png_m(const std::string& path, int* width, int* height);

}  // namespace sim
