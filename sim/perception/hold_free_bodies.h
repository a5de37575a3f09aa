// Holding a scene still while the wrist camera scans it.
//
// Perception measures a static scene, but MuJoCo 2.2.2 gives a flat mesh
// bottom on the table box a single contact point, so light flat objects rock
// and sink millimetres over a scan's seconds of arm motion. During a scan the
// free bodies are pinned where they are.
#pragma once

#include "sim/backend/mujoco_robot.h"

namespace sim {

// The hook: every free joint of `robot`'s model kept at its qpos of now,
// velocity zeroed (for composing with other pre-step hooks, as the robot
// server does).
MujocoRobot::StepHook free_body_hold(const MujocoRobot& robot);

// Installs free_body_hold(robot) as the pre-step hook of `robot` (replacing
// any pre-step hook). Release with robot.set_pre_step(nullptr).
void hold_free_bodies(MujocoRobot& robot);

}  // namespace sim
