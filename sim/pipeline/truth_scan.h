// The oracle "scan": the true geometry of the placed objects from the
// simulator (generated meshes at their current MuJoCo body poses), as the
// pipeline's SceneObjects. An ablation of the perception (`--perception
// oracle`), never the default.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "gift/pipeline/scene_objects.h"
#include "sim/scenario/scene_builder.h"

namespace sim {

// Every object of `scene` (target first, then distractors), mesh_W = the
// generated mesh (read from objects_dir) at the body's pose in `d`;
// points_W / normals_W = its vertices and vertex normals; X_WO = the body
// pose; label = the object name. Table plane z = 0. Throws
// gift::InputError if an object's files are missing.
gift::SceneObjects truth_scan(const BuiltScene& scene, const mjData* d, const std::string& objects_dir);

}  // namespace sim
