#include "gift/fmap/functional_map.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "gift/core/error.h"

namespace gift {
namespace {

// Descriptor columns scaled to unit M-norm (so every descriptor weighs alike).
Eigen::MatrixXd normalise_descriptors(const Eigen::MatrixXd& D, const Eigen::VectorXd& mass) {
  Eigen::MatrixXd out = D;
  for (int c = 0; c < D.cols(); ++c) {
    const double norm = std::sqrt((mass.array() * D.col(c).array().square()).sum());
    if (norm > 0) out.col(c) /= norm;
  }
  return out;
}

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Stacked multiplicative operators [X_0 | X_1 | ...], k x (k * count),
// X_d = Φᵀ diag(m ∘ D_d) Φ, each as one symmetric rank-n product (only the
// lower triangle is computed, n k² flops, then mirrored: exactly symmetric).
Eigen::MatrixXd multiplicative_operators(const LaplaceBasis& b, const Eigen::MatrixXd& D, int k,
                                         const std::vector<int>& which) {
  const int n = b.num_vertices(), m = int(which.size());
  const auto phi = b.eigenvectors.leftCols(k);  // n x k
  Eigen::MatrixXd out(k, k * m);
  Eigen::MatrixXd WPhi(n, k), X(k, k);
  for (int i = 0; i < m; ++i) {
    WPhi.noalias() = b.mass.cwiseProduct(D.col(which[i])).asDiagonal() * phi;
    X.setZero();
    X.triangularView<Eigen::Lower>() = phi.transpose() * WPhi;
    out.middleCols(i * k, k) = X.selfadjointView<Eigen::Lower>();
  }
  return out;
}

// The descriptor-independent part of the orientation operators of one mesh:
// per face the gradients of the three hat functions and the unit normal,
// and the basis in row-major order (rows are gathered per face corner).
struct OrientationFrame {
  Eigen::MatrixXd grad;  // nf x 9: ∇ of the hat functions of corners 0, 1, 2 (x, y, z each)
  Eigen::MatrixXd unit_normal;  // nf x 3
  Eigen::VectorXd weight;       // nf: area_f / 3 / total area (vertex averaging)
  RowMat phi;                   // n x k
  double area = 0.0;            // total area of the mesh as given

  OrientationFrame(const TriangleMesh& mesh, const LaplaceBasis& basis, int k) {
    const int nf = mesh.num_faces();
    grad.resize(nf, 9);
    unit_normal.resize(nf, 3);
    weight.resize(nf);
    const double inv_total = 1.0 / basis.area;
    for (int f = 0; f < nf; ++f) {
      const Eigen::Vector3d p0 = mesh.V.row(mesh.F(f, 0)), p1 = mesh.V.row(mesh.F(f, 1)),
                            p2 = mesh.V.row(mesh.F(f, 2));
      const Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0);
      const double a2 = nrm.norm();  // twice the area
      const Eigen::Vector3d nu = nrm / a2;
      // ∇(hat function of corner c) = nu × (opposite edge) / (2 A)
      grad.block<1, 3>(f, 0) = (nu.cross(p2 - p1) / a2).transpose();
      grad.block<1, 3>(f, 3) = (nu.cross(p0 - p2) / a2).transpose();
      grad.block<1, 3>(f, 6) = (nu.cross(p1 - p0) / a2).transpose();
      unit_normal.row(f) = nu.transpose();
      weight[f] = 0.5 * a2 / 3.0 * inv_total;
    }
    phi = basis.eigenvectors.leftCols(k);
    area = basis.area;
  }

  // k x k operator of descriptor d (n values).
  Eigen::MatrixXd operator_of(const TriangleMesh& mesh, const Eigen::VectorXd& d) const {
    const int nf = mesh.num_faces(), k = int(phi.cols());
    // M · O(φ) row by row: for every face f, v_f = n_f × ∇d, and (v_f · ∇φ)
    // on f, averaged to the face's vertices with weight area_f / 3 / area.
    RowMat weighted = RowMat::Zero(phi.rows(), k);  // n x k
    Eigen::RowVectorXd value(k);
    for (int f = 0; f < nf; ++f) {
      const int i0 = mesh.F(f, 0), i1 = mesh.F(f, 1), i2 = mesh.F(f, 2);
      const Eigen::Vector3d g0 = grad.block<1, 3>(f, 0).transpose(),
                            g1 = grad.block<1, 3>(f, 3).transpose(),
                            g2 = grad.block<1, 3>(f, 6).transpose();
      const Eigen::Vector3d grad_d = d[i0] * g0 + d[i1] * g1 + d[i2] * g2;
      const Eigen::Vector3d nu = unit_normal.row(f).transpose();
      const Eigen::Vector3d v = nu.cross(grad_d);
      value.noalias() = v.dot(g0) * phi.row(i0) + v.dot(g1) * phi.row(i1) + v.dot(g2) * phi.row(i2);
      const double w = weight[f];
      weighted.row(i0) += w * value;
      weighted.row(i1) += w * value;
      weighted.row(i2) += w * value;
    }
    // Gradients scale like 1/length: express them on the unit-area mesh.
    return area * (phi.transpose() * weighted);
  }
};

struct Quadratic {
  Eigen::MatrixXd AAt;      // k1 x k1, w_d A Aᵀ
  Eigen::MatrixXd lap;      // k2 x k1, w_l (μ2_i - μ1_j)² / Z
  Eigen::MatrixXd ops1;     // k1 x k1*m, sqrt(w) X1 stacked (commutativity + orientation)
  Eigen::MatrixXd ops2;     // k2 x k2*m, matching sqrt(w) X2
  std::vector<bool> symmetric;  // per operator: X symmetric (multiplicative) or not
  int k1 = 0, k2 = 0;

  int count() const { return k1 ? int(ops1.cols() / k1) : 0; }

  // H(C) = C AAt + lap ∘ C + Σ_d [R X1ᵀ - X2ᵀ R],  R = C X1 - X2 C
  //      = C (AAt + S1) + S2 C + lap ∘ C - Σ_d [X2 C X1ᵀ + X2ᵀ C X1],
  // S1 = Σ X1 X1ᵀ, S2 = Σ X2ᵀ X2 (precomputed by prepare()); for symmetric
  // (multiplicative) operators the cross terms are 2 X2 C X1.
  Eigen::MatrixXd S1, S2;
  void prepare() {
    S1 = AAt;
    S2 = Eigen::MatrixXd::Zero(k2, k2);
    for (int d = 0; d < count(); ++d) {
      const auto X1 = ops1.middleCols(d * k1, k1);
      const auto X2 = ops2.middleCols(d * k2, k2);
      S1.noalias() += X1 * X1.transpose();
      S2.noalias() += X2.transpose() * X2;
    }
  }
  // Cross terms of operators [begin, end) added to `out` (with the minus sign).
  void subtract_cross_terms(const Eigen::MatrixXd& C, int begin, int end, Eigen::MatrixXd& out,
                            Eigen::MatrixXd& X2C) const {
    for (int d = begin; d < end; ++d) {
      const auto X1 = ops1.middleCols(d * k1, k1);
      const auto X2 = ops2.middleCols(d * k2, k2);
      X2C.noalias() = X2 * C;
      if (symmetric[d]) {
        out.noalias() -= 2.0 * X2C * X1;
      } else {
        out.noalias() -= X2C * X1.transpose();
        X2C.noalias() = X2.transpose() * C;
        out.noalias() -= X2C * X1;
      }
    }
  }

  // The operator list is cut once (split_, about equal matrix products on
  // each side, the Sylvester part counted with the first): part one goes
  // into `out`, part two into a buffer added last. Two threads may run the
  // parts; the result is the same with one (same operations, same order).
  int split_ = 0;
  void plan_split() {
    const int m = count();
    std::vector<int> cost(m);
    int total = 2;  // C S1, S2 C
    for (int d = 0; d < m; ++d) total += cost[d] = symmetric[d] ? 2 : 4;
    int acc = 2;
    split_ = 0;
    while (split_ < m && 2 * (acc + cost[split_]) <= total) acc += cost[split_++];
  }
  mutable Eigen::MatrixXd part2_, tmp1_, tmp2_;
  void apply(const Eigen::MatrixXd& C, Eigen::MatrixXd& out, bool two_threads) const {
    const int m = count();
    tmp1_.resize(k2, k1);
    tmp2_.resize(k2, k1);
    part2_.setZero(k2, k1);
    auto first = [&] {
      out.noalias() = C * S1;
      out.noalias() += lap.cwiseProduct(C);
      if (m == 0) return;
      out.noalias() += S2 * C;
      subtract_cross_terms(C, 0, split_, out, tmp1_);
    };
    auto second = [&] { subtract_cross_terms(C, split_, m, part2_, tmp2_); };
    if (two_threads && split_ < m) {
      std::thread worker(second);
      first();
      worker.join();
    } else {
      first();
      second();
    }
    out += part2_;
  }
  Eigen::MatrixXd apply(const Eigen::MatrixXd& C) const {
    Eigen::MatrixXd out(k2, k1);
    apply(C, out, false);
    return out;
  }

  Eigen::MatrixXd diagonal() const {
    Eigen::MatrixXd diag = lap;
    diag.rowwise() += AAt.diagonal().transpose();
    for (int d = 0; d < count(); ++d) {
      const auto X1 = ops1.middleCols(d * k1, k1);
      const auto X2 = ops2.middleCols(d * k2, k2);
      // |E_ij X1 - X2 E_ij|² = |X1 row j|² + |X2 col i|² - 2 X1_jj X2_ii
      const Eigen::VectorXd r1 = X1.rowwise().squaredNorm();
      const Eigen::VectorXd c2 = X2.colwise().squaredNorm().transpose();
      diag.rowwise() += r1.transpose();
      diag.colwise() += c2;
      diag -= 2.0 * X2.diagonal() * X1.diagonal().transpose();
    }
    return diag;
  }
};

std::string pair_label(const LaplaceBasis& src, const LaplaceBasis& dst) {
  return "meshes '" + src.name + "' -> '" + dst.name + "'";
}

}  // namespace

Eigen::MatrixXd orientation_operator(const TriangleMesh& mesh, const LaplaceBasis& basis,
                                     const Eigen::VectorXd& d, int k) {
  const int n = mesh.num_vertices();
  if (basis.num_vertices() != n || d.size() != n)
    throw InputError("mesh '" + mesh.name + "'", "does not match its basis or descriptor",
                     "recompute the basis for this mesh");
  if (k < 1 || k > basis.size())
    throw InputError("orientation operator of mesh '" + mesh.name + "'",
                     "k = " + std::to_string(k) + " does not fit the basis (" +
                         std::to_string(basis.size()) + " eigenpairs)",
                     "use a smaller k");
  return OrientationFrame(mesh, basis, k).operator_of(mesh, d);
}

Eigen::MatrixXd fit_functional_map(const LaplaceBasis& src, const LaplaceBasis& dst,
                                   const Eigen::MatrixXd& desc_src, const Eigen::MatrixXd& desc_dst,
                                   int k1, int k2, const FitOptions& o, FitReport* report,
                                   const TriangleMesh* mesh_src, const TriangleMesh* mesh_dst) {
  const std::string label = pair_label(src, dst);
  if (k1 < 2 || k1 > src.size() || k2 < 2 || k2 > dst.size())
    throw InputError(label,
                     "k1 = " + std::to_string(k1) + ", k2 = " + std::to_string(k2) +
                         " do not fit the bases (" + std::to_string(src.size()) + ", " +
                         std::to_string(dst.size()) + " eigenpairs)",
                     "compute larger bases or use a smaller k");
  if (desc_src.rows() != src.num_vertices() || desc_dst.rows() != dst.num_vertices())
    throw InputError(label, "descriptors do not have one row per vertex of their mesh",
                     "compute the descriptors from these bases");
  if (desc_src.cols() != desc_dst.cols() || desc_src.cols() < 1)
    throw InputError(label,
                     "descriptor counts differ (" + std::to_string(desc_src.cols()) + " vs " +
                         std::to_string(desc_dst.cols()) + ")",
                     "use the same descriptor options on both meshes");
  if (!desc_src.allFinite() || !desc_dst.allFinite())
    throw InputError(label, "descriptors contain NaN/Inf", "check the meshes and bases");
  if (o.w_orientation > 0 && (!mesh_src || !mesh_dst))
    throw InputError("fit option 'w_orientation'", "needs the meshes", "pass both meshes");
  if (o.w_orientation > 0 && (mesh_src->num_vertices() != src.num_vertices() ||
                              mesh_dst->num_vertices() != dst.num_vertices()))
    throw InputError(label, "the meshes do not match their bases (vertex counts)",
                     "pass the meshes the bases were computed from");
  if (o.w_descriptor < 0 || o.w_laplacian < 0 || o.w_commutativity < 0 || o.w_orientation < 0 ||
      o.commutativity_step < 1)
    throw InputError("fit options", "weights must be >= 0 and commutativity_step >= 1");

  const Eigen::MatrixXd D1 = normalise_descriptors(desc_src, src.mass);
  const Eigen::MatrixXd D2 = normalise_descriptors(desc_dst, dst.mass);
  const Eigen::MatrixXd A = src.project(D1, k1);  // k1 x p
  const Eigen::MatrixXd B = dst.project(D2, k2);  // k2 x p

  Quadratic q;
  q.k1 = k1;
  q.k2 = k2;
  q.AAt = o.w_descriptor * A * A.transpose();
  Eigen::MatrixXd sq(k2, k1);
  for (int i = 0; i < k2; ++i)
    for (int j = 0; j < k1; ++j) sq(i, j) = std::pow(dst.eigenvalues[i] - src.eigenvalues[j], 2);
  const double z = sq.norm();
  q.lap = z > 0 ? Eigen::MatrixXd(o.w_laplacian / z * sq) : Eigen::MatrixXd::Zero(k2, k1);

  std::vector<int> which;
  for (int d = 0; d < desc_src.cols(); d += o.commutativity_step) which.push_back(d);
  const int m_comm = o.w_commutativity > 0 ? int(which.size()) : 0;
  const int m_orient = o.w_orientation > 0 ? int(which.size()) : 0;
  q.ops1.resize(k1, k1 * (m_comm + m_orient));
  q.ops2.resize(k2, k2 * (m_comm + m_orient));
  // The two meshes' operators are independent: build SRC's on a second thread.
  auto build = [&](const LaplaceBasis& b, const Eigen::MatrixXd& D, const TriangleMesh* mesh, int k,
                   Eigen::MatrixXd& ops) {
    if (m_comm)
      ops.leftCols(k * m_comm) = std::sqrt(o.w_commutativity) * multiplicative_operators(b, D, k, which);
    if (m_orient == 0) return;
    const OrientationFrame frame(*mesh, b, k);
    for (int i = 0; i < m_orient; ++i)
      ops.middleCols(k * (m_comm + i), k) =
          std::sqrt(o.w_orientation) * frame.operator_of(*mesh, D.col(which[i]));
  };
  {
    std::exception_ptr err;
    std::thread worker([&] {
      try {
        build(src, D1, mesh_src, k1, q.ops1);
      } catch (...) {
        err = std::current_exception();
      }
    });
    try {
      build(dst, D2, mesh_dst, k2, q.ops2);
    } catch (...) {
      worker.join();
      throw;
    }
    worker.join();
    if (err) std::rethrow_exception(err);
  }

  q.symmetric.assign(m_comm + m_orient, false);
  for (int i = 0; i < m_comm; ++i) q.symmetric[i] = true;
  q.prepare();
  q.plan_split();
  const bool two_threads =
      (o.threads > 0 ? o.threads : int(std::thread::hardware_concurrency())) > 1;
  const Eigen::MatrixXd rhs = o.w_descriptor * B * A.transpose();  // k2 x k1
  // Without operator terms the rows of C decouple and the closed form
  //   c_i (AAt + diag(lap_i)) = rhs_i
  // is the answer.
  Eigen::MatrixXd C(k2, k1);
  for (int i = 0; i < k2; ++i) {
    Eigen::MatrixXd H = q.AAt;
    H.diagonal() += q.lap.row(i).transpose();
    H.diagonal().array() += 1e-12 * (1.0 + H.diagonal().cwiseAbs().maxCoeff());
    C.row(i) = H.ldlt().solve(rhs.row(i).transpose()).transpose();
  }

  // Otherwise preconditioned CG on H(C) = rhs, started from β C with the β
  // that minimises E along C (E(β C) <= E(0)): the closed form itself can be a
  // poor start with the operator terms (FAUST 000 -> 024, tolerance 1e-6:
  // residual 5e3 |rhs|, 61 iterations; β = 2e-5 there, 41), while on near-isometric
  // pairs (β ≈ 1) it keeps the weakly constrained directions where it put them.
  // Preconditioner: the Sylvester part C ↦ C S1 + S2 C + λ̄ C (λ̄: mean of the
  // Laplacian weights), inverted exactly in the eigenbases of S1 and S2:
  // C̃ = U2ᵀ R U1, C̃_ij /= (d2_i + d1_j + λ̄).
  FitReport rep;
  const double rhs_norm = rhs.norm();
  if (q.count() > 0 && rhs_norm > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e1(q.S1), e2(q.S2);
    const Eigen::MatrixXd& U1 = e1.eigenvectors();
    const Eigen::MatrixXd& U2 = e2.eigenvectors();
    Eigen::MatrixXd inv_den(k2, k1);
    const double lap_mean = q.lap.mean();
    for (int j = 0; j < k1; ++j)
      for (int i = 0; i < k2; ++i)
        inv_den(i, j) =
            1.0 / std::max(e2.eigenvalues()[i] + e1.eigenvalues()[j] + lap_mean, 1e-12);
    Eigen::MatrixXd t1(k2, k1), t2(k2, k1);
    auto precondition = [&](const Eigen::MatrixXd& R, Eigen::MatrixXd& out) {
      t1.noalias() = U2.transpose() * R;
      t2.noalias() = t1 * U1;
      t2.array() *= inv_den.array();
      t1.noalias() = U2 * t2;
      out.noalias() = t1 * U1.transpose();
    };
    Eigen::MatrixXd zr(k2, k1), Hp(k2, k1);
    q.apply(C, Hp, two_threads);
    const double cHc = (C.array() * Hp.array()).sum(), c_rhs = (C.array() * rhs.array()).sum();
    const double beta = cHc > 0 ? c_rhs / cHc : 0.0;
    C *= beta;
    Eigen::MatrixXd r = rhs - beta * Hp;
    precondition(r, zr);
    Eigen::MatrixXd p = zr;
    double rz = (r.array() * zr.array()).sum();
    for (rep.iterations = 0; rep.iterations < o.max_iterations; ++rep.iterations) {
      if (r.norm() <= o.tolerance * rhs_norm) break;
      q.apply(p, Hp, two_threads);
      const double pHp = (p.array() * Hp.array()).sum();
      if (!(pHp > 0)) break;
      const double alpha = rz / pHp;
      C += alpha * p;
      r -= alpha * Hp;
      precondition(r, zr);
      const double rz_new = (r.array() * zr.array()).sum();
      p = zr + (rz_new / rz) * p;
      rz = rz_new;
    }
    rep.relative_residual = r.norm() / rhs_norm;
  }
  if (!C.allFinite()) throw InputError(label, "functional map fit produced NaN/Inf",
                                       "check the descriptors and the fit weights");
  if (report) {
    const Eigen::MatrixXd HC = q.apply(C);
    // E = ½ cᵀHc - cᵀ rhs + ½ w_d |B|²
    rep.energy = 0.5 * (C.array() * HC.array()).sum() - (C.array() * rhs.array()).sum() +
                 0.5 * o.w_descriptor * B.squaredNorm();
    *report = rep;
  }
  return C;
}

}  // namespace gift
