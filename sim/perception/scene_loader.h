// Scenes whose objects are the generated category meshes (scenes/README.md).
//
// Such a scene names each object's mesh relative to the objects directory
// (`file="bottles/bottles_03.stl"`) and points MuJoCo there with one
//   <compiler meshdir="../build/objects"/>
// (the default build directory, so plain MuJoCo tools load the scene after
// `cmake -B build`). load_scene() substitutes another objects directory for
// that meshdir before loading; the text is loaded under the scene's own path
// so its <include>s resolve as usual (MuJoCo 2.2.2 resolves them relative to
// the main file).
#pragma once

#include <memory>
#include <string>

#include "gift/robot/urdf_kinematics.h"

#include "sim/world/mjcf_model.h"

namespace sim {

// Where the build wrote the generated objects (GIFT_OBJECTS_DIR of the
// program that calls it), "" if not known.
std::string default_objects_dir();

// Replaces the value of the first <compiler meshdir="..."> of `xml` with
// objects_dir. Returns xml unchanged if objects_dir is empty; throws
// gift::InputError naming `name` if a non-empty objects_dir is given and
// the scene has no <compiler meshdir> to replace.
std::string substitute_objects_dir(const std::string& xml, const std::string& objects_dir,
                                   const std::string& name);

// Loads the scene with its objects taken from objects_dir ("" = as written).
// Throws gift::InputError (with MuJoCo's text) when the scene or a mesh is
// missing; when objects_dir lacks a mesh the hint says how to generate it.
ModelPtr load_scene(const std::string& path, const std::string& objects_dir);

// The bench arm's kinematics for planning without MuJoCo (scan_scene's view
// rolls by IK): models/iiwa14_pg70.urdf beside the scene's directory
// (<scene dir>/../models, as for imitation), chain iiwa_link0 -> pg70_tcp,
// whose base is the world origin in every bench scene. Null when that file
// does not exist (a scene elsewhere: the caller goes without IK).
std::shared_ptr<const gift::UrdfKinematics> bench_arm_kinematics(const std::string& scene_path);

}  // namespace sim
