#include "gift/robot/status.h"

namespace gift {

const char* to_string(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kInvalidArgument: return "invalid_argument";
    case StatusCode::kNotReady: return "not_ready";
    case StatusCode::kUnreachable: return "unreachable";
    case StatusCode::kJointLimit: return "joint_limit";
    case StatusCode::kCollision: return "collision";
    case StatusCode::kTimeout: return "timeout";
    case StatusCode::kDiverged: return "diverged";
    case StatusCode::kGraspFailed: return "grasp_failed";
    case StatusCode::kFailed: return "failed";
  }
  return "unknown";
}

std::string Status::message() const {
  if (ok()) return "ok";
  return std::string(to_string(code)) + ": " + reason;
}

}  // namespace gift
