#include "gift/pipeline/planner_grasps.h"

namespace gift {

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
    if (scene_W.cols() > 0) g = filter_by_scene_collision(g, scene_W, options.collision);
    count("scene collision");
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
