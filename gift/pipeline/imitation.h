// Imitation of a skill on a scanned scene, through any RobotInterface
// (NOTES.md, imitation steps 2-7):
//  1. a functional map from the demo mesh (its cached basis) to every
//     scanned object (estimate_map_from_bases), selection by R(C) (higher is
//     better, selection_score.h), the functions transferred through the
//     point map (values stay in [0, 1]);
//  2. touch skills: the closed gripper's goal relative to the transferred
//     RIF region (touch_goal), the demonstrated path rebuilt at it and
//     blended in from the actual start (ScLERP), executed;
//  3. grasp skills: the grasp on the transferred RIF (a planner callback on
//     the cloud where RIF >= δ, or the two per-finger regions), the object's
//     end pose from the EIF alignment (point map + ICP), the end-effector
//     goal x_eff^n = X_END (X_INIT* x_eff^0); approach rebuilt at the grasp,
//     grasp at the demonstrated close event, the task rebuilt at x_eff^n,
//     release at the demonstrated open event, retreat; each part blended in
//     from the robot's actual pose.
// Control calls return Status; failures come back in the outcome, never as
// exceptions (bad skill or options still throw InputError).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/fmap/map_pipeline.h"
#include "gift/motion/time_scaling.h"
#include "gift/pipeline/aligned_map.h"
#include "gift/pipeline/contact_task.h"
#include "gift/pipeline/goal_pose.h"
#include "gift/pipeline/path_feasibility.h"
#include "gift/pipeline/scene_objects.h"
#include "gift/grasp/reachability.h"
#include "gift/robot/urdf_kinematics.h"
#include "gift/robot/robot_interface.h"
#include "gift/skill/skill.h"

namespace gift {

// A grasp proposal for the planner callback (a GraspCandidate of the grasp
// planner, in our own terms so this header does not depend on it).
struct ProposedGrasp {
  DualQuaternion X_WG;
  double opening_m = 0.0;
  double score = 0.0;
};
// points_W / normals_W: 3 x m, the object's cloud; rif: m, the transferred
// RIF at each point (contacts only where rif >= delta); scene_W: 3 x s,
// every other scanned point (collision); approach_W, theta_rad: the
// demonstrated approach and cone. Returns grasps best first, and how many
// candidates each filter left (said in the failure when none is left).
struct GraspProposals {
  std::vector<ProposedGrasp> grasps;
  std::string filter_counts;  // e.g. "planned 120, region 80, approach 12, ..."
};
using GraspProposer = std::function<GraspProposals(
    const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W, const Eigen::VectorXd& rif,
    double delta, const Eigen::Matrix3Xd& scene_W, const Eigen::Vector3d& approach_W, double theta_rad)>;

// How the demo -> object point map is made. Selection always uses R(C) of
// the paper's descriptor fit at k0.
//   "aligned": principal-axes initial map + ZoomOut (aligned_map.h), default;
//   "descriptors": the paper's WKS fit + ZoomOut (map_pipeline.h), an ablation.
struct MatchOptions {
  MapPipelineOptions map;          // k0 85 -> k_final 200 (paper), WKS, fit weights
  std::string init = "aligned";
  AlignedMapOptions aligned;
};

struct ImitationOptions {
  MatchOptions match;
  // Which object is the match, highest first: "aligned_score" (default) =
  // R(C) (selection_score.h) of the functional map of the point map that is
  // used for the transfer, at k0; "score" = R(C) of the paper's descriptor
  // fit at k0 (the paper; measured on the D1 scene blocks_01 seed 1 it
  // prefers the can cans_06, 0.912 vs 0.884, as issue 4's notes found for
  // every box-like object); "chamfer" = the smallest chamfer of the aligned
  // initial alignment.
  std::string select = "aligned_score";
  double blend_s = 1.5;            // s, ScLERP blend-in from the actual pose per part
  SpeedLimits limits;              // TCP speed limits of the executed paths
  double open_margin_m = 0.02;     // grasp: jaws open to the planned width + this before the approach
  // Grasp skills: when no planner grasp passes the filters and the object is
  // a body of revolution about its z_O axis (or has a turn symmetry), try the
  // transferred RIF turned about that axis by multiples of this step, nearest
  // turns first (axial_symmetry.h: the map cannot fix the azimuth). 0 = off.
  double symmetric_turn_step_deg = 30.0;
  double symmetry_tolerance_m = 0.0025;  // mean turned-cloud distance under which a turn is a symmetry
  // Grasp skills, last resort: when no grasp within the skill's approach
  // cone (SkillParameters::theta_rad) passes the filters or the path check,
  // turned RIFs included, plan again on the transferred RIF and its turns
  // with the cone widened to this half-angle (rad; <= theta_rad: off). A
  // distractor behind a D3 bottle along the demonstrated approach put the
  // palm into it for every grasp within 30 deg (bottles_01 seed 3: 18 of 18
  // unturned, all of every turn); at 60 deg the RIF turned 30 deg has
  // grasps that clear it. Only as a fallback: with 60 deg from the start the
  // planner's order changed the grasps of unobstructed trials (paper seeds,
  // camera: 14/20 against 15/20 at 30 deg); as the fallback 17/20 (bottles_01
  // seeds 3 and 2003, the latter after every 30 deg grasp failed the arm
  // check).
  double approach_cone_fallback_rad = 1.0471975511965976;  // 60 deg
  // The EIF's point-map pull-back: when it has fewer than eif_min_vertices,
  // the demo EIF region is grown by the first of these radii that gives them
  // (m, ascending; grown_transfer.h: a nib of 18 demo vertices was hit by
  // no vertex of a marker whose tip end was half seen).
  int eif_min_vertices = 3;
  std::vector<double> eif_grow_radii_m = {0.002, 0.004, 0.008, 0.016};
  // Planner grasps are moved back along their approach to the demonstrated
  // depth of the pads on the object, at most this far (m; 0 = off;
  // grasp_depth.h: D1's blocks otherwise pressed the finger tips onto the table).
  double demo_depth_max_shift_m = 0.015;
  IcpOptions icp;
  GraspProposer grasp_proposer;    // empty: grasp from the two per-finger RIF regions
  // Arm kinematics (chain base B -> TCP; null: off). When given, a part whose
  // start is away from the TCP is reached by a joint-space move to an IK
  // solution instead of the task-space blend: the IK is solved at the part's
  // lowest pose (the contact of a press, the grasp of an approach: where the
  // arm is most constrained) from the current joints, then at the start from
  // that solution, so the whole part runs in the arm branch that reaches its
  // hardest pose (a task-space blend from home ran the elbow into its limit).
  std::shared_ptr<const UrdfKinematics> kinematics;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // the chain's base in W
  IkOptions ik;
  double joint_move_min_m = 0.02;        // start closer than this (and joint_move_min_deg): blend instead
  double joint_move_min_deg = 10.0;
  double joint_speed_rad_s = 0.6;        // the joint move's largest joint speed (rad/s)
  double gripper_settle_s = 0.2;   // s of hold after each gripper event
  // A part run while holding the object (departure, task) that ends pushing on
  // something (a put-down pressed into the table, a press) cannot settle on its
  // goal: a timeout that leaves the TCP within these of it counts as the part
  // done, with a note, and the skill goes on (release, retreat). Joint limits,
  // collisions and unreachable goals still stop the trial.
  double contact_residual_max_m = 0.005;
  double contact_residual_max_deg = 3.0;
  // Grasp skills: replay the task's departure (the lift after the close, up to
  // the demo's highest pose before the EIF pose) at the grasp, the rest at
  // x_eff^n (imitation.cc); only when the demo lifts by at least depart_min_lift_m.
  bool depart_at_grasp = true;
  double depart_min_lift_m = 0.01;
  // With the path check: a departure the arm loses (a joint at its limit,
  // not a collision) is cut where every joint is still this far inside its
  // limits (rad; 0 = off; imitation.cc).
  double depart_trim_margin_rad = 0.1;
  // EIF levelling: the contact face's normal from the object's convex hull when
  // it has a flat face this large (m^2) near the region's normal (imitation.cc); 0 = off.
  double hull_face_min_area_m2 = 1e-4;
  // Grasp skills: how the task (and retreat) is rebuilt at x_eff^n: "object"
  // (x'_i = x_i x_e* x_eff^n: the object follows the demo object's trajectory)
  // or "world" (x'_i = x_eff^n x_e* x_i, NOTES.md: the path moved rigidly in W).
  std::string task_rebuild = "object";
  // Grasp skills whose demonstration measured contact forces: the press is
  // replayed as a force (force-limited tracking, contact_task.h), not as the
  // demonstrated depth. A robot without force measurement (kNotReady) runs
  // the plain path, with a note.
  ContactTaskOptions contact;
  // Grasp skills with kinematics: every candidate grasp (the planner's, on
  // the RIF and its axial turns) is planned and its whole path (joint move,
  // approach, departure, task, retreat) tracked by IK inside the joint limits
  // with the arm clear of the table and the other objects
  // (path_feasibility.h); the first that passes is executed (the first with a
  // joint margin >= path_check_preferred_margin_rad, else the largest margin
  // among at most path_check_max_candidates checked). Off: the best grasp.
  bool check_path_feasibility = true;
  PathFeasibilityOptions path_check;     // blend, joint-move and IK fields are set from the ones above
  int path_check_max_candidates = 30;
  double path_check_preferred_margin_rad = 0.15;
};

struct ObjectMatch {
  int object = -1;                  // index in the scan
  double score = 0.0;               // R(C) at k0
  std::vector<int> dst_to_src;      // object vertex -> demo vertex
  MapTimings timings;               // the descriptor fit's stages; total_s / total_cpu_s include aligned_s
  double aligned_s = 0.0, aligned_cpu_s = 0.0;  // "aligned": wall / process CPU s of the aligned map (ZoomOut to k_final)
  std::string error;                // non-empty: no map (e.g. mesh too small)
  double chamfer_m = 0.0;           // "aligned": chamfer of the chosen initial alignment
  bool warped = false;              // "aligned": the chosen initial alignment follows the long-axis profile
  double aligned_score = 0.0;       // "aligned": R(C) of the aligned point map's functional map at k0
};

struct ImitationOutcome {
  Status status;                    // first failing robot call, or a planning failure (kInvalidArgument)
  std::string failure_stage;        // "" | "map" | "plan" | "grasp" | "execute"
  std::vector<ObjectMatch> matches;  // one per scanned object (dst_to_src cleared except the selected)
  int selected = -1;
  std::vector<std::pair<std::string, double>> stage_s;  // wall seconds per stage, in order
  double execute_robot_s = 0.0;     // robot clock spent executing
  DualQuaternion X_WG_goal;         // touch: the contact goal; grasp: the grasp
  DualQuaternion X_WG_task_goal;    // grasp: x_eff^n
  DualQuaternion T_end;             // grasp: X_END X_INIT* (the object's motion to its end pose)
  double icp_rms_m = 0.0;
  int region_vertices = 0;          // touch: RIF region size; grasp: both finger regions
  double grasp_width_m = 0.0;
  std::vector<std::string> notes;
  std::vector<Eigen::VectorXd> transferred;  // on the selected object, one per skill function
};

// Maps from the demo mesh to every object, sorted by nothing (scan order).
// Throws InputError for an unknown init.
std::vector<ObjectMatch> match_objects(const Skill& skill, const SceneObjects& scan,
                                       const MatchOptions& options = {});

// The selection (ImitationOptions::select): the key of a match under a rule,
// higher is better ("aligned_score" -> aligned_score, "score" -> score,
// "chamfer" -> -chamfer_m); throws InputError naming an unknown rule.
double selection_key(const ObjectMatch& match, const std::string& rule);
// The index into `matches` of the selected one: the highest key among the
// matches without an error (NaN keys skipped; a tie goes to the lower
// ObjectMatch::object, so the order of `matches` does not matter); -1 when
// none is left. Measured on 80 camera trials (5 per test object of
// D1-D4, the records' matches; session 7): aligned_score picks the test
// object in D1 19/20, D2 19/20, D3 20/20, D4 19/20; score 13, 7, 0, 16 of
// 20; chamfer 17, 19, 13, 17 of 20; no weighted sum of aligned_score with
// score or with chamfer / object size did better. Two of the three misses
// are perception's (a marker the scan did not find; a button box
// reconstructed with a corner cut off, chamfer 5.5 mm against its usual
// 2.4); the third is a block whose aligned map came out less diagonal than
// in its other 4 trials (R -0.75 against -0.50) although its initial
// alignment was the best of the scene (chamfer 1.98 mm).
int select_match(const std::vector<ObjectMatch>& matches, const std::string& rule);

ImitationOutcome imitate(RobotInterface& robot, const Skill& skill, const SceneObjects& scan,
                         const ImitationOptions& options = {});

}  // namespace gift
