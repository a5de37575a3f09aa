#include "gift/pipeline/planner_grasps.h"

#include <cstdio>
#include <cstdlib>

namespace gift {
namespace {

// Which part of the gripper meets the scene for each grasp the scene filter
// dropped (the first part hit, in gripper_boxes order, then the closing
// volume): " (palm a, camera housing b, fingers c, between the pads d)".
// With GIFT_GRASP_DEBUG set, each dropped grasp's pose goes to stderr too.
std::string collision_breakdown(const std::vector<GraspCandidate>& before, const std::vector<GraspCandidate>& after,
                                const Eigen::Matrix3Xd& scene_W, const SceneCollisionOptions& o) {
  const char* debug = std::getenv("GIFT_GRASP_DEBUG");
  int palm = 0, housing = 0, fingers = 0, between = 0;
  for (const GraspCandidate& g : before) {
    bool kept = false;
    for (const GraspCandidate& k : after) kept = kept || (k.X_WG.translation() - g.X_WG.translation()).norm() < 1e-12;
    if (kept) continue;
    const double w = o.pregrasp_opening_m > 0 ? o.pregrasp_opening_m : o.gripper.max_opening_m;
    std::vector<GripperBox> boxes = gripper_boxes(o.gripper, w, o.approach_clearance_m);
    if (o.closing_volume_collides) boxes.push_back(closing_volume(o.gripper, w));
    const Eigen::Isometry3d X_GW = g.X_WG.isometry().inverse();
    int first = -1;
    Eigen::Vector3d hit_W = Eigen::Vector3d::Zero();
    for (Eigen::Index j = 0; j < scene_W.cols() && first < 0; ++j) {
      const Eigen::Vector3d p_G = X_GW * Eigen::Vector3d(scene_W.col(j));
      for (size_t b = 0; b < boxes.size(); ++b) {
        GripperBox grown = boxes[b];
        grown.min_G.array() -= o.margin_m;
        grown.max_G.array() += o.margin_m;
        if (grown.contains(p_G)) {
          first = int(b), hit_W = scene_W.col(j);
          break;
        }
      }
    }
    (first == 0 ? palm : first == 1 ? housing : first == 4 ? between : fingers) += first >= 0 ? 1 : 0;
    if (debug) {
      const Eigen::Isometry3d X = g.X_WG.isometry();
      std::fprintf(stderr, "grasp debug: dropped p_W (%.4f %.4f %.4f) z_G (%.2f %.2f %.2f) x_G (%.2f %.2f %.2f) part %d at (%.4f %.4f %.4f)\n",
                   X.translation().x(), X.translation().y(), X.translation().z(), X.linear()(0, 2), X.linear()(1, 2),
                   X.linear()(2, 2), X.linear()(0, 0), X.linear()(1, 0), X.linear()(2, 0), first, hit_W.x(), hit_W.y(),
                   hit_W.z());
    }
  }
  if (palm + housing + fingers + between == 0) return "";
  return " (palm " + std::to_string(palm) + ", camera housing " + std::to_string(housing) + ", fingers " +
         std::to_string(fingers) + ", between the pads " + std::to_string(between) + ")";
}

}  // namespace

GraspProposer planner_grasp_proposer(const PlannerProposerOptions& options) {
  return [options](const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W, const Eigen::VectorXd& rif,
                   double delta, const Eigen::Matrix3Xd& scene_W, const Eigen::Vector3d& approach_W,
                   double theta_rad) {
    GraspPlannerOptions p = options.planner;
    p.region_weights = rif;
    p.region_threshold = delta;
    p.approach_W = approach_W;
    p.approach_max_angle_rad = theta_rad;
    // The table during planning, not only after: otherwise the suppression
    // may keep a pose whose camera housing is under the table over its
    // turned twin (pads swapped) that clears it, and the filter drops both.
    p.table_plane_W = options.table_plane_W;
    GraspPlan plan = plan_grasps_report(points_W, normals_W, p);
    std::vector<GraspCandidate> g = std::move(plan.grasps);
    const GraspPlanStats& st = plan.stats;
    GraspProposals out;
    out.filter_counts = "planner: " + std::to_string(st.samples) + " contact samples, " + std::to_string(st.pairs) +
                        " antipodal pairs, " + std::to_string(st.poses) + " poses (" + std::to_string(st.pad_rejected) +
                        " pads failed, " + std::to_string(st.below_table) + " below the table, " +
                        std::to_string(st.lifted) + " slid off the table, " + std::to_string(st.collisions) +
                        " colliding) -> " + std::to_string(g.size()) + " grasps";
    if (!plan.message.empty()) out.filter_counts += " [" + plan.message + "]";
    const auto count = [&](const char* filter) { out.filter_counts += std::string(", ") + filter + " " + std::to_string(g.size()); };
    if (!g.empty()) g = filter_by_region(g, points_W, rif, delta);
    count("region");
    g = filter_by_approach(g, approach_W, theta_rad);
    count("approach");
    std::string collided;
    if (scene_W.cols() > 0) {
      std::vector<GraspCandidate> kept = filter_by_scene_collision(g, scene_W, options.collision);
      collided = collision_breakdown(g, kept, scene_W, options.collision);
      g = std::move(kept);
    }
    count("scene collision");
    out.filter_counts += collided;
    g = filter_by_plane(g, options.table_plane_W, options.collision);
    count("table");
    if (options.kinematics) {
      g = filter_by_reachability(g, *options.kinematics, options.reachability);
      count("reachable");
    }
    for (const GraspCandidate& c : g) out.grasps.push_back({c.X_WG, c.opening_m, c.score});
    return out;
  };
}

}  // namespace gift
