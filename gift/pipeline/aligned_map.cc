#include "gift/pipeline/aligned_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/pipeline/profile_warp.h"

namespace gift {
namespace {

struct Frame {
  Eigen::Vector3d c;
  Eigen::Matrix3d R;      // columns: principal axes, descending variance, det +1
  Eigen::Vector3d sigma;  // standard deviation along each axis (m)
};

// Area-weighted centroid and vertex covariance of a mesh.
struct Moments {
  Eigen::Vector3d c;
  Eigen::Matrix3d C;
};

Moments moments_of(const TriangleMesh& m) {
  const Eigen::VectorXd a = lumped_vertex_areas(m);
  const double A = a.sum();
  Moments mo;
  mo.c = (m.V.transpose() * a) / A;
  const Eigen::MatrixX3d X = m.V.rowwise() - mo.c.transpose();
  mo.C = (X.transpose() * a.asDiagonal() * X) / A;
  return mo;
}

Frame principal_frame(const Moments& mo) {
  Frame f;
  f.c = mo.c;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(mo.C);
  for (int k = 0; k < 3; ++k) {  // descending
    f.R.col(k) = es.eigenvectors().col(2 - k);
    f.sigma[k] = std::sqrt(std::max(es.eigenvalues()[2 - k], 1e-12));
  }
  if (f.R.determinant() < 0) f.R.col(2) *= -1.0;
  return f;
}

// The upright frame: z = up exactly, x, y = the principal axes of the
// covariance restricted to the plane normal to up (descending variance).
// Not the 3-D principal axes: a block whose height is near its width has a
// near-degenerate covariance in that plane, and its 3-D axes came out tilted
// by ~25 deg (blocks_01: 54 x 45 mm), which carried the demo's bottom (the
// EIF) onto a side face.
Frame upright_frame(const Moments& mo, const Eigen::Vector3d& up) {
  // Any basis (e1, e2) of the plane normal to up; the 2-D covariance in it.
  const Eigen::Vector3d e1 = (std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(up).normalized();
  const Eigen::Vector3d e2 = up.cross(e1);
  Eigen::Matrix<double, 3, 2> E;
  E << e1, e2;
  const Eigen::Matrix2d C2 = E.transpose() * mo.C * E;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C2);
  Frame f;
  f.c = mo.c;
  f.R.col(0) = E * es.eigenvectors().col(1);  // largest horizontal variance
  f.R.col(2) = up;
  f.R.col(1) = up.cross(f.R.col(0));
  f.sigma = Eigen::Vector3d(std::sqrt(std::max(es.eigenvalues()[1], 1e-12)), std::sqrt(std::max(es.eigenvalues()[0], 1e-12)),
                            std::sqrt(std::max(double(up.transpose() * mo.C * up), 1e-12)));
  return f;
}

double mean_nn(const Eigen::MatrixXd& data, const Eigen::MatrixXd& queries) {
  const std::vector<int> nn = nearest_rows(data, queries, 1);
  double s = 0;
  for (size_t i = 0; i < nn.size(); ++i) s += (queries.row(Eigen::Index(i)) - data.row(nn[i])).norm();
  return s / double(nn.size());
}

}  // namespace

AlignedMapResult aligned_point_map(const TriangleMesh& src, const LaplaceBasis& src_basis, const TriangleMesh& dst,
                                   const LaplaceBasis& dst_basis, const AlignedMapOptions& o) {
  check_basis_matches(src_basis, src.num_vertices(), src.name);
  check_basis_matches(dst_basis, dst.num_vertices(), dst.name);
  if (!o.up_W.allFinite()) throw InputError("aligned map up direction", "must be finite", "zero turns the upright frames off");
  const bool upright = o.up_W.norm() > 0;
  const Moments ms = moments_of(src), md = moments_of(dst);
  const Frame fs = upright ? upright_frame(ms, o.up_W.normalized()) : principal_frame(ms);
  const Frame fd = upright ? upright_frame(md, o.up_W.normalized()) : principal_frame(md);
  const Eigen::MatrixXd dst_V = dst.V;
  // Upright: z stays up, so only the half turn about it is a candidate.
  const Eigen::Vector3d signs[4] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
  const int candidates = upright ? 2 : 4;
  AlignedMapResult r;
  std::vector<Eigen::MatrixXd> moved;
  std::vector<double> angle;
  auto add = [&](Eigen::MatrixXd P, double a, bool warped) {
    r.chamfer_m.push_back(0.5 * (mean_nn(dst_V, P) + mean_nn(P, dst_V)));
    moved.push_back(std::move(P));
    angle.push_back(a);
    r.warped.push_back(warped);
  };
  for (int k = 0; k < candidates; ++k) {
    const Eigen::Matrix3d S = signs[k].asDiagonal();
    const Eigen::Matrix3d A = fd.R * S * fd.sigma.cwiseQuotient(fs.sigma).asDiagonal() * fs.R.transpose();
    add(((src.V.rowwise() - fs.c.transpose()) * A.transpose()).rowwise() + fd.c.transpose(),
        Eigen::AngleAxisd(Eigen::Matrix3d(fd.R * S * fs.R.transpose())).angle(), false);
  }
  if (o.profile) {
    // The same sign choices, the long axis through the profile warp
    // (profile_warp.h): coordinates in DST's frame, SRC's axes flipped by S.
    const Eigen::MatrixX3d U_d = (dst.V.rowwise() - fd.c.transpose()) * fd.R;
    const Eigen::MatrixX3d U_s0 = (src.V.rowwise() - fs.c.transpose()) * fs.R;
    const Eigen::Vector3d extent = (U_d.colwise().maxCoeff() - U_d.colwise().minCoeff() +
                                    U_s0.colwise().maxCoeff() - U_s0.colwise().minCoeff()).transpose();
    int axis = 0;
    extent.maxCoeff(&axis);
    const AxisProfile pd = axis_profile(U_d, lumped_vertex_areas(dst), axis, o.profile_warp.bins);
    const Eigen::VectorXd a_s = lumped_vertex_areas(src);
    for (int k = 0; k < candidates; ++k) {
      const Eigen::MatrixX3d U_s = U_s0 * signs[k].asDiagonal();
      const AxisProfile ps = axis_profile(U_s, a_s, axis, o.profile_warp.bins);
      const Eigen::VectorXd warp = profile_warp(ps, pd, o.profile_warp);
      const Eigen::MatrixX3d U = map_along_profile(U_s, ps, pd, warp, fd.sigma.cwiseQuotient(fs.sigma));
      add((U * fd.R.transpose()).rowwise() + fd.c.transpose(), angle[size_t(k)], true);
    }
  }
  // Within tie_fraction of the best: the smallest rotation, then (the same
  // rotation, affine vs warped) the lower chamfer.
  const double best = *std::min_element(r.chamfer_m.begin(), r.chamfer_m.end());
  for (size_t k = 0; k < moved.size(); ++k) {
    if (r.chamfer_m[k] > best * (1.0 + o.tie_fraction)) continue;
    if (r.chosen < 0) { r.chosen = int(k); continue; }
    const double da = angle[k] - angle[size_t(r.chosen)];
    if (da < -1e-6 || (std::abs(da) <= 1e-6 && r.chamfer_m[k] < r.chamfer_m[size_t(r.chosen)])) r.chosen = int(k);
  }
  r.rotation_rad = angle[size_t(r.chosen)];
  r.init_dst_to_src = nearest_rows(moved[size_t(r.chosen)], dst_V, 1);
  const std::vector<int>& init = r.init_dst_to_src;
  const int k0 = std::min({o.k_init, src_basis.size(), dst_basis.size()});
  const Eigen::MatrixXd C0 = functional_map_from_point_map(init, src_basis, dst_basis, k0, k0);
  ZoomOutResult z = zoomout(C0, src_basis, dst_basis, src, dst, o.zoomout);
  r.dst_to_src = std::move(z.dst_to_src);
  return r;
}

}  // namespace gift
