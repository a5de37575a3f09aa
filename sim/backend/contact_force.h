// The force the environment exerts on the robot's tool and what it holds,
// as a wrist force/torque sensor would measure it (after compensating the
// tool's weight): the sum over MuJoCo contacts between a "tool" geom (a
// robot body, or `held_body`) and any other geom of the contact force on the
// tool side (normal + friction, from mj_contactForce, in W). Contacts
// between two tool geoms (pad on the held object) are internal and left out.
// Valid after mj_step1/mj_forward (the last step's constraint forces).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace sim {

// robot_body: one flag per body (non-zero: the robot's); held_body: -1 = none. N, W.
Eigen::Vector3d environment_force_W(const mjModel* m, const mjData* d, const std::vector<char>& robot_body,
                                    int held_body);

}  // namespace sim
