// Test helpers: the bench arm (models/iiwa14_pg70.urdf, chain iiwa_link0 ->
// pg70_tcp) and its home joint configuration (the scenes' "home" keyframe).
#pragma once

#include <string>

#include <Eigen/Core>

#include "gift/robot/urdf_kinematics.h"

namespace gift::testing {

inline UrdfKinematics bench_arm() {
  return UrdfKinematics::from_file(std::string(GIFT_SOURCE_DIR) + "/models/iiwa14_pg70.urdf", "iiwa_link0",
                                   "pg70_tcp");
}

inline Eigen::VectorXd bench_home_q() {  // rad, 7 joints
  Eigen::VectorXd q(7);
  q << 0.0, 0.3718, 0.0, -1.3124, 0.0, 1.4574, 0.0;
  return q;
}

}  // namespace gift::testing
