// Object selection score R(C): how diagonally dominant a functional map is.
//
// NOTES.md: the paper prints R = Σ (1 - w)|c| - Σ w|c|, which grows with the
// OFF-diagonal mass while the text picks the highest score; we use the
// corrected sign, normalised by the total mass so that it lies in [-1, 1]:
//   R(C) = (Σ_ij w_ij |c_ij| - Σ_ij (1 - w_ij) |c_ij|) / Σ_ij |c_ij|,
//   w_ij = exp(-(i - j)² / (2 b²))   (Gaussian band, 1 on the diagonal),
// b = band_fraction · k (at least 1). Higher is better. Only comparable
// between maps of the same size k (use C at k0, before ZoomOut).
//
// Which C is scored matters more than the band. Table I selection (gift
// table1, 4 demos x 6 test objects x 18 distractors = 432 triples, k0 = 85):
//   C fitted from WKS descriptors (the paper):   index band 38.7 %, spectral 79.2 %;
//   C of the aligned map's final point map
//   (gift/pipeline/aligned_map.h, what the imitation selects by):
//                                                 index band 95.6 %, spectral 93.1 %
// (seed 1; held-out seed 2: 94.9 % and 91.4 %). The descriptor fit of box-like
// and revolution shapes is a patchwork of their symmetric copies, so its C is
// spread whatever the object; the aligned map's C is diagonal when the shapes
// correspond. The remaining failures are distractors that are the
// category's shape up to per-axis scale (the 55 x 36 x 16 mm box boxes_03
// against blocks and button boxes, the tall can cans_03 against bottles).
#pragma once

#include <Eigen/Core>

namespace gift {

struct SelectionScoreOptions {
  double band_fraction = 0.03;  // Gaussian band half-width as a fraction of k (k = 85: b ≈ 2.6)
  double log_band = 0.1;        // spectral variant: band width in log-eigenvalue
};

// C: k2 x k1. Throws InputError for an empty or non-finite C.
double selection_score(const Eigen::MatrixXd& C, const SelectionScoreOptions& options = {});

// The same R(C) with the "diagonal" taken in the spectrum instead of the
// index: w_ij = exp(-(log μ2_i - log μ1_j)² / (2 log_band²)) (μ: unit-area
// eigenvalues, λ_0 = 0 replaced by λ_1), i.e. the weight favours the entries
// that the Laplacian-commutativity of an isometry allows. Index order of
// eigenfunctions changes between instances of a category (a wide and a
// slender bottle swap axial and angular modes); eigenvalue proximity does not
// depend on that order. Table I selection, seed 1, 432 (demo, test,
// distractor) triples at k0 = 85: index band 44.9 % correct, this 79.4 %.
// mu_src: >= C.cols() values, mu_dst: >= C.rows() values.
double selection_score_spectral(const Eigen::MatrixXd& C, const Eigen::VectorXd& mu_src,
                                const Eigen::VectorXd& mu_dst,
                                const SelectionScoreOptions& options = {});

}  // namespace gift
