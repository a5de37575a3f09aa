#include "gift/motion/time_scaling.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"

namespace gift {
namespace {

// Rotation vector (axis * angle, world frame) of q_b q_a*, shortest way.
Eigen::Vector3d world_rotation_vector(const Eigen::Quaterniond& q_a,
                                      const Eigen::Quaterniond& q_b) {
  Eigen::Quaterniond q = q_b * q_a.conjugate();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();  // angle ~ 2 s
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

// Smallest duration of a -> b that keeps every axis within its limit.
double minimum_duration(const DualQuaternion& X_a, const DualQuaternion& X_b,
                        const SpeedLimits& limits) {
  const AxisSpeeds per_second = segment_axis_speeds(X_a, X_b, 1.0);
  return std::max(per_second.linear_mps.cwiseQuotient(limits.linear_mps).maxCoeff(),
                  per_second.angular_radps.cwiseQuotient(limits.angular_radps).maxCoeff());
}

}  // namespace

void check_speed_limits(const SpeedLimits& limits) {
  for (int i = 0; i < 3; ++i) {
    if (!(limits.linear_mps[i] > 0.0) || !std::isfinite(limits.linear_mps[i])) {
      throw InputError("linear speed limit", "must be positive and finite (m/s)");
    }
    if (!(limits.angular_radps[i] > 0.0) || !std::isfinite(limits.angular_radps[i])) {
      throw InputError("angular speed limit", "must be positive and finite (rad/s)");
    }
  }
}

AxisSpeeds segment_axis_speeds(const DualQuaternion& X_a, const DualQuaternion& X_b,
                               double dt_s) {
  AxisSpeeds s;
  s.linear_mps = ((X_b.translation() - X_a.translation()) / dt_s).cwiseAbs();
  s.angular_radps = (world_rotation_vector(X_a.rotation(), X_b.rotation()) / dt_s).cwiseAbs();
  return s;
}

AxisSpeeds peak_axis_speeds(const PoseTrajectory& trajectory) {
  AxisSpeeds peak;
  for (size_t i = 1; i < trajectory.size(); ++i) {
    const AxisSpeeds s = segment_axis_speeds(trajectory[i - 1].X_WG, trajectory[i].X_WG,
                                             trajectory[i].t_s - trajectory[i - 1].t_s);
    peak.linear_mps = peak.linear_mps.cwiseMax(s.linear_mps);
    peak.angular_radps = peak.angular_radps.cwiseMax(s.angular_radps);
  }
  return peak;
}

PoseTrajectory respect_speed_limits(const PoseTrajectory& trajectory, const SpeedLimits& limits,
                                    TimeScaling scaling) {
  check_pose_trajectory(trajectory, "trajectory to time");
  check_speed_limits(limits);
  const size_t n = trajectory.size();
  std::vector<double> dt(n, 0.0);
  double uniform_factor = 1.0;
  for (size_t i = 1; i < n; ++i) {
    const double dt_given = trajectory[i].t_s - trajectory[i - 1].t_s;
    const double dt_min = minimum_duration(trajectory[i - 1].X_WG, trajectory[i].X_WG, limits);
    dt[i] = std::max(dt_given, dt_min);
    uniform_factor = std::max(uniform_factor, dt_min / dt_given);
  }
  PoseTrajectory out = trajectory;
  for (size_t i = 1; i < n; ++i) {
    const double dt_given = trajectory[i].t_s - trajectory[i - 1].t_s;
    const double step = scaling == TimeScaling::kUniform ? dt_given * uniform_factor : dt[i];
    out[i].t_s = out[i - 1].t_s + step;
  }
  return out;
}

}  // namespace gift
