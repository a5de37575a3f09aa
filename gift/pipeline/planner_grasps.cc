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
    std::vector<GraspCandidate> g = plan_grasps(points_W, normals_W, p);
    if (!g.empty()) g = filter_by_region(g, points_W, rif, delta);
    g = filter_by_approach(g, approach_W, theta_rad);
    if (scene_W.cols() > 0) g = filter_by_scene_collision(g, scene_W, options.collision);
    g = filter_by_plane(g, options.table_plane_W, options.collision);
    if (options.kinematics) g = filter_by_reachability(g, *options.kinematics, options.reachability);
    std::vector<ProposedGrasp> out;
    for (const GraspCandidate& c : g) out.push_back({c.X_WG, c.opening_m, c.score});
    return out;
  };
}

}  // namespace gift
