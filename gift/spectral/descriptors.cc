#include "gift/spectral/descriptors.h"

#include <cmath>
#include <string>

#include "gift/core/error.h"

namespace gift {
namespace {

// Eigenpairs 1..K-1 (skip the constant one); checks there are enough.
int usable_count(const LaplaceBasis& basis, int requested, const char* what) {
  const int K = requested > 0 ? std::min(requested, basis.size()) : basis.size();
  if (K < 3)
    throw InputError(std::string(what) + " of mesh '" + basis.name + "'",
                     "needs at least 3 eigenpairs, the basis has " + std::to_string(basis.size()),
                     "compute a larger basis");
  for (int k = 1; k < K; ++k)
    if (!(basis.eigenvalues[k] > 0.0))
      throw InputError(std::string(what) + " of mesh '" + basis.name + "'",
                       "eigenvalue " + std::to_string(k) + " is not positive",
                       "the mesh may be disconnected; run `gift mesh check`");
  return K;
}

}  // namespace

Eigen::MatrixXd wave_kernel_signature(const LaplaceBasis& basis, const WksOptions& o) {
  if (o.num_energies < 1 || !(o.variance > 0.0) || o.energy_step < 1)
    throw InputError("WKS options",
                     "num_energies and energy_step must be >= 1 and variance > 0");
  const int K = usable_count(basis, o.num_eigenpairs, "WKS");
  const Eigen::ArrayXd log_l = basis.eigenvalues.segment(1, K - 1).array().log();
  const double e_min0 = log_l[0], e_max0 = log_l[K - 2];
  const double sigma = o.variance * (e_max0 - e_min0) / o.num_energies;
  const double e_min = e_min0 + 2 * sigma, e_max = e_max0 - 2 * sigma;
  const int columns = (o.num_energies + o.energy_step - 1) / o.energy_step;
  Eigen::MatrixXd weights(K - 1, columns);  // (K-1) x columns
  for (int c = 0; c < columns; ++c) {
    const int t = c * o.energy_step;  // energy index
    const double e = o.num_energies == 1 ? 0.5 * (e_min + e_max)
                                         : e_min + (e_max - e_min) * t / (o.num_energies - 1);
    weights.col(c) = (-(e - log_l).square() / (2 * sigma * sigma)).exp().matrix();
    if (o.scaled) weights.col(c) /= weights.col(c).sum();
  }
  const Eigen::MatrixXd phi2 = basis.eigenvectors.middleCols(1, K - 1).array().square();
  return phi2 * weights;
}

Eigen::MatrixXd heat_kernel_signature(const LaplaceBasis& basis, const HksOptions& o) {
  if (o.num_times < 1) throw InputError("HKS options", "num_times must be >= 1");
  const int K = usable_count(basis, o.num_eigenpairs, "HKS");
  const Eigen::ArrayXd l = basis.eigenvalues.segment(1, K - 1).array();
  const double t_min = std::log(4 * std::log(10.0) / l[K - 2]);
  const double t_max = std::log(4 * std::log(10.0) / l[0]);
  Eigen::MatrixXd weights(K - 1, o.num_times);
  for (int t = 0; t < o.num_times; ++t) {
    const double log_t =
        o.num_times == 1 ? 0.5 * (t_min + t_max) : t_min + (t_max - t_min) * t / (o.num_times - 1);
    weights.col(t) = (-l * std::exp(log_t)).exp().matrix();
    if (o.scaled) weights.col(t) /= weights.col(t).sum();
  }
  const Eigen::MatrixXd phi2 = basis.eigenvectors.middleCols(1, K - 1).array().square();
  return phi2 * weights;
}

}  // namespace gift
