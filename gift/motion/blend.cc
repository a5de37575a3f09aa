#include "gift/motion/blend.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"
#include "gift/core/screw.h"

namespace gift {
namespace {

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

void check_pose(const DualQuaternion& X, const std::string& name) {
  if (!X.all_finite() || !X.is_unit(1e-6)) {
    throw InputError(name, "is not a finite unit dual quaternion");
  }
}

}  // namespace

PoseTrajectory blend_from_start(const PoseTrajectory& path, const DualQuaternion& X_WG_start,
                                const BlendOptions& options) {
  check_pose_trajectory(path, "path to blend into");
  check_pose(X_WG_start, "start pose");
  if (!(options.duration_s > 0.0) || !std::isfinite(options.duration_s)) {
    throw InputError("blend duration", "must be positive and finite (s)");
  }
  const DualQuaternion D = path.front().X_WG.conjugate() * X_WG_start;
  const double t0 = path.front().t_s;
  PoseTrajectory out(path.size());
  for (size_t i = 0; i < path.size(); ++i) {
    const double w = smoothstep((path[i].t_s - t0) / options.duration_s);
    const DualQuaternion& X_path = path[i].X_WG;
    out[i].t_s = path[i].t_s;
    out[i].X_WG = w >= 1.0 ? X_path : sclerp(X_path * D, X_path, w).normalized();
  }
  return out;
}

PoseTrajectory screw_segment(const DualQuaternion& X_WG_from, const DualQuaternion& X_WG_to,
                             double t0_s, const SpeedLimits& limits, double sample_period_s) {
  check_pose(X_WG_from, "segment start pose");
  check_pose(X_WG_to, "segment end pose");
  check_speed_limits(limits);
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s) || !std::isfinite(t0_s)) {
    throw InputError("segment timing", "start time must be finite, sample period positive");
  }
  // Speed per unit of the screw parameter, sampled finely; the smoothstep's
  // peak rate is 1.5 / duration, so duration = 1.5 * max(speed / limit).
  constexpr int kProbe = 64;
  double per_tau_over_limit = 0.0;
  DualQuaternion previous = X_WG_from;
  for (int k = 1; k <= kProbe; ++k) {
    const DualQuaternion current = sclerp(X_WG_from, X_WG_to, double(k) / kProbe);
    const AxisSpeeds s = segment_axis_speeds(previous, current, 1.0 / kProbe);
    per_tau_over_limit =
        std::max({per_tau_over_limit, s.linear_mps.cwiseQuotient(limits.linear_mps).maxCoeff(),
                  s.angular_radps.cwiseQuotient(limits.angular_radps).maxCoeff()});
    previous = current;
  }
  const double duration = std::max(1.5 * per_tau_over_limit, sample_period_s);
  const int steps = std::max(1, int(std::ceil(duration / sample_period_s)));
  PoseTrajectory out(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    out[k].t_s = t0_s + duration * k / steps;
    out[k].X_WG = sclerp(X_WG_from, X_WG_to, smoothstep(double(k) / steps)).normalized();
  }
  out.front().X_WG = X_WG_from;
  // Sampling can exceed the continuous bound slightly; make it exact.
  return respect_speed_limits(out, limits);
}

}  // namespace gift
