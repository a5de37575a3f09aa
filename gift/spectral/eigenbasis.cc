#include "gift/spectral/eigenbasis.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Spectra/SymEigsShiftSolver.h>

#include "gift/core/error.h"
#include "gift/spectral/laplacian.h"

namespace gift {
namespace {

std::string mesh_label(const std::string& name) {
  return "mesh '" + (name.empty() ? std::string("<unnamed>") : name) + "'";
}

using SpMat = Eigen::SparseMatrix<double>;
using Factor = Eigen::CholmodSimplicialLDLT<SpMat, Eigen::Lower>;

// Spectra operator: y = (A - σI)^{-1} x = M^{1/2} (W - σM)^{-1} M^{1/2} x with
// the factorisation of (W - σM) computed once. set_shift only checks that
// Spectra asks for the shift we factorised.
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const Factor& factor, const Eigen::VectorXd& sqrt_mass, double sigma)
      : factor_(factor), sqrt_mass_(sqrt_mass), sigma_(sigma), tmp_(sqrt_mass.size()) {}
  Eigen::Index rows() const { return sqrt_mass_.size(); }
  Eigen::Index cols() const { return sqrt_mass_.size(); }
  void set_shift(double sigma) {
    if (sigma != sigma_) throw std::logic_error("ShiftInvertOp: shift differs from factorised one");
  }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    tmp_ = sqrt_mass_.cwiseProduct(x);
    y = factor_.solve(tmp_);
    y.array() *= sqrt_mass_.array();
  }

 private:
  const Factor& factor_;
  const Eigen::VectorXd& sqrt_mass_;
  double sigma_;
  mutable Eigen::VectorXd tmp_;
};

// The same operator restricted to the orthogonal complement of the columns
// of Y (orthonormal): y = P (A - σI)^{-1} P x, P = I - Y Yᵀ. Its dominant
// eigenpairs are the eigenpairs nearest σ that Y does not contain yet.
class DeflatedOp {
 public:
  using Scalar = double;
  DeflatedOp(const ShiftInvertOp& op, const Eigen::MatrixXd& Y) : op_(op), Y_(Y), tmp_(op.rows()) {}
  Eigen::Index rows() const { return op_.rows(); }
  Eigen::Index cols() const { return op_.rows(); }
  void set_shift(double sigma) { const_cast<ShiftInvertOp&>(op_).set_shift(sigma); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    tmp_ = x - Y_ * (Y_.transpose() * x);
    op_.perform_op(tmp_.data(), y_out);
    y -= Y_ * (Y_.transpose() * y);
  }

 private:
  const ShiftInvertOp& op_;
  const Eigen::MatrixXd& Y_;
  mutable Eigen::VectorXd tmp_;
};

void fix_sign(Eigen::Ref<Eigen::VectorXd> phi, const Eigen::VectorXd& mass) {
  const double moment = (mass.array() * phi.array().cube()).sum();
  // φ is M-normalised (Σ m φ² = 1); the third moment scales like 1/sqrt(area)
  // = 1 for the unit-area mesh, so an absolute threshold is meaningful.
  double s = 0.0;
  if (std::abs(moment) > 1e-6) {
    s = moment > 0 ? 1.0 : -1.0;
  } else {
    Eigen::Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    s = phi[imax] >= 0 ? 1.0 : -1.0;
  }
  phi *= s;
}

}  // namespace

Eigen::MatrixXd LaplaceBasis::project(const Eigen::MatrixXd& f, int k) const {
  if (k <= 0) k = size();
  if (f.rows() != num_vertices())
    throw InputError("function on " + mesh_label(name),
                     "has " + std::to_string(f.rows()) + " values, the mesh has " +
                         std::to_string(num_vertices()) + " vertices",
                     "give one value per vertex");
  return eigenvectors.leftCols(k).transpose() * (mass.asDiagonal() * f);
}

LaplaceBasis LaplaceBasis::truncated(int k) const {
  if (k < 1 || k > size())
    throw InputError("basis of " + mesh_label(name),
                     "has " + std::to_string(size()) + " eigenpairs, " + std::to_string(k) +
                         " requested",
                     "compute the basis with at least that many eigenpairs");
  LaplaceBasis b;
  b.name = name;
  b.area = area;
  b.eigenvalues = eigenvalues.head(k);
  b.eigenvectors = eigenvectors.leftCols(k);
  b.mass = mass;
  return b;
}

struct LaplaceBeltramiSolver::Impl {
  std::string name;
  EigenbasisOptions options;
  SpMat W;                  // nV x nV stiffness
  Eigen::VectorXd mass;     // nV, unit-area lumped mass
  Eigen::VectorXd sqrt_mass;
  double area = 0.0;
  Factor factor;
};

LaplaceBeltramiSolver::LaplaceBeltramiSolver(const TriangleMesh& mesh, EigenbasisOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.name = mesh.name;
  s.options = options;
  if (!(options.shift < 0.0))
    throw InputError("eigenbasis option 'shift'", "must be negative", "use e.g. -0.01");
  if (!(options.tolerance > 0.0))
    throw InputError("eigenbasis option 'tolerance'", "must be positive", "use e.g. 1e-6");
  s.W = cotangent_laplacian(mesh);  // checks indices, NaN, zero-area faces
  const int components = count_connected_components(mesh);
  if (components > 1)
    throw InputError(mesh_label(mesh.name),
                     "is disconnected: " + std::to_string(components) +
                         " connected components (counting vertices in no face)",
                     "run `gift mesh repair` to keep the largest component");
  const Eigen::VectorXd m = lumped_mass(mesh);
  s.area = m.sum();
  s.mass = m / s.area;
  s.sqrt_mass = s.mass.cwiseSqrt();
  SpMat A = s.W;
  A.diagonal() -= options.shift * s.mass;  // W - σ M (σ < 0): symmetric positive definite
  s.factor.compute(A);
  if (s.factor.info() != Eigen::Success)
    throw InputError(mesh_label(mesh.name), "factorisation of W - sigma M failed (CHOLMOD)",
                     "the mesh may have degenerate or flipped faces; run `gift mesh repair`");
}

LaplaceBeltramiSolver::~LaplaceBeltramiSolver() = default;
LaplaceBeltramiSolver::LaplaceBeltramiSolver(LaplaceBeltramiSolver&&) noexcept = default;
LaplaceBeltramiSolver& LaplaceBeltramiSolver::operator=(LaplaceBeltramiSolver&&) noexcept = default;

const Eigen::SparseMatrix<double>& LaplaceBeltramiSolver::stiffness() const { return impl_->W; }
const Eigen::VectorXd& LaplaceBeltramiSolver::unit_area_mass() const { return impl_->mass; }
double LaplaceBeltramiSolver::area() const { return impl_->area; }
int LaplaceBeltramiSolver::num_vertices() const { return int(impl_->mass.size()); }

LaplaceBasis LaplaceBeltramiSolver::compute(int k) const {
  const Impl& s = *impl_;
  const int n = num_vertices();
  if (k < 1) throw InputError("number of eigenpairs k", "must be at least 1");
  if (n <= k)
    throw InputError(mesh_label(s.name),
                     "is too small for k = " + std::to_string(k) + ": it has " + std::to_string(n) +
                         " vertices (needs more than k)",
                     "use a smaller k or a finer mesh (`gift mesh repair --vertices N`)");
  const int ncv = std::min(n, std::max(k + s.options.extra_lanczos_vectors, 2 * k + 1));
  ShiftInvertOp op(s.factor, s.sqrt_mass, s.options.shift);
  Spectra::SymEigsShiftSolver<ShiftInvertOp> eigs(op, k, ncv, s.options.shift);
  eigs.init();
  const Eigen::Index nconv =
      eigs.compute(Spectra::SortRule::LargestMagn, s.options.max_restarts, s.options.tolerance,
                   Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful || nconv < k)
    throw InputError(mesh_label(s.name),
                     "Laplace-Beltrami eigen-solve failed: " + std::to_string(nconv) + " of " +
                         std::to_string(k) + " eigenpairs converged",
                     "check the mesh (`gift mesh check`), or use a smaller k");
  Eigen::VectorXd values = eigs.eigenvalues();  // k, eigenvalues of A
  Eigen::MatrixXd y = eigs.eigenvectors();        // nV x k, orthonormal

  // Single-vector Lanczos can miss copies of a repeated eigenvalue (symmetric
  // shapes: spheres, cylinders, bottles). Deflation pass: look for eigenpairs
  // orthogonal to those found that lie below the largest one found; swap them
  // in, and repeat until there is none.
  for (int round = 0; round < s.options.max_deflation_rounds && k + 1 < n; ++round) {
    const int extra = std::min({s.options.deflation_block, k, n - k - 1});
    const int ncv2 = std::min(n - k, std::max(2 * extra + 1, extra + 20));
    if (extra < 1 || ncv2 <= extra) break;
    DeflatedOp dop(op, y);
    Spectra::SymEigsShiftSolver<DeflatedOp> more(dop, extra, ncv2, s.options.shift);
    more.init();
    more.compute(Spectra::SortRule::LargestMagn, s.options.max_restarts, s.options.tolerance,
                 Spectra::SortRule::SmallestAlge);
    if (more.info() != Spectra::CompInfo::Successful) break;
    const Eigen::VectorXd v2 = more.eigenvalues();
    const Eigen::MatrixXd y2 = more.eigenvectors();
    const double top = values.maxCoeff();
    std::vector<std::pair<double, int>> all;  // (λ, index: < k old, >= k new)
    for (int i = 0; i < k; ++i) all.emplace_back(values[i], i);
    int below = 0;
    for (int i = 0; i < int(v2.size()); ++i)
      if (v2[i] < top - s.options.tolerance * std::max(1.0, std::abs(top))) {
        all.emplace_back(v2[i], k + i);
        ++below;
      }
    if (below == 0) break;
    std::stable_sort(all.begin(), all.end());
    Eigen::VectorXd nv(k);
    Eigen::MatrixXd ny(n, k);
    for (int i = 0; i < k; ++i) {
      const int j = all[i].second;
      nv[i] = all[i].first;
      if (j < k)
        ny.col(i) = y.col(j);
      else
        ny.col(i) = y2.col(j - k);
    }
    values = nv;
    y = ny;
  }
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });

  LaplaceBasis basis;
  basis.name = s.name;
  basis.area = s.area;
  basis.mass = s.mass;
  basis.eigenvalues.resize(k);
  basis.eigenvectors.resize(n, k);
  const Eigen::VectorXd inv_sqrt_mass = s.sqrt_mass.cwiseInverse();
  for (int c = 0; c < k; ++c) {
    basis.eigenvalues[c] = values[order[c]];
    basis.eigenvectors.col(c) = inv_sqrt_mass.cwiseProduct(y.col(order[c]));
    fix_sign(basis.eigenvectors.col(c), s.mass);
  }
  if (!basis.eigenvectors.allFinite() || !basis.eigenvalues.allFinite())
    throw InputError(mesh_label(s.name), "eigen-solve produced NaN/Inf",
                     "check the mesh (`gift mesh check`)");
  return basis;
}

LaplaceBasis compute_laplace_basis(const TriangleMesh& mesh, int k,
                                   const EigenbasisOptions& options) {
  return LaplaceBeltramiSolver(mesh, options).compute(k);
}

void check_basis_matches(const LaplaceBasis& basis, int num_vertices, const std::string& mesh_name) {
  if (basis.num_vertices() != num_vertices || basis.mass.size() != num_vertices)
    throw InputError(mesh_label(mesh_name),
                     "has " + std::to_string(num_vertices) + " vertices but its basis ('" +
                         basis.name + "') has " + std::to_string(basis.num_vertices()),
                     "recompute the basis for this mesh");
}

}  // namespace gift
