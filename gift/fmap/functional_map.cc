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

// Stacked multiplicative operators [X_0 | X_1 | ...], k x (k * count),
// X_d = Φᵀ diag(m ∘ D_d) Φ. All at once as one product over vertex blocks:
// X_d[a, b] = Σ_i (m D_d)[i] φ_a[i] φ_b[i] = (Dᵀ diag(m) P)[d, (a, b)], P the
// row-wise products φ_a φ_b (a <= b), which keeps the work in large GEMMs.
Eigen::MatrixXd multiplicative_operators(const LaplaceBasis& b, const Eigen::MatrixXd& D, int k,
                                         const std::vector<int>& which) {
  const int n = b.num_vertices(), m = int(which.size());
  Eigen::MatrixXd WD(m, n);  // m x n, rows m ∘ D_d
  for (int i = 0; i < m; ++i) WD.row(i) = b.mass.cwiseProduct(D.col(which[i])).transpose();
  const int pairs = k * (k + 1) / 2;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(m, pairs);
  constexpr int kBlock = 256;
  Eigen::MatrixXd P(kBlock, pairs);
  for (int r0 = 0; r0 < n; r0 += kBlock) {
    const int rows = std::min(kBlock, n - r0);
    for (int a = 0, c = 0; a < k; ++a) {
      const auto pa = b.eigenvectors.col(a).segment(r0, rows);
      for (int bb = a; bb < k; ++bb, ++c)
        P.col(c).head(rows) = pa.cwiseProduct(b.eigenvectors.col(bb).segment(r0, rows));
    }
    X.noalias() += WD.middleCols(r0, rows) * P.topRows(rows);
  }
  Eigen::MatrixXd out(k, k * m);
  for (int i = 0; i < m; ++i)
    for (int a = 0, c = 0; a < k; ++a)
      for (int bb = a; bb < k; ++bb, ++c) {
        out(a, i * k + bb) = X(i, c);
        out(bb, i * k + a) = X(i, c);
      }
  return out;
}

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
  Eigen::MatrixXd apply(const Eigen::MatrixXd& C) const {
    Eigen::MatrixXd out = C * S1 + lap.cwiseProduct(C);
    const int m = count();
    if (m == 0) return out;
    out.noalias() += S2 * C;
    Eigen::MatrixXd X2C(k2, k1);
    for (int d = 0; d < m; ++d) {
      const auto X1 = ops1.middleCols(d * k1, k1);
      const auto X2 = ops2.middleCols(d * k2, k2);
      if (symmetric[d]) {
        X2C.noalias() = X2 * C;
        out.noalias() -= 2.0 * X2C * X1;
      } else {
        X2C.noalias() = X2 * C;
        out.noalias() -= X2C * X1.transpose();
        X2C.noalias() = X2.transpose() * C;
        out.noalias() -= X2C * X1;
      }
    }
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
  // Per face f: unit normal n_f, gradient of the linear interpolant of d, and
  // the vector field v_f = n_f × ∇d. Then (v_f · ∇g) for every basis
  // function g, averaged to vertices with the face areas, projected.
  const int nf = mesh.num_faces();
  Eigen::MatrixXd face_rows = Eigen::MatrixXd::Zero(nf, 3);  // coefficients of g at the 3 corners
  Eigen::VectorXd area(nf);
  for (int f = 0; f < nf; ++f) {
    const int i0 = mesh.F(f, 0), i1 = mesh.F(f, 1), i2 = mesh.F(f, 2);
    const Eigen::Vector3d p0 = mesh.V.row(i0), p1 = mesh.V.row(i1), p2 = mesh.V.row(i2);
    const Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0);
    const double a2 = nrm.norm();  // twice the area
    area[f] = 0.5 * a2;
    const Eigen::Vector3d nu = nrm / a2;
    // ∇(hat function of corner c) = nu × (opposite edge) / (2 A)
    const Eigen::Vector3d g0 = nu.cross(p2 - p1) / a2, g1 = nu.cross(p0 - p2) / a2,
                          g2 = nu.cross(p1 - p0) / a2;
    const Eigen::Vector3d grad_d = d[i0] * g0 + d[i1] * g1 + d[i2] * g2;
    const Eigen::Vector3d v = nu.cross(grad_d);
    face_rows(f, 0) = v.dot(g0);
    face_rows(f, 1) = v.dot(g1);
    face_rows(f, 2) = v.dot(g2);
  }
  const Eigen::MatrixXd phi = basis.eigenvectors.leftCols(k);
  // Vertex values of the operator applied to each basis function, weighted by
  // the (unit-area) vertex mass implicitly: Φᵀ M (avg) = Φᵀ (Σ_f area_f/3 ...)/area_total.
  Eigen::MatrixXd weighted = Eigen::MatrixXd::Zero(n, k);  // M · O(φ)
  const double inv_total = 1.0 / basis.area;
  for (int f = 0; f < nf; ++f) {
    const int i0 = mesh.F(f, 0), i1 = mesh.F(f, 1), i2 = mesh.F(f, 2);
    const Eigen::RowVectorXd value =
        face_rows(f, 0) * phi.row(i0) + face_rows(f, 1) * phi.row(i1) + face_rows(f, 2) * phi.row(i2);
    const double w = area[f] / 3.0 * inv_total;
    weighted.row(i0) += w * value;
    weighted.row(i1) += w * value;
    weighted.row(i2) += w * value;
  }
  // Gradients scale like 1/length: express them on the unit-area mesh.
  return basis.area * (phi.transpose() * weighted);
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
    for (int i = 0; i < m_orient; ++i)
      ops.middleCols(k * (m_comm + i), k) =
          std::sqrt(o.w_orientation) * orientation_operator(*mesh, b, D.col(which[i]), k);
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
  const Eigen::MatrixXd rhs = o.w_descriptor * B * A.transpose();  // k2 x k1
  // Warm start: rows of C decouple without the operator terms:
  //   c_i (AAt + diag(lap_i)) = rhs_i.
  Eigen::MatrixXd C(k2, k1);
  for (int i = 0; i < k2; ++i) {
    Eigen::MatrixXd H = q.AAt;
    H.diagonal() += q.lap.row(i).transpose();
    H.diagonal().array() += 1e-12 * (1.0 + H.diagonal().cwiseAbs().maxCoeff());
    C.row(i) = H.ldlt().solve(rhs.row(i).transpose()).transpose();
  }

  // Preconditioned CG on H(C) = rhs. Preconditioner: the Sylvester part
  // C ↦ C S1 + S2 C + λ̄ C (λ̄: mean of the Laplacian weights), inverted
  // exactly in the eigenbases of S1 and S2: C̃ = U2ᵀ R U1, C̃_ij /= (d2_i + d1_j + λ̄).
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
    auto precondition = [&](const Eigen::MatrixXd& R) -> Eigen::MatrixXd {
      const Eigen::MatrixXd t = inv_den.cwiseProduct(U2.transpose() * R * U1);
      return U2 * t * U1.transpose();
    };
    Eigen::MatrixXd r = rhs - q.apply(C);
    Eigen::MatrixXd zr = precondition(r);
    Eigen::MatrixXd p = zr;
    double rz = (r.array() * zr.array()).sum();
    for (rep.iterations = 0; rep.iterations < o.max_iterations; ++rep.iterations) {
      if (r.norm() <= o.tolerance * rhs_norm) break;
      const Eigen::MatrixXd Hp = q.apply(p);
      const double pHp = (p.array() * Hp.array()).sum();
      if (!(pHp > 0)) break;
      const double alpha = rz / pHp;
      C += alpha * p;
      r -= alpha * Hp;
      zr = precondition(r);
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
