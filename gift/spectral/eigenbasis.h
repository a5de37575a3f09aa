// Laplace–Beltrami eigenbasis: the k smallest eigenpairs of W φ = λ M φ
// (W cotangent stiffness, M lumped mass, see laplacian.h).
//
// Area normalisation: the basis is that of the mesh scaled to unit total
// area. W is scale-free, so only M changes: M_unit = M / area. Eigenvalues
// are therefore dimensionless (λ_unit = λ_physical · area) and comparable
// between meshes of different size; `physical_eigenvalues()` undoes it.
//
// Solver: Spectra's implicitly restarted Lanczos in shift-invert mode with a
// sparse CHOLMOD simplicial LDLᵀ factorisation of (W - σ M), σ < 0 so that
// the matrix is positive definite. Because M is diagonal the generalised
// problem is solved as the equivalent standard one
//   A y = λ y,  A = M^{-1/2} W M^{-1/2},  φ = M^{-1/2} y,
// with the operator (A - σI)^{-1} x = M^{1/2} (W - σM)^{-1} M^{1/2} x. This is
// exactly what SymGEigsShiftSolver (ShiftInvert mode) computes, with
// Euclidean instead of M-inner products inside Lanczos (cheaper); the
// resulting eigenvectors are M-orthonormal: Φᵀ M Φ = I.
//
// Repeated eigenvalues (symmetric shapes): single-vector Lanczos may miss
// copies; deflation passes (options below) recover them.
//
// Sign rule (deterministic, independent of vertex order): each eigenvector is
// flipped so that its M-weighted third moment Σ_i m_i φ_i³ is positive; when
// that moment is negligible (|·| < 1e-6, e.g. an odd function of a symmetric
// shape) the entry of largest magnitude (lowest index on ties) is made positive.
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
