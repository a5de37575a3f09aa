// Depth images of a toy world rendered by exact ray casting (no OpenGL):
// oriented boxes standing on a bounded table plane z = 0. For perception
// tests that must stay cheap and free of OSMesa.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/perception/scene_scan.h"
#include "gift/robot/depth_image.h"

namespace test_views {

struct Box {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // box centre and axes
  Eigen::Vector3d half_m{0.02, 0.03, 0.04};
};

struct World {
  std::vector<Box> boxes;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  // table frame: top is z = 0 of T
  Eigen::Vector2d table_half_m{0.4, 0.4};                  // around T's origin
};

// A box standing on the table of `world` at (x, y) of T, turned yaw_rad about z.
inline Box box_on_table(const World& world, double x, double y, double yaw_rad,
                        const Eigen::Vector3d& half_m) {
  Box b;
  b.half_m = half_m;
  b.X_WB = world.X_WT * Eigen::Translation3d(x, y, half_m.z()) *
           Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  return b;
}

// Ray p + t d (t > 0) against a box: slab method in the box frame.
inline double hit_box(const Box& b, const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W) {
  const Eigen::Isometry3d X_BW = b.X_WB.inverse();
  const Eigen::Vector3d p = X_BW * p_W, d = X_BW.linear() * d_W;
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(p[k]) > b.half_m[k]) return -1;
      continue;
    }
    double a = (-b.half_m[k] - p[k]) / d[k], c = (b.half_m[k] - p[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return -1;
  }
  return t0 > 0 ? t0 : -1;
}

inline gift::CameraIntrinsics intrinsics(int width = 320, int height = 240, double fovy_deg = 45.0) {
  gift::CameraIntrinsics K;
  K.width = width;
  K.height = height;
  K.fy = K.fx = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  K.cx = 0.5 * (width - 1);
  K.cy = 0.5 * (height - 1);
  return K;
}

// Exact depth (z in C) of the first surface along each pixel ray; 0 = miss.
inline gift::DepthImage render(const World& world, const gift::DualQuaternion& X_WC,
                               const gift::CameraIntrinsics& K = intrinsics()) {
  gift::DepthImage im;
  im.intrinsics = K;
  im.X_WC = X_WC;
  im.depth_m.assign(size_t(K.width) * size_t(K.height), 0.0f);
  const Eigen::Isometry3d T = X_WC.isometry();
  const Eigen::Isometry3d X_TW = world.X_WT.inverse();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      // d_C has z = 1, so the ray parameter t is the depth z.
      const Eigen::Vector3d d_W = T.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const Eigen::Vector3d p_W = T.translation();
      double best = std::numeric_limits<double>::infinity();
      for (const Box& b : world.boxes) {
        const double t = hit_box(b, p_W, d_W);
        if (t > 0) best = std::min(best, t);
      }
      // Table plane z_T = 0 within its rectangle.
      const Eigen::Vector3d p_T = X_TW * p_W, d_T = X_TW.linear() * d_W;
      if (std::abs(d_T.z()) > 1e-12) {
        const double t = -p_T.z() / d_T.z();
        const Eigen::Vector3d q = p_T + t * d_T;
        if (t > 0 && std::abs(q.x()) <= world.table_half_m.x() && std::abs(q.y()) <= world.table_half_m.y())
          best = std::min(best, t);
      }
      if (std::isfinite(best)) im.depth_m[size_t(v) * size_t(K.width) + size_t(u)] = float(best);
    }
  return im;
}

// Views of the planner around a point (camera poses only).
inline std::vector<gift::DepthImage> render_views(const World& world, const gift::ViewPlanOptions& plan,
                                                  const gift::CameraIntrinsics& K = intrinsics()) {
  std::vector<gift::DepthImage> out;
  for (const gift::DualQuaternion& X_WC : gift::plan_views(plan)) out.push_back(render(world, X_WC, K));
  return out;
}

// Every 2nd pixel of every view back-projected to W, kept when higher than
// min_height_m above the table (z_W = 0), with the camera that saw it.
struct SeenPoints {
  Eigen::Matrix3Xd points_W, viewpoints_W;  // 3 x n each
};
inline SeenPoints seen_above_table(const std::vector<gift::DepthImage>& views, double min_height_m) {
  std::vector<Eigen::Vector3d> p, c;
  for (const gift::DepthImage& im : views) {
    const Eigen::Isometry3d T = im.X_WC.isometry();
    const gift::CameraIntrinsics& K = im.intrinsics;
    for (int v = 0; v < K.height; v += 2)
      for (int u = 0; u < K.width; u += 2) {
        const float z = im.at(u, v);
        if (!(z > 0)) continue;
        const Eigen::Vector3d q = T * Eigen::Vector3d(z * (u - K.cx) / K.fx, z * (v - K.cy) / K.fy, z);
        if (q.z() > min_height_m) p.push_back(q), c.push_back(T.translation());
      }
  }
  SeenPoints s;
  s.points_W.resize(3, Eigen::Index(p.size()));
  s.viewpoints_W.resize(3, Eigen::Index(p.size()));
  for (size_t i = 0; i < p.size(); ++i) s.points_W.col(Eigen::Index(i)) = p[i], s.viewpoints_W.col(Eigen::Index(i)) = c[i];
  return s;
}

// The box's true surface (world frame).
inline gift::TriangleMesh box_mesh(const Box& b, int n = 12) {
  gift::TriangleMesh m = gift::make_box(2 * b.half_m.x(), 2 * b.half_m.y(), 2 * b.half_m.z(), n);
  for (int i = 0; i < m.num_vertices(); ++i)
    m.V.row(i) = (b.X_WB * Eigen::Vector3d(m.V.row(i).transpose())).transpose();
  return m;
}

}  // namespace test_views
