#include "sim/camera/point_cloud.h"

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace sim {
namespace {

gift::DepthImage random_image(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> U(0.3f, 1.8f);
  gift::DepthImage im;
  im.intrinsics = {w, h, 300.0, 310.0, 0.5 * (w - 1) + 2.0, 0.5 * (h - 1) - 1.0};
  im.depth_m.resize(size_t(w) * h);
  for (size_t i = 0; i < im.depth_m.size(); ++i) im.depth_m[i] = (i % 7 == 3) ? 0.0f : U(rng);
  return im;
}

TEST(PointCloud, BackProjectionReprojectsToThePixel) {
  const gift::DepthImage im = random_image(40, 30, 1);
  const Eigen::Matrix3Xd p = depth_to_points_C(im);
  const gift::CameraIntrinsics& K = im.intrinsics;
  Eigen::Index k = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      if (im.at(u, v) <= 0) continue;
      const Eigen::Vector3d q = p.col(k++);
      EXPECT_NEAR(K.fx * q.x() / q.z() + K.cx, u, 1e-9);
      EXPECT_NEAR(K.fy * q.y() / q.z() + K.cy, v, 1e-9);
      EXPECT_NEAR(q.z(), im.at(u, v), 1e-7);
    }
  EXPECT_EQ(k, p.cols());
}

TEST(PointCloud, WorldFrameIsTheRigidImageOfTheCameraFrame) {
  gift::DepthImage im = random_image(20, 10, 2);
  const Eigen::Isometry3d X_WC =
      Eigen::Translation3d(0.4, -0.2, 0.9) * Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 2, -1).normalized());
  im.X_WC = gift::DualQuaternion::from_isometry(X_WC);
  const Eigen::Matrix3Xd pc = depth_to_points_C(im), pw = depth_to_points_W(im);
  ASSERT_EQ(pc.cols(), pw.cols());
  for (Eigen::Index i = 0; i < pc.cols(); ++i) EXPECT_NEAR((X_WC * Eigen::Vector3d(pc.col(i)) - pw.col(i)).norm(), 0.0, 1e-9);
}

TEST(PointCloud, DepthPngRoundTripsInMillimetres) {
  const gift::DepthImage im = random_image(64, 48, 3);
  const std::string path = ::testing::TempDir() + "/depth_roundtrip.png";
  write_depth_png_mm(path, im);
  int w = 0, h = 0;
  const std::vector<float> z = read_depth_png_m(path, &w, &h);
  ASSERT_EQ(w, 64);
  ASSERT_EQ(h, 48);
  for (size_t i = 0; i < z.size(); ++i) {
    if (im.depth_m[i] == 0.0f) {
      EXPECT_EQ(z[i], 0.0f);
    } else {
      EXPECT_NEAR(z[i], im.depth_m[i], 0.0005 + 1e-6);
    }
  }
}

TEST(PointCloud, PlyHasOneVertexPerPoint) {
  Eigen::Matrix3Xd p(3, 5);
  p.setRandom();
  const std::string path = ::testing::TempDir() + "/cloud.ply";
  write_ply(path, p);
  std::ifstream in(path);
  std::string line;
  int lines_after_header = -1;
  bool saw_count = false;
  while (std::getline(in, line)) {
    if (line == "element vertex 5") saw_count = true;
    if (lines_after_header >= 0) ++lines_after_header;
    if (line == "end_header") lines_after_header = 0;
  }
  EXPECT_TRUE(saw_count);
  EXPECT_EQ(lines_after_header, 5);
  EXPECT_THROW(write_ply("/nonexistent/dir/cloud.ply", p), gift::InputError);
}

}  // namespace
}  // namespace sim
