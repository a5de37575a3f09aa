#include "sim/backend/mujoco_robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "gift/core/error.h"
#include "gift/core/format_number.h"
#include "gift/core/screw.h"
#include "gift/robot/contact_offset.h"
#include "sim/backend/contact_force.h"

namespace sim {
namespace {

using gift::Status;
using gift::StatusCode;

const char* warning_name(int i) {
  switch (i) {
    case mjWARN_INERTIA: return "(near) singular inertia matrix";
    case mjWARN_CONTACTFULL: return "too many contacts";
    case mjWARN_CNSTRFULL: return "too many constraints";
    case mjWARN_VGEOMFULL: return "too many visual geoms";
    case mjWARN_BADQPOS: return "bad number in qpos";
    case mjWARN_BADQVEL: return "bad number in qvel";
    case mjWARN_BADQACC: return "bad number in qacc";
    case mjWARN_BADCTRL: return "bad number in ctrl";
    default: return "unknown warning";
  }
}

// Rotation vector (rad, world frame) taking q to q_ref: log(q_ref q*).
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& q_ref, const Eigen::Quaterniond& q) {
  Eigen::Quaterniond e = q_ref * q.conjugate();
  if (e.w() < 0.0) e.coeffs() = -e.coeffs();
  const double s = e.vec().norm();
  if (s < 1e-12) return 2.0 * e.vec();
  return (2.0 * std::atan2(s, e.w()) / s) * e.vec();
}

int require_id(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw gift::InputError(std::string(what) + " '" + name + "'", "not found in the model",
                           "check the names in models/README.md or the robot options");
  }
  return id;
}

bool in_subtree(const mjModel* m, int body, int root) {
  while (body > 0 && body != root) body = m->body_parentid[body];
  return body == root;
}

bool trajectory_times_ok(const std::vector<double>& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) return false;
    if (i > 0 && !(t[i] > t[i - 1])) return false;
  }
  return true;
}

}  // namespace

MujocoRobot::MujocoRobot(ModelPtr model, MujocoRobotOptions options)
    : model_(std::move(model)), options_(std::move(options)) {
  if (!model_) throw gift::InputError("robot model", "is null");
  const mjModel* m = model_.get();
  const int n = int(options_.arm_joints.size());
  if (n == 0 || int(options_.arm_actuators.size()) != n) {
    throw gift::InputError("robot options", "need one actuator per arm joint");
  }
  auto per_joint = [&](const std::vector<double>& v, const char* name) {
    if (int(v.size()) != n) {
      throw gift::InputError(std::string("robot option '") + name + "'",
                             "needs " + std::to_string(n) + " values");
    }
    return Eigen::Map<const Eigen::VectorXd>(v.data(), n).eval();
  };
  kp_ = per_joint(options_.kp, "kp");
  kd_ = per_joint(options_.kd, "kd");
  qd_max_ = per_joint(options_.qd_max, "qd_max") * options_.velocity_limit_fraction;
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int j = require_id(m, mjOBJ_JOINT, options_.arm_joints[i], "arm joint");
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw gift::InputError("arm joint '" + options_.arm_joints[i] + "'", "is not a hinge");
    }
    if (!m->jnt_limited[j]) {
      throw gift::InputError("arm joint '" + options_.arm_joints[i] + "'", "has no range",
                             "set limited=\"true\" and range in the MJCF");
    }
    arm_qpos_.push_back(m->jnt_qposadr[j]);
    arm_dof_.push_back(m->jnt_dofadr[j]);
    lower_[i] = m->jnt_range[2 * j];
    upper_[i] = m->jnt_range[2 * j + 1];
    const int a = require_id(m, mjOBJ_ACTUATOR, options_.arm_actuators[i], "arm actuator");
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j ||
        m->actuator_biastype[a] != mjBIAS_NONE || m->actuator_dyntype[a] != mjDYN_NONE ||
        m->actuator_gaintype[a] != mjGAIN_FIXED) {
      throw gift::InputError("arm actuator '" + options_.arm_actuators[i] + "'",
                             "is not a torque (motor) actuator on joint '" +
                                 options_.arm_joints[i] + "'");
    }
    arm_act_.push_back(a);
  }
  site_ = require_id(m, mjOBJ_SITE, options_.tcp_site, "TCP site");
  camera_ = mj_name2id(m, mjOBJ_CAMERA, options_.camera.c_str());  // optional

  for (int f = 0; f < 2; ++f) {
    const int j = require_id(m, mjOBJ_JOINT, options_.finger_joints[f], "finger joint");
    if (m->jnt_type[j] != mjJNT_SLIDE) {
      throw gift::InputError("finger joint '" + options_.finger_joints[f] + "'", "is not a slide joint");
    }
    finger_qpos_[f] = m->jnt_qposadr[j];
    finger_dof_[f] = m->jnt_dofadr[j];
    finger_body_[f] = m->jnt_bodyid[j];
    finger_lo_.push_back(m->jnt_limited[j] ? m->jnt_range[2 * j] : -1.0);
    finger_hi_.push_back(m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : 1.0);
    const int a = require_id(m, mjOBJ_ACTUATOR, options_.finger_actuators[f], "finger actuator");
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) {
      throw gift::InputError("finger actuator '" + options_.finger_actuators[f] + "'",
                             "does not drive joint '" + options_.finger_joints[f] + "'");
    }
    finger_act_[f] = a;
    finger_is_motor_[f] = m->actuator_biastype[a] == mjBIAS_NONE;
  }

  // Robot bodies: the subtree of the first arm link's parent (the base)
  // unless that is the world. Gripper: the subtree of the TCP site's body.
  const int link1 = m->jnt_bodyid[m->dof_jntid[arm_dof_[0]]];
  const int base = m->body_parentid[link1] > 0 ? m->body_parentid[link1] : link1;
  const int hand = m->site_bodyid[site_];
  robot_body_.assign(size_t(m->nbody), 0);
  gripper_body_.assign(size_t(m->nbody), 0);
  for (int f = 0; f < 2; ++f) finger_subtree_[f].assign(size_t(m->nbody), 0);
  for (int b = 1; b < m->nbody; ++b) {
    robot_body_[b] = in_subtree(m, b, base);
    gripper_body_[b] = in_subtree(m, b, hand);
    for (int f = 0; f < 2; ++f) finger_subtree_[f][b] = in_subtree(m, b, finger_body_[f]);
  }

  home_q_.resize(n);
  const int key = mj_name2id(m, mjOBJ_KEY, options_.home_keyframe.c_str());
  if (key >= 0) {
    for (int i = 0; i < n; ++i) home_q_[i] = m->key_qpos[key * m->nq + arm_qpos_[i]];
  } else if (!options_.home_q.empty()) {
    home_q_ = per_joint(options_.home_q, "home_q");
  } else {
    for (int i = 0; i < n; ++i) home_q_[i] = m->qpos0[arm_qpos_[i]];
  }
  posture_q_ = options_.posture_q.empty() ? home_q_ : per_joint(options_.posture_q, "posture_q");
  q_d_ = home_q_;
  qd_d_ = Eigen::VectorXd::Zero(n);
  at_limit_ = Eigen::VectorXi::Zero(n);
  jac_.resize(6, m->nv);
  data_ = mj_makeData(m);
}

MujocoRobot::~MujocoRobot() {
  if (data_) mj_deleteData(data_);
}

Status MujocoRobot::start() { return start(0, 0.0); }

Status MujocoRobot::start(unsigned seed, double home_noise_rad) {
  const mjModel* m = model_.get();
  const int key = mj_name2id(m, mjOBJ_KEY, options_.home_keyframe.c_str());
  if (key >= 0) {
    mj_resetDataKeyframe(m, data_, key);
  } else {
    mj_resetData(m, data_);
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < num_joints(); ++i) {
    double q = home_q_[i];
    if (home_noise_rad > 0.0) q += home_noise_rad * normal(rng);
    data_->qpos[arm_qpos_[i]] = std::clamp(q, lower_[i], upper_[i]);
  }
  mj_forward(m, data_);
  warnings_seen_.fill(0);
  for (int i = 0; i < mjNWARNING; ++i) warnings_seen_[i] = data_->warning[i].number;
  q_d_ = arm_q();
  qd_d_.setZero();
  at_limit_.setZero();
  X_ref_ = site_pose_now();
  V_ff_.setZero();
  arm_mode_ = ArmMode::kPoseHold;
  gripper_mode_ = GripperMode::kWidth;
  gripper_target_width_m_ = gripper_width_m();
  // A new trial: the depth noise stream restarts from its seed (same seed, same images).
  if (depth_sensor_) depth_sensor_->reset();
  started_ = true;
  return check_health();
}

Status MujocoRobot::stop() {
  started_ = false;
  return Status::Ok();
}

Eigen::VectorXd MujocoRobot::arm_q() const {
  Eigen::VectorXd q(num_joints());
  for (int i = 0; i < num_joints(); ++i) q[i] = data_->qpos[arm_qpos_[i]];
  return q;
}

Eigen::VectorXd MujocoRobot::arm_qd() const {
  Eigen::VectorXd qd(num_joints());
  for (int i = 0; i < num_joints(); ++i) qd[i] = data_->qvel[arm_dof_[i]];
  return qd;
}

gift::DualQuaternion MujocoRobot::site_pose_now() const {
  const mjtNum* p = data_->site_xpos + 3 * site_;
  const mjtNum* R = data_->site_xmat + 9 * site_;
  Eigen::Matrix3d Rm;
  Rm << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  Eigen::Quaterniond q(Rm);
  q.normalize();
  return gift::DualQuaternion::from_position_quaternion(Eigen::Vector3d(p[0], p[1], p[2]), q);
}

gift::DualQuaternion MujocoRobot::tcp_pose() {
  mj_kinematics(model_.get(), data_);  // derived positions only; the next step recomputes them
  return site_pose_now();
}

double MujocoRobot::gripper_width_m() const {
  return options_.finger_width_offset_m +
         options_.finger_width_per_m * (data_->qpos[finger_qpos_[0]] + data_->qpos[finger_qpos_[1]]);
}

int MujocoRobot::held_body() const {
  const mjModel* m = model_.get();
  // Bodies touched by each finger (a contact list is short: a linear scan).
  std::vector<int> touched[2];
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (con.dist > 0.0) continue;
    const int b1 = m->geom_bodyid[con.geom1];
    const int b2 = m->geom_bodyid[con.geom2];
    // Static bodies (welded to the world: the table) cannot be held.
    for (int f = 0; f < 2; ++f) {
      if (finger_subtree_[f][b1] && !robot_body_[b2] && m->body_weldid[b2] != 0) touched[f].push_back(b2);
      if (finger_subtree_[f][b2] && !robot_body_[b1] && m->body_weldid[b1] != 0) touched[f].push_back(b1);
    }
  }
  for (int b : touched[0]) {
    if (std::find(touched[1].begin(), touched[1].end(), b) != touched[1].end()) return b;
  }
  return -1;
}

bool MujocoRobot::object_held() const { return held_body() >= 0; }

bool MujocoRobot::finger_touches_object(int f) const {
  const mjModel* m = model_.get();
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (con.dist > 0.0) continue;
    const int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
    if (finger_subtree_[size_t(f)][b1] && !robot_body_[b2] && m->body_weldid[b2] != 0) return true;
    if (finger_subtree_[size_t(f)][b2] && !robot_body_[b1] && m->body_weldid[b1] != 0) return true;
  }
  return false;
}

Status MujocoRobot::read_state(gift::RobotState& state) {
  if (!started_) return Status::Error(StatusCode::kNotReady, "robot not started");
  state.t_s = data_->time;
  state.joints.q = arm_q();
  state.joints.qd = arm_qd();
  state.X_WG = tcp_pose();
  state.gripper_width_m = gripper_width_m();
  state.object_held = object_held();
  return Status::Ok();
}

void MujocoRobot::set_compliant(bool compliant) {
  if (compliant) {
    arm_mode_ = ArmMode::kCompliant;
  } else {
    hold_current();
  }
}

void MujocoRobot::hold_current() {
  X_ref_ = tcp_pose();
  V_ff_.setZero();
  q_d_ = arm_q();
  qd_d_.setZero();
  arm_mode_ = ArmMode::kPoseHold;
}

void MujocoRobot::compute_arm_controls() {
  const mjModel* m = model_.get();
  const int n = num_joints();
  const Eigen::VectorXd q = arm_q();
  const Eigen::VectorXd qd = arm_qd();
  if (arm_mode_ == ArmMode::kCompliant) {
    for (int i = 0; i < n; ++i) {
      data_->ctrl[arm_act_[i]] = 0.0;
      data_->qfrc_applied[arm_dof_[i]] = data_->qfrc_bias[arm_dof_[i]];
    }
    q_d_ = q;
    qd_d_.setZero();
    return;
  }
  const double dt = m->opt.timestep;
  if (arm_mode_ == ArmMode::kPoseHold) {
    const gift::DualQuaternion X = site_pose_now();
    const Eigen::Vector3d e_p = X_ref_.translation() - X.translation();
    const Eigen::Vector3d e_r = rotation_error(X_ref_.rotation(), X.rotation());
    last_position_error_m_ = e_p.norm();
    last_rotation_error_rad_ = e_r.norm();
    Eigen::Matrix<double, 6, 1> V = V_ff_;
    V.head<3>() += options_.position_gain_per_s * e_p;
    V.tail<3>() += options_.rotation_gain_per_s * e_r;
    // mj_jacSite: 3 x nv row-major translational and rotational Jacobians.
    Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
    mj_jacSite(m, data_, jp.data(), jr.data(), site_);
    Eigen::MatrixXd J(6, n);
    for (int i = 0; i < n; ++i) {
      J.block<3, 1>(0, i) = jp.col(arm_dof_[i]);
      J.block<3, 1>(3, i) = jr.col(arm_dof_[i]);
    }
    const DiffIkResult ik =
        solve_diff_ik(J, V, q_d_, posture_q_, lower_, upper_, qd_max_, dt, options_.ik);
    qd_d_ = ik.qd;
    at_limit_ = ik.at_limit;
    q_d_ += qd_d_ * dt;
    for (int i = 0; i < n; ++i) {
      q_d_[i] = std::clamp(q_d_[i], lower_[i], upper_[i]);
      q_d_[i] = std::clamp(q_d_[i], q[i] - options_.max_lead_rad, q[i] + options_.max_lead_rad);
    }
  }
  // Joint impedance with gravity (and Coriolis) compensation.
  for (int i = 0; i < n; ++i) {
    const int a = arm_act_[i];
    const double tau = kp_[i] * (q_d_[i] - q[i]) + kd_[i] * (qd_d_[i] - qd[i]) +
                       data_->qfrc_bias[arm_dof_[i]];
    data_->ctrl[a] = tau / (m->actuator_gear[6 * a] * m->actuator_gainprm[mjNGAIN * a]);
    data_->qfrc_applied[arm_dof_[i]] = 0.0;
  }
}

void MujocoRobot::compute_gripper_controls() {
  const mjModel* m = model_.get();
  // Equal finger openings: q_f = (width - offset) / (2 per_m).
  const double sign = options_.finger_width_per_m >= 0.0 ? 1.0 : -1.0;
  for (int f = 0; f < 2; ++f) {
    const int a = finger_act_[f];
    const double q = data_->qpos[finger_qpos_[f]];
    const double qd = data_->qvel[finger_dof_[f]];
    double q_target = (gripper_target_width_m_ - options_.finger_width_offset_m) /
                      (2.0 * options_.finger_width_per_m);
    q_target = std::clamp(q_target, finger_lo_[f], finger_hi_[f]);
    const double scale = m->actuator_gear[6 * a] * m->actuator_gainprm[mjNGAIN * a];
    // Force mode: a closing reference moves towards closed at
    // grasp_closing_speed_m_s (a servo gripper's bounded gripping speed);
    // each finger gets the grasp force or its servo's pull to that
    // reference, whichever closes less. The reference may run past the
    // closed stop (a stalled finger is squeezed with the full force once it
    // leads by grasp_force / kp), never further.
    const double v_close = options_.grasp_closing_speed_m_s;
    // Once the reference leads a stalled finger by the full force, the grasp
    // is the plain constant force (latched until the next grasp).
    const bool limited = gripper_mode_ == GripperMode::kForce && v_close > 0.0 && !grasp_stalled_[size_t(f)];
    const double kp_servo = finger_is_motor_[f] ? options_.finger_kp
                                                : -m->actuator_biasprm[mjNBIAS * a + 1] * m->actuator_gear[6 * a];
    if (limited && kp_servo > 0.0) {
      const double step = v_close * m->opt.timestep, lead = gripper_force_n_ / kp_servo;
      double& r = grasp_ref_q_[size_t(f)];
      r = sign > 0 ? std::max(r - step, q - lead) : std::min(r + step, q + lead);
    }
    const double q_ref = grasp_ref_q_[size_t(f)];
    // The closing force asked (N along the joint; closing is -sign).
    double f_close = -sign * gripper_force_n_;
    if (limited && kp_servo > 0.0) {
      const double servo = kp_servo * (q_ref - q);
      if (sign > 0 ? servo <= f_close : servo >= f_close) grasp_stalled_[size_t(f)] = true;
      f_close = sign > 0 ? std::max(f_close, servo) : std::min(f_close, servo);
    }
    if (finger_is_motor_[f]) {
      double force;
      if (gripper_mode_ == GripperMode::kForce) {
        force = f_close - (limited ? options_.finger_kd * qd : 0.0);
      } else {
        force = options_.finger_kp * (q_target - q) - options_.finger_kd * qd;
        force = std::clamp(force, -options_.finger_max_force_n, options_.finger_max_force_n);
      }
      data_->ctrl[a] = force / scale;
      data_->qfrc_applied[finger_dof_[f]] = 0.0;
    } else if (gripper_mode_ == GripperMode::kForce) {
      // Actuator force = gear (gain ctrl + b0 + b1 q + b2 qd) (affine bias).
      // The constant force cancels the qd term too; while closing at the
      // limited speed the servo's damping b2 qd stays.
      const mjtNum* b = m->actuator_biasprm + mjNBIAS * a;
      const double gear = m->actuator_gear[6 * a], gain = m->actuator_gainprm[mjNGAIN * a];
      double ctrl = (f_close / gear - b[0] - b[1] * q - (limited ? 0.0 : b[2] * qd)) / gain;
      if (m->actuator_ctrllimited[a]) {
        ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
      }
      data_->ctrl[a] = ctrl;
      // The servo's target cannot pass the closed stop (ctrl >= 0), so it
      // pushes at most kp q: 18 N for a 12 mm marker against the 40 N asked,
      // and the marker slid 15 mm up the pads when its nib met the board.
      // The rest of the asked force is applied on the joint, within the
      // actuator's force range (zero when the servo can deliver it).
      // Unlimited closing: only while the finger touches an object (the last
      // mm, in contact), never on the way: undamped, the full force slammed
      // the pads onto a lying marker and knocked it away (D2 demo).
      double extra = 0.0;
      if (options_.grasp_full_force_below_stop && (v_close > 0.0 || finger_touches_object(f))) {
        const double servo = gear * (gain * ctrl + b[0] + b[1] * q + (limited ? 0.0 : b[2] * qd));
        extra = f_close - servo;
        if (m->actuator_forcelimited[a]) {
          const double lo = m->actuator_forcerange[2 * a] * gear, hi = m->actuator_forcerange[2 * a + 1] * gear;
          extra = std::clamp(servo + extra, std::min(lo, hi), std::max(lo, hi)) - servo;
        }
      }
      data_->qfrc_applied[finger_dof_[f]] = extra;
    } else {
      data_->ctrl[a] = q_target;
      data_->qfrc_applied[finger_dof_[f]] = 0.0;
    }
  }
}

Status MujocoRobot::check_health() {
  const mjModel* m = model_.get();
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data_->warning[i].number != warnings_seen_[i]) {
      warnings_seen_[i] = data_->warning[i].number;
      if (i == mjWARN_VGEOMFULL) continue;  // rendering only
      started_ = false;
      return Status::Error(StatusCode::kDiverged,
                           std::string("MuJoCo warning: ") + warning_name(i) + " (index " +
                               std::to_string(data_->warning[i].lastinfo) + ") at t = " +
                               gift::format_numbers("%.3f s", data_->time));
    }
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(data_->qpos[i])) {
      started_ = false;
      return Status::Error(StatusCode::kDiverged, "qpos[" + std::to_string(i) + "] is not finite");
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(data_->qvel[i])) {
      started_ = false;
      return Status::Error(StatusCode::kDiverged, "qvel[" + std::to_string(i) + "] is not finite");
    }
  }
  for (int i = 0; i < num_joints(); ++i) {
    if (std::abs(data_->qvel[arm_dof_[i]]) > options_.max_joint_speed) {
      started_ = false;
      return Status::Error(StatusCode::kDiverged,
                           "arm joint " + std::to_string(i + 1) + " speed " +
                               gift::format_numbers("%.1f rad/s exceeds %.1f rad/s", std::abs(data_->qvel[arm_dof_[i]]),
                                   options_.max_joint_speed));
    }
  }
  return Status::Ok();
}

Status MujocoRobot::check_collision() const {
  const mjModel* m = model_.get();
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (con.dist > -0.001) continue;  // touching lightly is not a collision
    const int b1 = m->geom_bodyid[con.geom1];
    const int b2 = m->geom_bodyid[con.geom2];
    const bool arm1 = robot_body_[b1] && !gripper_body_[b1];
    const bool arm2 = robot_body_[b2] && !gripper_body_[b2];
    if (!arm1 && !arm2) continue;
    const char* n1 = mj_id2name(m, mjOBJ_BODY, b1);
    const char* n2 = mj_id2name(m, mjOBJ_BODY, b2);
    return Status::Error(StatusCode::kCollision,
                         std::string("arm body '") + (arm1 ? (n1 ? n1 : "?") : (n2 ? n2 : "?")) +
                             "' touches '" + (arm1 ? (n2 ? n2 : "?") : (n1 ? n1 : "?")) + "' at t = " +
                             gift::format_numbers("%.3f s", data_->time));
  }
  return Status::Ok();
}

Status MujocoRobot::step_once() {
  const mjModel* m = model_.get();
  if (pre_step_) pre_step_(m, data_);
  mj_step1(m, data_);
  if (observer_) observer_(m, data_);
  compute_arm_controls();
  compute_gripper_controls();
  mj_step2(m, data_);
  return check_health();
}

Status MujocoRobot::step_for(double duration_s) {
  if (!started_) return Status::Error(StatusCode::kNotReady, "robot not started");
  const double dt = model_->opt.timestep;
  const long steps = std::lround(duration_s / dt);
  for (long k = 0; k < steps; ++k) {
    Status s = step_once();
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status MujocoRobot::wait(double duration_s) {
  if (!std::isfinite(duration_s) || duration_s < 0.0) {
    return Status::Error(StatusCode::kInvalidArgument, "wait duration must be finite and >= 0");
  }
  return step_for(duration_s);
}

Eigen::Vector3d MujocoRobot::environment_force_W() const {
  return sim::environment_force_W(model_.get(), data_, robot_body_, held_body());
}

Status MujocoRobot::follow_pose_trajectory(const gift::PoseTrajectory& trajectory,
                                           gift::TrackingReport* report) {
  return follow_impl(trajectory, report, nullptr, nullptr);
}

Status MujocoRobot::follow_pose_trajectory_in_contact(const gift::PoseTrajectory& trajectory,
                                                      const gift::ContactForceSpec& spec,
                                                      gift::TrackingReport* report,
                                                      gift::ContactForceReport* contact) {
  const std::string bad = gift::check_contact_force_spec(spec);
  if (!bad.empty()) return Status::Error(StatusCode::kInvalidArgument, bad);
  return follow_impl(trajectory, report, &spec, contact);
}

Status MujocoRobot::follow_impl(const gift::PoseTrajectory& trajectory, gift::TrackingReport* report,
                                const gift::ContactForceSpec* spec, gift::ContactForceReport* contact) {
  if (!started_) return Status::Error(StatusCode::kNotReady, "robot not started");
  if (trajectory.empty()) return Status::Error(StatusCode::kInvalidArgument, "empty trajectory");
  std::vector<double> times;
  for (size_t i = 0; i < trajectory.size(); ++i) {
    times.push_back(trajectory[i].t_s);
    if (!trajectory[i].X_WG.all_finite()) {
      return Status::Error(StatusCode::kInvalidArgument,
                           "trajectory pose " + std::to_string(i) + " is not finite (NaN or Inf)");
    }
    if (!trajectory[i].X_WG.is_unit(1e-6)) {
      return Status::Error(StatusCode::kInvalidArgument,
                           "trajectory pose " + std::to_string(i) + " is not a unit dual quaternion");
    }
  }
  if (!trajectory_times_ok(times)) {
    return Status::Error(StatusCode::kInvalidArgument,
                         "trajectory times must be finite and strictly increasing");
  }
  const gift::DualQuaternion X_now = tcp_pose();
  const double dev_m = gift::translation_distance(X_now, trajectory[0].X_WG);
  const double dev_rad = gift::rotation_angle_between(X_now, trajectory[0].X_WG);
  if (dev_m > options_.max_start_deviation_m || dev_rad > options_.max_start_deviation_rad) {
    return Status::Error(StatusCode::kInvalidArgument,
                         gift::format_numbers("first pose is %.1f mm / %.1f deg from the current TCP pose", 1e3 * dev_m,
                             dev_rad * 180.0 / M_PI) +
                             "; blend from the current pose first (gift/motion/blend.h)");
  }
  if (arm_mode_ != ArmMode::kPoseHold) {
    q_d_ = arm_q();
    qd_d_.setZero();
  }
  arm_mode_ = ArmMode::kPoseHold;

  const double dt = model_->opt.timestep;
  const double t0 = trajectory.front().t_s;
  const double T = trajectory.back().t_s - t0;
  size_t seg = 0;
  // Reference pose at relative time t (ScLERP inside a segment).
  auto reference = [&](double t) {
    const double ta = t0 + std::clamp(t, 0.0, T);
    while (seg + 1 < trajectory.size() && trajectory[seg + 1].t_s < ta) ++seg;
    if (seg + 1 >= trajectory.size()) return trajectory.back().X_WG;
    const double u = (ta - trajectory[seg].t_s) / (trajectory[seg + 1].t_s - trajectory[seg].t_s);
    return gift::sclerp(trajectory[seg].X_WG, trajectory[seg + 1].X_WG, std::clamp(u, 0.0, 1.0))
        .normalized();
  };

  gift::TrackingReport r;
  double sum_p = 0.0, sum_r = 0.0;
  const double t_start = data_->time;
  gift::DualQuaternion X_cur = reference(0.0);
  // Force-limited tracking: the reference moved by s along the push direction.
  gift::ContactOffset offset(spec ? *spec : gift::ContactForceSpec{});
  const auto finish_contact = [&]() {
    if (spec && contact) *contact = offset.report();
  };
  for (long k = 0;; ++k) {
    const double t = k * dt;
    const gift::DualQuaternion X_next = reference(t + dt);
    X_ref_ = X_cur;
    if (t < T) {
      V_ff_.head<3>() = (X_next.translation() - X_cur.translation()) / dt;
      V_ff_.tail<3>() = rotation_error(X_next.rotation(), X_cur.rotation()) / dt;
    } else {
      V_ff_.setZero();
    }
    if (spec) {
      // The push of the last step's contacts (the state the controller sees).
      const double F = -spec->direction_W.dot(environment_force_W());
      offset.note(F);
      const double s_m = offset.update(F, dt);
      X_ref_ = (gift::DualQuaternion::from_translation(s_m * spec->direction_W) * X_cur).normalized();
      V_ff_.head<3>() += offset.speed_m_s() * spec->direction_W;
      // GIFT_CONTACT_DEBUG=N: the push and the offset every N steps.
      static const long debug_every = std::getenv("GIFT_CONTACT_DEBUG") ? std::max(1L, std::atol(std::getenv("GIFT_CONTACT_DEBUG"))) : 0;
      if (debug_every > 0 && k % debug_every == 0)
        std::fprintf(stderr, "contact t %.3f F %.2f N (target %.1f) offset %.2f mm\n", data_->time, F, spec->force_n, 1e3 * s_m);
    }
    Status s = step_once();
    if (!s.ok()) return finish_contact(), s;
    // Errors of the state the controller just saw (kinematics of step1).
    r.max_position_error_m = std::max(r.max_position_error_m, last_position_error_m_);
    r.max_rotation_error_rad = std::max(r.max_rotation_error_rad, last_rotation_error_rad_);
    sum_p += last_position_error_m_;
    sum_r += last_rotation_error_rad_;
    ++r.samples;
    s = check_collision();
    if (!s.ok()) {
      hold_current();
      return s;
    }
    X_cur = X_next;
    if (t >= T) {
      const bool inside = last_position_error_m_ < options_.position_tolerance_m &&
                          last_rotation_error_rad_ < options_.rotation_tolerance_rad &&
                          arm_qd().cwiseAbs().maxCoeff() < 0.02;
      if (inside) break;
      if (t > T + options_.settle_timeout_s) {
        r.final_position_error_m = last_position_error_m_;
        r.final_rotation_error_rad = last_rotation_error_rad_;
        r.mean_position_error_m = sum_p / r.samples;
        r.mean_rotation_error_rad = sum_r / r.samples;
        r.duration_s = data_->time - t_start;
        if (report) *report = r;
        finish_contact();
        const std::string left = gift::format_numbers("%.1f mm / %.2f deg from the goal after settling",
                                     1e3 * last_position_error_m_,
                                     last_rotation_error_rad_ * 180.0 / M_PI);
        for (int i = 0; i < num_joints(); ++i) {
          if (at_limit_[i]) {
            const double q = data_->qpos[arm_qpos_[i]];
            return Status::Error(StatusCode::kJointLimit,
                                 "joint " + std::to_string(i + 1) +
                                     gift::format_numbers(" at its limit (q = %.3f rad, range [%.3f, %.3f])", q,
                                         lower_[i], upper_[i]) +
                                     ", " + left);
          }
        }
        if (last_position_error_m_ > options_.unreachable_error_m) {
          return Status::Error(StatusCode::kUnreachable, "goal out of reach: " + left);
        }
        return Status::Error(StatusCode::kTimeout, "did not settle: " + left);
      }
    }
  }
  r.final_position_error_m = last_position_error_m_;
  r.final_rotation_error_rad = last_rotation_error_rad_;
  r.mean_position_error_m = sum_p / r.samples;
  r.mean_rotation_error_rad = sum_r / r.samples;
  r.duration_s = data_->time - t_start;
  if (report) *report = r;
  finish_contact();
  return Status::Ok();
}

Status MujocoRobot::follow_joint_trajectory(const gift::JointTrajectory& trajectory) {
  if (!started_) return Status::Error(StatusCode::kNotReady, "robot not started");
  if (trajectory.empty()) return Status::Error(StatusCode::kInvalidArgument, "empty trajectory");
  const int n = num_joints();
  std::vector<double> times;
  for (size_t k = 0; k < trajectory.size(); ++k) {
    times.push_back(trajectory[k].t_s);
    const Eigen::VectorXd& q = trajectory[k].q;
    if (q.size() != n) {
      return Status::Error(StatusCode::kInvalidArgument,
                           "joint trajectory point " + std::to_string(k) + " has " +
                               std::to_string(q.size()) + " values, expected " + std::to_string(n));
    }
    if (!q.allFinite()) {
      return Status::Error(StatusCode::kInvalidArgument,
                           "joint trajectory point " + std::to_string(k) + " is not finite (NaN or Inf)");
    }
    for (int i = 0; i < n; ++i) {
      if (q[i] < lower_[i] || q[i] > upper_[i]) {
        return Status::Error(StatusCode::kJointLimit,
                             "joint trajectory point " + std::to_string(k) + ": joint " +
                                 std::to_string(i + 1) +
                                 gift::format_numbers(" target %.3f rad is outside [%.3f, %.3f]", q[i], lower_[i], upper_[i]));
      }
    }
  }
  if (!trajectory_times_ok(times)) {
    return Status::Error(StatusCode::kInvalidArgument,
                         "trajectory times must be finite and strictly increasing");
  }
  // Joint speeds implied by the points, against the (fractional) speed limits.
  for (size_t k = 1; k < trajectory.size(); ++k) {
    const double h = trajectory[k].t_s - trajectory[k - 1].t_s;
    for (int i = 0; i < n; ++i) {
      const double v = std::abs(trajectory[k].q[i] - trajectory[k - 1].q[i]) / h;
      if (v > qd_max_[i] + 1e-9) {
        return Status::Error(StatusCode::kInvalidArgument,
                             "joint trajectory point " + std::to_string(k) + ": joint " + std::to_string(i + 1) +
                                 gift::format_numbers(" would move at %.2f rad/s, above its limit %.2f rad/s", v, qd_max_[i]) +
                                 "; slow the trajectory down");
      }
    }
  }
  const double dev = (trajectory[0].q - arm_q()).cwiseAbs().maxCoeff();
  if (dev > 0.05) {
    return Status::Error(StatusCode::kInvalidArgument,
                         gift::format_numbers("first point is %.3f rad from the current joints", dev));
  }
  arm_mode_ = ArmMode::kJointHold;
  const double dt = model_->opt.timestep;
  const double t0 = trajectory.front().t_s;
  const double T = trajectory.back().t_s - t0;
  size_t seg = 0;
  for (long k = 0;; ++k) {
    const double t = k * dt;
    const double ta = t0 + std::min(t, T);
    while (seg + 1 < trajectory.size() && trajectory[seg + 1].t_s < ta) ++seg;
    if (seg + 1 < trajectory.size() && t < T) {
      const double h = trajectory[seg + 1].t_s - trajectory[seg].t_s;
      const double u = std::clamp((ta - trajectory[seg].t_s) / h, 0.0, 1.0);
      q_d_ = (1.0 - u) * trajectory[seg].q + u * trajectory[seg + 1].q;
      qd_d_ = (trajectory[seg + 1].q - trajectory[seg].q) / h;
    } else {
      q_d_ = trajectory.back().q;
      qd_d_.setZero();
    }
    Status s = step_once();
    if (!s.ok()) return s;
    s = check_collision();
    if (!s.ok()) {
      hold_current();
      return s;
    }
    if (t >= T) {
      const double err = (arm_q() - trajectory.back().q).cwiseAbs().maxCoeff();
      if (err < 1e-3 && arm_qd().cwiseAbs().maxCoeff() < 0.02) break;
      if (t > T + options_.settle_timeout_s) {
        return Status::Error(StatusCode::kTimeout,
                             gift::format_numbers("joints %.4f rad from the last point after settling", err));
      }
    }
  }
  return Status::Ok();
}

Status MujocoRobot::run_gripper_until_stopped(double target_width_m, bool squeeze) {
  if (!started_) return Status::Error(StatusCode::kNotReady, "robot not started");
  const double dt = model_->opt.timestep;
  double still_s = 0.0;
  for (double t = 0.0; t < options_.gripper_timeout_s; t += dt) {
    Status s = step_once();
    if (!s.ok()) return s;
    const double v = std::max(std::abs(data_->qvel[finger_dof_[0]]), std::abs(data_->qvel[finger_dof_[1]]));
    still_s = v < options_.gripper_settle_speed ? still_s + dt : 0.0;
    if (t > 0.05 && still_s >= 0.05) {
      if (squeeze) {
        if (object_held()) return Status::Ok();
        return Status::Error(StatusCode::kGraspFailed,
                             gift::format_numbers("fingers closed to %.1f mm and hold nothing", 1e3 * gripper_width_m()));
      }
      const double w = gripper_width_m();
      if (std::abs(w - target_width_m) <= options_.gripper_width_tolerance_m) return Status::Ok();
      return Status::Error(StatusCode::kTimeout,
                           gift::format_numbers("fingers stopped at %.1f mm, commanded %.1f mm (blocked?)", 1e3 * w,
                               1e3 * target_width_m));
    }
  }
  if (squeeze && object_held()) return Status::Ok();
  return Status::Error(StatusCode::kTimeout,
                       gift::format_numbers("fingers still moving after %.1f s (width %.1f mm)", options_.gripper_timeout_s,
                           1e3 * gripper_width_m()));
}

Status MujocoRobot::move_gripper(double width_m) {
  if (!std::isfinite(width_m)) {
    return Status::Error(StatusCode::kInvalidArgument, "gripper width is not finite");
  }
  const double w_min = options_.finger_width_offset_m +
                       options_.finger_width_per_m * 2.0 * (options_.finger_width_per_m > 0 ? finger_lo_[0] : finger_hi_[0]);
  const double w_max = options_.finger_width_offset_m +
                       options_.finger_width_per_m * 2.0 * (options_.finger_width_per_m > 0 ? finger_hi_[0] : finger_lo_[0]);
  if (width_m < w_min - 1e-9 || width_m > w_max + 1e-9) {
    return Status::Error(StatusCode::kInvalidArgument,
                         gift::format_numbers("gripper width %.1f mm outside [%.1f, %.1f] mm", 1e3 * width_m, 1e3 * w_min,
                             1e3 * w_max));
  }
  gripper_mode_ = GripperMode::kWidth;
  gripper_target_width_m_ = width_m;
  return run_gripper_until_stopped(width_m, false);
}

Status MujocoRobot::grasp(double force_n) {
  if (!std::isfinite(force_n) || force_n <= 0.0) {
    return Status::Error(StatusCode::kInvalidArgument, "grasp force must be finite and > 0 N");
  }
  if (gripper_mode_ != GripperMode::kForce)
    for (int f = 0; f < 2; ++f) grasp_ref_q_[size_t(f)] = data_->qpos[finger_qpos_[f]], grasp_stalled_[size_t(f)] = false;
  gripper_mode_ = GripperMode::kForce;
  gripper_force_n_ = force_n;
  return run_gripper_until_stopped(0.0, true);
}

void MujocoRobot::command_gripper_width(double width_m) {
  gripper_mode_ = GripperMode::kWidth;
  gripper_target_width_m_ = width_m;
}

void MujocoRobot::command_gripper_force(double force_n) {
  if (gripper_mode_ != GripperMode::kForce)
    for (int f = 0; f < 2; ++f) grasp_ref_q_[size_t(f)] = data_->qpos[finger_qpos_[f]], grasp_stalled_[size_t(f)] = false;
  gripper_mode_ = GripperMode::kForce;
  gripper_force_n_ = force_n;
}

Status MujocoRobot::capture_depth(gift::DepthImage& image) {
  if (!started_) return Status::Error(StatusCode::kNotReady, "robot not started");
  const mjModel* m = model_.get();
  mj_kinematics(m, data_);
  mj_comPos(m, data_);
  mj_camlight(m, data_);
  if (depth_renderer_) return depth_renderer_(m, data_, image);
  if (camera_ < 0) {
    return Status::Error(StatusCode::kNotReady, "the model has no camera '" + options_.camera + "'");
  }
  try {
    if (!depth_sensor_) {
      depth_sensor_ = std::make_unique<DepthSensor>(model_, options_.camera, options_.camera_options,
                                                    options_.depth_noise);
    }
    image = depth_sensor_->capture(*data_);
  } catch (const std::exception& e) {
    return Status::Error(StatusCode::kFailed, std::string("depth capture: ") + e.what());
  }
  return Status::Ok();
}

}  // namespace sim
