// The demonstrated press, replayed as a force instead of a depth.
//
// A stiff arm that replays the TCP poses a compliant demonstrator reached in
// contact replays the press DEPTH: a few millimetres of error in the new
// object's end pose become 80-100 N on the surface (a D2 marker slid 24 mm up
// the pads at the touchdown) or no contact at all (D2 markers_04 stopped
// 4 mm above the board). The demonstration measures the environment's force
// on the tool per pose (SkillSegment::contact_force_W); where the
// demonstrator pressed, the task is split into
//   A  the poses before the press (up to lead_s before the first pose in
//      contact): force LIMIT at the press force (yields when a too-deep path
//      meets the surface early);
//   B  the press (lead_s before its first pose in contact to its last): force
//      TARGET, advancing up to max_advance_m beyond the path to find the
//      surface when the path is too shallow;
//   C  the rest (the lift): force limit.
// The press ends where the demo path lifts: after the last pose in contact,
// while the TCP stays within hold_height_m of the highest pose in contact
// along the normal (the D2 demonstrator drew its fourth side at ~0 N).
// Push direction d = -surface_normal_W (friction tilts the measured force
// by ~25 deg along a stroke); press force = median of -d.f over the poses in
// contact, clamped to [force_min_n, force_max_n] (the grip must hold the
// reaction: 2 x 40 N pads hold ~96 N of friction at best).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/motion/pose_trajectory.h"
#include "gift/robot/robot_interface.h"

namespace gift {

struct ContactTaskOptions {
  bool enabled = true;
  double contact_on_n = 2.0;      // N: a demo pose pushing harder than this is in contact
  double min_contact_s = 0.2;     // s: shorter presses are ignored (a bump)
  double lead_s = 0.3;            // s: part B starts this long before the first pose in contact
  double hold_height_m = 0.001;   // m: the press goes on while the TCP is this close to its contact height
  double force_min_n = 1.0;       // N, bounds on the replayed press force
  // N. 1.5, not 3: the board's friction on the nib (0.6 x the press) turns a
  // long tool in the pads about the jaw axis (MuJoCo's soft friction creeps
  // under a steady load, the more the harder it is pressed): the
  // screwdriver markers_05, held 119 mm from its tip, traced 74 % of the
  // square at 3 N, 100 % at 1.5 N (it pitched 3.5 deg in the pads over the
  // square). D1's press is replayed at 1.5 N too (d1_wipe 4/4, session 7).
  double force_max_n = 1.5;
  double max_advance_m = 0.012;   // m, part B's search beyond the path
  double max_yield_m = 0.03;      // m
  double admittance_m_s_per_n = 4e-3;  // (m/s) per N of force error
  double max_speed_m_s = 0.08;    // m/s, yield speed bound (>= the path's speed into the surface)
  double advance_speed_m_s = 0.01;  // m/s, search speed bound (a gentle touchdown)
};

struct ContactPart {
  PoseTrajectory poses;                 // a piece of the path (consecutive pieces share their end pose)
  std::optional<ContactForceSpec> spec;  // none: plain tracking
  std::string name;                     // "before press" | "press" | "after press" | "task"
};

struct ContactTaskPlan {
  std::vector<ContactPart> parts;  // in order; one plain part when no press was demonstrated
  std::string note;                // what was found (for the imitation's notes)
};

// path: n poses (the rebuilt task); demo_path: the same n poses as
// demonstrated (heights along the normal); demo_force_W: n forces measured
// there (N, W), or empty; surface_normal_W: unit, out of the pressed surface
// (the table plane's). Throws InputError when the sizes differ.
ContactTaskPlan plan_contact_task(const PoseTrajectory& path, const PoseTrajectory& demo_path,
                                  const std::vector<Eigen::Vector3d>& demo_force_W,
                                  const Eigen::Vector3d& surface_normal_W, const ContactTaskOptions& options = {});

}  // namespace gift
