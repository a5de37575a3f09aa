#include "gift/grasp/grasp_filters.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"
#include "gift/grasp/point_index.h"

namespace gift {
namespace {

double pregrasp_of(const SceneCollisionOptions& o) {
  return o.pregrasp_opening_m > 0.0 ? o.pregrasp_opening_m : o.gripper.max_opening_m;
}

std::vector<GripperBox> scene_boxes(const SceneCollisionOptions& o) {
  const double w = pregrasp_of(o);
  std::vector<GripperBox> boxes = gripper_boxes(o.gripper, w, o.approach_clearance_m);
  if (o.closing_volume_collides) boxes.push_back(closing_volume(o.gripper, w));
  for (GripperBox& b : boxes) {
    b.min_G.array() -= o.margin_m;
    b.max_G.array() += o.margin_m;
  }
  return boxes;
}

void check_cloud(const Eigen::Matrix3Xd& P, const char* name) {
  if (!P.allFinite()) throw InputError(name, "contains NaN or Inf", "remove invalid points first");
}

}  // namespace

void region_subcloud(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                     const Eigen::VectorXd& weights, double delta, Eigen::Matrix3Xd& region_points_W,
                     Eigen::Matrix3Xd& region_normals_W) {
  if (weights.size() != points_W.cols())
    throw InputError("weights", "has " + std::to_string(weights.size()) + " values for " +
                                    std::to_string(points_W.cols()) + " points",
                     "give one weight per point");
  if (normals_W.cols() != points_W.cols())
    throw InputError("normals_W", "does not match points_W in size");
  int m = 0;
  for (int i = 0; i < weights.size(); ++i) m += weights[i] >= delta;
  region_points_W.resize(3, m);
  region_normals_W.resize(3, m);
  int k = 0;
  for (int i = 0; i < weights.size(); ++i)
    if (weights[i] >= delta) {
      region_points_W.col(k) = points_W.col(i);
      region_normals_W.col(k) = normals_W.col(i);
      ++k;
    }
}

std::vector<GraspCandidate> filter_by_region(const std::vector<GraspCandidate>& grasps,
                                             const Eigen::Matrix3Xd& points_W,
                                             const Eigen::VectorXd& weights, double delta,
                                             double max_distance_m) {
  if (weights.size() != points_W.cols())
    throw InputError("weights", "has " + std::to_string(weights.size()) + " values for " +
                                    std::to_string(points_W.cols()) + " points",
                     "give one weight per point");
  check_cloud(points_W, "points_W");
  if (!weights.allFinite()) throw InputError("weights", "contains NaN or Inf");
  if (!(max_distance_m > 0.0)) throw InputError("max_distance_m", "must be positive");
  Eigen::Matrix3Xd region, unused;
  region_subcloud(points_W, points_W, weights, delta, region, unused);
  if (region.cols() == 0)
    throw InputError("weights", "no point has a weight >= delta = " + std::to_string(delta),
                     "lower delta or check the transferred function");
  const PointIndex index(region);
  const double d2 = max_distance_m * max_distance_m;
  std::vector<GraspCandidate> out;
  for (const GraspCandidate& g : grasps) {
    double da = 0.0, db = 0.0;
    index.nearest(g.contact_a_W, &da);
    index.nearest(g.contact_b_W, &db);
    if (da <= d2 && db <= d2) out.push_back(g);
  }
  return out;
}

std::vector<GraspCandidate> filter_by_approach(const std::vector<GraspCandidate>& grasps,
                                               const Eigen::Vector3d& approach_W, double theta_rad) {
  if (!approach_W.allFinite() || !(approach_W.norm() > 1e-12))
    throw InputError("approach_W", "must be a finite non-zero direction");
  if (!(theta_rad >= 0.0) || !std::isfinite(theta_rad))
    throw InputError("theta_rad", "must be a finite angle >= 0");
  const Eigen::Vector3d ref = approach_W.normalized();
  const double cos_t = std::cos(std::min(theta_rad, 3.14159265358979323846));
  std::vector<GraspCandidate> out;
  for (const GraspCandidate& g : grasps)
    if (g.X_WG.transform_vector(Eigen::Vector3d::UnitZ()).dot(ref) >= cos_t - 1e-12) out.push_back(g);
  return out;
}

bool gripper_contains(const DualQuaternion& X_WG, const Eigen::Vector3d& p_W,
                      const SceneCollisionOptions& o) {
  const Eigen::Vector3d p_G = X_WG.conjugate().transform_point(p_W);
  for (const GripperBox& b : scene_boxes(o))
    if (b.contains(p_G)) return true;
  return false;
}

std::vector<GraspCandidate> filter_by_scene_collision(const std::vector<GraspCandidate>& grasps,
                                                      const Eigen::Matrix3Xd& scene_points_W,
                                                      const SceneCollisionOptions& o) {
  check_cloud(scene_points_W, "scene_points_W");
  if (scene_points_W.cols() == 0) return grasps;
  const std::vector<GripperBox> boxes = scene_boxes(o);
  double r = 0.0;
  for (const GripperBox& b : boxes)
    for (int c = 0; c < 8; ++c)
      r = std::max(r, Eigen::Vector3d((c & 1) ? b.max_G.x() : b.min_G.x(),
                                      (c & 2) ? b.max_G.y() : b.min_G.y(),
                                      (c & 4) ? b.max_G.z() : b.min_G.z())
                          .norm());
  const PointIndex index(scene_points_W);
  std::vector<int> nb;
  std::vector<GraspCandidate> out;
  for (const GraspCandidate& g : grasps) {
    const Eigen::Isometry3d X_GW = g.X_WG.isometry().inverse();
    index.radius(g.X_WG.translation(), r, nb);
    bool hit = false;
    for (int j : nb) {
      const Eigen::Vector3d p_G = X_GW * Eigen::Vector3d(scene_points_W.col(j));
      for (const GripperBox& b : boxes)
        if (b.contains(p_G)) {
          hit = true;
          break;
        }
      if (hit) break;
    }
    if (!hit) out.push_back(g);
  }
  return out;
}

std::vector<GraspCandidate> filter_by_plane(const std::vector<GraspCandidate>& grasps,
                                            const Eigen::Vector4d& plane_W,
                                            const SceneCollisionOptions& o) {
  const Eigen::Vector3d n = plane_W.head<3>();
  if (!plane_W.allFinite() || !(n.norm() > 1e-12))
    throw InputError("plane_W", "must be a finite plane (n, d) with n != 0");
  const double nn = n.norm();
  // Fingers at the pre-grasp opening; the closing volume is where the
  // object is and never lies below the table, so it is not included.
  SceneCollisionOptions oo = o;
  oo.closing_volume_collides = false;
  const std::vector<GripperBox> boxes = scene_boxes(oo);
  std::vector<GraspCandidate> out;
  for (const GraspCandidate& g : grasps) {
    const Eigen::Isometry3d X = g.X_WG.isometry();
    bool below = false;
    for (const GripperBox& b : boxes)
      for (int c = 0; c < 8 && !below; ++c) {
        const Eigen::Vector3d p_G((c & 1) ? b.max_G.x() : b.min_G.x(), (c & 2) ? b.max_G.y() : b.min_G.y(),
                                  (c & 4) ? b.max_G.z() : b.min_G.z());
        below = (n.dot(X * p_G) + plane_W[3]) / nn < 0.0;
      }
    if (!below) out.push_back(g);
  }
  return out;
}

}  // namespace gift
