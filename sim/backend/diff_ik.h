// Differential inverse kinematics: one control step of damped least
// squares with joint position limits, joint velocity limits and a
// null-space posture task. Pure Eigen (no MuJoCo), so it is testable alone.
//
//   qd = J^T (J J^T + lambda^2 I)^-1 V  +  (I - J# J) k_posture (q_posture - q)
//
// V = [v_W; w_W] is the wanted TCP twist (m/s, rad/s, world frame, linear
// part at the TCP). Joints that would leave [lower + margin, upper - margin]
// within dt are frozen at the bound and the rest re-solved without them
// (a small saturation-in-the-null-space loop); then qd is scaled so that
// every |qd_i| <= qd_max_i (uniform scaling keeps the twist direction).
#pragma once

#include <Eigen/Core>

namespace sim {

struct DiffIkOptions {
  double damping = 0.02;             // lambda (m, rad): DLS damping near singularities
  double posture_gain_per_s = 1.0;   // k_posture (1/s)
  double limit_margin_rad = 0.035;   // stay this far inside the joint limits (2 deg)
};

struct DiffIkResult {
  Eigen::VectorXd qd;           // n, rad/s, the joint velocity command
  Eigen::VectorXi at_limit;     // n, 1 where the joint was frozen at a bound it was pushed past
  double velocity_scale = 1.0;  // <= 1 when velocity limits scaled qd down
};

// J: 6 x n ([linear; angular] rows, world frame); V: 6; q, q_posture,
// lower, upper, qd_max: n. dt (s) > 0.
DiffIkResult solve_diff_ik(const Eigen::MatrixXd& J, const Eigen::VectorXd& V,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& q_posture,
                           const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           const Eigen::VectorXd& qd_max, double dt,
                           const DiffIkOptions& options = {});

}  // namespace sim
