#include "gift/pipeline/goal_pose.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"
#include "gift/mesh/mesh_geometry.h"

namespace gift {

WeightedRegion weighted_region(const TriangleMesh& mesh, const Eigen::VectorXd& f, double delta) {
  if (f.size() != mesh.num_vertices())
    throw InputError("region function", "has " + std::to_string(f.size()) + " values for " +
                                            std::to_string(mesh.num_vertices()) + " vertices");
  const Eigen::MatrixX3d N = vertex_normals(mesh);
  WeightedRegion r;
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    if (!(f[i] >= delta)) continue;
    c += f[i] * mesh.V.row(i).transpose();
    n += f[i] * N.row(i).transpose();
    r.weight += f[i];
    ++r.vertices;
  }
  if (r.vertices == 0) return r;
  r.centroid_W = c / r.weight;
  if (n.norm() > 1e-12) r.normal_W = n.normalized();
  return r;
}

Eigen::Matrix3d minimal_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

DualQuaternion touch_goal(const WeightedRegion& demo, const WeightedRegion& now, const DualQuaternion& X_WG_demo) {
  const Eigen::Matrix3d R = minimal_rotation(demo.normal_W, now.normal_W);
  const Eigen::Vector3d p = now.centroid_W + R * (X_WG_demo.translation() - demo.centroid_W);
  const Eigen::Quaterniond q(R * X_WG_demo.rotation().toRotationMatrix());
  return DualQuaternion::from_position_quaternion(p, q.normalized());
}

DualQuaternion grasp_from_finger_regions(const Eigen::Vector3d& cl, const Eigen::Vector3d& cr,
                                         const DualQuaternion& X_demo, const Eigen::Vector3d& dl,
                                         const Eigen::Vector3d& dr, const Eigen::Vector3d& approach) {
  const Eigen::Vector3d jaw = cl - cr;
  if (jaw.norm() < 0.005)
    throw InputError("finger regions", "the two transferred pad regions coincide (" +
                                           std::to_string(1e3 * jaw.norm()) + " mm apart)",
                     "the map may have folded both fingers onto one side");
  const Eigen::Vector3d y = jaw.normalized();
  Eigen::Vector3d z = approach - approach.dot(y) * y;
  if (z.norm() < 0.1)
    throw InputError("finger regions", "the jaw axis is nearly parallel to the demonstrated approach");
  z.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R;
  R << x, y, z;
  const Eigen::Matrix3d R_demo = X_demo.rotation().toRotationMatrix();
  // TCP offset from the pads' contact midpoint, in G, from the demo.
  const Eigen::Vector3d o_G = R_demo.transpose() * (X_demo.translation() - 0.5 * (dl + dr));
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto angle = [&](const Eigen::Matrix3d& A) {
    return Eigen::AngleAxisd(A.transpose() * R_demo).angle();
  };
  if (angle(R * flip) < angle(R)) R = R * flip;
  const Eigen::Vector3d p = 0.5 * (cl + cr) + R * o_G;
  return DualQuaternion::from_position_quaternion(p, Eigen::Quaterniond(R).normalized());
}

DualQuaternion end_effector_goal(const DualQuaternion& X_WO_end, const DualQuaternion& X_WO_init,
                                 const DualQuaternion& X_WG_grasp) {
  return (X_WO_end * (X_WO_init.conjugate() * X_WG_grasp)).normalized();
}

DualQuaternion kabsch(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  if (a.cols() != b.cols()) throw InputError("kabsch points", "the two sets differ in size");
  if (a.cols() < 3) throw InputError("kabsch points", "needs at least 3 pairs, has " + std::to_string(a.cols()));
  const Eigen::Vector3d ca = a.rowwise().mean(), cb = b.rowwise().mean();
  const Eigen::Matrix3d H = (a.colwise() - ca) * (b.colwise() - cb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  const Eigen::Vector3d t = cb - R * ca;
  return DualQuaternion::from_position_quaternion(t, Eigen::Quaterniond(R).normalized());
}

IcpResult align_regions(const Eigen::Matrix3Xd& sp, const Eigen::Matrix3Xd& tp, const Eigen::Matrix3Xd& sa,
                        const Eigen::Matrix3Xd& ta, const IcpOptions& opt) {
  IcpResult r;
  r.T = kabsch(sp, tp);
  if (sa.cols() < 3 || ta.cols() < 3) return r;
  const Eigen::MatrixXd target_rows = ta.transpose();
  double last = std::numeric_limits<double>::infinity();
  for (int it = 0; it < opt.iterations; ++it) {
    const Eigen::Matrix3d R = r.T.rotation().toRotationMatrix();
    const Eigen::Matrix3Xd moved = (R * sa).colwise() + r.T.translation();
    const Eigen::MatrixXd q = moved.transpose();
    const std::vector<int> nn = nearest_rows(target_rows, q, 1);
    std::vector<int> keep;
    double sum = 0;
    for (int i = 0; i < int(nn.size()); ++i) {
      const double d = (moved.col(i) - ta.col(nn[size_t(i)])).norm();
      if (d <= opt.max_pair_distance_m) keep.push_back(i), sum += d * d;
    }
    if (keep.size() < 3) break;
    Eigen::Matrix3Xd a(3, keep.size()), b(3, keep.size());
    for (size_t k = 0; k < keep.size(); ++k) a.col(Eigen::Index(k)) = sa.col(keep[k]), b.col(Eigen::Index(k)) = ta.col(nn[size_t(keep[k])]);
    r.T = kabsch(a, b);
    r.pairs = int(keep.size());
    r.rms_m = std::sqrt(sum / keep.size());
    r.iterations = it + 1;
    if (std::abs(last - r.rms_m) < opt.tolerance_m) break;
    last = r.rms_m;
  }
  return r;
}

}  // namespace gift
