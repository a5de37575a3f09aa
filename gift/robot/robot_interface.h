// What GIFT needs from a robot, simulated or real.
//
// The MuJoCo bench (sim/backend) implements it; a hardware backend will
// implement the same class over a process boundary. Nothing that uses a
// RobotInterface may know which one runs: no MuJoCo type, no sim time in
// here. Frames: W world, G the gripper's tool centre point (TCP, between the
// finger pads), C the depth camera's optical frame (see depth_image.h).
//
// Every call made in the control loop returns a Status and never throws.
// Motion calls block until the motion has finished (or failed): a robot's
// clock advances while they run (sim: physics steps; hardware: wall time).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/motion/pose_trajectory.h"
#include "gift/robot/depth_image.h"
#include "gift/robot/status.h"

namespace gift {

struct JointState {
  Eigen::VectorXd q;   // n, rad
  Eigen::VectorXd qd;  // n, rad/s
};

struct RobotState {
  double t_s = 0.0;             // robot clock (s)
  JointState joints;            // arm joints only
  DualQuaternion X_WG;          // TCP pose from forward kinematics of the measured joints
  double gripper_width_m = 0.0;  // distance between the finger pads
  bool object_held = false;      // both pads touch the same object
};

struct TimedJoints {
  double t_s = 0.0;
  Eigen::VectorXd q;  // n, rad
};
using JointTrajectory = std::vector<TimedJoints>;

// How well a trajectory was followed: measured TCP pose against the
// reference at the same time, over the whole run including the settling.
struct TrackingReport {
  double max_position_error_m = 0.0;
  double mean_position_error_m = 0.0;
  double max_rotation_error_rad = 0.0;
  double mean_rotation_error_rad = 0.0;
  double final_position_error_m = 0.0;   // after settling at the last pose
  double final_rotation_error_rad = 0.0;
  double duration_s = 0.0;               // robot time the call took
  int samples = 0;
};

// Force-limited tracking of a path that touches a surface (a pen drawing on
// a board, a sponge pressed on a table). Along the unit push direction d
// (W), the tool leaves the path by an offset s (m, + = further along d):
//   F = -d . f_ext   the environment's push back on the tool and what it holds
//                    (N; a wrist force/torque sensor after gravity compensation;
//                    sim: the contact forces on the gripper and the held body),
//   ds/dt = clamp(admittance_m_s_per_n (force_n - F), -max_speed_m_s, advance_speed_m_s),
//   s in [-max_yield_m, max_advance_m].
// max_advance_m = 0: a force LIMIT (the tool yields when it pushes harder than
// force_n and returns to the path when it pushes less); > 0: a force TARGET
// (it also moves on along d, searching for the surface, when it pushes less).
struct ContactForceSpec {
  Eigen::Vector3d direction_W = -Eigen::Vector3d::UnitZ();  // unit; the way the tool pushes
  double force_n = 10.0;                 // N, > 0
  double max_advance_m = 0.0;            // m, >= 0
  double max_yield_m = 0.03;             // m, >= 0
  double admittance_m_s_per_n = 5e-4;    // (m/s) per N of force error
  double max_speed_m_s = 0.02;           // m/s, bound on the yield speed -ds/dt
  double advance_speed_m_s = 0.01;       // m/s, bound on ds/dt (the search: a gentle touchdown)
};

// What follow_pose_trajectory_in_contact did: the offset and the force.
struct ContactForceReport {
  double max_force_n = 0.0;      // largest F measured
  double mean_force_n = 0.0;     // mean F over the steps in contact (F > 0.5 N)
  double contact_fraction = 0.0;  // fraction of the steps in contact
  double min_offset_m = 0.0;     // most yielded (<= 0)
  double max_offset_m = 0.0;     // most advanced (>= 0)
  double final_offset_m = 0.0;   // at the end of the call
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  // Makes the robot ready for commands and holds its current pose (sim:
  // reset to the home configuration; hardware: connect, enable the drives).
  virtual Status start() = 0;
  // Holds still and refuses motion commands (kNotReady) until start().
  virtual Status stop() = 0;

  virtual int num_joints() const = 0;
  // Joint limits (rad), n each.
  virtual Eigen::VectorXd lower_limits() const = 0;
  virtual Eigen::VectorXd upper_limits() const = 0;

  virtual Status read_state(RobotState& state) = 0;

  // Follows timed TCP poses X_WG. Times are relative: the first pose is
  // commanded when the call starts, pose i at (t_i - t_0) later; between
  // poses the reference is the ScLERP of its neighbours. The first pose
  // must be near the current TCP pose (blend from it first: gift/motion).
  // Returns after the last pose is reached and settled; `report` (if not
  // null) gets the tracking error. Fails with kUnreachable, kJointLimit,
  // kCollision, kTimeout, kDiverged or kInvalidArgument, with a reason.
  virtual Status follow_pose_trajectory(const PoseTrajectory& trajectory,
                                        TrackingReport* report = nullptr) = 0;
  // follow_pose_trajectory with force-limited tracking along spec.direction_W
  // (ContactForceSpec above); the other five directions follow the path. The
  // tracking report is against the shifted reference. kInvalidArgument for a
  // bad spec; kNotReady when the robot cannot measure contact forces (the
  // default: a backend without a force sensor; then call
  // follow_pose_trajectory).
  virtual Status follow_pose_trajectory_in_contact(const PoseTrajectory& trajectory, const ContactForceSpec& spec,
                                                   TrackingReport* report = nullptr,
                                                   ContactForceReport* contact = nullptr) {
    (void)trajectory, (void)spec, (void)report, (void)contact;
    return Status::Error(StatusCode::kNotReady, "this robot has no contact force measurement");
  }
  // Same for joint positions (linear interpolation, same timing rules).
  virtual Status follow_joint_trajectory(const JointTrajectory& trajectory) = 0;

  // Holds the current reference for a while (robot time, s).
  virtual Status wait(double duration_s) = 0;

  // Moves both fingers to a pad distance (m) and returns when they stop;
  // kTimeout when something blocks them short of it.
  virtual Status move_gripper(double width_m) = 0;
  // Closes with a squeezing force (N, per finger) until the fingers stop;
  // kGraspFailed when nothing is held then.
  virtual Status grasp(double force_n) = 0;

  // One depth image from the wrist camera.
  virtual Status capture_depth(DepthImage& image) = 0;
};

}  // namespace gift
