// An off-screen RGB view of a MuJoCo scene from a free camera placed in the
// world (not one of the model's cameras): the fixed "scene camera" of the
// execution videos (sim/scenario/trial_artifacts.h). Same GL context as the
// depth cameras (gl_context.h), its own off-screen framebuffer (offscreen_view.h).
//
// Camera (MuJoCo's free camera, world frame W, z up): it looks along
//   f = (cos el cos az, cos el sin az, sin el)
// and sits at lookat_W - distance_m f; el < 0 looks down. The defaults frame
// the bench's table and the robot from the front right (the robot base is
// at the origin, the workspace centre at (0.55, 0, 0.04), scenes/README.md).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/camera/offscreen_view.h"
#include "sim/viz/image.h"
#include "sim/world/mjcf_model.h"

namespace sim {

struct SceneCameraOptions {
  int width_px = 320, height_px = 240;
  Eigen::Vector3d lookat_W{0.5, 0.0, 0.3};  // m
  double distance_m = 1.65;
  double azimuth_deg = 145.0;    // viewing direction about z, from +x (145: from the front right)
  double elevation_deg = -25.0;  // viewing direction above the horizontal (negative: from above)
  double fovy_deg = 45.0;        // vertical field of view
  bool shadows = false;          // on: 3.5x the frame time in software (97 vs 28 ms, measured)
};

class SceneCamera {
 public:
  // Throws gift::InputError for a size outside 16..4096 px, a non-positive
  // distance or fovy outside (0, 180), a non-finite look-at point.
  SceneCamera(ModelPtr model, const SceneCameraOptions& options = {});
  ~SceneCamera();
  SceneCamera(const SceneCamera&) = delete;
  SceneCamera& operator=(const SceneCamera&) = delete;

  // The scene in state d (its kinematics current: after mj_step1/mj_forward).
  // Reads d only.
  Image render(const mjData& d);
  const SceneCameraOptions& options() const { return options_; }

 private:
  ModelPtr model_;
  SceneCameraOptions options_;
  std::unique_ptr<OffscreenView> view_;
  std::vector<unsigned char> buffer_;  // height x width x 3, bottom-up
};

}  // namespace sim
