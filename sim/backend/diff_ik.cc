#include "sim/backend/diff_ik.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/Cholesky>

namespace sim {
namespace {

// Damped pseudo-inverse solution on the columns in `active` (others 0).
// Returns qd for the twist V_rest and the null-space projected posture term.
Eigen::VectorXd dls(const Eigen::MatrixXd& J, const Eigen::VectorXd& V, const Eigen::VectorXd& posture_qd,
                    const Eigen::VectorXi& active, double lambda) {
  const int n = int(J.cols());
  Eigen::MatrixXd Ja = J;
  for (int i = 0; i < n; ++i) {
    if (!active[i]) Ja.col(i).setZero();
  }
  Eigen::MatrixXd A = Ja * Ja.transpose();
  A.diagonal().array() += lambda * lambda;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  Eigen::VectorXd p = posture_qd;
  for (int i = 0; i < n; ++i) {
    if (!active[i]) p[i] = 0.0;
  }
  // qd = Ja# V + (I - Ja# Ja) p, Ja# = Ja^T (Ja Ja^T + l^2 I)^-1.
  return Ja.transpose() * ldlt.solve(V - Ja * p) + p;
}

}  // namespace

DiffIkResult solve_diff_ik(const Eigen::MatrixXd& J, const Eigen::VectorXd& V,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& q_posture,
                           const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           const Eigen::VectorXd& qd_max, double dt,
                           const DiffIkOptions& options) {
  const int n = int(J.cols());
  assert(J.rows() == 6 && V.size() == 6 && q.size() == n && dt > 0.0);
  DiffIkResult r;
  r.at_limit = Eigen::VectorXi::Zero(n);
  Eigen::VectorXi active = Eigen::VectorXi::Ones(n);
  const Eigen::VectorXd posture_qd = options.posture_gain_per_s * (q_posture - q);
  const Eigen::VectorXd lo = lower.array() + options.limit_margin_rad;
  const Eigen::VectorXd hi = upper.array() - options.limit_margin_rad;

  Eigen::VectorXd frozen_qd = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(n);
  for (int pass = 0; pass <= n; ++pass) {
    // Frozen joints contribute their (bounded) motion; the rest solve for what is left.
    const Eigen::VectorXd V_rest = V - J * frozen_qd;
    qd = dls(J, V_rest, posture_qd, active, options.damping) + frozen_qd;
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      if (!active[i]) continue;
      const double next = q[i] + qd[i] * dt;
      if (next > hi[i] && qd[i] > 0.0) {
        // Stop at the bound; from outside it, come back slowly.
        frozen_qd[i] = std::max((hi[i] - q[i]) / dt, -0.2 * qd_max[i]);
        active[i] = 0;
        r.at_limit[i] = 1;
        changed = true;
      } else if (next < lo[i] && qd[i] < 0.0) {
        frozen_qd[i] = std::min((lo[i] - q[i]) / dt, 0.2 * qd_max[i]);
        active[i] = 0;
        r.at_limit[i] = 1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    if (std::abs(qd[i]) > qd_max[i]) scale = std::min(scale, qd_max[i] / std::abs(qd[i]));
  }
  r.qd = scale * qd;
  r.velocity_scale = scale;
  return r;
}

}  // namespace sim
