// A GIFT skill: what one kinesthetic demonstration teaches (NOTES.md, "The
// flow", demonstration step 5): the demonstrated paths split at the gripper
// events, the interaction functions on the demo object's mesh (RIF per
// finger, EIF per contacted plane), the demo mesh with its cached spectral
// basis, the demonstrated approach and the parameters.
//
// Frames: W world (the demo scene's), G the TCP (gift/robot), O the demo
// object's perceived frame. Every pose and point is stored in W as it was
// during the demonstration; imitation moves them to the new scene.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/triangle_mesh.h"
#include "gift/motion/pose_trajectory.h"
#include "gift/objects/demo_regions.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

// (i) the closed gripper touches the object (button, push): one RIF, the
// path is moved to a goal relative to the transferred RIF.
// (ii) grasp + task: RIF for the grasp, EIF for the task's end pose.
enum class SkillShape { kTouch, kGrasp };

// Gripper command issued at the START of a segment (the demonstrated event).
enum class SkillGripperEvent { kNone, kClose, kOpen };

struct SkillSegment {
  std::string name;                           // "approach", "task", "retreat", "touch", ...
  SkillGripperEvent start_event = SkillGripperEvent::kNone;
  PoseTrajectory poses;                       // X_WG as recorded, times from the demo start (s)
  std::vector<double> gripper_width_m;        // one per pose (pad distance, m)
  // One per pose or empty (not measured): the environment's force on the
  // tool and the held object during the demonstration (N, W; a wrist F/T
  // sensor's reading): where and how hard the demonstrator pressed.
  std::vector<Eigen::Vector3d> contact_force_W;
};

struct SkillFunction {
  std::string name;                 // "rif_left", "rif_right", "eif_table", ...
  FunctionKind kind = FunctionKind::kRif;
  Eigen::VectorXd values;           // nV of the demo mesh, in [0, 1]
  // RIF: the mean finger contact point Q̄ (W, m). EIF: a point o_k of the
  // contacted plane (W, m).
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  // EIF: the plane's unit normal n_k (W), pointing away from the
  // environment into free space. RIF: zero.
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();
  // The pose that defines it: segment and index into its poses (RIF: the
  // grasp or contact pose; EIF: the pose of the object moved by the
  // demonstrated relative motion).
  int segment = 0;
  int pose_index = 0;
};

struct SkillParameters {
  double lambda_D = 0.02;     // m, RIF radius per finger pad (NOTES: max(1 - |Q̄ - p|/λ_D, 0))
  double lambda_p = 0.004;    // m, EIF distance to a contacted plane
  double delta = 0.5;         // RIF threshold: grasps are planned where the transferred RIF >= δ
  double theta_rad = 0.5236;  // rad (30°), cone about the demonstrated approach for grasps
  double grasp_force_n = 40;  // N per finger, at the demonstrated close event
  double open_width_m = 0.07; // m, pad distance at the demonstrated open event
};

struct Skill {
  static constexpr int kVersion = 1;
  int version = kVersion;
  std::string name;             // the skill ("D4", ...)
  SkillShape shape = SkillShape::kTouch;
  std::string scenario;         // the scenario file the demonstration came from
  std::string perception;       // how the demo scene was scanned ("camera" | "oracle")
  std::string demo_object;      // label of the object of interest in the demo scan
  DualQuaternion X_WO;          // its perceived pose at the scan
  TriangleMesh mesh_W;          // its mesh (W, at the scan), file beside the skill
  LaplaceBasis basis;           // its cached Laplace–Beltrami basis, file beside the skill
  std::string mesh_file;        // relative to the skill file ("<stem>.mesh.obj")
  std::string basis_file;       // relative to the skill file ("<stem>.basis")
  std::vector<SkillSegment> segments;
  std::vector<SkillFunction> functions;
  // The contact (touch) or grasp: the TCP pose there, its place in the
  // segments, the pad distance and the two pads' mean contact points.
  int contact_segment = 0;
  int contact_index = 0;
  DualQuaternion X_WG_contact;
  double contact_width_m = 0.0;
  std::array<Eigen::Vector3d, 2> finger_contacts_W{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // Demonstrated approach direction (unit, W): the TCP's z axis at the
  // contact (the direction the gripper points along).
  Eigen::Vector3d approach_W = -Eigen::Vector3d::UnitZ();
  Eigen::Vector4d table_plane_W = Eigen::Vector4d(0, 0, 1, 0);  // n·p + d = 0, n up
  SkillParameters parameters;
};

const char* to_string(SkillShape shape);          // "touch" | "grasp"
const char* to_string(SkillGripperEvent event);   // "none" | "close" | "open"

// All functions of a kind, in file order.
std::vector<const SkillFunction*> functions_of_kind(const Skill& skill, FunctionKind kind);

// Throws InputError naming `name` for anything inconsistent: sizes of the
// functions against the mesh, the basis against the mesh, indices out of
// range, non-unit poses, values outside [0, 1], bad parameters.
void check_skill(const Skill& skill, const std::string& name);

}  // namespace gift
