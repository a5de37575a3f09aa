// Whether the arm can run a whole imitation (approach, departure, task,
// retreat) before any of it is executed: inverse kinematics tracked along
// every rebuilt path, each pose from the previous solution as the robot's
// differential IK follows it, inside the joint limits with a margin, and the
// arm's links clear of the table and of the other scanned objects.
//
// Checking only the grasp and the goal (grasp/reachability.h) passed grasps
// whose path then ran a joint into its limit, the wrist into the table (a
// side grasp 42 mm above it puts link 7's capsule, r 45 mm, below it) or the
// forearm into a distractor (D3 bottles_01). The imitation (imitation.cc)
// plans each candidate grasp (and axial turn of the RIF) in turn and takes
// the first whose whole path passes.
//
// The arm model: the links' collision capsules of models/iiwa14_pg70.xml
// (link k from joint k's origin to joint k+1's, link 7 from joint 7 along
// its axis to the flange; radii in ArmCapsules), posed by the URDF chain's
// joint frames. The gripper is not part of it (the robot's collision check
// leaves it out too: it touches the object by design).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gift/core/dual_quaternion.h"
#include "gift/grasp/reachability.h"
#include "gift/motion/pose_trajectory.h"
#include "gift/robot/urdf_kinematics.h"

namespace gift {

// Link capsules along the chain: capsule k (0-based) joins joint k's origin
// to joint k+1's (the last to joint dof's origin + last_length_m along its
// z axis); one radius per actuated joint (m). Defaults: the iiwa 14 of
// models/iiwa14_pg70.xml (links 1..7; link 7 to the flange, 45 mm).
struct ArmCapsules {
  std::vector<double> radius_m = {0.07, 0.07, 0.065, 0.065, 0.06, 0.06, 0.045};
  double last_length_m = 0.045;
  int first_checked = 1;  // capsules before this index are not checked (link 1 stands on the base)
};

struct PathFeasibilityOptions {
  // Tracking: damped least squares from the previous solution, at most
  // track_iterations steps per pose (lambda = track_damping, m and rad).
  int track_iterations = 50;
  double track_damping = 0.02;
  double max_step_m = 0.01;        // tracked poses at most this far apart (ScLERP in between)
  double max_step_rad = 0.05;      // ... and this much turned
  double track_tolerance_m = 0.002;     // a tracked pose farther than this from its target: lost
  double track_tolerance_rad = 0.02;
  // Tracked joints must stay this far inside their limits. The tracking
  // itself stops joints 0.035 rad inside them, as the robot's diff IK does
  // (sim/backend/diff_ik.h), so a path that needs a joint beyond is lost there.
  double limit_margin_rad = 0.0;
  double posture_gain_per_s = 1.0;      // null-space pull towards q_posture, as the robot's diff IK
  Eigen::VectorXd q_posture;            // dof, or empty: no posture term
  ArmCapsules capsules;
  // Capsules must stay this far from the table and the obstacle points (the
  // robot stops at a penetration of 1 mm, sim/backend/mujoco_robot.cc; with
  // 2 mm here D3 bottles_04 seed 4, which succeeds, had no candidate left:
  // its paths came 1.8-2.0 mm from the table).
  double clearance_m = 0.0;
  int collision_every = 2;         // check collisions at every this-many tracked poses (and at the ends)
  // The part's start from a joint-space move (as imitation.cc's follow_from_here):
  // when its start is farther than joint_move_min_m / joint_move_min_deg from
  // the current TCP, IK at its lowest pose from the current joints, then at
  // its start from that solution (none there: no joint move, the part is
  // blended in from the current pose, as the robot does); joint_step_rad:
  // spacing of the checked configurations along the move (linear in joint space).
  double joint_move_min_m = 0.02;
  double joint_move_min_deg = 10.0;
  double joint_step_rad = 0.05;
  IkOptions joint_move_ik{};
  double blend_s = 1.5;            // the blend-in of each part from the actual pose (ImitationOptions::blend_s)
};

// One part of the imitation as executed: its rebuilt path (blended in from
// wherever the previous part ended), optionally reached by a joint move.
struct ArmPathPart {
  std::string name;
  PoseTrajectory path;
  bool joint_move = false;
  bool target_in_place = false;  // the object to grasp still stands where it was scanned: an obstacle too
};

struct PathFeasibility {
  bool feasible = false;
  std::string reason;                  // the first failure (part, time, what), "" when feasible
  std::string failed_part;             // the name of the part it failed in, "" when feasible
  bool collision = false;              // the failure is a link too near the table or an obstacle (else lost / at a limit)
  double min_limit_margin_rad = 0.0;   // smallest distance of any joint to its limit along the parts
  double min_clearance_m = 0.0;        // smallest capsule distance to the table or an obstacle point
  int tracked_poses = 0;
  Eigen::VectorXd q_end;               // dof, where the last part ended
};

// The joint-move target of a part (see PathFeasibilityOptions): needed =
// false when the part starts near X_WG_now; else start.success says whether
// a target exists, and start.q is it. X_WB: the chain's base in W.
struct JointMoveTarget {
  bool needed = false;
  IkResult lowest;  // IK at the part's lowest pose (z_W), from q_now
  IkResult start;   // IK at the part's start, from lowest.q (q_now when that failed)
};
JointMoveTarget joint_move_target(const UrdfKinematics& kinematics, const Eigen::Isometry3d& X_WB,
                                  const Eigen::VectorXd& q_now, const DualQuaternion& X_WG_now,
                                  const PoseTrajectory& path, double min_m, double min_deg, const IkOptions& ik);

// Distance (m) from the arm's capsules at q to the table plane (n·p + d = 0,
// n up, W) and to the obstacle points (3 x m, W), the smaller of the two
// (negative: penetration). X_WB: the chain's base in W.
double arm_clearance_m(const UrdfKinematics& kinematics, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q,
                       const Eigen::Vector4d& table_plane_W, const Eigen::Matrix3Xd& obstacles_W,
                       const ArmCapsules& capsules = {});

// Tracks the parts in order from q_start (dof). obstacles_W: 3 x m, the
// other scanned objects; target_W: 3 x t, the object to grasp (an obstacle
// for the parts with target_in_place). Throws InputError for a
// q_start of the wrong size, capsule radii not one per joint, or a bad
// option; infeasibility is the result, never an exception.
PathFeasibility check_arm_path(const UrdfKinematics& kinematics, const Eigen::Isometry3d& X_WB,
                               const Eigen::VectorXd& q_start, const std::vector<ArmPathPart>& parts,
                               const Eigen::Vector4d& table_plane_W, const Eigen::Matrix3Xd& obstacles_W,
                               const Eigen::Matrix3Xd& target_W, const PathFeasibilityOptions& options = {});

// The longest prefix of `part` the arm tracks from q_from with every joint
// at least margin_rad inside its limits (options.limit_margin_rad when that
// is larger): n in [1, part.path.size()], n = 1 the part's start alone (not
// checked). The margin holds along the part only, not on the way to
// q_from (imitation.cc cuts the departure so; with the approach in the
// checked prefix, a joint within the margin on the way down failed every
// prefix). Bisection: the prefixes are assumed to fail from some n on.
size_t feasible_prefix(const UrdfKinematics& kinematics, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q_from,
                       const ArmPathPart& part, const Eigen::Vector4d& table_plane_W,
                       const Eigen::Matrix3Xd& obstacles_W, const Eigen::Matrix3Xd& target_W,
                       const PathFeasibilityOptions& options, double margin_rad);

}  // namespace gift

namespace gift {

// A grasp to try (imitation.cc): the TCP pose, the planner's opening, the
// turn of the RIF about the object's axis it was planned on, and its rank.
struct GraspCandidateOption {
  DualQuaternion X_WG;
  double opening_m = 0.0;
  double turn_rad = 0.0;       // RIF turned about the axis by this (axial_symmetry.h)
  double cost = 0.0;           // lower is preferred within its turn
  int planner_rank = -1;       // index among that turn's planner grasps (-1: not from the planner)
  int planner_count = 0;
};

// What the whole-path check needs (null kinematics: no check).
struct PathCheckSetup {
  const UrdfKinematics* kinematics = nullptr;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_start;                     // dof: the arm now
  Eigen::Vector4d table_plane_W = Eigen::Vector4d(0, 0, 1, 0);
  Eigen::Matrix3Xd obstacles_W;                // 3 x m: the other scanned objects
  Eigen::Matrix3Xd target_W;                   // 3 x t: the object to grasp, at its scan pose
  PathFeasibilityOptions options;
  int max_checked = 30;                        // candidates checked at most
  // Of the feasible candidates, the first whose smallest joint-limit margin
  // reaches this is taken; when none does (among max_checked), the feasible
  // one with the largest margin (rad).
  double preferred_margin_rad = 0.15;
};

// Takes the candidates in order (calling more() for further ones when the
// list is used up and none has passed the check yet): set(c) makes c the grasp, plan()
// rebuilds the end pose and paths for it ("" or why not), parts() lists the
// parts as they will run, and check_arm_path decides. The chosen candidate is
// set and planned again last, so its notes (plan()'s) and paths are the ones
// left. Returns "" when one was chosen; else why none could be planned. With
// check null, the first candidate that plans is taken. When candidates plan
// but none passes the check (every turn tried, at most max_checked checked),
// none is taken: the result says so with the first candidate's reason (an
// arm link on the table or a joint at its limit is a collision or a stop on
// hardware, not something to try). notes: one line per rejected candidate
// and one for the chosen.
std::string choose_feasible_grasp(std::vector<GraspCandidateOption>& candidates, const std::function<bool()>& more,
                                  const std::function<void(const GraspCandidateOption&)>& set,
                                  const std::function<std::string()>& plan,
                                  const std::function<std::vector<ArmPathPart>()>& parts, const PathCheckSetup* check,
                                  std::vector<std::string>* notes);

}  // namespace gift
