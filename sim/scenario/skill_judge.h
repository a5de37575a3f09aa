// Physics-measured success of the four skills (issue 7), from the MuJoCo
// state only (never from what the planner believes).
//
// attach() installs an observer (MujocoRobot::set_observer, called after
// every mj_step1 when positions and contacts are current) that records what
// the verdict needs; verdict() scores it. Criteria (JudgeParams):
//   D1 wipe: the object's footprint on the table (the xy convex hull of its
//      mesh vertices within 2 mm of the table plane, sampled while the object
//      touches the table top and both fingers touch it) swept over a grid on
//      the marked area (cell area_cell_m; a cell counts when its centre falls
//      in a footprint; figures.coverage_map draws it); coverage >= 90 % and
//      the grasp held: from the first carry (both fingers touching the
//      object while it is lifted 2 mm above its rest height and off the
//      table; pads grazing a block on the table are no grasp) and 0.5 s of settling, the fingers never let go for
//      more than 50 ms until the end (D1 has no release; lost_grasp_at_s, -1
//      when held) and the drift in hand (as D3) stays <= drift_max_m.
//   D2 draw: the tip (the marker's far end, O's (0, 0, z_max), the canonical
//      tip region) sampled while within contact_height_m (2 mm) of the surface;
//      >= 90 % of the square's outline (1 mm samples) within 1 cm of the
//      trace and no trace sample further than 1.5 cm from the outline.
//   D3 stir: held from the first grasp until the release; drift in hand
//      (the object's position in the TCP frame, max change from the grasp
//      settling to the release) <= 1 cm; turns: the winding of the azimuth
//      of the object's axis about z_W while it is tilted, >= turns_fraction_min
//      x the demonstrated turns; at the end, the axis tilt <= 10 deg and the
//      object resting on the table (in contact with it, not held).
//   D4 button: the button joint's lowest value <= -switch_travel_m.
//   All: the ground-truth region: the object vertices nearest to where the
//      fingers' pads touched the object (the pad centres while in contact;
//      D4: the closed gripper's finger-tip centre while any robot geom
//      touches the box), in the object frame, must carry the demo function
//      (demo_regions.h, the demo's primary RIF carried to the object up to
//      the category's symmetries, ground_truth.h
//      carry_function_up_to_symmetry: for a bottle or a marker the band of
//      the pads' height all round the axis, since every turn of the pads is
//      as good a grasp and the imitation turns a transferred RIF about the
//      axis; judge.region_symmetric: false takes the plain carried pads) >=
//      region_min at the majority of touches; reported in figures
//      (region_hit_fraction; region_hit_fraction_plain against the plain
//      carried function either way) and part of success when require_region.
// Debugging: GIFT_JUDGE_DEBUG=1 in the environment prints the TCP, object
// pose and contact list every 0.5 s (D2 also the tip; D3 also the object's
// position in the TCP frame, p_GO, and the drift so far, while held) to stderr.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/backend/mujoco_robot.h"
#include "sim/scenario/scene_builder.h"

namespace sim {

struct Verdict {
  bool success = false;
  std::string failure_reason;        // "" on success
  nlohmann::json figures;            // the numbers behind it
};

class SkillJudge {
 public:
  virtual ~SkillJudge() = default;
  virtual void attach(MujocoRobot& robot) = 0;   // installs robot.set_observer(...)
  virtual Verdict verdict(const MujocoRobot& robot) const = 0;
  // What the observer calls (after mj_step1): for a loop that owns the
  // observer itself, e.g. the kinesthetic teacher (TeachOptions::observer).
  virtual void observe(const mjModel* m, const mjData* d) = 0;
  // The verdict from what was observed (verdict(robot) is this).
  virtual Verdict verdict() const = 0;
};

// The judge of spec.skill for `object_name` (a PlacedObject of `scene`).
// Throws gift::InputError if the object is not in the scene or its files are
// missing under objects_dir.
std::unique_ptr<SkillJudge> make_judge(const ScenarioSpec& spec, const BuiltScene& scene,
                                       const std::string& object_name,
                                       const std::string& objects_dir);

}  // namespace sim
