// A skill scenario (scenarios/*.yaml): which skill, the demonstration scene,
// object and hand path, the test objects and distractors, how test scenes are
// randomised, the budgets of the stages and the judge's parameters.
//
// YAML layout (every key but `skill`, `demo` and `hand_path` optional;
// unknown keys, wrong types and missing files are errors naming "file:line"):
//   skill: D1                         # D1 | D2 | D3 | D4
//   demo:
//     scene: ../scenes/skill_wiping.xml   # relative to the YAML file
//     object: blocks_demo             # generated object name (<build>/objects)
//     xy: [0.45, 0.15]                # m, where the object stands (world)
//     yaw_deg: 0                      # about z_W
//   rest: upright                     # upright | lying (markers lie on their side)
//   hand_path:                        # the demonstrator's hand = TCP, world frame
//     - {t: 2.0, pose: "x y z qw qx qy qz"}
//     - {t: 3.0, pose: "...", gripper: close}    # open | close (sim/demo/waypoints.h)
//   test_objects: [blocks_01, blocks_03, blocks_05]
//   distractors: [cups_01, cans_02]   # placed in every test scene
//   placement: {x: [0.40, 0.62], y: [0.05, 0.28], yaw_deg: [-30, 30]}
//   keep_out:                         # rectangles no placed object may overlap
//     - [x_min, y_min, x_max, y_max]
//   sensor_noise: true
//   trials: 5                         # per test object
//   seed: 1
//   budgets_s: {scan: 120, map: 120, grasp: 60, plan: 60, execute: 120, total: 600}
//   judge: {...}                      # see JudgeParams
// Poses in YAML are "x y z qw qx qy qz" (gift/core/pose_text.h): metres,
// unit quaternion w first.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "sim/demo/waypoints.h"

namespace sim {

using gift::DualQuaternion;

// Randomisation of a placed object: position of its origin (bottom centre)
// uniform in [xy_min, xy_max] (m, world) and yaw about z_W uniform in
// [yaw_min, yaw_max] (rad).
struct PlacementRange {
  Eigen::Vector2d xy_min_m{0.40, -0.20};
  Eigen::Vector2d xy_max_m{0.65, 0.20};
  double yaw_min_rad = -0.5;
  double yaw_max_rad = 0.5;
};

// Axis-aligned rectangle on the table (m, world): x_min, y_min, x_max, y_max.
struct TableRect {
  Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
};

// How an object rests on the table. Upright: O's z axis up (the generated
// frame: bottom face on the table). Lying: a body of revolution on its side,
// axis (z_O) horizontal along +x_W at yaw 0 (tip towards +x_W), tilted as
// its profile's convex hull and centre of mass dictate.
enum class RestPose { kUpright, kLying };

// Wall-clock budgets per stage (s). The runner records a trial exceeding
// one as a timeout.
struct StageBudgets {
  double scan_s = 120.0;
  double map_s = 120.0;
  double grasp_s = 60.0;
  double plan_s = 60.0;
  double execute_s = 180.0;
  double total_s = 600.0;
};

// Judge parameters (skill_judge.h). Lengths m, angles rad (YAML *_deg keys
// are converted).
struct JudgeParams {
  // D1 wiping: the marked area (centre, full size, world), grid cell (m),
  // the fraction to cover.
  Eigen::Vector2d area_centre_m{0.55, -0.10};
  Eigen::Vector2d area_size_m{0.12, 0.08};
  double area_cell_m = 0.005;
  double coverage_min = 0.90;
  // D2 drawing: the square outline on the surface (centre, side, yaw about
  // z_W), the surface height (m), trace tolerance, stray bound, coverage; a
  // tip sample counts as tracing while within contact_height_m of the surface.
  Eigen::Vector2d square_centre_m{0.55, 0.0};
  double square_side_m = 0.06;
  double square_yaw_rad = 0.0;
  double surface_z_m = 0.005;
  double trace_tolerance_m = 0.01;
  double stray_max_m = 0.015;
  double trace_coverage_min = 0.90;
  double contact_height_m = 0.002;
  // D3 stirring: the demonstrated number of turns (of the object's axis
  // about z_W while tilted), turns_fraction_min of them must be completed;
  // in-hand drift bound, the axis tilt bound at the end, min axis tilt for a
  // sample to count in the turn (rad).
  double turns = 3.0;
  double turns_fraction_min = 0.9;
  double drift_max_m = 0.01;
  double upright_tilt_max_rad = 0.1745;  // 10 deg
  double stir_tilt_min_rad = 0.03;
  // D4: the button joint must travel at least this far (m) down (switching
  // point, positive = pressed depth).
  double switch_travel_m = 0.006;
  // Ground-truth region: a touch counts as on the region when the demo
  // function (carried to the object) at the touched vertex is >= this.
  double region_min = 0.2;
  bool require_region = true;
  // The region is the demo function carried up to the category's symmetries
  // (gift/objects/ground_truth.h carry_function_up_to_symmetry: a bottle's
  // or a marker's pads turned about its axis are the band at their height);
  // false: the plain carried function (the pads at the canonical azimuths
  // only). YAML judge.region_symmetric.
  bool region_up_to_symmetry = true;
};

struct ScenarioSpec {
  std::string file;                  // the YAML path
  std::string skill;                 // "D1" | "D2" | "D3" | "D4"
  std::string demo_scene;            // base MJCF scene (resolved path)
  std::string demo_object;           // generated object name, e.g. "blocks_demo"
  // Where the demo object stands in the demo scene. load_scenario sets z = 0;
  // build_demo_scene computes the resting height from the mesh (use
  // BuiltScene::objects[0].X_WO for the exact pose).
  DualQuaternion X_WO_demo;
  Eigen::Vector2d demo_xy_m{0.5, 0.0};
  double demo_yaw_rad = 0.0;
  RestPose rest = RestPose::kUpright;
  std::vector<Waypoint> hand_path;   // demonstrator's hand (sim/demo/waypoints.h), world frame
  std::vector<std::string> test_objects;   // YAML key `test_objects` (names)
  std::vector<std::string> distractors;    // names of distractor objects placed in test scenes
  PlacementRange placement;          // randomisation of the test object (and distractors)
  std::vector<TableRect> keep_out;   // no placed object overlaps these
  bool sensor_noise = true;
  int trials = 1;
  unsigned seed = 0;
  StageBudgets budgets;
  JudgeParams judge;
  std::string category;              // of the skill ("blocks", ...), from gift/objects
};

// Reads and validates a scenario file. Throws gift::InputError naming
// "file:line" for an unknown key, a wrong type, a bad value, a missing scene
// file, or a missing required key.
ScenarioSpec load_scenario(const std::string& path);

// Parses YAML text; `file` names it in errors and relative paths resolve
// against its directory.
ScenarioSpec parse_scenario(const std::string& yaml_text, const std::string& file);

}  // namespace sim
