// Off-screen rendering of a named MuJoCo camera: metric depth and RGB.
//
// Frames: MuJoCo cameras look along their -z with y up. The images and
// clouds here use the optical frame C (x right, y down, z forward, as in
// gift/robot/depth_image.h): R_WC = R_W,mj * diag(1, -1, -1).
// Intrinsics (pinhole, pixel indices, row 0 at the top):
//   fy = (height / 2) / tan(fovy / 2),  fx = fy (square pixels),
//   cx = (width - 1) / 2,  cy = (height - 1) / 2.
// Depth: MuJoCo's depth buffer value d in [0, 1] becomes metric
//   z = zn zf / (zf - d (zf - zn)),  zn = vis.map.znear * extent, zf = vis.map.zfar * extent
// (DESIGN.md); glReadPixels rows come bottom-up and are flipped. Pixels that
// see nothing (d = 1) are 0 (invalid).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "gift/robot/depth_image.h"
#include "sim/camera/depth_noise.h"
#include "sim/camera/offscreen_view.h"
#include "sim/world/mjcf_model.h"

namespace sim {

struct CameraOptions {
  int width = 640;          // px (Ensenso N35 class sensors deliver about 640 x 512 binned depth)
  int height = 480;         // px
  double fovy_deg = 0.0;    // vertical field of view; 0 = the MJCF camera's fovy
  bool shadows = false;     // shadows only change RGB; off renders faster
};

// An RGB image, height x width x 3 bytes, row-major, row 0 at the top.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

class DepthCamera {
 public:
  // Throws gift::InputError if the model has no camera `camera_name` (naming
  // it and listing the cameras) or the options are out of range.
  DepthCamera(ModelPtr model, const std::string& camera_name, const CameraOptions& options = {});
  ~DepthCamera();
  DepthCamera(const DepthCamera&) = delete;
  DepthCamera& operator=(const DepthCamera&) = delete;

  const gift::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const std::string& camera_name() const { return camera_name_; }
  double fovy_deg() const { return fovy_deg_; }

  // The optical frame in the world for state d (needs mj_kinematics/mj_forward run on d).
  Eigen::Isometry3d X_WC(const mjData& d) const;

  // Exact metric depth (no noise) of state d; X_WC and t_s filled in.
  gift::DepthImage render_depth(const mjData& d);
  // Depth and RGB from one render; either pointer may be null.
  void render(const mjData& d, gift::DepthImage* depth, RgbImage* rgb);

 private:
  ModelPtr model_;
  std::string camera_name_;
  int camera_id_ = -1;
  CameraOptions options_;
  double fovy_deg_ = 0.0;
  gift::CameraIntrinsics intrinsics_;
  double znear_m_ = 0.0, zfar_m_ = 0.0;
  std::unique_ptr<OffscreenView> view_;
  std::vector<float> depth_buffer_;          // height x width, bottom-up
  std::vector<std::uint8_t> rgb_buffer_;     // height x width x 3, bottom-up
};

// A depth sensor: camera + noise model + its own random stream. Frame k of a
// sensor built with seed s is the same in every run (deterministic).
class DepthSensor {
 public:
  DepthSensor(ModelPtr model, const std::string& camera_name, const CameraOptions& camera = {},
              const DepthNoiseOptions& noise = {});
  gift::DepthImage capture(const mjData& d);
  // Starts the random stream again at frame 0 (a new trial), optionally with a new seed.
  void reset(std::uint64_t seed) {
    noise_.seed = seed;
    frame_ = 0;
  }
  void reset() { frame_ = 0; }
  std::uint64_t frames_captured() const { return frame_; }
  DepthCamera& camera() { return camera_; }
  const DepthNoiseOptions& noise() const { return noise_; }

 private:
  DepthCamera camera_;
  DepthNoiseOptions noise_;
  std::uint64_t frame_ = 0;
};

// Median wall time of `repeats` depth renders (after one warm-up), ms: the
// figure `render_depth_ms` of `gift sim bench` and `gift sim render --bench`.
double median_depth_render_ms(DepthCamera& camera, const mjData& d, int repeats = 20);

}  // namespace sim
