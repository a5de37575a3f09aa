#include "gift/spectral/eigenbasis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <thread>
#include <string>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>
#include <Spectra/SymEigsShiftSolver.h>

#include "gift/core/error.h"
#include "gift/spectral/laplacian.h"

namespace gift {
namespace {

std::string mesh_label(const std::string& name) {
  return "mesh '" + (name.empty() ? std::string("<unnamed>") : name) + "'";
}

using SpMat = Eigen::SparseMatrix<double>;

// CHOLMOD simplicial LDLᵀ (no pivoting, so it also factorises the indefinite
// W - σM of an interior shift) plus the inertia count of its pivots.
class Factor : public Eigen::CholmodSimplicialLDLT<SpMat, Eigen::Lower> {
 public:
  // Number of negative pivots D_jj = number of eigenvalues of the factorised
  // matrix below 0 (Sylvester's law of inertia: P A Pᵀ = L D Lᵀ is a congruence).
  int negative_pivots() const {
    const cholmod_factor* L = m_cholmodFactor;
    if (!L || L->is_super || L->is_ll) return -1;
    const int* p = static_cast<const int*>(L->p);
    const double* x = static_cast<const double*>(L->x);
    int count = 0;
    for (size_t j = 0; j < L->n; ++j)
      if (x[p[j]] < 0) ++count;
    return count;
  }
};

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
template <class BaseOp>
class DeflatedOp {
 public:
  using Scalar = double;
  DeflatedOp(const BaseOp& op, const Eigen::MatrixXd& Y) : op_(op), Y_(Y), tmp_(op.rows()) {}
  Eigen::Index rows() const { return op_.rows(); }
  Eigen::Index cols() const { return op_.rows(); }
  void set_shift(double sigma) { const_cast<BaseOp&>(op_).set_shift(sigma); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    tmp_ = x - Y_ * (Y_.transpose() * x);
    op_.perform_op(tmp_.data(), y_out);
    y -= Y_ * (Y_.transpose() * y);
  }

 private:
  const BaseOp& op_;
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
  Factor factor;            // of W - shift M (positive definite), for slices = 1

  // Factorises W - x M into `f` (pattern analysed already); a zero pivot (x
  // exactly an eigenvalue) is avoided by nudging x. Returns the x used.
  double factorise_at(Factor& f, double x) const {
    for (int attempt = 0; attempt < 4; ++attempt) {
      SpMat A = W;
      A.diagonal() -= x * mass;
      f.factorize(A);
      if (f.info() == Eigen::Success) return x;
      x += (1e-7 + 1e-9 * std::abs(x)) * (attempt + 1);
    }
    throw InputError(mesh_label(name), "LDL^T factorisation of W - x M failed (CHOLMOD)",
                     "the mesh may have degenerate or flipped faces; run `gift mesh repair`");
  }
  // Number of eigenvalues below x (inertia of W - x M).
  int count_below(Factor& f, double x) const {
    factorise_at(f, x);
    return f.negative_pivots();
  }
  void analyse(Factor& f) const {
    f.analyzePattern(W);
  }
};

namespace {

struct Eigenpairs {
  std::vector<double> values;  // eigenvalues of A (unit-area λ)
  Eigen::MatrixXd vectors;     // nV x count, orthonormal columns y (φ = M^{-1/2} y)
};

// Copies of repeated eigenvalues that single-vector Lanczos missed: ask the
// operator restricted to the complement of what was found, until `out`
// holds `want` eigenpairs in [lower, upper).
template <class Op>
void recover_missing(Op& op, double sigma, double lower, double upper, int want, int n,
                     const EigenbasisOptions& o, const std::string& name, Eigenpairs& out) {
  auto keep = [&](const Eigen::VectorXd& v, const Eigen::MatrixXd& y) {
    for (int i = 0; i < int(v.size()); ++i)
      if (v[i] >= lower && v[i] < upper && int(out.values.size()) < want) {
        out.values.push_back(v[i]);
        out.vectors.conservativeResize(n, out.vectors.cols() + 1);
        out.vectors.rightCols(1) = y.col(i);
      }
  };
  for (int round = 0; int(out.values.size()) < want && round < o.max_deflation_rounds; ++round) {
    const int have = int(out.vectors.cols());
    const int missing = want - int(out.values.size());
    const int nev2 = std::min(missing + std::max(4, missing), n - have - 2);
    const int ncv2 = std::min(n - have - 1, 2 * nev2 + 10);
    if (nev2 < 1 || ncv2 <= nev2) break;
    const Eigen::MatrixXd found = out.vectors;
    DeflatedOp<Op> dop(op, found);
    Spectra::SymEigsShiftSolver<DeflatedOp<Op>> more(dop, nev2, ncv2, sigma);
    more.init();
    more.compute(Spectra::SortRule::LargestMagn, o.max_restarts, o.tolerance,
                 Spectra::SortRule::SmallestAlge);
    if (more.info() != Spectra::CompInfo::Successful) break;
    keep(more.eigenvalues(), more.eigenvectors());
  }
  if (int(out.values.size()) < want)
    throw InputError(mesh_label(name),
                     "Laplace-Beltrami eigen-solve found " + std::to_string(out.values.size()) +
                         " of the " + std::to_string(want) + " eigenpairs in [" +
                         std::to_string(lower) + ", " + std::to_string(upper) + ")",
                     "check the mesh (`gift mesh check`), or use a smaller k");
}

// One shift-invert run (+ deflated runs) for the eigenpairs with λ in
// [lower, upper), of which there are exactly `want` (inertia). `op` is the
// operator of the factorised shift σ. Keeps those in the interval.
template <class Op>
Eigenpairs solve_interval(Op& op, double sigma, double lower, double upper, int want,
                          int n, const EigenbasisOptions& o, const std::string& name) {
  Eigenpairs out;
  out.vectors.resize(n, 0);
  auto keep = [&](const Eigen::VectorXd& v, const Eigen::MatrixXd& y) {
    std::vector<int> in;
    for (int i = 0; i < int(v.size()); ++i)
      if (v[i] >= lower && v[i] < upper) in.push_back(i);
    const int old = int(out.vectors.cols());
    out.vectors.conservativeResize(n, old + int(in.size()));
    for (size_t j = 0; j < in.size(); ++j) {
      out.values.push_back(v[in[j]]);
      out.vectors.col(old + int(j)) = y.col(in[j]);
    }
  };
  // Eigenpairs nearest σ: the interval's plus a margin for an asymmetric spread.
  const int margin = std::max(4, want / 5);
  const int nev = std::min(want + margin, n - 2);
  const int ncv = std::min(n - 1, 2 * nev + 10);
  if (nev < 1 || ncv <= nev)
    throw InputError(mesh_label(name), "is too small for the requested eigenpairs",
                     "use a smaller k or a finer mesh");
  Spectra::SymEigsShiftSolver<Op> eigs(op, nev, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, o.max_restarts, o.tolerance,
               Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw InputError(mesh_label(name),
                     "Laplace-Beltrami eigen-solve failed near lambda = " + std::to_string(sigma),
                     "check the mesh (`gift mesh check`), or use a smaller k");
  keep(eigs.eigenvalues(), eigs.eigenvectors());
  recover_missing(op, sigma, lower, upper, want, n, o, name, out);
  return out;
}

// Runs job(i, worker) for i in [0, jobs) on `threads` threads (dynamic order;
// each job's result must not depend on which worker runs it).
template <class Job>
void run_jobs(int jobs, int threads, const Job& job) {
  threads = std::max(1, std::min(threads, jobs));
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(threads);
  auto worker = [&](int w) {
    try {
      for (int i = next++; i < jobs; i = next++) job(i, w);
    } catch (...) {
      errors[w] = std::current_exception();
      next = jobs;
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

LaplaceBeltramiSolver::LaplaceBeltramiSolver(const TriangleMesh& mesh, EigenbasisOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.name = mesh.name;
  s.options = options;
  if (!(options.shift < 0.0))
    throw InputError("eigenbasis option 'shift'", "must be negative", "use e.g. -0.01");
  if (!(options.tolerance > 0.0))
    throw InputError("eigenbasis option 'tolerance'", "must be positive", "use e.g. 1e-6");
  if (options.slices < 0)
    throw InputError("eigenbasis option 'slices'", "must be >= 0", "0 = automatic");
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
  s.analyse(s.factor);
  s.factorise_at(s.factor, options.shift);  // W - σ M (σ < 0): symmetric positive definite
  if (s.factor.negative_pivots() != 0)
    throw InputError(mesh_label(mesh.name), "W - sigma M is not positive definite",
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
  const EigenbasisOptions& o = s.options;
  const int n = num_vertices();
  if (k < 1) throw InputError("number of eigenpairs k", "must be at least 1");
  if (n <= k)
    throw InputError(mesh_label(s.name),
                     "is too small for k = " + std::to_string(k) + ": it has " + std::to_string(n) +
                         " vertices (needs more than k)",
                     "use a smaller k or a finer mesh (`gift mesh repair --vertices N`)");
  int slices = o.slices;
  if (slices == 0) slices = (k < 40 || n < 500) ? 1 : std::min(16, (k + 12) / 25);
  const int threads = o.threads > 0 ? o.threads
                                    : int(std::max(1u, std::thread::hardware_concurrency()));

  std::vector<double> values;  // eigenvalues of A, any order
  Eigen::MatrixXd y;           // nV x (count), orthonormal
  std::vector<double> edges;   // slice edges (for the re-orthogonalisation below)
  if (slices == 1) {
    // One run at the negative shift; the inertia count below the largest
    // eigenvalue found tells whether copies were missed.
    ShiftInvertOp op(s.factor, s.sqrt_mass, o.shift);
    const int ncv = std::min(n, std::max(k + o.extra_lanczos_vectors, 2 * k + 1));
    Spectra::SymEigsShiftSolver<ShiftInvertOp> eigs(op, k, ncv, o.shift);
    eigs.init();
    const Eigen::Index nconv = eigs.compute(Spectra::SortRule::LargestMagn, o.max_restarts,
                                            o.tolerance, Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful || nconv < k)
      throw InputError(mesh_label(s.name),
                       "Laplace-Beltrami eigen-solve failed: " + std::to_string(nconv) + " of " +
                           std::to_string(k) + " eigenpairs converged",
                       "check the mesh (`gift mesh check`), or use a smaller k");
    const Eigen::VectorXd v = eigs.eigenvalues();
    values.assign(v.data(), v.data() + v.size());
    y = eigs.eigenvectors();
    // Inertia check: eigenvalues strictly below the largest one found that
    // the run missed (copies of repeated eigenvalues) are recovered.
    const double top = v.maxCoeff();
    const double cut = top - 1e-6 * std::max(1.0, std::abs(top));
    Factor probe;
    s.analyse(probe);
    const int below = s.count_below(probe, cut);
    Eigenpairs low;
    low.vectors.resize(n, 0);
    std::vector<int> at_top;
    for (int i = 0; i < int(v.size()); ++i) {
      if (v[i] < cut) {
        low.values.push_back(v[i]);
        low.vectors.conservativeResize(n, low.vectors.cols() + 1);
        low.vectors.rightCols(1) = y.col(i);
      } else {
        at_top.push_back(i);
      }
    }
    if (below > int(low.values.size())) {
      recover_missing(op, o.shift, -std::numeric_limits<double>::infinity(), cut, below, n, o,
                      s.name, low);
      Eigen::MatrixXd merged(n, low.vectors.cols() + int(at_top.size()));
      merged << low.vectors, y(Eigen::all, at_top);
      for (int i : at_top) low.values.push_back(v[i]);
      values = low.values;
      y = merged;
    }
  } else {
    // 1. Upper end x with count(x) >= k, near k (Weyl estimate, then secant on counts).
    Factor probe;
    s.analyse(probe);
    const int margin = 2 + k / 50;
    double x = 4 * M_PI * (k + margin);
    int c = s.count_below(probe, x);
    double lo = 0.0;
    int c_lo = 0;
    for (int it = 0; it < 12 && (c < k || c > k + 2 * margin + k / 10); ++it) {
      if (c < k) {
        lo = x;
        c_lo = c;
        x = x * std::max(1.05, double(k + margin) / std::max(c, 1));
      } else {
        // Shrink towards the target count, staying above the last x known too low.
        const double target = lo + (x - lo) * double(k + margin - c_lo) / double(c - c_lo);
        if (target <= lo) break;
        x = target;
      }
      c = s.count_below(probe, x);
    }
    if (c < k)
      throw InputError(mesh_label(s.name),
                       "eigenvalue count stays below k = " + std::to_string(k) + " (" +
                           std::to_string(c) + ")",
                       "use a smaller k or a finer mesh");
    // 2. Slice edges, counts at the inner edges, one shift-invert run per slice.
    edges.resize(slices + 1);
    for (int i = 0; i <= slices; ++i) edges[i] = x * i / slices;
    std::vector<int> counts(slices + 1, 0);
    counts[slices] = c;
    std::vector<Factor> factors(std::max(1, std::min(threads, slices)));
    for (Factor& f : factors) s.analyse(f);
    run_jobs(slices - 1, int(factors.size()),
             [&](int i, int w) { counts[i + 1] = s.count_below(factors[w], edges[i + 1]); });
    for (int i = 1; i <= slices; ++i)
      if (counts[i] < counts[i - 1])
        throw InputError(mesh_label(s.name), "inconsistent eigenvalue counts (LDL^T inertia)",
                         "check the mesh (`gift mesh check`)");
    std::vector<Eigenpairs> found(slices);
    run_jobs(slices, int(factors.size()), [&](int i, int w) {
      const int want = counts[i + 1] - counts[i];
      if (want == 0) return;
      const double lower = i == 0 ? -std::numeric_limits<double>::infinity() : edges[i];
      const double upper = edges[i + 1];
      const double sigma = s.factorise_at(factors[w], 0.5 * (edges[i] + edges[i + 1]));
      ShiftInvertOp op(factors[w], s.sqrt_mass, sigma);
      found[i] = solve_interval(op, sigma, lower, upper, want, n, o, s.name);
    });
    int total = 0;
    for (const Eigenpairs& e : found) total += int(e.values.size());
    y.resize(n, total);
    int col = 0;
    for (const Eigenpairs& e : found) {
      values.insert(values.end(), e.values.begin(), e.values.end());
      y.middleCols(col, e.vectors.cols()) = e.vectors;
      col += int(e.vectors.cols());
    }
  }

  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  if (int(order.size()) < k)
    throw InputError(mesh_label(s.name),
                     "Laplace-Beltrami eigen-solve found " + std::to_string(order.size()) + " of " +
                         std::to_string(k) + " eigenpairs",
                     "check the mesh (`gift mesh check`), or use a smaller k");
  order.resize(k);

  LaplaceBasis basis;
  basis.name = s.name;
  basis.area = s.area;
  basis.mass = s.mass;
  basis.eigenvalues.resize(k);
  basis.eigenvectors.resize(n, k);
  for (int c = 0; c < k; ++c) {
    basis.eigenvalues[c] = values[order[c]];
    basis.eigenvectors.col(c) = y.col(order[c]);  // still y = M^{1/2} φ
  }
  // Eigenvectors from neighbouring slices with nearly equal eigenvalues at an
  // edge are orthogonal only up to residual / gap: re-orthogonalise each such
  // group by Rayleigh–Ritz (y-space: Gram G = YᵀY, stiffness S = Yᵀ A Y).
  for (size_t e = 1; e + 1 < edges.size(); ++e) {
    const double width = edges[e] - edges[e - 1];
    int first = k, last = -1;
    for (int c = 0; c < k; ++c)
      if (std::abs(basis.eigenvalues[c] - edges[e]) < 0.02 * width) {
        first = std::min(first, c);
        last = std::max(last, c);
      }
    if (last <= first) continue;
    const int g = last - first + 1;
    const auto Y = basis.eigenvectors.middleCols(first, g);
    const Eigen::MatrixXd G = Y.transpose() * Y;
    if ((G - Eigen::MatrixXd::Identity(g, g)).cwiseAbs().maxCoeff() < 1e-9) continue;
    const Eigen::MatrixXd phi = s.sqrt_mass.cwiseInverse().asDiagonal() * Y;
    const Eigen::MatrixXd S = phi.transpose() * (s.W * phi);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> rr(0.5 * (S + S.transpose()), G);
    if (rr.info() != Eigen::Success) continue;
    basis.eigenvectors.middleCols(first, g) = Y * rr.eigenvectors();
    basis.eigenvalues.segment(first, g) = rr.eigenvalues();
  }
  for (int c = 0; c < k; ++c) {
    basis.eigenvectors.col(c) = s.sqrt_mass.cwiseInverse().cwiseProduct(basis.eigenvectors.col(c));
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
