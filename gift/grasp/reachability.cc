#include "gift/grasp/reachability.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "gift/core/error.h"

namespace gift {

Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& X, const Eigen::Isometry3d& target) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - X.translation();
  const Eigen::AngleAxisd aa(target.linear() * X.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

namespace {

IkResult solve_from(const UrdfKinematics& kin, const Eigen::Isometry3d& target, Eigen::VectorXd q,
                    const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const IkOptions& o) {
  IkResult r;
  const double lambda2 = o.damping * o.damping;
  for (int it = 0; it < o.max_iterations; ++it) {
    const Eigen::Matrix<double, 6, 1> e = pose_error(kin.forward(q), target);
    r.iterations = it;
    r.position_error_m = e.head<3>().norm();
    r.rotation_error_rad = e.tail<3>().norm();
    if (r.position_error_m <= o.position_tolerance_m && r.rotation_error_rad <= o.rotation_tolerance_rad) {
      r.success = true;
      break;
    }
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = kin.jacobian(q);
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > o.max_step_rad) dq *= o.max_step_rad / step;
    q = (q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  r.q = q;
  return r;
}

}  // namespace

IkResult solve_ik(const UrdfKinematics& kin, const Eigen::Isometry3d& X_BT_target,
                  const Eigen::VectorXd& q_seed, const IkOptions& o) {
  const int dof = kin.dof();
  if (q_seed.size() != 0 && q_seed.size() != dof)
    throw InputError("q_seed", "has " + std::to_string(q_seed.size()) + " values for a " +
                                   std::to_string(dof) + "-joint chain");
  if (!X_BT_target.matrix().allFinite()) throw InputError("X_BT_target", "contains NaN or Inf");
  Eigen::VectorXd lo = kin.lower_limits(), hi = kin.upper_limits();
  for (int i = 0; i < dof; ++i) {
    // Continuous joints: any angle, searched within one turn each way.
    if (!std::isfinite(lo[i])) lo[i] = -2.0 * M_PI;
    if (!std::isfinite(hi[i])) hi[i] = 2.0 * M_PI;
    if (hi[i] - lo[i] > 2.0 * o.limit_margin_rad) {
      lo[i] += o.limit_margin_rad;
      hi[i] -= o.limit_margin_rad;
    }
  }
  Eigen::VectorXd q0 = q_seed.size() == dof ? Eigen::VectorXd(q_seed) : Eigen::VectorXd(0.5 * (lo + hi));
  q0 = q0.cwiseMax(lo).cwiseMin(hi);
  IkResult best = solve_from(kin, X_BT_target, q0, lo, hi, o);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int s = 0; s < o.random_seeds && !best.success; ++s) {
    Eigen::VectorXd q(dof);
    for (int i = 0; i < dof; ++i) q[i] = lo[i] + unit(rng) * (hi[i] - lo[i]);
    IkResult r = solve_from(kin, X_BT_target, q, lo, hi, o);
    if (r.success || r.position_error_m + 0.1 * r.rotation_error_rad <
                         best.position_error_m + 0.1 * best.rotation_error_rad)
      best = r;
  }
  return best;
}

std::vector<GraspCandidate> filter_by_reachability(const std::vector<GraspCandidate>& grasps,
                                                   const UrdfKinematics& kin,
                                                   const ReachabilityOptions& o) {
  if (!(o.pregrasp_distance_m >= 0.0)) throw InputError("pregrasp_distance_m", "must be >= 0");
  const Eigen::Isometry3d X_BW = o.X_WB.inverse();
  std::vector<GraspCandidate> out;
  for (const GraspCandidate& g : grasps) {
    const Eigen::Isometry3d X_BG = X_BW * g.X_WG.isometry();
    const IkResult at = solve_ik(kin, X_BG, o.q_seed, o.ik);
    if (!at.success) continue;
    if (o.pregrasp_distance_m > 0.0) {
      Eigen::Isometry3d X_BP = X_BG;
      X_BP.translation() -= o.pregrasp_distance_m * X_BG.linear().col(2);  // back along -z_G
      if (!solve_ik(kin, X_BP, at.q, o.ik).success) continue;
    }
    out.push_back(g);
  }
  return out;
}

}  // namespace gift
