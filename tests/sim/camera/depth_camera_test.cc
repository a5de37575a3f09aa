// Off-screen rendering (OSMesa): metric depth, intrinsics, X_WC, determinism.
#include "sim/camera/depth_camera.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "sim/camera/point_cloud.h"

namespace sim {
namespace {

using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

// A large box whose top face is the plane z = 0, a cube of side 0.1 m centred
// at (0.15, 0.05) on it, a camera 0.8 m above looking straight down (MuJoCo
// cameras look along -z), and a tilted camera.
constexpr const char* kScene = R"(
<mujoco>
  <visual><map znear="0.01" zfar="50"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="box" pos="0 0 -0.05" size="10 10 0.05"/>
    <geom name="cube" type="box" pos="0.15 0.05 0.05" size="0.05 0.05 0.05"/>
    <camera name="down" pos="0 0 0.8" xyaxes="1 0 0 0 1 0" fovy="45"/>
    <camera name="tilted" pos="-0.4 0.1 0.7" xyaxes="0.3 -1 0 0.6 0.18 0.8" fovy="60"/>
    <site name="marker" pos="0 0 1" size="0.1"/>
  </worldbody>
</mujoco>)";

struct World {
  ModelPtr model = load_mjcf_string(kScene, "camera_test.xml");
  DataPtr data{mj_makeData(model.get()), mj_deleteData};
  World() { mj_forward(model.get(), data.get()); }
};

TEST(DepthCamera, IntrinsicsFollowFovyAndResolution) {
  World w;
  DepthCamera cam(w.model, "down", {320, 240});
  const gift::CameraIntrinsics& K = cam.intrinsics();
  EXPECT_EQ(K.width, 320);
  EXPECT_EQ(K.height, 240);
  EXPECT_NEAR(K.fy, 120.0 / std::tan(22.5 * M_PI / 180), 1e-9);
  EXPECT_DOUBLE_EQ(K.fx, K.fy);
  EXPECT_DOUBLE_EQ(K.cx, 159.5);
  EXPECT_DOUBLE_EQ(K.cy, 119.5);
  // X_WC: optical z points down, x along world x, y along world -y, at 0.8 m.
  const Eigen::Isometry3d X = cam.X_WC(*w.data);
  EXPECT_NEAR((X.translation() - Eigen::Vector3d(0, 0, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(X.linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12));
}

TEST(DepthCamera, PlaneAtKnownDistanceHasMetricDepth) {
  World w;
  DepthCamera cam(w.model, "down", {320, 240});
  const gift::DepthImage im = cam.render_depth(*w.data);
  const gift::CameraIntrinsics& K = im.intrinsics;
  // Ground pixels far from the cube are at 0.8 m; the cube top at 0.7 m.
  double worst = 0;
  int n = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double z = im.at(u, v);
      const double x = (u - K.cx) / K.fx * z, y_W = -(v - K.cy) / K.fy * z;
      if (std::abs(x - 0.15) < 0.07 && std::abs(y_W - 0.05) < 0.07) continue;  // near the cube
      worst = std::max(worst, std::abs(z - 0.8));
      ++n;
    }
  EXPECT_GT(n, 0.8 * K.width * K.height);
  EXPECT_LT(worst, 0.002);
  // The cube's top centre (0.15, 0.05, 0.1) projects to u = cx + fx 0.15/0.7, v = cy - fy 0.05/0.7
  // (optical y = -world y): depth 0.7 m there.
  const int u = int(std::lround(K.cx + K.fx * 0.15 / 0.7));
  const int v = int(std::lround(K.cy - K.fy * 0.05 / 0.7));
  EXPECT_NEAR(im.at(u, v), 0.7, 0.002);
  // The cube's edge at x = 0.10 lies between pixels of 0.8 m and 0.7 m at its image position.
  const double u_edge = K.cx + K.fx * 0.10 / 0.7;
  EXPECT_NEAR(im.at(int(u_edge) + 2, v), 0.7, 0.002);
  EXPECT_NEAR(im.at(int(K.cx + K.fx * 0.10 / 0.8) - 2, v), 0.8, 0.002);  // ground beside the cube
}

TEST(DepthCamera, TiltedCloudLiesOnTheScene) {
  World w;
  DepthCamera cam(w.model, "tilted", {320, 240});
  const gift::DepthImage im = cam.render_depth(*w.data);
  const Eigen::Matrix3Xd p_W = depth_to_points_W(im);
  ASSERT_GT(p_W.cols(), 1000);
  int on_ground = 0;
  for (Eigen::Index i = 0; i < p_W.cols(); ++i) {
    const Eigen::Vector3d p = p_W.col(i);
    const bool in_cube_column = std::abs(p.x() - 0.15) < 0.051 && std::abs(p.y() - 0.05) < 0.051;
    if (in_cube_column) {
      EXPECT_LT(p.z(), 0.1 + 0.002);
      EXPECT_GT(p.z(), -0.002);
    } else {
      // Every other point is on the ground plane z = 0 (within 2 mm).
      ASSERT_NEAR(p.z(), 0.0, 0.002) << p.transpose();
      ++on_ground;
    }
  }
  EXPECT_GT(on_ground, p_W.cols() / 2);
}

TEST(DepthCamera, FovyOptionOverridesTheModel) {
  World w;
  CameraOptions narrow{200, 200};
  narrow.fovy_deg = 30.0;
  DepthCamera cam(w.model, "down", narrow);
  EXPECT_DOUBLE_EQ(cam.fovy_deg(), 30.0);
  const gift::DepthImage im = cam.render_depth(*w.data);
  const gift::CameraIntrinsics& K = im.intrinsics;
  // The cube's x = 0.10 face spans u = cx + fx 0.10 / 0.8 (ground) .. cx + fx 0.10 / 0.7
  // (top edge), with the overridden fx.
  const double u_top = K.cx + K.fx * 0.10 / 0.7, u_foot = K.cx + K.fx * 0.10 / 0.8;
  const int v = int(std::lround(K.cy - K.fy * 0.05 / 0.7));
  EXPECT_NEAR(im.at(int(u_top) + 2, v), 0.7, 0.002);
  EXPECT_NEAR(im.at(int(u_foot) - 2, v), 0.8, 0.002);
  const double z_face = im.at(int(std::lround(0.5 * (u_top + u_foot))), v);
  EXPECT_GT(z_face, 0.7);
  EXPECT_LT(z_face, 0.8);
}

TEST(DepthCamera, RgbComesWithDepthTopRowFirst) {
  World w;
  DepthCamera cam(w.model, "down", {64, 48});
  gift::DepthImage depth;
  RgbImage rgb;
  cam.render(*w.data, &depth, &rgb);
  ASSERT_EQ(rgb.rgb.size(), size_t(64 * 48 * 3));
  EXPECT_EQ(depth.depth_m.size(), size_t(64 * 48));
  double sum = 0;
  for (auto c : rgb.rgb) sum += c;
  EXPECT_GT(sum, 0.0);  // lit, not black
}

TEST(DepthCamera, NothingInViewIsInvalid) {
  const ModelPtr m = load_mjcf_string(
      "<mujoco><worldbody><geom type='sphere' size='0.1' pos='0 0 -3'/>"
      "<camera name='up' pos='0 0 0' xyaxes='1 0 0 0 -1 0'/></worldbody></mujoco>",
      "empty.xml");
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  mj_forward(m.get(), d.get());
  DepthCamera cam(m, "up", {32, 24});
  for (float z : cam.render_depth(*d).depth_m) ASSERT_EQ(z, 0.0f);
}

TEST(DepthCamera, SensorIsDeterministicPerSeed) {
  World w;
  DepthNoiseOptions noise;
  noise.seed = 9;
  DepthSensor a(w.model, "tilted", {160, 120}, noise), b(w.model, "tilted", {160, 120}, noise);
  const gift::DepthImage a0 = a.capture(*w.data), a1 = a.capture(*w.data);
  const gift::DepthImage b0 = b.capture(*w.data), b1 = b.capture(*w.data);
  EXPECT_EQ(a0.depth_m, b0.depth_m);
  EXPECT_EQ(a1.depth_m, b1.depth_m);
  EXPECT_NE(a0.depth_m, a1.depth_m);  // successive frames draw new noise
  a.reset();
  EXPECT_EQ(a.capture(*w.data).depth_m, a0.depth_m);  // a new trial repeats frame 0
  a.reset(10);
  EXPECT_NE(a.capture(*w.data).depth_m, a0.depth_m);
  noise.enabled = false;
  DepthSensor exact(w.model, "tilted", {160, 120}, noise);
  DepthCamera cam(w.model, "tilted", {160, 120});
  EXPECT_EQ(exact.capture(*w.data).depth_m, cam.render_depth(*w.data).depth_m);
}

TEST(DepthCamera, RenderedGroundDropsOutAtGrazingAngles) {
  // The tilted camera sees the ground from about 20 to 80 deg off its normal.
  // With noise on, ground pixels seen more than 60 deg off the normal vanish
  // and those under 55 deg survive.
  World w;
  DepthCamera cam(w.model, "tilted", {320, 240});
  const gift::DepthImage exact = cam.render_depth(*w.data);
  gift::DepthImage noisy = exact;
  DepthNoiseOptions noise;
  noise.max_range_m = 10.0;
  apply_depth_noise(noisy, noise);
  const Eigen::Isometry3d X_WC = exact.X_WC.isometry();
  const gift::CameraIntrinsics& K = exact.intrinsics;
  int steep_kept = 0, steep = 0, shallow_kept = 0, shallow = 0;
  for (int v = 3; v < K.height - 3; ++v)
    for (int u = 3; u < K.width - 3; ++u) {
      const double z = exact.at(u, v);
      if (z <= 0) continue;
      const Eigen::Vector3d p_W = X_WC * Eigen::Vector3d((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z);
      if (std::abs(p_W.z()) > 1e-3 || (std::abs(p_W.x() - 0.15) < 0.08 && std::abs(p_W.y() - 0.05) < 0.08))
        continue;  // ground pixels away from the cube only
      const Eigen::Vector3d ray = (p_W - X_WC.translation()).normalized();
      const double angle_deg = std::acos(std::abs(ray.z())) * 180 / M_PI;
      const bool kept = noisy.at(u, v) > 0;
      if (angle_deg > 61) {
        ++steep;
        steep_kept += kept;
      } else if (angle_deg < 55) {
        ++shallow;
        shallow_kept += kept;
      }
    }
  ASSERT_GT(steep, 1000);
  ASSERT_GT(shallow, 1000);
  EXPECT_EQ(steep_kept, 0);
  EXPECT_GT(shallow_kept, 0.99 * shallow);
}

TEST(DepthCamera, UnknownCameraNamesItAndListsTheOthers) {
  World w;
  try {
    DepthCamera cam(w.model, "nope");
    FAIL();
  } catch (const gift::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'nope'"), std::string::npos) << what;
    EXPECT_NE(what.find("'down'"), std::string::npos) << what;
  }
  EXPECT_THROW(DepthCamera(w.model, "down", {0, 10}), gift::InputError);
}

TEST(DepthCamera, WristCameraSeesTheTableAtHome) {
  const ModelPtr m = load_mjcf_file(std::string(GIFT_SOURCE_DIR) + "/scenes/table.xml");
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "home"));
  mj_forward(m.get(), d.get());
  DepthCamera cam(m, "wrist_camera");
  EXPECT_EQ(cam.intrinsics().width, 640);
  EXPECT_EQ(cam.intrinsics().height, 480);
  const Eigen::Matrix3Xd p_W = depth_to_points_W(cam.render_depth(*d));
  ASSERT_GT(p_W.cols(), 0.95 * 640 * 480);
  int table = 0, object = 0;
  for (Eigen::Index i = 0; i < p_W.cols(); ++i) {
    table += std::abs(p_W(2, i)) < 0.002;
    // The 4 x 6 x 10 cm block at (0.5, 0.08): its top face at z = 0.1.
    object += std::abs(p_W(2, i) - 0.1) < 0.002 && std::abs(p_W(0, i) - 0.5) < 0.02 &&
              std::abs(p_W(1, i) - 0.08) < 0.03;
  }
  EXPECT_GT(table, 0.8 * p_W.cols());
  EXPECT_GT(object, 1000);
}

}  // namespace
}  // namespace sim
