// Functional map estimation from descriptors (Ovsjanikov et al. 2012, with
// the regularisers of Nogneng & Ovsjanikov 2017, pyFM's weighting).
//
// C (k2 x k1) maps spectral coefficients on SRC (mesh 1) to DST (mesh 2), see
// point_map.h. With A = Φ1ᵀ M1 D1 (k1 x p), B = Φ2ᵀ M2 D2 (k2 x p) the
// projected descriptors (each descriptor column first scaled to unit M-norm),
// μ1, μ2 the unit-area eigenvalues, X_d = Φᵀ M diag(d) Φ the multiplicative
// operator of descriptor d, the energy is
//   E(C) = w_descriptor/2 |C A - B|²
//        + w_laplacian/2 Σ_ij (μ2_i - μ1_j)² C_ij² / |(μ2_i - μ1_j)²|_F
//        + w_commutativity/2 Σ_d |C X1_d - X2_d C|²       (d: every `commutativity_step`-th descriptor)
//        + w_orientation/2 Σ_d |C O1_d - O2_d C|²          (orientation-preserving operators)
// E is a convex quadratic in C, so its minimiser solves the linear normal
// equations H(C) = w_descriptor B Aᵀ. Without operator terms the rows of C
// decouple and are solved in closed form. Otherwise: preconditioned conjugate
// gradients (matrix-free H; preconditioner: the Sylvester part C S1 + S2 C +
// mean Laplacian weight, inverted exactly in the eigenbases of S1, S2) from
// the closed form of the first two terms scaled by the best factor along it
// (near 0 when the operator terms dominate), to |residual| <= tolerance |rhs|. The products of one iteration are
// split in two fixed halves (two threads if allowed; same result on one).
//
// Orientation operator (Ren et al. 2018): for a descriptor d,
//   O_d(g) = Φᵀ M · face-to-vertex average of  n_f · (∇d × ∇g),
// the derivative of g along the direction 90° from ∇d in the tangent plane.
// It flips sign under a reflection, so the term penalises orientation-
// reversing maps (left/right flips) that the intrinsic WKS cannot see. Needs
// the meshes (for gradients and normals), consistently oriented.
#pragma once

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

struct FitOptions {
  double w_descriptor = 1.0;      // descriptor preservation
  double w_laplacian = 1e-2;      // Laplacian commutativity (isometry prior)
  double w_commutativity = 1e-1;  // descriptor commutativity
  double w_orientation = 0.0;     // orientation preservation (0 = off; needs meshes)
  int commutativity_step = 1;     // operators from descriptors 0, step, 2 step, ...
  int max_iterations = 300;       // conjugate gradient iterations
  // CG stop: |residual| <= tolerance · |rhs|. 1e-8 rather than 1e-6: C moves by
  // ~1e-7 between the two, which ZoomOut's nearest neighbours amplify (Table I
  // per-object MAE ±0.02, aggregates ±0.002); FAUST 000 -> 024: 54 iterations.
  double tolerance = 1e-8;
  int threads = 0;                // for the CG products (0 = all cores, 1 or 2 used);
                                  // the result does not depend on it
};

struct FitReport {
  int iterations = 0;          // CG iterations used
  double relative_residual = 0.0;
  double energy = 0.0;         // E(C) at the solution
};

// desc_src: n1 x p, desc_dst: n2 x p (same descriptor type and parameters on
// both). Uses the first k1 / k2 eigenpairs of the bases. Throws InputError
// for mismatched bases or descriptors (naming the meshes), NaN descriptors,
// or k larger than a basis. The meshes are needed only when
// w_orientation > 0 (pass nullptr otherwise).
Eigen::MatrixXd fit_functional_map(const LaplaceBasis& src, const LaplaceBasis& dst,
                                   const Eigen::MatrixXd& desc_src, const Eigen::MatrixXd& desc_dst,
                                   int k1, int k2, const FitOptions& options = {},
                                   FitReport* report = nullptr, const TriangleMesh* mesh_src = nullptr,
                                   const TriangleMesh* mesh_dst = nullptr);
// returns k2 x k1

// The orientation operator of descriptor d on a mesh, in the first k
// eigenvectors: k x k (see above).
Eigen::MatrixXd orientation_operator(const TriangleMesh& mesh, const LaplaceBasis& basis,
                                     const Eigen::VectorXd& descriptor, int k);

}  // namespace gift
