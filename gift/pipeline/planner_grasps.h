// The grasp planner of gift/grasp as the imitation's GraspProposer (NOTES.md
// imitation step 5): LoCoMo-style grasps whose contacts lie where the
// transferred RIF >= δ, approach within θ of the demonstrated one, then the
// filters in order: region, approach cone, collision with the other scanned
// objects, the table plane, and (when a URDF chain is given) reachability.
// The filter counts (GraspProposals::filter_counts) say after "scene
// collision" which gripper part met the scene for the dropped grasps (palm,
// camera housing, fingers, between the pads: the first part hit); with
// GIFT_GRASP_DEBUG set in the environment each dropped grasp's pose and the
// scene point it met go to stderr.
#pragma once

#include <memory>

#include "gift/grasp/grasp_filters.h"
#include "gift/grasp/grasp_planner.h"
#include "gift/grasp/reachability.h"
#include "gift/pipeline/imitation.h"
#include "gift/robot/urdf_kinematics.h"

namespace gift {

struct PlannerProposerOptions {
  GraspPlannerOptions planner;            // region weights, threshold and cone are set per call
  SceneCollisionOptions collision;        // gripper boxes against the other objects and the table
  Eigen::Vector4d table_plane_W = Eigen::Vector4d(0, 0, 1, 0);
  std::shared_ptr<const UrdfKinematics> kinematics;  // null: no reachability filter
  ReachabilityOptions reachability;
};

GraspProposer planner_grasp_proposer(const PlannerProposerOptions& options);

}  // namespace gift
