// Laplace–Beltrami eigenbasis: the k smallest eigenpairs of W φ = λ M φ
// (W cotangent stiffness, M lumped mass, see laplacian.h).
//
// Area normalisation: the basis is that of the mesh scaled to unit total
// area. W is scale-free, so only M changes: M_unit = M / area. Eigenvalues
// are therefore dimensionless (λ_unit = λ_physical · area) and comparable
// between meshes of different size; `physical_eigenvalues()` undoes it.
//
// Solver: Spectra's implicitly restarted Lanczos in shift-invert mode with a
// sparse CHOLMOD simplicial LDLᵀ factorisation of (W - σ M). Because M is
// diagonal the generalised problem is solved as the equivalent standard one
//   A y = λ y,  A = M^{-1/2} W M^{-1/2},  φ = M^{-1/2} y,
// with the operator (A - σI)^{-1} x = M^{1/2} (W - σM)^{-1} M^{1/2} x (Euclidean
// inner products inside Lanczos, cheaper than M-products); the resulting
// eigenvectors are M-orthonormal: Φᵀ M Φ = I.
//
// Spectrum slicing (default for k >= 40): the cost of one Lanczos run grows
// like n · ncv², ncv ≈ 2k, and its convergence at the top of [0, λ_k] is slow
// (relative gaps of 1/λ are tiny there). So [0, x] (x just above λ_{k-1}) is
// cut into S equal slices (Weyl: eigenvalues are about uniformly spread,
// N(λ) ≈ λ / 4π on the unit-area mesh), and each slice [a, b) gets its own
// shift-invert run with σ at its centre, asking for the eigenpairs nearest σ.
// Sylvester's law of inertia gives the exact number of eigenvalues below any
// x: the number of negative pivots of the LDLᵀ factorisation of W - x M
// (a congruence). So x is found by counting, every slice knows how many
// eigenpairs it must return, and copies of repeated eigenvalues that
// single-vector Lanczos misses are detected and recovered by a deflated run
// (orthogonal to those found) instead of blind extra passes. The slices are
// independent and run on `threads` threads; results do not depend on the
// thread count. Eigenvectors of neighbouring slices whose eigenvalues nearly
// coincide at a slice edge are re-orthogonalised by a small Rayleigh–Ritz
// step. Cost (FAUST, 6890 vertices, k = 200, one thread): 1.2–1.5 s with one
// shift σ = -0.01, about 0.5 s with 8 slices.
// W - σM is indefinite for σ > 0: the LDLᵀ pivots without pivoting is what
// CHOLMOD does; a zero pivot (σ exactly an eigenvalue) is handled by nudging σ.
//
// slices = 1: one run at the negative shift σ = `shift` (W - σM positive
// definite), followed by the same inertia check and deflation.
//
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct LaplaceBasis {
  std::string name;              // the mesh's name, for error messages
  double area = 0.0;             // total area of the mesh as given (m²)
  Eigen::VectorXd eigenvalues;   // k, ascending, unit-area units (λ_0 ≈ 0)
  Eigen::MatrixXd eigenvectors;  // nV x k, M-orthonormal: Φᵀ diag(mass) Φ = I
  Eigen::VectorXd mass;          // nV, lumped mass of the unit-area mesh (sums to 1)

  int num_vertices() const { return int(eigenvectors.rows()); }
  int size() const { return int(eigenvectors.cols()); }
  // Eigenvalues of the mesh as given (1/m²): λ_unit / area.
  Eigen::VectorXd physical_eigenvalues() const { return eigenvalues / area; }
  // Spectral coefficients Φ_kᵀ M f of nV x p functions f, using the first k
  // eigenpairs (k = 0: all): k x p. Since Φ is M-orthonormal, Φ⁺ = Φᵀ M.
  Eigen::MatrixXd project(const Eigen::MatrixXd& f, int k = 0) const;
  // The first k eigenpairs (k <= size()).
  LaplaceBasis truncated(int k) const;
};

struct EigenbasisOptions {
  double tolerance = 1e-6;         // Spectra relative tolerance on Ritz values
  int extra_lanczos_vectors = 60;  // ncv = min(nV, k + this)
  double shift = -1e-2;            // σ, unit-area eigenvalue units (< 0: W - σM is PD)
  int max_restarts = 1000;         // Lanczos restarts before giving up
  // Deflation passes that look for copies of repeated eigenvalues that
  // single-vector Lanczos missed (0 = off): each asks for `deflation_block`
  // eigenpairs orthogonal to those found.
  int max_deflation_rounds = 4;
  int deflation_block = 8;
  // Spectrum slices (see above): 0 = automatic (about k / 25, 1 below k = 40
  // or for meshes under 500 vertices), 1 = a single run at `shift`.
  int slices = 0;
  int threads = 0;  // threads solving slices in parallel (0 = all cores)
};

// Stateful solver: builds W and M and factorises (W - σM) once; compute(k)
// can then be called for several k without refactorising. Throws InputError
// naming the mesh: a disconnected mesh (several components or isolated
// vertices), a mesh too small for k, a failed factorisation or eigen-solve.
class LaplaceBeltramiSolver {
 public:
  explicit LaplaceBeltramiSolver(const TriangleMesh& mesh, EigenbasisOptions options = {});
  ~LaplaceBeltramiSolver();
  LaplaceBeltramiSolver(LaplaceBeltramiSolver&&) noexcept;
  LaplaceBeltramiSolver& operator=(LaplaceBeltramiSolver&&) noexcept;

  LaplaceBasis compute(int k) const;

  const Eigen::SparseMatrix<double>& stiffness() const;  // W, nV x nV
  const Eigen::VectorXd& unit_area_mass() const;         // M / area, nV
  double area() const;
  int num_vertices() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-off use: LaplaceBeltramiSolver(mesh, options).compute(k).
LaplaceBasis compute_laplace_basis(const TriangleMesh& mesh, int k,
                                   const EigenbasisOptions& options = {});

// Throws InputError if `basis` does not belong to a mesh with `num_vertices`
// vertices (e.g. a cached basis loaded for the wrong mesh).
void check_basis_matches(const LaplaceBasis& basis, int num_vertices, const std::string& mesh_name);

}  // namespace gift
