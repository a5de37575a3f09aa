// A point-to-point TCP motion on any RobotInterface: ScLERP from the current
// pose to a goal, with a smooth (quintic) time scaling.
#pragma once

#include "gift/robot/robot_interface.h"

namespace gift {

// Poses of the motion, sampled at `rate_hz`; s(t) = 10 u^3 - 15 u^4 + 6 u^5,
// u = t / duration_s, so the motion starts and ends at rest.
PoseTrajectory screw_motion(const DualQuaternion& X_WG_start, const DualQuaternion& X_WG_goal,
                            double duration_s, double rate_hz = 100.0);

// Reads the current pose and follows screw_motion to the goal.
Status move_to_pose(RobotInterface& robot, const DualQuaternion& X_WG_goal, double duration_s,
                    TrackingReport* report = nullptr);

}  // namespace gift
