#include "sim/demo/replay.h"

#include <algorithm>
#include <cstdio>

namespace sim {

ReplayResult replay(gift::RobotInterface& robot, const Demonstration& demo, const ReplayOptions& options) {
  ReplayResult result;
  if (demo.poses.size() < 2) {
    result.status = gift::Status::Error(gift::StatusCode::kInvalidArgument, "demonstration has fewer than 2 poses");
    return result;
  }
  double sum_p = 0.0, sum_r = 0.0;
  auto follow = [&](size_t a, size_t b) {
    if (b <= a) return gift::Status::Ok();
    gift::PoseTrajectory piece(demo.poses.begin() + long(a), demo.poses.begin() + long(b) + 1);
    gift::TrackingReport r;
    const gift::Status s = robot.follow_pose_trajectory(piece, &r);
    ++result.segments;
    gift::TrackingReport& t = result.tracking;
    t.max_position_error_m = std::max(t.max_position_error_m, r.max_position_error_m);
    t.max_rotation_error_rad = std::max(t.max_rotation_error_rad, r.max_rotation_error_rad);
    sum_p += r.mean_position_error_m * r.samples;
    sum_r += r.mean_rotation_error_rad * r.samples;
    t.samples += r.samples;
    t.duration_s += r.duration_s;
    t.final_position_error_m = r.final_position_error_m;
    t.final_rotation_error_rad = r.final_rotation_error_rad;
    return s;
  };
  size_t start = 0;
  std::vector<GripperEvent> events = demo.events;
  std::stable_sort(events.begin(), events.end(),
                   [](const GripperEvent& a, const GripperEvent& b) { return a.t_s < b.t_s; });
  for (const GripperEvent& e : events) {
    // The sample at (or just after) the event.
    size_t k = start;
    while (k + 1 < demo.poses.size() && demo.poses[k].t_s < e.t_s - 1e-9) ++k;
    result.status = follow(start, k);
    if (!result.status.ok()) break;
    start = k;
    if (e.action == GripperAction::kClose) {
      const gift::Status g = robot.grasp(options.grasp_force_n);
      if (g.code == gift::StatusCode::kGraspFailed) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "close at %.2f s: ", e.t_s);
        result.notes.push_back(buf + g.reason);
      } else if (!g.ok()) {
        result.status = g;
        break;
      }
    } else if (e.action == GripperAction::kOpen) {
      result.status = robot.move_gripper(options.open_width_m);
      if (!result.status.ok()) break;
    }
  }
  if (result.status.ok()) result.status = follow(start, demo.poses.size() - 1);
  if (result.tracking.samples > 0) {
    result.tracking.mean_position_error_m = sum_p / result.tracking.samples;
    result.tracking.mean_rotation_error_rad = sum_r / result.tracking.samples;
  }
  return result;
}

}  // namespace sim
