// Scenes for a scenario: the skill's base scene plus generated category
// objects (gift/objects) placed at rest on the table.
//
// The XML is the base scene's text with its includes inlined, mesh paths made
// absolute, the objects' assets and bodies added and a keyframe "home"
// (arm at home, jaws open, objects at their resting poses) replacing the
// base scene's: it loads from any directory (write_built_scene) and the
// kinesthetic teacher (sim/demo/kinesthetic_teacher.h) can record in it.
//
// Objects: body <name> with freejoint <name>_free and the mesh geom
// <name>_geom (object_mjcf). MuJoCo collides meshes as their convex hulls.
// A lying body of revolution (RestPose::kLying) collides as capsules
// <name>_capsule_<k> inscribed in its hull instead (revolution_capsules,
// object_rest.h; the mesh stays visual and carries the mass), and the
// scene is stepped 1 s (arm held) so that the keyframe has it settled.
// Button boxes get an articulated button instead of the mesh's bump: the
// mesh geom is visual only (contype = conaffinity = 0, still rendered, so
// the camera sees the generated shape), collision comes from the convex
// hull of the mesh without the button (geom <name>_hull) and a child body
// <name>_button (cylinder geom <name>_button_cap of the button's radius,
// its top where the mesh's button top is) on slide joint
// <name>_button_joint along z_O: range [-travel, 0] (0 = up at the top
// stop), stiffness 300 N/m, springref +3 mm (preload), damping 2 N s/m.
// Switching point: pressed when the joint <= -JudgeParams::switch_travel_m
// (6 mm by default, about 2.7 N of spring force).
//
// Placement (test scenes): per object, uniform (x, y, yaw) from the
// scenario's PlacementRange (mt19937_64 seeded with the trial seed),
// rejected if its footprint (the mesh's xy convex hull, turned by the yaw,
// plus 2 cm clearance) overlaps another placed object or a keep-out
// rectangle, or leaves the reachable workspace (0.35 m <= |p_xy| <= 0.75 m,
// on the table). The resting height is the mesh's lowest point in the
// rest orientation (RestPose): the object's lowest vertex touches z = 0.
#pragma once

#include <string>
#include <vector>

#include "gift/core/dual_quaternion.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/world/mjcf_model.h"

namespace sim {

struct PlacedObject {
  std::string name, category;        // "blocks_03", "blocks"
  int body_id = -1;                  // in BuiltScene::model
  DualQuaternion X_WO;               // resting pose (object frame O: bottom centre)
  bool is_target = false;            // the demo / test object (not a distractor)
  // Button boxes only (else -1 / ""):
  int button_joint_id = -1;
  std::string button_joint;          // "<name>_button_joint"
  double button_top_z_O = 0.0;       // m, top of the button cap in O when up
  double button_radius_m = 0.0;
};

struct BuiltScene {
  ModelPtr model;
  std::string xml;                   // loadable from anywhere (absolute paths)
  std::vector<PlacedObject> objects; // the demo / test object first, then distractors
  unsigned seed = 0;                 // placement seed (test scenes)
  const PlacedObject& target() const { return objects.front(); }
};

// The demonstration scene: spec.demo_scene with spec.demo_object at
// (demo_xy, demo_yaw) at rest. Throws gift::InputError for a missing object
// file (hint: gift objects generate) or a base scene that does not load.
BuiltScene build_demo_scene(const ScenarioSpec& spec, const std::string& objects_dir);

// A test scene: object_name plus the scenario's distractors, placed from
// `seed` (same seed -> same scene), non-overlapping, reachable, at rest.
// Throws gift::InputError when no placement is found (the range is too
// small for the objects).
BuiltScene build_test_scene(const ScenarioSpec& spec, const std::string& object_name,
                            unsigned seed, const std::string& objects_dir);

// Writes BuiltScene::xml to `path` (e.g. for sim::teach, which takes a file).
void write_built_scene(const BuiltScene& scene, const std::string& path);

// The category of a generated object from its name ("blocks_03" -> "blocks").
std::string category_of_object(const std::string& object_name);

}  // namespace sim
