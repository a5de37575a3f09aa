#include "sim/camera/point_cloud.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gift/core/error.h"

namespace sim {

Eigen::Matrix3Xd depth_to_points_C(const gift::DepthImage& image) {
  const gift::CameraIntrinsics& K = image.intrinsics;
  if (image.depth_m.size() != size_t(K.width) * size_t(K.height) || !(K.fx > 0) || !(K.fy > 0)) {
    throw gift::InputError("depth image", "size or intrinsics inconsistent");
  }
  size_t n = 0;
  for (float z : image.depth_m) n += z > 0;
  Eigen::Matrix3Xd p(3, Eigen::Index(n));
  Eigen::Index k = 0;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const double z = image.at(u, v);
      if (!(z > 0)) continue;
      p.col(k++) << (u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z;
    }
  }
  return p;
}

Eigen::Matrix3Xd depth_to_points_W(const gift::DepthImage& image) {
  const Eigen::Isometry3d X_WC = image.X_WC.isometry();
  return (X_WC.linear() * depth_to_points_C(image)).colwise() + X_WC.translation();
}

void write_ply(const std::string& path, const Eigen::Matrix3Xd& points) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw gift::InputError("point cloud file '" + path + "'", "cannot be written");
  std::fprintf(f,
               "ply\nformat ascii 1.0\ncomment gift bench point cloud, metres\n"
               "element vertex %ld\nproperty float x\nproperty float y\nproperty float z\n"
               "end_header\n",
               long(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    std::fprintf(f, "%.6f %.6f %.6f\n", points(0, i), points(1, i), points(2, i));
  }
  const bool ok = std::fclose(f) == 0;
  if (!ok) throw gift::InputError("point cloud file '" + path + "'", "could not be written fully");
}

void write_depth_png_mm(const std::string& path, const gift::DepthImage& image) {
  const int W = image.width(), H = image.height();
  cv::Mat mm(H, W, CV_16UC1);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const double z = image.at(u, v);
      mm.at<std::uint16_t>(v, u) =
          z > 0 ? std::uint16_t(std::min(65535.0, std::round(z * 1000.0))) : 0;
    }
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, mm);
  } catch (const cv::Exception& e) {
    throw gift::InputError("depth image file '" + path + "'", e.what(), "use a .png name");
  }
  if (!ok) throw gift::InputError("depth image file '" + path + "'", "cannot be written");
}

void write_rgb_png(const std::string& path, const RgbImage& image) {
  cv::Mat bgr(image.height, image.width, CV_8UC3);  // OpenCV stores blue first
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const std::uint8_t* p = image.rgb.data() + (size_t(v) * image.width + u) * 3;
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(p[2], p[1], p[0]);
    }
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception& e) {
    throw gift::InputError("RGB image file '" + path + "'", e.what(), "use a .png name");
  }
  if (!ok) throw gift::InputError("RGB image file '" + path + "'", "cannot be written");
}

std::vector<float> read_depth_png_m(const std::string& path, int* width, int* height) {
  const cv::Mat mm = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (mm.empty() || mm.type() != CV_16UC1) {
    throw gift::InputError("depth image file '" + path + "'", "is not a 16-bit one-channel PNG");
  }
  *width = mm.cols;
  *height = mm.rows;
  std::vector<float> z(size_t(mm.rows) * mm.cols);
  for (int v = 0; v < mm.rows; ++v)
    for (int u = 0; u < mm.cols; ++u) z[size_t(v) * mm.cols + u] = mm.at<std::uint16_t>(v, u) / 1000.0f;
  return z;
}

}  // namespace sim
