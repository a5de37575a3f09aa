// Rigid alignment of point sets (GIFT imitation step 6: align the EIF
// regions of the demo and the matched object to get the object's end pose).
//
//  - kabsch: the rigid motion X_BA minimising sum_i w_i |X_BA a_i - b_i|^2
//    for known correspondences a_i <-> b_i (e.g. from a point map),
//    weighted Kabsch/Umeyama without scale (SVD, reflection removed);
//  - icp: refines an initial X_TS by iterating nearest neighbours (kd-tree)
//    and point-to-plane (target normals) or point-to-point steps, with a
//    correspondence distance cut-off; reports per-point residuals.
#pragma once

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"

namespace gift {

struct RigidFit {
  DualQuaternion X_BA;           // maps the frame of `a` onto the frame of `b`
  double rms_m = 0.0;            // sqrt(sum w r^2 / sum w), r = |X a - b| (m)
  Eigen::VectorXd residuals_m;   // n, |X a_i - b_i| (m)
};

// a, b: 3 x n (n >= 3, not all collinear), weights: n (>= 0, sum > 0) or
// empty (all 1). Throws InputError naming "a"/"b"/"weights" otherwise.
RigidFit kabsch(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                const Eigen::VectorXd& weights = Eigen::VectorXd());

struct IcpOptions {
  int max_iterations = 60;
  double max_correspondence_m = 0.02;  // pairs farther apart are ignored (m)
  bool point_to_plane = true;          // needs target normals; else point-to-point
  double convergence_m = 1e-7;         // stop when the update moves points less (m)
  int min_inliers = 6;
};

struct IcpResult {
  DualQuaternion X_TS;           // source frame S -> target frame T
  double rms_m = 0.0;            // point-to-point distance of the inliers (m)
  double inlier_fraction = 0.0;  // source points with a target within max_correspondence_m
  int iterations = 0;
  bool converged = false;
  Eigen::VectorXd residuals_m;   // n_source, distance to the nearest target point (m), after X_TS
};

// source_S: 3 x n, target_T: 3 x m, target_normals_T: 3 x m (unit) or
// empty (point-to-point). X_TS_init: the starting guess (e.g. from kabsch).
IcpResult icp(const Eigen::Matrix3Xd& source_S, const Eigen::Matrix3Xd& target_T,
              const Eigen::Matrix3Xd& target_normals_T, const DualQuaternion& X_TS_init,
              const IcpOptions& options = {});

}  // namespace gift
