// Timed end-effector poses, and their text file format.
//
// File format (demonstrations, rebuilt paths): one pose a line,
//   t x y z qw qx qy qz
// t in seconds, strictly increasing; position in metres; unit quaternion,
// Hamilton, world frame. '#' starts a comment (to the end of the line);
// blank lines are ignored.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "gift/core/dual_quaternion.h"

namespace gift {

struct TimedPose {
  double t_s = 0.0;
  DualQuaternion X_WG;  // end-effector (gripper) G in world W
};

using PoseTrajectory = std::vector<TimedPose>;

// Reads the file format above. Throws InputError naming the file and line
// for a missing file, a malformed line, a bad pose, times that do not
// strictly increase, or a file with no pose.
PoseTrajectory read_pose_trajectory(const std::string& path);
// Same, from a stream; source_name is used in errors.
PoseTrajectory read_pose_trajectory(std::istream& in, const std::string& source_name);

void write_pose_trajectory(std::ostream& out, const PoseTrajectory& trajectory);
// Writes to a file; throws InputError if it cannot be written.
void write_pose_trajectory(const std::string& path, const PoseTrajectory& trajectory);

// Throws InputError (naming `name`) unless the trajectory is non-empty, its
// times are finite and strictly increasing and its poses finite unit dual
// quaternions (within 1e-6).
void check_pose_trajectory(const PoseTrajectory& trajectory, const std::string& name);

}  // namespace gift
