// A category object as the camera would give it: the object alone on the
// bench table, scanned by the wrist camera through the simulated robot and
// meshed by the perception pipeline, returned in its own object frame O so
// that it can replace the clean mesh (e.g. Table I on reconstructed meshes).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/objects/generated_object.h"
#include "gift/perception/scene_scan.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/world/mjcf_model.h"

namespace sim {

struct ObjectReconstructionOptions {
  // Where the object's bottom centre stands on the table (m, world; z = 0
  // is the table top), turned yaw_rad about z.
  Eigen::Vector2d position_W{0.55, 0.0};
  double yaw_rad = 0.0;
  gift::ScanOptions scan;          // views (look-at set to the object), perception
  MujocoRobotOptions robot;        // camera size, depth noise (on by default), seed
  // The directory with models/ and scenes/ (the scene is composed under
  // <source_dir>/scenes so its includes resolve); "" = this build's source tree.
  std::string source_dir;
};

struct ObjectReconstruction {
  gift::TriangleMesh mesh_O;       // the reconstructed mesh in the object frame (empty if none)
  gift::SceneScan scan;            // the whole scan (world frame), warnings included
  bool ok() const { return mesh_O.num_faces() > 0; }
};

// The bench (robot + table, scenes/table_world.xml) with this object alone,
// its bottom centre at position_W on the table turned yaw_rad about z, at
// rest in the `home` keyframe. source_dir: as in the options ("" = this
// build's source tree); model_name names the model and its scene path.
// Throws InputError for a source tree without the scenes, or a model MuJoCo
// refuses (the object's STL is written to a temporary directory, removed).
ModelPtr single_object_scene(const gift::GeneratedObject& object, const Eigen::Vector2d& position_W, double yaw_rad,
                             const std::string& source_dir, const std::string& model_name);

// Composes robot + table + this object (its STL written to a temporary
// directory), scans it, and maps the detected object nearest to the
// placement back into O with the known placement pose. Not ok (empty mesh,
// warnings say why) when nothing was detected; never throws on a failed
// scan, only on bad options (InputError).
ObjectReconstruction reconstruct_from_renders(const gift::GeneratedObject& object,
                                              const ObjectReconstructionOptions& options = {});

}  // namespace sim
