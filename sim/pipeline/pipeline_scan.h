// Scanning a bench scene for the pipeline: the wrist camera (perception,
// gift/perception/scene_scan.h) or, as an ablation, the simulator's truth.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "gift/pipeline/scene_objects.h"
#include "gift/robot/urdf_kinematics.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/pipeline/trial_world.h"
#include "sim/scenario/scene_builder.h"

namespace sim {

// Through a trial world (in process or remote): "camera" holds the free
// bodies through world.hold_objects during the scan, "oracle" builds the
// truth from world.placed() and the generated meshes under objects_dir (the
// client's copy: the same files the server placed).
// Camera-only choices of the scan.
struct PipelineScanOptions {
  // The point the views look at, default the workspace centre of
  // gift::ViewPlanOptions; a demonstration spot away from it passes its own
  // (demo_record: the scenario's demo.xy). The workspace crop box moves with it in x, y.
  std::optional<Eigen::Vector3d> look_at_W;
  // The arm (bench_arm_kinematics): each view's camera roll is chosen by IK
  // inside the joint limits and unreachable views are skipped before any
  // motion (gift::ScanOptions::kinematics); null = fixed rolls.
  std::shared_ptr<const gift::UrdfKinematics> kinematics;
  // The cloud each object hands to the pipeline (grasp planner, collision
  // scene, path check): the reconstructed mesh sampled uniformly by area
  // with its normals interpolated from the vertices (gift::sample_surface,
  // SampleNormals::kSmooth), about one point per
  // cloud_spacing_m^2 and at least cloud_min_points, instead of the measured
  // points plus the mesh vertices no view saw. The measured side of a lying
  // marker is its top only; the rest is the Poisson surface either way, and
  // the mesh is watertight and smooth where the depth noise is not. <= 0
  // spacing: the perception's cloud as it is (measured + completion).
  double cloud_spacing_m = 0.0015;
  int cloud_min_points = 3000;
  std::uint64_t cloud_seed = 1;  // same seed, same cloud
  // gift::ScanOptions::mesh_first_look (false: the second look decided from
  // clusters, less CPU, slightly different scans; true: as before).
  bool mesh_first_look = true;
};
gift::SceneObjects scan_for_pipeline(TrialWorld& world, const std::string& perception,
                                     const std::string& objects_dir, const PipelineScanOptions& camera = {});

// The oracle scan from true poses: every placed object's generated mesh at
// its pose (PlacedPose: from mjData in process, from sim.placed remotely).
gift::SceneObjects truth_scan_from_poses(const std::vector<PlacedPose>& placed, const std::string& objects_dir);

// In process, the same on a MujocoRobot and its scene.
// perception: "camera" (the robot moves the wrist camera over its views and
// returns to where it was) or "oracle" (truth_scan_from_poses, no motion). Throws
// gift::InputError for an unknown mode; a failed scan comes back with no
// objects and the reason in warnings.
gift::SceneObjects scan_for_pipeline(MujocoRobot& robot, const BuiltScene& scene,
                                     const std::string& perception, const std::string& objects_dir);

// The placed object nearest (centroid distance) to a scanned one: how the
// bench names what the pipeline selected ("" when the scene has none).
std::string nearest_placed_object(const BuiltScene& scene, const mjData* d, const gift::SceneObject& object);
std::string nearest_placed_object(const std::vector<PlacedPose>& placed, const gift::SceneObject& object);

}  // namespace sim
