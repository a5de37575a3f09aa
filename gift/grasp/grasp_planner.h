// LoCoMo-style grasp planning for a parallel-jaw gripper (Schunk PG70) on an
// oriented point cloud (Adjigble et al., IROS 2018, re-designed: neighbour
// search and sampling instead of all pairs).
//
// Pipeline (frames: W world, G gripper TCP, see gripper_model.h):
//  1. contact samples: a seeded random order of the points thinned to a
//     minimum spacing (Poisson disk in that order), at most num_samples
//     (a finer spacing when that leaves fewer than min_samples);
//  2. contact profile at each sample: the points of the cloud within
//     surface_radius_m, a plane fit (PCA normal, planarity) and the
//     zero-moment shift z = mean(points in the sphere) - contact point,
//     projected on the tangent plane (LoCoMo: exp(-|z|^2 / (2 sigma^2)));
//  3. antipodal pairs from a kd-tree radius search among the samples:
//     distance within the opening, the line between the contacts inside the
//     friction cone (half-angle atan(mu)) of both outward normals;
//  4. the best pairs (by profile scores) are expanded into num_rotations
//     poses about the contact axis (y_G along the axis, z_G the approach;
//     with an approach cone, poses spread over the arc inside the cone);
//     for each pose the pads' footprint (30 x 40 mm) is intersected with the
//     cloud: the extreme points along ±y_G are where the pads stop (the
//     finger plate behind a pad must not touch first), the points within
//     patch_depth_m of them are the contact patches; G is re-centred between
//     the patches, the patches' mean normals must lie in the friction cone,
//     and score = exp(-(|s_a|^2 + |s_b|^2) / (4 sigma^2))      (zero-moment
//     shifts s of the patch centroids from the pad centres, geometric mean)
//               x (0.5 + 0.5 coverage)   (share of a 3 x 5 pad grid touched)
//               x (1 - 0.5 max cone angle / cone half-angle);
//  5. with a table plane, a pose reaching below it slides G in the pad
//     plane away from the table (the contact moves along the pad, e.g. up
//     the fingers for a thin object lying on the table) and its pads are
//     evaluated again there (table_clearance_m, pad_edge_margin_m);
//  6. the gripper (palm, camera housing, fingers open at the pre-grasp
//     opening, swept back along -z_G by approach_clearance_m) must not
//     contain a cloud point; near-duplicates are suppressed; best first.
// Every step depends only on distances and on point indices, so a rigid
// motion of the cloud moves every grasp by the same motion.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/grasp/gripper_model.h"

namespace gift {

struct GraspCandidate {
  DualQuaternion X_WG;            // TCP pose: z_G approach, jaws along ±y_G, G between the pads
  double opening_m = 0.0;         // distance between the two contact patches along y_G (m)
  double score = 0.0;             // in (0, 1], larger is better
  Eigen::Vector3d contact_a_W = Eigen::Vector3d::Zero();  // left pad (+y_G) contact, W (m)
  Eigen::Vector3d contact_b_W = Eigen::Vector3d::Zero();  // right pad (-y_G) contact, W (m)
};

struct GraspPlannerOptions {
  GripperModel gripper{};                 // PG70 geometry (gripper_model.h)
  double friction_coefficient = 0.5;      // mu; cone half-angle atan(mu). Planning value, below
                                          // the sim pads' 1.2 and LoCoMo's 45 deg for margin
  int num_samples = 500;                  // contact samples (at most)
  double sample_spacing_m = 0.004;        // minimum distance between contact samples (m)
  int min_samples = 60;                   // fewer samples at that spacing (a small region): the
                                          // spacing is halved, at most twice
  double surface_radius_m = 0.015;        // contact-profile sphere radius (m)
  double zero_moment_sigma_m = 0.01;      // sigma of exp(-|z|^2 / (2 sigma^2)) (m)
  int num_rotations = 12;                 // approaches about each contact axis, 2 pi / n apart, from the
                                          // one towards the cloud centroid (or approach_W); each is
                                          // also tried turned by pi about z_G (pads swapped)
  int max_pairs = 400;                    // contact pairs expanded into poses (best first)
  int max_grasps = 20;                    // grasps returned (at most)
  double min_opening_m = 0.002;           // thinner contact pairs are ignored (m)
  double clearance_m = 0.002;             // pads must open this much beyond each contact (m)
  double pregrasp_opening_m = 0.0;        // jaw opening on the approach (m); <= 0: fully open
  double patch_depth_m = 0.002;           // points within this of a pad's stop belong to its patch
  double approach_clearance_m = 0.02;     // gripper swept back along -z_G for the approach (m)
  double nms_distance_m = 0.005;          // a grasp within this distance ...
  double nms_angle_rad = 0.26;            // ... and this rotation of a better one (or of it turned
                                          // by pi about z_G, pads swapped) is dropped
  std::uint64_t seed = 1;                 // sampling order (same seed -> same grasps)
  // Optional region (e.g. the transferred RIF): one weight per point; only
  // points with weight >= region_threshold (delta) may be contact samples,
  // and the cloud point nearest to each reported contact (patch centroid)
  // must be one of them. Empty = every point. The whole cloud still counts
  // for the pads and the collisions.
  Eigen::VectorXd region_weights;         // n or empty
  double region_threshold = 0.5;          // delta
  // Optional approach cone (the demonstrated approach, theta): when
  // approach_W is non-zero, the rotations about each contact axis start at
  // the approach nearest to approach_W and only those within
  // approach_max_angle_rad of it are kept (cheaper than filter_by_approach
  // afterwards, and it always tries the best-aligned approach).
  Eigen::Vector3d approach_W = Eigen::Vector3d::Zero();  // W, any length; zero = no cone
  double approach_max_angle_rad = 3.14159265358979323846;
  // With a cone narrower than the full circle, the rotations about each
  // contact axis are spread over the arc inside the cone at this step (the
  // nearest approach and +-k steps, at most num_rotations in all), not on
  // the full circle's 2 pi / num_rotations grid, which leaves at most one
  // approach inside a 30 deg cone (rad).
  double cone_rotation_step_rad = 10.0 * 3.14159265358979323846 / 180.0;
  // Optional support plane (the table) n.p + d = 0, n towards the free side:
  // poses whose gripper boxes (as for the cloud) reach below it are
  // dropped during planning. Zero = none. Same test as filter_by_plane.
  Eigen::Vector4d table_plane_W = Eigen::Vector4d::Zero();
  // A pose whose gripper reaches below the table is not dropped at once: G
  // slides in the pad plane (x_G, z_G) away from the table, the contact the
  // other way on the pads (up the fingers for a top grasp of a marker lying
  // on the table, whose axis is a few mm above it), just enough that the
  // lowest box clears the table by table_clearance_m, and the pads are
  // evaluated again there. The pair's contact line (G's old place) must stay
  // pad_edge_margin_m inside the pad. The zero-moment score charges the
  // off-centre contact.
  double table_clearance_m = 0.002;
  double pad_edge_margin_m = 0.002;
  // The jaw axis (y_G) of a contact pair's poses: along n_a - n_b (the
  // pair's outward normals: the pose the object settles in once parallel
  // pads have closed on it) instead of the line between the two contact
  // samples, which on a cylinder is skewed when they lie at different
  // heights along its axis (within the friction cone).
  bool jaw_axis_from_normals = true;
};

// What the planner saw, for messages and benchmarks.
struct GraspPlanStats {
  int points = 0;            // cloud size
  int samples = 0;           // contact samples drawn
  int pairs = 0;             // antipodal pairs within the opening
  int poses = 0;             // poses evaluated (pairs x rotations, after early stop)
  int pad_rejected = 0;      // poses whose pad patches failed, the sum of:
  int pad_missing = 0;       //   a pad touches nothing
  int pad_plate = 0;         //   the finger plate behind a pad touches first
  int pad_opening = 0;       //   the patches are too close or too far apart
  int pad_cone = 0;          //   a patch's normal is outside the friction cone
  int pad_region = 0;        //   a patch is outside the region (region_weights)
  int outside_cone = 0;      // approaches of the full-circle grid outside the approach cone (when one is given)
  int below_table = 0;       // poses whose gripper reached below table_plane_W (even after sliding G)
  int lifted = 0;            // poses kept after sliding G away from the table
  void count_pad_failure(int reason) {
    ++pad_rejected;
    if (reason == 1) ++pad_missing;
    if (reason == 2) ++pad_plate;
    if (reason == 3) ++pad_opening;
    if (reason == 4) ++pad_cone;
    if (reason == 5) ++pad_region;
  }
  int collisions = 0;        // poses whose gripper contained a cloud point
  int accepted = 0;          // collision-free poses before suppression
  double extent_m = 0.0;     // largest side of the cloud's bounding box (m)
};

struct GraspPlan {
  std::vector<GraspCandidate> grasps;  // best first
  GraspPlanStats stats;
  std::string message;                 // why no grasp was found (empty when grasps exist)
};

// Plans grasps on an oriented cloud. points_W, normals_W: 3 x n, W (m),
// normals outward (unit length not required, zero not allowed).
// Throws InputError naming "points_W"/"normals_W"/"options.*" on an empty
// cloud, fewer than 10 points, NaN/Inf, missing or zero normals, a size
// mismatch, or options out of range.
std::vector<GraspCandidate> plan_grasps(const Eigen::Matrix3Xd& points_W,
                                        const Eigen::Matrix3Xd& normals_W,
                                        const GraspPlannerOptions& options = {});

// The same, with the statistics and a message when nothing was found.
GraspPlan plan_grasps_report(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                             const GraspPlannerOptions& options = {});

// Checks an oriented cloud as plan_grasps does; `name` prefixes the input
// names in errors (e.g. "cloud 'mug.ply'").
void check_oriented_cloud(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                          const std::string& name, int min_points = 10);

}  // namespace gift
