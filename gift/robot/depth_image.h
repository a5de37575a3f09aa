// A depth image as every robot backend delivers it: metric, with its
// intrinsics and the camera pose it was taken from.
#pragma once

#include <vector>

#include "gift/core/dual_quaternion.h"

namespace gift {

// Pinhole intrinsics in pixels; (u, v) = (column, row), row 0 at the top.
struct CameraIntrinsics {
  int width = 0;    // px
  int height = 0;   // px
  double fx = 0.0;  // px
  double fy = 0.0;  // px
  double cx = 0.0;  // px
  double cy = 0.0;  // px
};

// Camera frame C is the optical frame: z along the viewing direction, x to
// the right of the image, y down it. A valid pixel (u, v) with depth z sees
//   p_C = z * ((u - cx) / fx, (v - cy) / fy, 1),   p_W = X_WC * p_C.
struct DepthImage {
  CameraIntrinsics intrinsics;
  std::vector<float> depth_m;  // height x width, row-major, row 0 at the top; 0 = invalid
  DualQuaternion X_WC;         // optical frame C in world W at capture time
  double t_s = 0.0;            // capture time on the robot's clock (s)

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  float at(int u, int v) const { return depth_m[size_t(v) * size_t(intrinsics.width) + size_t(u)]; }
};

}  // namespace gift
