// The result of every control-loop call of the robot interface.
//
// Control-loop calls never throw (ros2_control): they return a Status whose
// code says what happened and whose reason says why, in words a person can
// act on ("joint 4 at its limit 2.094 rad", "MuJoCo warning: bad qacc").
#pragma once

#include <string>

namespace gift {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // the command itself is bad (NaN, wrong size, times not increasing)
  kNotReady,         // not started, stopped, or a capability not available yet
  kUnreachable,      // the goal pose is outside the workspace (the error stays large)
  kJointLimit,       // a joint limit stops the motion, or a joint target is beyond one
  kCollision,        // the arm touches something it must not
  kTimeout,          // did not converge in the allowed time
  kDiverged,         // the simulation or the controller blew up (NaN, solver warning)
  kGraspFailed,      // the gripper closed but holds nothing
  kFailed,           // any other failure (hardware fault, lost connection)
};

// "ok", "invalid_argument", "not_ready", "unreachable", "joint_limit",
// "collision", "timeout", "diverged", "grasp_failed", "failed".
const char* to_string(StatusCode code);

struct Status {
  StatusCode code = StatusCode::kOk;
  std::string reason;  // empty when ok

  bool ok() const { return code == StatusCode::kOk; }
  // "ok" or "<code>: <reason>".
  std::string message() const;

  static Status Ok() { return {}; }
  static Status Error(StatusCode code, std::string reason) { return {code, std::move(reason)}; }
};

}  // namespace gift
