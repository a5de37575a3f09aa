#include "sim/camera/depth_camera.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gift/core/error.h"

namespace sim {
namespace {

std::string camera_list(const mjModel* m) {
  std::string s;
  for (int i = 0; i < m->ncam; ++i) {
    s += (i ? ", " : "") + std::string("'") + mj_id2name(m, mjOBJ_CAMERA, i) + "'";
  }
  return s.empty() ? "none" : s;
}

}  // namespace

DepthCamera::DepthCamera(ModelPtr model, const std::string& camera_name,
                         const CameraOptions& options)
    : model_(std::move(model)), camera_name_(camera_name), options_(options) {
  if (!model_) throw gift::InputError("camera '" + camera_name + "'", "no model given");
  const mjModel* m = model_.get();
  camera_id_ = mj_name2id(m, mjOBJ_CAMERA, camera_name.c_str());
  if (camera_id_ < 0) {
    throw gift::InputError("camera '" + camera_name + "'", "is not in the model",
                           "cameras in the model: " + camera_list(m));
  }
  if (options.width < 1 || options.height < 1 || options.width > 8192 || options.height > 8192) {
    throw gift::InputError("camera resolution", std::to_string(options.width) + " x " +
                                                    std::to_string(options.height) +
                                                    " is out of range (1..8192 px)");
  }
  if (options.fovy_deg < 0 || options.fovy_deg >= 180) {
    throw gift::InputError("camera fovy_deg", "must be in (0, 180), or 0 for the model's fovy");
  }
  fovy_deg_ = options.fovy_deg > 0 ? options.fovy_deg : m->cam_fovy[camera_id_];
  const double fy = 0.5 * options.height / std::tan(0.5 * fovy_deg_ * M_PI / 180.0);
  intrinsics_ = {options.width, options.height, fy, fy, 0.5 * (options.width - 1),
                 0.5 * (options.height - 1)};
  znear_m_ = m->vis.map.znear * m->stat.extent;
  zfar_m_ = m->vis.map.zfar * m->stat.extent;

  // Without multisampling (offscreen_view.h): multisampled depth would blend
  // foreground and background at edges.
  view_ = std::make_unique<OffscreenView>(m, options.width, options.height, options.shadows);
  depth_buffer_.resize(size_t(options.width) * options.height);
}

DepthCamera::~DepthCamera() = default;

Eigen::Isometry3d DepthCamera::X_WC(const mjData& d) const {
  // cam_xmat is row-major with the MuJoCo camera axes as columns; the optical
  // frame flips y and z.
  Eigen::Matrix3d R_Wmj;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_Wmj(r, c) = d.cam_xmat[9 * camera_id_ + 3 * r + c];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_Wmj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  X.translation() = Eigen::Vector3d(d.cam_xpos[3 * camera_id_], d.cam_xpos[3 * camera_id_ + 1],
                                    d.cam_xpos[3 * camera_id_ + 2]);
  return X;
}

void DepthCamera::render(const mjData& d, gift::DepthImage* depth, RgbImage* rgb) {
  const int W = options_.width, H = options_.height;
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = camera_id_;
  // options_.fovy_deg > 0 overrides the model's fovy (the frustum spans +-znear tan(fovy/2)).
  view_->render(model_.get(), d, cam, options_.fovy_deg > 0 ? fovy_deg_ : 0.0, znear_m_);
  if (rgb) rgb_buffer_.resize(size_t(W) * H * 3);
  view_->read(rgb ? rgb_buffer_.data() : nullptr, depth ? depth_buffer_.data() : nullptr);

  if (depth) {
    depth->intrinsics = intrinsics_;
    depth->X_WC = gift::DualQuaternion::from_isometry(X_WC(d));
    depth->t_s = d.time;
    depth->depth_m.resize(size_t(W) * H);
    const double zn = znear_m_, zf = zfar_m_;
    for (int v = 0; v < H; ++v) {
      const float* src = depth_buffer_.data() + size_t(H - 1 - v) * W;  // bottom-up rows
      float* dst = depth->depth_m.data() + size_t(v) * W;
      for (int u = 0; u < W; ++u) {
        const double b = src[u];
        dst[u] = b >= 1.0 ? 0.0f : float(zn * zf / (zf - b * (zf - zn)));
      }
    }
  }
  if (rgb) {
    rgb->width = W;
    rgb->height = H;
    rgb->rgb.resize(size_t(W) * H * 3);
    flip_rgb_rows(rgb_buffer_.data(), W, H, rgb->rgb.data());
  }
}

gift::DepthImage DepthCamera::render_depth(const mjData& d) {
  gift::DepthImage image;
  render(d, &image, nullptr);
  return image;
}

DepthSensor::DepthSensor(ModelPtr model, const std::string& camera_name,
                         const CameraOptions& camera, const DepthNoiseOptions& noise)
    : camera_(std::move(model), camera_name, camera), noise_(noise) {}

gift::DepthImage DepthSensor::capture(const mjData& d) {
  gift::DepthImage image = camera_.render_depth(d);
  apply_depth_noise(image, noise_, frame_++);
  return image;
}

double median_depth_render_ms(DepthCamera& camera, const mjData& d, int repeats) {
  if (repeats < 1) throw gift::InputError("render repeats", "must be at least 1");
  gift::DepthImage image;
  camera.render(d, &image, nullptr);  // warm-up: shader compilation, buffer allocation
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    camera.render(d, &image, nullptr);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

}  // namespace sim
