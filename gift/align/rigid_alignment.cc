#include "gift/align/rigid_alignment.h"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "gift/core/error.h"
#include "gift/grasp/point_index.h"

namespace gift {
namespace {

void check_points(const Eigen::Matrix3Xd& p, const char* name, int min_n) {
  if (p.cols() < min_n)
    throw InputError(name, "has " + std::to_string(p.cols()) + " points; need at least " + std::to_string(min_n));
  if (!p.allFinite()) throw InputError(name, "contains NaN or Inf", "remove invalid points first");
}

DualQuaternion from_rt(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  return DualQuaternion::from_position_quaternion(t, Eigen::Quaterniond(R).normalized());
}

}  // namespace

RigidFit kabsch(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, const Eigen::VectorXd& weights) {
  check_points(a, "a", 3);
  check_points(b, "b", 3);
  const int n = int(a.cols());
  if (b.cols() != n)
    throw InputError("b", "has " + std::to_string(b.cols()) + " points for " + std::to_string(n) + " in a",
                     "give one corresponding point per point");
  Eigen::VectorXd w = weights.size() == 0 ? Eigen::VectorXd::Ones(n) : weights;
  if (w.size() != n) throw InputError("weights", "has " + std::to_string(w.size()) + " values for " + std::to_string(n) + " points");
  if (!w.allFinite() || (w.array() < 0).any() || !(w.sum() > 0))
    throw InputError("weights", "must be finite, >= 0, with a positive sum");
  const double W = w.sum();
  const Eigen::Vector3d ca = a * w / W, cb = b * w / W;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // sum w (a - ca)(b - cb)^T
  for (int i = 0; i < n; ++i) H += w[i] * (a.col(i) - ca) * (b.col(i) - cb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv[1] > 1e-12 * std::max(1.0, sv[0])))
    throw InputError("a", "points are collinear or coincide (weighted)", "give at least 3 non-collinear points");
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;  // no reflection
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  const Eigen::Vector3d t = cb - R * ca;
  RigidFit fit;
  fit.X_BA = from_rt(R, t);
  fit.residuals_m.resize(n);
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    fit.residuals_m[i] = (R * a.col(i) + t - b.col(i)).norm();
    s += w[i] * fit.residuals_m[i] * fit.residuals_m[i];
  }
  fit.rms_m = std::sqrt(s / W);
  return fit;
}

IcpResult icp(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& tgt, const Eigen::Matrix3Xd& tgt_n,
              const DualQuaternion& X_init, const IcpOptions& o) {
  check_points(src, "source_S", 3);
  check_points(tgt, "target_T", 3);
  const bool plane = o.point_to_plane && tgt_n.cols() > 0;
  if (o.point_to_plane && tgt_n.cols() != 0 && tgt_n.cols() != tgt.cols())
    throw InputError("target_normals_T", "has " + std::to_string(tgt_n.cols()) + " normals for " +
                                             std::to_string(tgt.cols()) + " target points");
  if (plane && !tgt_n.allFinite()) throw InputError("target_normals_T", "contains NaN or Inf");
  if (!(o.max_correspondence_m > 0)) throw InputError("options.max_correspondence_m", "must be positive");
  if (!X_init.all_finite()) throw InputError("X_TS_init", "contains NaN or Inf");
  const PointIndex index(tgt);
  const int n = int(src.cols());
  Eigen::Matrix3d R = X_init.rotation().toRotationMatrix();
  Eigen::Vector3d t = X_init.translation();
  const double max_d2 = o.max_correspondence_m * o.max_correspondence_m;
  IcpResult res;
  for (int it = 0; it < o.max_iterations; ++it) {
    res.iterations = it + 1;
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix3Xd ps(3, n), qs(3, n);
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = R * src.col(i) + t;
      double d2 = 0.0;
      const int j = index.nearest(p, &d2);
      if (d2 > max_d2) continue;
      ps.col(m) = p;
      qs.col(m) = tgt.col(j);
      ++m;
      if (plane) {
        // r = n.(p - q) + (p x n).w + n.dt  (small rotation w, translation dt)
        const Eigen::Vector3d nn = tgt_n.col(j);
        Eigen::Matrix<double, 6, 1> J;
        J << p.cross(nn), nn;
        const double r = nn.dot(p - tgt.col(j));
        A += J * J.transpose();
        rhs -= J * r;
      }
    }
    if (m < o.min_inliers) break;
    Eigen::Matrix3d dR;
    Eigen::Vector3d dt;
    if (plane) {
      const Eigen::Matrix<double, 6, 1> x = (A + 1e-12 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(rhs);
      const Eigen::Vector3d w = x.head<3>();
      dR = w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
      dt = x.tail<3>();
    } else {
      const RigidFit f = kabsch(ps.leftCols(m), qs.leftCols(m));
      dR = f.X_BA.rotation().toRotationMatrix();
      dt = f.X_BA.translation();
    }
    R = dR * R;
    t = dR * t + dt;
    // Largest displacement of a source point by this update.
    double move = 0.0;
    for (int i = 0; i < m; ++i) move = std::max(move, (dR * ps.col(i) + dt - ps.col(i)).norm());
    if (move < o.convergence_m) {
      res.converged = true;
      break;
    }
  }
  // Orthonormalise (the small-angle updates keep R a rotation, up to rounding).
  res.X_TS = from_rt(Eigen::Quaterniond(R).normalized().toRotationMatrix(), t);
  res.residuals_m.resize(n);
  double s = 0.0;
  int inl = 0;
  for (int i = 0; i < n; ++i) {
    double d2 = 0.0;
    index.nearest(R * src.col(i) + t, &d2);
    res.residuals_m[i] = std::sqrt(d2);
    if (d2 <= max_d2) {
      s += d2;
      ++inl;
    }
  }
  res.inlier_fraction = double(inl) / n;
  res.rms_m = inl > 0 ? std::sqrt(s / inl) : 0.0;
  return res;
}

}  // namespace gift
