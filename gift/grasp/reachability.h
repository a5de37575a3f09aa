// Reachability of grasp poses for the arm (URDF kinematics, no MuJoCo):
// damped least-squares inverse kinematics inside the joint limits, from a
// few seeds, for the grasp pose and its pre-grasp stand-off.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gift/grasp/grasp_planner.h"
#include "gift/robot/urdf_kinematics.h"

namespace gift {

struct IkOptions {
  int max_iterations = 200;
  double position_tolerance_m = 1e-3;
  double rotation_tolerance_rad = 1e-2;
  double damping = 0.05;            // lambda of (J J^T + lambda^2 I)^-1
  double max_step_rad = 0.3;        // joint step clamp per iteration
  int random_seeds = 6;             // extra random starts after the given seed
  std::uint64_t seed = 1;           // for the random starts
  double limit_margin_rad = 0.02;   // solutions stay this far inside the limits
};

struct IkResult {
  bool success = false;
  Eigen::VectorXd q;                // dof (the best found, even on failure)
  double position_error_m = 0.0;
  double rotation_error_rad = 0.0;
  int iterations = 0;
};

// 6-vector error of X against target (target minus X: position, m; rotation
// vector of R_target R_X^T, rad), both in the base frame: what the IK drives to 0.
Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& X, const Eigen::Isometry3d& target);

// Solves X_BT(q) = X_BT_target for the chain of `kinematics` (B its base,
// T its tip), starting from q_seed (dof; empty = mid-range) then random
// starts. Throws InputError on a seed of the wrong size.
IkResult solve_ik(const UrdfKinematics& kinematics, const Eigen::Isometry3d& X_BT_target,
                  const Eigen::VectorXd& q_seed, const IkOptions& options = {});

struct ReachabilityOptions {
  IkOptions ik{};
  // The robot base B in W (X_WB); identity when W is the base frame.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_seed;           // dof or empty
  double pregrasp_distance_m = 0.08;  // stand-off along -z_G that must be reachable too (0 = none)
};

// Keeps the grasps whose pose (and pre-grasp) the chain can reach; the
// chain's tip must be the TCP (e.g. iiwa_link0 -> pg70_tcp).
std::vector<GraspCandidate> filter_by_reachability(const std::vector<GraspCandidate>& grasps,
                                                   const UrdfKinematics& kinematics,
                                                   const ReachabilityOptions& options = {});

}  // namespace gift
