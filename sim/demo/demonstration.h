// A recorded kinesthetic demonstration and its file.
//
// File format (readable by gift::read_pose_trajectory, which skips '#'):
//   # gift demonstration
//   # scene: scenes/table.xml            the scene it was recorded in (as given)
//   # rate_hz: 100
//   # source: forward kinematics of site 'tcp'
//   # gripper: 3.600 close               one line per gripper event (t in s)
//   0.00 x y z qw qx qy qz  # width_m 0.0700 held 0 f_W 0.00 0.00 12.30
//   ...
// Pose lines are "t x y z qw qx qy qz" (TCP in world, from forward
// kinematics); the trailing comment gives the pad distance (m) and whether
// an object was held at that sample, and (optional) the environment's force
// on the tool and the held object (N, W: sim/backend/contact_force.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "gift/motion/pose_trajectory.h"
#include "sim/demo/waypoints.h"

namespace sim {

struct GripperEvent {
  double t_s = 0.0;
  GripperAction action = GripperAction::kNone;
};

struct Demonstration {
  std::string scene;                 // scene path as given when recording
  double rate_hz = 100.0;
  std::string source = "forward kinematics of site 'tcp'";
  gift::PoseTrajectory poses;        // TCP X_WG at rate_hz
  std::vector<double> gripper_width_m;  // one per pose
  std::vector<char> object_held;        // one per pose
  std::vector<Eigen::Vector3d> contact_force_W;  // one per pose (N, W) or empty (not measured)
  std::vector<GripperEvent> events;
};

void write_demonstration(std::ostream& out, const Demonstration& demo);
// Throws gift::InputError if the file cannot be written.
void write_demonstration(const std::string& path, const Demonstration& demo);
// Throws gift::InputError naming the file and line on anything malformed
// (poses through gift::read_pose_trajectory's rules; a missing scene line).
Demonstration read_demonstration(const std::string& path);
Demonstration read_demonstration(std::istream& in, const std::string& source_name);

}  // namespace sim
