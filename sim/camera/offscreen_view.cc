#include "sim/camera/offscreen_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/camera/gl_context.h"

namespace sim {

OffscreenView::OffscreenView(const mjModel* m, int width_px, int height_px, bool shadows)
    : width_px_(width_px), height_px_(height_px) {
  OffscreenGlContext::instance().make_current();
  mjModel* sized = mj_copyModel(nullptr, m);
  sized->vis.global.offwidth = std::max(sized->vis.global.offwidth, width_px);
  sized->vis.global.offheight = std::max(sized->vis.global.offheight, height_px);
  sized->vis.quality.offsamples = 0;
  scene_ = std::make_unique<mjvScene>();
  mjv_defaultScene(scene_.get());
  mjv_makeScene(m, scene_.get(), 4000);
  context_ = std::make_unique<mjrContext>();
  mjr_defaultContext(context_.get());
  mjr_makeContext(sized, context_.get(), mjFONTSCALE_100);
  mj_deleteModel(sized);
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());
  if (context_->currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo: the off-screen framebuffer is not available");
  mjv_defaultOption(&vis_option_);
  for (int i = 0; i < mjNGROUP; ++i) vis_option_.sitegroup[i] = 0;  // sites are markers, not surfaces
  scene_->flags[mjRND_SHADOW] = shadows;
  scene_->flags[mjRND_REFLECTION] = 0;
  scene_->flags[mjRND_SKYBOX] = 0;
}

OffscreenView::~OffscreenView() {
  if (context_) {
    OffscreenGlContext::instance().make_current();
    mjr_freeContext(context_.get());
  }
  if (scene_) mjv_freeScene(scene_.get());
}

void OffscreenView::bind() {
  OffscreenGlContext::instance().make_current();
  // Every view has its own framebuffer object in the one GL context: bind ours.
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());
}

void OffscreenView::render(const mjModel* m, const mjData& d, const mjvCamera& camera, double fovy_deg,
                           double znear_m) {
  bind();
  mjvCamera cam = camera;
  // mjv_updateScene only reads the state (its mjData* is non-const for
  // perturbation bookkeeping we do not use).
  mjv_updateScene(m, const_cast<mjData*>(&d), &vis_option_, nullptr, &cam, mjCAT_ALL, scene_.get());
  if (fovy_deg > 0) {
    const double znear = znear_m > 0 ? znear_m : scene_->camera[0].frustum_near;
    const float half = float(znear * std::tan(0.5 * fovy_deg * M_PI / 180.0));
    for (int e = 0; e < 2; ++e) {
      scene_->camera[e].frustum_bottom = -half;
      scene_->camera[e].frustum_top = half;
    }
  }
  const mjrRect viewport = {0, 0, width_px_, height_px_};
  mjr_render(viewport, scene_.get(), context_.get());
}

void OffscreenView::read(std::uint8_t* rgb, float* depth) {
  bind();
  const mjrRect viewport = {0, 0, width_px_, height_px_};
  mjr_readPixels(rgb, depth, viewport, context_.get());
}

void flip_rgb_rows(const std::uint8_t* src, int width_px, int height_px, std::uint8_t* dst) {
  const size_t row = size_t(width_px) * 3;
  for (int v = 0; v < height_px; ++v) std::copy_n(src + size_t(height_px - 1 - v) * row, row, dst + size_t(v) * row);
}

}  // namespace sim
