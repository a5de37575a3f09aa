// Filters over planned grasps (GIFT imitation step 5): each keeps the order
// of its input (best first stays best first) and returns the survivors.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/grasp/grasp_planner.h"

namespace gift {

// Region (the transferred RIF cut at delta): keeps a grasp when both
// contacts lie within max_distance_m of a point whose weight is >= delta.
// points_W: 3 x n, weights: n (one per point). Throws InputError on a size
// mismatch, NaN, an empty region, or max_distance_m <= 0.
std::vector<GraspCandidate> filter_by_region(const std::vector<GraspCandidate>& grasps,
                                             const Eigen::Matrix3Xd& points_W,
                                             const Eigen::VectorXd& weights, double delta,
                                             double max_distance_m = 0.004);

// The points of a cloud whose weight is >= delta (3 x m, and their normals).
void region_subcloud(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                     const Eigen::VectorXd& weights, double delta, Eigen::Matrix3Xd& region_points_W,
                     Eigen::Matrix3Xd& region_normals_W);

// Approach within theta_rad of a reference approach direction (W, any
// length > 0): angle(z_G, reference) <= theta_rad.
std::vector<GraspCandidate> filter_by_approach(const std::vector<GraspCandidate>& grasps,
                                               const Eigen::Vector3d& approach_W, double theta_rad);

struct SceneCollisionOptions {
  GripperModel gripper{};
  // Jaw opening during the approach: the fingers are checked here (m);
  // <= 0 means fully open (gripper.max_opening_m).
  double pregrasp_opening_m = 0.0;
  double approach_clearance_m = 0.02;  // boxes swept back along -z_G (m)
  // Scene points between the pads are a collision too (another object
  // would be squeezed); the grasped object must not be in the scene cloud.
  bool closing_volume_collides = true;
  double margin_m = 0.0;               // boxes grown by this on every side (m)
};

// Drops grasps whose gripper contains a point of scene_points_W (3 x m, W:
// the other objects and the table, NOT the grasped object).
std::vector<GraspCandidate> filter_by_scene_collision(const std::vector<GraspCandidate>& grasps,
                                                      const Eigen::Matrix3Xd& scene_points_W,
                                                      const SceneCollisionOptions& options = {});

// Drops grasps whose gripper boxes reach below a plane n·p + d = 0 (W,
// plane_W = (n, d), n pointing to the free side), less margin_m.
std::vector<GraspCandidate> filter_by_plane(const std::vector<GraspCandidate>& grasps,
                                            const Eigen::Vector4d& plane_W,
                                            const SceneCollisionOptions& options = {});

// True when the gripper at X_WG (boxes as in filter_by_scene_collision)
// contains p_W.
bool gripper_contains(const DualQuaternion& X_WG, const Eigen::Vector3d& p_W,
                      const SceneCollisionOptions& options);

}  // namespace gift
