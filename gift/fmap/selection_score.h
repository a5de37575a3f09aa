// Object selection score R(C): how diagonally dominant a functional map is.
//
// NOTES.md: the paper prints R = Σ (1 - w)|c| - Σ w|c|, which grows with the
// OFF-diagonal mass while the text picks the highest score; we use the
// corrected sign, normalised by the total mass so that it lies in [-1, 1]:
//   R(C) = (Σ_ij w_ij |c_ij| - Σ_ij (1 - w_ij) |c_ij|) / Σ_ij |c_ij|,
//   w_ij = exp(-(i - j)² / (2 b²))   (Gaussian band, 1 on the diagonal),
// b = band_fraction · k (at least 1). Higher is better. Only comparable
// between maps of the same size k (use C at k0, before ZoomOut).
#pragma once

#include <Eigen/Core>

namespace gift {

struct SelectionScoreOptions {
  double band_fraction = 0.03;  // Gaussian band half-width as a fraction of k (k = 85: b ≈ 2.6)
};

// C: k2 x k1. Throws InputError for an empty or non-finite C.
double selection_score(const Eigen::MatrixXd& C, const SelectionScoreOptions& options = {});

}  // namespace gift
