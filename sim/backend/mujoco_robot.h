// The MuJoCo implementation of gift::RobotInterface.
//
// Control, every physics step (mj_step1 -> controls -> mj_step2):
//  - task space: differential IK (diff_ik.h) on the TCP site Jacobian
//    (mj_jacSite) turns the reference pose and twist into joint velocity
//    commands qd_d, integrated into joint targets q_d (clamped to the limits
//    and to max_lead_rad from q, against wind-up). The loop is closed on the
//    measured TCP pose: V = V_ff + K (X_ref (-) X_WG).
//  - joint impedance with gravity compensation on torque actuators:
//      tau = kp (q_d - q) + kd (qd_d - qd) + qfrc_bias,   ctrl = tau / gear
//    (MuJoCo clamps ctrl to the actuator's torque range).
//  - compliant mode (kinesthetic teaching): arm actuators at 0 and
//    qfrc_applied = qfrc_bias on the arm joints.
//  - gripper: one actuator per finger. Motor actuators get a force-limited
//    PD on the finger position; position-like (affine bias) actuators get
//    the target position. Grasping asks each finger for a constant closing
//    force f: motor ctrl = -f / gear; affine ctrl solves
//    gain ctrl + b0 + b1 q + b2 qd = -f (bounded by the ctrl range).
// Checks after every step: MuJoCo warning counters (d->warning), finite
// qpos/qvel, joint speed; any of them ends the call with kDiverged.
//
// Model vs data: the model is shared and never modified; start() resets
// this robot's mjData to the home configuration (the "home" keyframe if the
// model has one, else options.home_q, else qpos0).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "gift/robot/robot_interface.h"
#include "sim/backend/diff_ik.h"
#include "sim/camera/depth_camera.h"
#include "sim/world/mjcf_model.h"

namespace sim {

struct MujocoRobotOptions {
  // Names in the MJCF (defaults: models/README.md).
  std::vector<std::string> arm_joints = {"iiwa_joint1", "iiwa_joint2", "iiwa_joint3",
                                         "iiwa_joint4", "iiwa_joint5", "iiwa_joint6",
                                         "iiwa_joint7"};
  std::vector<std::string> arm_actuators = {"iiwa_torque1", "iiwa_torque2", "iiwa_torque3",
                                            "iiwa_torque4", "iiwa_torque5", "iiwa_torque6",
                                            "iiwa_torque7"};
  std::string tcp_site = "tcp";
  std::array<std::string, 2> finger_joints = {"pg70_finger_left", "pg70_finger_right"};
  std::array<std::string, 2> finger_actuators = {"pg70_left", "pg70_right"};
  // Pad distance (m) = finger_width_offset_m + finger_width_per_m * (q_left + q_right).
  double finger_width_offset_m = 0.0;
  double finger_width_per_m = 1.0;
  std::string camera = "wrist_camera";
  CameraOptions camera_options;        // 640 x 480, the MJCF camera's fovy
  DepthNoiseOptions depth_noise;       // sim/camera/depth_noise.h
  std::string home_keyframe = "home";
  std::vector<double> home_q;  // 7, rad; used when the model has no home keyframe

  // Joint impedance (N m/rad, N m s/rad), per arm joint.
  std::vector<double> kp = {4000, 4000, 2500, 2500, 1000, 600, 300};
  std::vector<double> kd = {150, 150, 90, 90, 35, 20, 10};
  // Joint speed limits (rad/s): iiwa 14 R820 85, 85, 100, 75, 130, 135, 135 deg/s (NOTES.md),
  // times velocity_limit_fraction.
  std::vector<double> qd_max = {1.4835, 1.4835, 1.7453, 1.3090, 2.2689, 2.3562, 2.3562};
  double velocity_limit_fraction = 0.9;
  double max_lead_rad = 0.15;           // |q_d - q| bound (anti wind-up)
  double position_gain_per_s = 12.0;    // K on the position error (1/s)
  double rotation_gain_per_s = 12.0;    // K on the rotation error (1/s)
  DiffIkOptions ik;                     // damping, posture gain, limit margin
  std::vector<double> posture_q;        // 7, rad; empty = home

  // Finishing a motion: settle until inside these, at most settle_timeout_s.
  double position_tolerance_m = 0.0005;
  double rotation_tolerance_rad = 0.0035;  // 0.2 deg
  double settle_timeout_s = 2.0;
  double unreachable_error_m = 0.005;      // still this far after settling: unreachable
  double max_start_deviation_m = 0.02;     // first trajectory pose vs the current pose
  double max_start_deviation_rad = 0.09;   // 5 deg
  double max_joint_speed = 20.0;           // rad/s; beyond it the run has diverged

  // Gripper (motor actuators): PD to the width target, force-limited.
  double finger_kp = 2000.0;         // N/m
  double finger_kd = 40.0;           // N s/m
  double finger_max_force_n = 100.0;
  double gripper_timeout_s = 1.5;
  double gripper_settle_speed = 0.002;  // m/s: fingers count as stopped below it
  double gripper_width_tolerance_m = 0.001;
  // Grasping (force mode) closes each finger at most this fast until it
  // stalls on the object, then squeezes with the constant grasp force, as a
  // servo gripper limits its gripping speed to keep the impact small.
  // Unlimited, the constant force slams the pads shut at 1-2 m/s: a 10 g
  // lying marker (D2 markers_01) was knocked out of the jaws and thrown off
  // the table; the slam pitched the screwdriver markers_05 3 deg in the pads
  // (its tip 7 mm off the square) and, at 80 N, shot it 12 mm up them.
  // 0.05 once made D1 blocks_04 seed 2 slip; since the D1 grasp depth and
  // judge fixes (session 6) D1 holds with it (4/4 and ci 2/2, session 7).
  // m/s per finger; <= 0: unlimited (the behaviour of sessions 1-6).
  double grasp_closing_speed_m_s = 0.05;
  // The part of the grasp force a position-like finger servo cannot give
  // (its target stops at the closed stop, so it pushes at most kp q: 15-23 N
  // on a 10-15 mm marker against the 40 N asked; the marker slid 10-15 mm
  // up the pads when its nib met the board, the screwdriver markers_05
  // turned in them) is applied on the joint: with the speed limit always,
  // unlimited only while the finger touches an object.
  bool grasp_full_force_below_stop = true;
};

class MujocoRobot : public gift::RobotInterface {
 public:
  // Throws gift::InputError when a named joint/actuator/site is missing or
  // an arm actuator is not a torque actuator.
  MujocoRobot(ModelPtr model, MujocoRobotOptions options = {});
  ~MujocoRobot() override;
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  // gift::RobotInterface
  gift::Status start() override;
  gift::Status stop() override;
  int num_joints() const override { return int(arm_qpos_.size()); }
  Eigen::VectorXd lower_limits() const override { return lower_; }
  Eigen::VectorXd upper_limits() const override { return upper_; }
  gift::Status read_state(gift::RobotState& state) override;
  gift::Status follow_pose_trajectory(const gift::PoseTrajectory& trajectory,
                                      gift::TrackingReport* report = nullptr) override;
  // Force-limited tracking (robot_interface.h): the push F is measured from
  // the contacts (contact_force.h: environment_force_W) after every step.
  gift::Status follow_pose_trajectory_in_contact(const gift::PoseTrajectory& trajectory,
                                                 const gift::ContactForceSpec& spec,
                                                 gift::TrackingReport* report = nullptr,
                                                 gift::ContactForceReport* contact = nullptr) override;
  gift::Status follow_joint_trajectory(const gift::JointTrajectory& trajectory) override;
  gift::Status wait(double duration_s) override;
  gift::Status move_gripper(double width_m) override;
  gift::Status grasp(double force_n) override;
  gift::Status capture_depth(gift::DepthImage& image) override;

  // ---- Bench-only (not in the interface) ----
  // start() with a seed: the home configuration gets N(0, home_noise_rad^2)
  // per arm joint from a std::mt19937_64(seed) (0 rad: exactly home).
  gift::Status start(unsigned seed, double home_noise_rad);
  // Compliant mode for kinesthetic teaching (arm torques off, gravity
  // compensated) until a motion call or hold_current() takes over.
  void set_compliant(bool compliant);
  // Task-space hold of the current TCP pose.
  void hold_current();
  // Steps the physics with the current mode for a while (like wait()).
  gift::Status step_for(double duration_s);
  // pre_step: called before every physics step, may change the state
  // (scene scripting: pinning a block, moving a mocap hand).
  // observer: called after mj_step1, when the kinematics (site poses,
  // contacts) are those of the state at d->time (recording).
  using StepHook = std::function<void(const mjModel*, mjData*)>;
  void set_pre_step(StepHook hook) { pre_step_ = std::move(hook); }
  void set_observer(StepHook hook) { observer_ = std::move(hook); }
  // Non-blocking gripper commands (the physics runs on in the caller's
  // loop, e.g. while a teaching hand keeps moving).
  void command_gripper_width(double width_m);
  void command_gripper_force(double force_n);
  // Depth capture: by default a sim::DepthSensor on options.camera (created
  // on the first capture: the GL context costs tens of ms). A renderer set
  // here replaces it (tests, other sensors).
  using DepthRenderer = std::function<gift::Status(const mjModel*, mjData*, gift::DepthImage&)>;
  void set_depth_renderer(DepthRenderer renderer) { depth_renderer_ = std::move(renderer); }

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  double time_s() const { return data_->time; }
  // Current TCP pose from the site (forward kinematics of the current qpos).
  gift::DualQuaternion tcp_pose();
  int tcp_site_id() const { return site_; }
  double gripper_width_m() const;
  bool object_held() const;
  // Body touched by both fingers' geoms (-1 if none); never the robot or a
  // static body (one welded to the world, like the table).
  int held_body() const;
  // The environment's force on the gripper, arm and held body (N, W; contact_force.h).
  Eigen::Vector3d environment_force_W() const;
  // True when body `b` belongs to the robot (arm or gripper).
  bool is_robot_body(int b) const { return robot_body_[size_t(b)] != 0; }

 private:
  enum class ArmMode { kPoseHold, kJointHold, kCompliant };
  enum class GripperMode { kWidth, kForce };

  gift::Status step_once();
  void compute_arm_controls();
  void compute_gripper_controls();
  gift::Status check_health();
  gift::Status check_collision() const;
  gift::DualQuaternion site_pose_now() const;  // from d->site_xpos/xmat (valid after step1)
  Eigen::VectorXd arm_q() const;
  Eigen::VectorXd arm_qd() const;
  gift::Status run_gripper_until_stopped(double target_width_m, bool squeeze);
  // Finger f's subtree touches a movable non-robot body (contacts of the last mj_step1).
  bool finger_touches_object(int f) const;
  // follow_pose_trajectory, with force-limited tracking when spec is given.
  gift::Status follow_impl(const gift::PoseTrajectory& trajectory, gift::TrackingReport* report,
                           const gift::ContactForceSpec* spec, gift::ContactForceReport* contact);

  ModelPtr model_;
  MujocoRobotOptions options_;
  mjData* data_ = nullptr;
  bool started_ = false;

  std::vector<int> arm_qpos_, arm_dof_, arm_act_;
  std::array<int, 2> finger_qpos_{}, finger_dof_{}, finger_act_{}, finger_body_{};
  std::array<bool, 2> finger_is_motor_{};
  int site_ = -1;
  int camera_ = -1;
  std::vector<char> robot_body_, gripper_body_;
  std::array<std::vector<char>, 2> finger_subtree_;
  Eigen::VectorXd lower_, upper_, qd_max_, kp_, kd_, posture_q_, home_q_;
  std::vector<double> finger_lo_, finger_hi_;

  // Controller state.
  ArmMode arm_mode_ = ArmMode::kPoseHold;
  gift::DualQuaternion X_ref_;
  Eigen::Matrix<double, 6, 1> V_ff_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd q_d_, qd_d_;
  Eigen::VectorXi at_limit_;
  GripperMode gripper_mode_ = GripperMode::kWidth;
  double gripper_target_width_m_ = 0.0;
  double gripper_force_n_ = 0.0;
  std::array<double, 2> grasp_ref_q_{};  // force mode: the speed-limited closing reference (finger q)
  std::array<bool, 2> grasp_stalled_{};  // force mode: the finger has stalled (constant force until the next grasp)
  std::array<int, mjNWARNING> warnings_seen_{};

  Eigen::MatrixXd jac_;  // 6 x nv scratch
  StepHook pre_step_, observer_;
  double last_position_error_m_ = 0.0;   // of the last task-space control step
  double last_rotation_error_rad_ = 0.0;
  DepthRenderer depth_renderer_;
  std::unique_ptr<DepthSensor> depth_sensor_;
};

}  // namespace sim
