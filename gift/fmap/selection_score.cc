#include "gift/fmap/selection_score.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"

namespace gift {

double selection_score(const Eigen::MatrixXd& C, const SelectionScoreOptions& o) {
  if (C.size() == 0 || !C.allFinite())
    throw InputError("functional map", "is empty or contains NaN/Inf");
  if (!(o.band_fraction > 0)) throw InputError("selection option 'band_fraction'", "must be > 0");
  const double b = std::max(1.0, o.band_fraction * double(std::max(C.rows(), C.cols())));
  double on = 0.0, off = 0.0;
  for (int j = 0; j < C.cols(); ++j)
    for (int i = 0; i < C.rows(); ++i) {
      const double w = std::exp(-double(i - j) * (i - j) / (2 * b * b));
      const double a = std::abs(C(i, j));
      on += w * a;
      off += (1.0 - w) * a;
    }
  const double total = on + off;
  return total > 0 ? (on - off) / total : -1.0;
}

double selection_score_spectral(const Eigen::MatrixXd& C, const Eigen::VectorXd& mu_src,
                                const Eigen::VectorXd& mu_dst, const SelectionScoreOptions& o) {
  if (C.size() == 0 || !C.allFinite())
    throw InputError("functional map", "is empty or contains NaN/Inf");
  if (mu_src.size() < C.cols() || mu_dst.size() < C.rows() || C.cols() < 2 || C.rows() < 2)
    throw InputError("eigenvalues for the selection score", "fewer than the map's size",
                     "pass the bases' eigenvalues");
  if (!(o.log_band > 0)) throw InputError("selection option 'log_band'", "must be > 0");
  auto log_mu = [](const Eigen::VectorXd& mu, int count) {
    Eigen::VectorXd out(count);
    for (int i = 0; i < count; ++i) out[i] = std::log(std::max(mu[std::max(i, 1)], 1e-12));
    return out;
  };
  const Eigen::VectorXd l1 = log_mu(mu_src, int(C.cols())), l2 = log_mu(mu_dst, int(C.rows()));
  double on = 0.0, total = 0.0;
  for (int j = 0; j < C.cols(); ++j)
    for (int i = 0; i < C.rows(); ++i) {
      const double d = l2[i] - l1[j];
      const double a = std::abs(C(i, j));
      on += std::exp(-d * d / (2 * o.log_band * o.log_band)) * a;
      total += a;
    }
  return total > 0 ? (2.0 * on - total) / total : -1.0;  // (on - off) / total
}

}  // namespace gift
