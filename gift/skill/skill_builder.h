// Demonstration -> skill (NOTES.md "The flow", demonstration steps 3-5).
//
// From the recording (TCP poses from forward kinematics, pad distance,
// gripper events) and the scan of the demo scene:
//  - shape: grasp if the demonstration closes the gripper, else touch;
//  - paths split at the gripper events (a segment starts at each event);
//  - contact pose: grasp: the first pose after the close event at which the
//    fingers hold the object and have stopped (pad distance steady over
//    settle_s); touch: the pose of deepest press of the fingertips into the
//    object of interest (signed distance of the tip centre along the
//    nearest vertex normal);
//  - object of interest S_sel: the scanned object nearest the end-effector
//    at the end of the path (grasp: the last pose before the close event;
//    touch: the fingertips' closest approach over the path);
//  - finger contacts from the gripper's kinematics: each pad is a box in G
//    (PG70: 30 x 6 x 40 mm, inner face at y_G = ±w/2); Q̄_k = mean of the
//    mesh vertices within contact_tolerance_m of pad k (the nearest vertex
//    if none); RIF_k(p) = max(1 - |Q̄_k - p| / λ_D, 0), one per finger;
//  - EIF (grasp): the mesh moved rigidly with the hand from the contact
//    pose, x(t) x_c*, over the segments while held; for every known plane
//    (the table from the scan, plus extra planes) that the moved mesh comes
//    within λ_p of, one function at the pose of deepest approach:
//    f(p) = 1 where n·p + d <= d_min + λ_p (d_min: the lowest vertex then,
//    so a demo that pressed the object "into" the plane, which the rigid
//    model cannot see, still marks the contact face and not more);
//  - approach: z_G at the contact pose;
//  - the demo mesh's Laplace–Beltrami basis (cached with the skill).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/motion/pose_trajectory.h"
#include "gift/pipeline/scene_objects.h"
#include "gift/skill/skill.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

// The recorded demonstration, robot-agnostic (sim::Demonstration converts).
struct DemoRecording {
  PoseTrajectory poses;                 // X_WG from forward kinematics, at a fixed rate
  std::vector<double> gripper_width_m;  // one per pose
  std::vector<char> object_held;        // one per pose
  std::vector<Eigen::Vector3d> contact_force_W;  // one per pose (N, W: the environment's push on the tool), or empty
  struct Event {
    double t_s = 0.0;
    SkillGripperEvent action = SkillGripperEvent::kNone;
  };
  std::vector<Event> events;            // in time order
};

// PG70 fingers in the TCP frame G (models/README.md).
struct GripperGeometry {
  Eigen::Vector3d pad_half_size_m{0.015, 0.003, 0.02};  // x_G, y_G (thickness), z_G
  double tip_offset_m = 0.02;                           // fingertips: +z_G from the TCP
};

struct SkillBuildOptions {
  SkillParameters parameters;
  GripperGeometry gripper;
  double contact_tolerance_m = 0.004;  // vertices this close to a pad are its contact
  double settle_s = 0.1;               // grasp: pad distance steady (< 0.5 mm) this long
  double min_grasp_width_m = 0.005;    // held with the pads at least this far apart = a grasp
  double hold_gap_max_s = 0.05;        // s: a shorter loss of the hold, no open command in it, does not end it
  int basis_size = 200;                // eigenpairs cached (ZoomOut's k_final)
  EigenbasisOptions eigen;
  std::vector<Eigen::Vector4d> extra_planes_W;  // n·p + d = 0 besides the table, n to free space
};

struct SkillBuildReport {
  int object_index = -1;              // S_sel in the scan
  double object_distance_m = 0.0;     // its distance to the end-effector
  std::vector<std::string> notes;     // what was decided and why
  double basis_s = 0.0;               // wall seconds
};

// Throws InputError naming the input for an empty or inconsistent
// recording, an empty scan, or a grasp demonstration in which nothing is held.
Skill build_skill(const DemoRecording& recording, const SceneObjects& scan, const std::string& name,
                  const SkillBuildOptions& options = {}, SkillBuildReport* report = nullptr);

// Distance (m) from p_W to pad k (0 left, +y_G; 1 right, -y_G) of a gripper
// at X_WG with pad distance width_m (0 inside the box).
double distance_to_pad(const DualQuaternion& X_WG, double width_m, int pad, const Eigen::Vector3d& p_W,
                       const GripperGeometry& gripper = {});

}  // namespace gift
