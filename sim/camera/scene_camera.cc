#include "sim/camera/scene_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gift/core/error.h"
#include "sim/camera/gl_context.h"

namespace sim {

SceneCamera::SceneCamera(ModelPtr model, const SceneCameraOptions& options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw gift::InputError("scene camera", "no model given");
  const auto in = [](int v) { return v >= 16 && v <= 4096; };
  if (!in(options.width_px) || !in(options.height_px))
    throw gift::InputError("scene camera size", std::to_string(options.width_px) + " x " +
                                                    std::to_string(options.height_px) + " px is out of range",
                           "16..4096 px each");
  if (!(options.distance_m > 0) || !std::isfinite(options.distance_m))
    throw gift::InputError("scene camera distance_m", "must be > 0");
  if (!(options.fovy_deg > 0 && options.fovy_deg < 180))
    throw gift::InputError("scene camera fovy_deg", "must be in (0, 180)");
  if (!options.lookat_W.allFinite() || !std::isfinite(options.azimuth_deg) || !std::isfinite(options.elevation_deg))
    throw gift::InputError("scene camera pose", "must be finite");

  OffscreenGlContext::instance().make_current();
  // As DepthCamera: the off-screen buffer is sized from the model at context
  // creation, so build the context from a copy whose buffer fits. No
  // multisampling: in software (OSMesa) 4x samples cost 1.5x the frame
  // (measured on a D4 trial: 28 -> 15 ms a frame at 320 x 240, load ~7).
  mjModel* sized = mj_copyModel(nullptr, model_.get());
  sized->vis.global.offwidth = std::max(sized->vis.global.offwidth, options.width_px);
  sized->vis.global.offheight = std::max(sized->vis.global.offheight, options.height_px);
  sized->vis.quality.offsamples = 0;
  scene_ = std::make_unique<mjvScene>();
  mjv_defaultScene(scene_.get());
  mjv_makeScene(model_.get(), scene_.get(), 4000);
  context_ = std::make_unique<mjrContext>();
  mjr_defaultContext(context_.get());
  mjr_makeContext(sized, context_.get(), mjFONTSCALE_100);
  mj_deleteModel(sized);
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());
  if (context_->currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo: the off-screen framebuffer is not available");
  mjv_defaultOption(&vis_option_);
  for (int i = 0; i < mjNGROUP; ++i) vis_option_.sitegroup[i] = 0;  // sites are markers, not surfaces
  scene_->flags[mjRND_SHADOW] = options.shadows;
  scene_->flags[mjRND_REFLECTION] = 0;
  scene_->flags[mjRND_SKYBOX] = 0;
  buffer_.resize(size_t(options.width_px) * options.height_px * 3);
}

SceneCamera::~SceneCamera() {
  if (context_) {
    OffscreenGlContext::instance().make_current();
    mjr_freeContext(context_.get());
  }
  if (scene_) mjv_freeScene(scene_.get());
}

Image SceneCamera::render(const mjData& d) {
  OffscreenGlContext::instance().make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());  // one GL context, one FBO per camera: bind ours
  const mjModel* m = model_.get();
  const int W = options_.width_px, H = options_.height_px;
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = options_.lookat_W[i];
  cam.distance = options_.distance_m;
  cam.azimuth = options_.azimuth_deg;
  cam.elevation = options_.elevation_deg;
  // mjv_updateScene only reads the state (its mjData* is non-const for
  // perturbation bookkeeping we do not use).
  mjv_updateScene(m, const_cast<mjData*>(&d), &vis_option_, nullptr, &cam, mjCAT_ALL, scene_.get());
  // The free camera's frustum comes from the model's vis.global.fovy: set ours
  // (the frustum spans +-znear tan(fovy/2) vertically).
  const float half = float(scene_->camera[0].frustum_near * std::tan(0.5 * options_.fovy_deg * M_PI / 180.0));
  for (int e = 0; e < 2; ++e) {
    scene_->camera[e].frustum_bottom = -half;
    scene_->camera[e].frustum_top = half;
  }
  const mjrRect viewport = {0, 0, W, H};
  mjr_render(viewport, scene_.get(), context_.get());
  mjr_readPixels(buffer_.data(), nullptr, viewport, context_.get());
  Image out;
  out.width = W;
  out.height = H;
  out.rgb.resize(buffer_.size());
  for (int v = 0; v < H; ++v)  // glReadPixels rows come bottom-up
    std::copy_n(buffer_.data() + size_t(H - 1 - v) * W * 3, size_t(W) * 3, out.rgb.data() + size_t(v) * W * 3);
  return out;
}

}  // namespace sim
