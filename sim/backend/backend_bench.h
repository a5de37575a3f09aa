// The fixed workloads behind `gift sim bench` (documented figures).
//
// All run in one scene (default scenes/table.xml: iiwa 14 + PG70 + a
// 4 x 6 x 10 cm, 0.2 kg block) from its home keyframe:
//  - free:     the TCP follows a 10 s Lissajous path above the table
//              (x +-0.12 m at 0.25 Hz, y +-0.15 m at 0.2 Hz, z +-0.05 m at
//              0.3 Hz, tool yaw +-0.4 rad at 0.15 Hz), no contact.
//              rtf_free = simulated s / wall s (and per thread-CPU s).
//  - contact:  the block is put between the open jaws (its 4 cm side across
//              them, its long axis along the tool, its top 5 mm short of the
//              palm; pinned until the jaws touch), grasped with 40 N per
//              finger, then shaken for 5 s: TCP offsets 0.05 m along x, y, z
//              at 1.5, 1.1, 1.3 Hz and +-0.25 rad about the tool axis at
//              1 Hz (peak accelerations ~4 m/s^2), ramped in over 0.5 s.
//              rtf_contact = 5 s / wall s of the shake; slip_mm = how far the
//              block moved in the TCP frame from before to after the shake
//              (after a 0.5 s hold).
//  - tracking: five goals around home (up to 0.2 m and 0.5 rad away) each
//              reached in 1.5 s and held 0.5 s; track_err_mm/deg = the largest
//              TCP error at the end of a hold (steady state).
//  - determinism: the contact workload twice on fresh mjData (seed 7,
//              home perturbed by N(0, 0.02^2) rad): qpos, qvel, act, ctrl,
//              qacc_warmstart and time compared bit for bit.
//  - render:   median of 20 640x480 depth renders of the wrist camera.
#pragma once

#include <optional>
#include <string>

#include "gift/robot/status.h"
#include "sim/backend/mujoco_robot.h"

namespace sim {

// Real-time factor: simulated s per wall-clock s, and per CPU s of the
// simulating thread (the machine's other load does not change the latter).
struct Rtf {
  double wall = 0.0;
  double cpu = 0.0;
};

struct BackendBenchResult {
  Rtf rtf_free;
  Rtf rtf_contact;
  double slip_mm = 0.0;
  double track_err_mm = 0.0;
  double track_err_deg = 0.0;
  std::optional<double> render_depth_ms;  // empty when rendering is unavailable
  std::string render_error;               // why, then
  bool deterministic = false;
  double timestep_s = 0.0;
};

// One run of each workload on `model` (a table-like scene with a free body
// `object_body` whose shortest side fits the jaws). Throws gift::InputError
// for a scene without those names; a workload that fails returns its status.
gift::Status run_free_workload(const ModelPtr& model, Rtf* rtf);
gift::Status run_contact_workload(const ModelPtr& model, const std::string& object_body, Rtf* rtf,
                                  double* slip_mm, MujocoRobot* robot_out = nullptr);
gift::Status run_tracking_workload(const ModelPtr& model, double* err_mm, double* err_deg);

}  // namespace sim
