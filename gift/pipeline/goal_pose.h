// Goals of an imitation from transferred interaction functions (NOTES.md,
// imitation steps 5-7). Pure geometry: no robot, no scene.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift {

// A region of a mesh weighted by a function: the vertices with f >= delta.
struct WeightedRegion {
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();  // Σ f p / Σ f over the region (m)
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();   // normalised Σ f n (area-weighted vertex normals)
  int vertices = 0;                                       // in the region
  double weight = 0.0;                                    // Σ f
};
// Throws InputError if f has the wrong size; an empty region has vertices = 0.
WeightedRegion weighted_region(const TriangleMesh& mesh_W, const Eigen::VectorXd& f, double delta);

// The smallest rotation taking unit a to unit b (b = R a).
Eigen::Matrix3d minimal_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Skill shape (i): the closed gripper's goal relative to the transferred
// RIF region. The demonstrated contact pose X_WG_demo relative to the demo
// region (centroid c_d, normal n_d) is carried to the new region (c, n):
//   R = minimal_rotation(n_d, n),  X_WG_goal = (c + R (p_demo - c_d), R R_demo),
// so the press depth, the offset from the region centre and the approach
// (turned by the change of surface normal only) are those of the demo.
DualQuaternion touch_goal(const WeightedRegion& demo_region, const WeightedRegion& new_region,
                          const DualQuaternion& X_WG_demo);

// Skill shape (ii) without a planner: a grasp from the two transferred
// per-finger RIF regions (pad contact centroids c_left, c_right). Jaw axis
// y_G = (c_left - c_right)/|.|, z_G = the demonstrated approach made
// orthogonal to y_G, the TCP at the midpoint plus the demonstrated offset
// of the TCP from the pad-contact midpoint (in G). Of the two equivalent
// jaw assignments (a turn of π about z_G) the one nearer the demonstrated
// rotation is taken. Throws InputError when the contacts coincide or the
// approach is parallel to the jaw axis.
DualQuaternion grasp_from_finger_regions(const Eigen::Vector3d& c_left_W, const Eigen::Vector3d& c_right_W,
                                         const DualQuaternion& X_WG_demo,
                                         const Eigen::Vector3d& demo_left_W,
                                         const Eigen::Vector3d& demo_right_W,
                                         const Eigen::Vector3d& approach_W);

// NOTES.md (corrected): the end-effector goal of the task is the object's
// end pose times the grasp expressed in the object frame,
//   x_eff^n = X_END (X_INIT* x_eff^0).
DualQuaternion end_effector_goal(const DualQuaternion& X_WO_end, const DualQuaternion& X_WO_init,
                                 const DualQuaternion& X_WG_grasp);

// The rigid motion T minimising Σ |T a_i - b_i|² (Kabsch, proper rotation).
// a, b: 3 x m, m >= 3 (not all collinear for a unique rotation). Throws
// InputError on mismatched or too few points.
DualQuaternion kabsch(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b);

struct IcpOptions {
  int iterations = 30;
  double max_pair_distance_m = 0.02;  // pairs farther apart after the initial alignment are dropped
  double tolerance_m = 1e-6;          // stop when the mean pair distance changes less
};
struct IcpResult {
  DualQuaternion T;              // refined T (moves `source` onto `target`)
  double rms_m = 0.0;            // of the final nearest pairs
  int iterations = 0;
  int pairs = 0;
};

// EIF alignment (NOTES.md imitation step 6): T from the correspondences of
// the point map (source[i] <-> target[i], Kabsch), then point-to-point ICP
// of source_all onto target_all from there. 3 x m each.
IcpResult align_regions(const Eigen::Matrix3Xd& source_pairs, const Eigen::Matrix3Xd& target_pairs,
                        const Eigen::Matrix3Xd& source_all, const Eigen::Matrix3Xd& target_all,
                        const IcpOptions& options = {});

}  // namespace gift
