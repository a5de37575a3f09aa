// The truth of a served plain scene on the client (`gift perceive
// --backend`): the client loads its own copy of the scene (the geometry
// only) and copies the served free bodies' configurations into it from
// sim.placed, so the chamfer ground truth (sim/perception/oracle_scan.h) is
// computed client-side from the same model at the server's state.
#pragma once

#include <mujoco/mujoco.h>

#include "gift/remote/remote_robot.h"

namespace sim {

// For every free joint of `m`, qpos := the served body's (matched by body
// name), velocity zeroed, then mj_forward. Throws std::runtime_error when the
// server has no sim extension, or a body is missing on either side (not the
// same scene).
void sync_free_bodies(gift::remote::RemoteRobot& robot, const mjModel* m, mjData* d);

// sim.hold_objects {on}: Status, never throws.
gift::Status remote_hold_objects(gift::remote::RemoteRobot& robot, bool on);

}  // namespace sim
