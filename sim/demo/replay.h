// Replays a recorded demonstration through the backend's tracking: the
// TCP follows the recorded poses (gift::RobotInterface only) and the
// gripper events are executed where they happened (the motion pauses while
// the fingers move). The tracking error is what `gift sim replay` reports.
#pragma once

#include <string>
#include <vector>

#include "gift/robot/robot_interface.h"
#include "sim/demo/demonstration.h"

namespace sim {

struct ReplayOptions {
  double grasp_force_n = 40.0;  // per finger, on a close event
  double open_width_m = 0.07;   // pad distance on an open event
};

struct ReplayResult {
  gift::Status status;
  gift::TrackingReport tracking;      // over the whole replay
  int segments = 0;                   // motions between gripper events
  std::vector<std::string> notes;     // e.g. a close that held nothing
};

// The robot must be started in the demonstration's scene (its home is the
// demonstration's first pose).
ReplayResult replay(gift::RobotInterface& robot, const Demonstration& demo,
                    const ReplayOptions& options = {});

}  // namespace sim
