#include "sim/camera/scene_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gift/core/error.h"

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

  view_ = std::make_unique<OffscreenView>(model_.get(), options.width_px, options.height_px, options.shadows);
  buffer_.resize(size_t(options.width_px) * options.height_px * 3);
}

SceneCamera::~SceneCamera() = default;

Image SceneCamera::render(const mjData& d) {
  const int W = options_.width_px, H = options_.height_px;
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = options_.lookat_W[i];
  cam.distance = options_.distance_m;
  cam.azimuth = options_.azimuth_deg;
  cam.elevation = options_.elevation_deg;
  // The free camera's frustum comes from the model's vis.global.fovy: set ours.
  view_->render(model_.get(), d, cam, options_.fovy_deg);
  view_->read(buffer_.data(), nullptr);
  Image out;
  out.width = W;
  out.height = H;
  out.rgb.resize(buffer_.size());
  flip_rgb_rows(buffer_.data(), W, H, out.rgb.data());
  return out;
}

}  // namespace sim
