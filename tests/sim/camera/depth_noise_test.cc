#include "sim/camera/depth_noise.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace sim {
namespace {

gift::CameraIntrinsics intrinsics(int w = 320, int h = 240) {
  const double f = 0.5 * h / std::tan(0.5 * 45.0 * M_PI / 180.0);
  return {w, h, f, f, 0.5 * (w - 1), 0.5 * (h - 1)};
}

// Exact depth of the plane n . p_C = d seen by the camera (0 where behind).
gift::DepthImage plane_image(const Eigen::Vector3d& n, double d, gift::CameraIntrinsics K = intrinsics()) {
  gift::DepthImage im;
  im.intrinsics = K;
  im.depth_m.resize(size_t(K.width) * K.height);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const double z = d / n.dot(ray);  // ray scaled by z hits the plane
      im.depth_m[size_t(v) * K.width + u] = z > 0 ? float(z) : 0.0f;
    }
  return im;
}

TEST(DepthNoise, OffLeavesTheImageExact) {
  gift::DepthImage im = plane_image(Eigen::Vector3d::UnitZ(), 0.8);
  const std::vector<float> exact = im.depth_m;
  DepthNoiseOptions o;
  o.enabled = false;
  apply_depth_noise(im, o);
  EXPECT_EQ(im.depth_m, exact);
}

TEST(DepthNoise, NoiseHasZeroMeanAndStatedSigma) {
  for (double z0 : {0.4, 0.8, 1.5}) {
    gift::DepthImage im = plane_image(Eigen::Vector3d::UnitZ(), z0);
    DepthNoiseOptions o;
    apply_depth_noise(im, o);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (float z : im.depth_m) {
      if (z <= 0) continue;
      sum += z - z0;
      sum2 += (z - z0) * (z - z0);
      ++n;
    }
    // A fronto-parallel plane: only the image border drops out.
    EXPECT_GT(n, int(0.97 * im.depth_m.size())) << z0;
    const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
    // Quantisation adds q^2 / 12 to the variance.
    const double expected = std::sqrt(std::pow(depth_sigma_m(o, z0), 2) + o.quantum_m * o.quantum_m / 12);
    EXPECT_NEAR(mean, 0.0, 4.0 * expected / std::sqrt(double(n)) + 1e-6) << z0;
    EXPECT_NEAR(stddev / expected, 1.0, 0.03) << z0;
    // Quantised: every value is a multiple of the step.
    for (size_t i = 0; i < im.depth_m.size(); i += 97) {
      const double z = im.depth_m[i];
      if (z > 0) {
        EXPECT_NEAR(std::remainder(z, o.quantum_m), 0.0, 2e-6);
      }
    }
  }
}

TEST(DepthNoise, GrazingSurfacesDropOut) {
  // A plane tilted about the camera's x axis: the angle between its normal and
  // the optical axis is `tilt`; at the image centre that is the normal-vs-ray angle.
  DepthNoiseOptions o;  // grazing_max_deg = 60
  o.sigma_a_m = o.sigma_b_per_m = o.quantum_m = 0.0;
  auto valid_centre_fraction = [&](double tilt_deg) {
    const double t = tilt_deg * M_PI / 180;
    gift::DepthImage im = plane_image(Eigen::Vector3d(0, std::sin(t), std::cos(t)), 0.7 * std::cos(t));
    apply_depth_noise(im, o);
    int valid = 0, n = 0;
    const int W = im.width(), H = im.height();
    for (int v = H / 2 - 10; v < H / 2 + 10; ++v)
      for (int u = W / 2 - 10; u < W / 2 + 10; ++u, ++n) valid += im.at(u, v) > 0;
    return double(valid) / n;
  };
  EXPECT_EQ(valid_centre_fraction(0.0), 1.0);
  EXPECT_EQ(valid_centre_fraction(45.0), 1.0);
  EXPECT_EQ(valid_centre_fraction(70.0), 0.0);
  EXPECT_EQ(valid_centre_fraction(80.0), 0.0);
}

TEST(DepthNoise, DepthDiscontinuitiesDropOut) {
  // Left half at 0.5 m, right half at 0.9 m: a 0.4 m jump down the middle column.
  gift::DepthImage im = plane_image(Eigen::Vector3d::UnitZ(), 0.5);
  const int W = im.width(), H = im.height();
  for (int v = 0; v < H; ++v)
    for (int u = W / 2; u < W; ++u) im.depth_m[size_t(v) * W + u] = 0.9f;
  DepthNoiseOptions o;
  o.edge_radius_px = 2;
  apply_depth_noise(im, o);
  for (int v = 5; v < H - 5; v += 17) {
    for (int u = W / 2 - 3; u <= W / 2 + 2; ++u) EXPECT_EQ(im.at(u, v), 0.0f) << u << "," << v;
    EXPECT_GT(im.at(W / 2 - 5, v), 0.0f);
    EXPECT_GT(im.at(W / 2 + 4, v), 0.0f);
  }
}

TEST(DepthNoise, RangeLimitsInvalidate) {
  DepthNoiseOptions o;
  o.min_range_m = 0.3;
  o.max_range_m = 1.0;
  gift::DepthImage near = plane_image(Eigen::Vector3d::UnitZ(), 0.2);
  gift::DepthImage far = plane_image(Eigen::Vector3d::UnitZ(), 1.2);
  apply_depth_noise(near, o);
  apply_depth_noise(far, o);
  for (float z : near.depth_m) ASSERT_EQ(z, 0.0f);
  for (float z : far.depth_m) ASSERT_EQ(z, 0.0f);
}

TEST(DepthNoise, DeterministicPerSeedAndStream) {
  const gift::DepthImage exact = plane_image(Eigen::Vector3d(0, 0.3, 1).normalized(), 0.7);
  DepthNoiseOptions o;
  o.seed = 42;
  gift::DepthImage a = exact, b = exact, c = exact, e = exact;
  apply_depth_noise(a, o, 3);
  apply_depth_noise(b, o, 3);
  apply_depth_noise(c, o, 4);
  o.seed = 43;
  apply_depth_noise(e, o, 3);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_NE(a.depth_m, c.depth_m);
  EXPECT_NE(a.depth_m, e.depth_m);
}

TEST(DepthNoise, BadInputIsRejected) {
  gift::DepthImage im = plane_image(Eigen::Vector3d::UnitZ(), 0.5);
  DepthNoiseOptions o;
  o.min_range_m = 2.0;
  o.max_range_m = 1.0;
  EXPECT_THROW(apply_depth_noise(im, o), gift::InputError);
  o = {};
  im.depth_m.pop_back();
  EXPECT_THROW(apply_depth_noise(im, o), gift::InputError);
}

}  // namespace
}  // namespace sim
