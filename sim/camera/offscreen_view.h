// The MuJoCo rendering state of one off-screen view, shared by DepthCamera
// and SceneCamera: its abstract scene (mjvScene), its own framebuffer object
// in the process's one GL context (mjrContext in gl_context.h's OSMesa
// context) and the visual options of every camera here (no site markers, no
// reflections, no skybox; shadows optional, they only change RGB).
//
// MuJoCo sizes the off-screen buffer from the model at context creation: the
// context is built from a copy of the model whose vis.global.offwidth/height
// fit the view, without multisampling (multisampled depth would blend
// foreground and background at edges; in software 4x samples also cost 1.5x
// the frame, measured on a D4 trial: 28 -> 15 ms a frame at 320 x 240).
#pragma once

#include <cstdint>
#include <memory>

#include <mujoco/mujoco.h>

namespace sim {

class OffscreenView {
 public:
  // A view of at most width_px x height_px of model m (read, not kept).
  // Throws std::runtime_error when the off-screen framebuffer is not available.
  OffscreenView(const mjModel* m, int width_px, int height_px, bool shadows);
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  // Renders state d of model m seen by camera `camera` into the framebuffer
  // (width_px x height_px from the bottom left). fovy_deg > 0 overrides the
  // vertical field of view: the frustum spans +-znear tan(fovy/2), znear_m
  // the near plane (m; 0: the frustum_near MuJoCo gave the scene's camera);
  // fovy_deg 0 keeps the model's. Reads d only.
  void render(const mjModel* m, const mjData& d, const mjvCamera& camera, double fovy_deg,
              double znear_m = 0.0);

  // Reads the last render back: rgb (height x width x 3 bytes) and/or depth
  // (height x width, MuJoCo's [0, 1] buffer values), rows bottom-up as GL
  // gives them; either may be null.
  void read(std::uint8_t* rgb, float* depth);

 private:
  void bind();  // the GL context current on this thread, our framebuffer bound

  int width_px_ = 0, height_px_ = 0;
  std::unique_ptr<mjvScene> scene_;
  std::unique_ptr<mjrContext> context_;
  mjvOption vis_option_;
};

// Copies an RGB image (height x width x 3) whose rows are bottom-up (glReadPixels)
// into top-down rows: dst row v = src row height - 1 - v.
void flip_rgb_rows(const std::uint8_t* src, int width_px, int height_px, std::uint8_t* dst);

}  // namespace sim
