// Waypoints of the simulated teaching hand, and their text file.
//
// File format, one waypoint a line:
//   t x y z qw qx qy qz [gripper open|close]
// t in seconds (> 0, strictly increasing), the hand (= TCP) pose in the
// world frame (metres, unit quaternion w first, Hamilton). The hand starts
// at the robot's TCP pose at t = 0 (the scene's home) and moves between
// waypoints along the ScLERP screw, with a smooth step in time (at rest at
// every waypoint). An optional
// "gripper open" or "gripper close" issues that command when the hand
// reaches the waypoint (the hand does not wait: repeat the pose at a later
// time to pause while the fingers move). '#' starts a comment.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "gift/core/dual_quaternion.h"

namespace sim {

enum class GripperAction { kNone, kOpen, kClose };

struct Waypoint {
  double t_s = 0.0;
  gift::DualQuaternion X_WG;
  GripperAction gripper = GripperAction::kNone;
};

// Throws gift::InputError naming the file and line on a malformed line, a
// bad pose, a time that is not > 0 or does not increase, or an empty file.
std::vector<Waypoint> read_waypoints(const std::string& path);
std::vector<Waypoint> read_waypoints(std::istream& in, const std::string& source_name);

const char* to_string(GripperAction a);  // "none", "open", "close"

}  // namespace sim
