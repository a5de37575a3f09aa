// Scanning a bench scene for the pipeline: the wrist camera (perception,
// gift/perception/scene_scan.h) or, as an ablation, the simulator's truth.
#pragma once

#include <string>

#include "gift/pipeline/scene_objects.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/scenario/scene_builder.h"

namespace sim {

// perception: "camera" (the robot moves the wrist camera over its views and
// returns to where it was) or "oracle" (truth_scan, no motion). Throws
// gift::InputError for an unknown mode; a failed scan comes back with no
// objects and the reason in warnings.
gift::SceneObjects scan_for_pipeline(MujocoRobot& robot, const BuiltScene& scene,
                                     const std::string& perception, const std::string& objects_dir);

// The placed object nearest (centroid distance) to a scanned one: how the
// bench names what the pipeline selected ("" when the scene has none).
std::string nearest_placed_object(const BuiltScene& scene, const mjData* d, const gift::SceneObject& object);

}  // namespace sim
