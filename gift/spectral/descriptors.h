// Intrinsic point descriptors from a Laplace–Beltrami basis (unit-area
// eigenvalues, see eigenbasis.h). The constant eigenpair (λ_0 ≈ 0) is skipped.
#pragma once

#include <Eigen/Core>

#include "gift/spectral/eigenbasis.h"

namespace gift {

// Wave Kernel Signature (Aubry, Schlickewei, Cremers 2011):
//   WKS(x, e) = Σ_k exp(-(e - log λ_k)² / (2σ²)) φ_k(x)²  [/ Σ_k exp(...) if scaled]
// with num_energies energies e linearly spaced in
//   [log λ_1 + 2σ, log λ_K - 2σ],  σ = variance · (log λ_K - log λ_1) / num_energies.
struct WksOptions {
  int num_energies = 100;  // columns of the descriptor
  double variance = 7.0;   // σ in units of the energy step (pyFM: 7, Aubry et al.: 6)
  int num_eigenpairs = 0;  // K: eigenpairs used (0 = all of the basis)
  bool scaled = true;      // divide by Σ_k of the Gaussian weights
  // Compute only energies 0, step, 2 step, ... of the num_energies (σ and the
  // energy range stay those of num_energies): ceil(num_energies / step)
  // columns, column c = column c * step of the full signature.
  int energy_step = 1;
};
Eigen::MatrixXd wave_kernel_signature(const LaplaceBasis& basis, const WksOptions& options = {});
// nV x ceil(num_energies / energy_step)

// Heat Kernel Signature (Sun, Ovsjanikov, Guibas 2009):
//   HKS(x, t) = Σ_k exp(-λ_k t) φ_k(x)²  [/ Σ_k exp(-λ_k t) if scaled]
// with num_times times log-spaced in [4 ln10 / λ_K, 4 ln10 / λ_1].
struct HksOptions {
  int num_times = 100;     // columns of the descriptor
  int num_eigenpairs = 0;  // K (0 = all of the basis)
  bool scaled = true;      // divide by the heat trace Σ_k exp(-λ_k t)
};
Eigen::MatrixXd heat_kernel_signature(const LaplaceBasis& basis, const HksOptions& options = {});
// nV x num_times

}  // namespace gift
