#include "sim/pipeline/pipeline_scan.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/object_files.h"
#include "gift/perception/scene_scan.h"
#include "gift/perception/surface_sampling.h"

namespace sim {
namespace {

// The wrist-camera scan (gift/perception/scene_scan.h) in the pipeline's
// terms. The free bodies are held still while the arm moves the camera
// around, as `gift perceive` does (hold_free_bodies.h), and let go afterwards.
gift::SceneObjects camera_scan(TrialWorld& world, const PipelineScanOptions& camera) {
  if (gift::Status h = world.hold_objects(true); !h.ok()) {
    gift::SceneObjects failed;
    failed.warnings.push_back("scan: holding the objects failed: " + h.message());
    return failed;
  }
  gift::SceneScan scan;
  try {
    gift::ScanOptions options;
    options.kinematics = camera.kinematics;
    options.mesh_first_look = camera.mesh_first_look;
    // The cloud is replaced by mesh samples below: the perception's completed
    // cloud (measured points + unseen mesh vertices) is then only read by
    // scan_scene's choice of a second look from meshed first views; without
    // those it is not made. (Its cost is small: a k-d tree query per mesh vertex.)
    if (camera.cloud_spacing_m > 0.0 && !camera.mesh_first_look) options.perception.complete_cloud = false;
    if (const std::optional<Eigen::Vector3d>& look_at_W = camera.look_at_W) {
      // The views and the workspace crop box move together: the box stays the
      // table area around what the camera looks at.
      Eigen::Vector3d shift_W = *look_at_W - options.views.look_at_W;
      shift_W.z() = 0.0;
      options.views.look_at_W = *look_at_W;
      options.perception.workspace_min_W += shift_W;
      options.perception.workspace_max_W += shift_W;
    }
    scan = gift::scan_scene(world.robot(), options);
  } catch (...) {
    world.hold_objects(false);
    throw;
  }
  const gift::Status released = world.hold_objects(false);

  gift::SceneObjects out;
  out.table_plane_W = scan.table_plane_W;
  if (scan.table_plane_W.head<3>().norm() == 0.0) out.table_plane_W = Eigen::Vector4d(0, 0, 1, 0);
  out.warnings = scan.warnings;
  out.timing_s = {{"render", scan.render_s}, {"process", scan.process_s}, {"process_cpu", scan.process_cpu_s}};
  out.timing_s.insert(out.timing_s.end(), scan.step_s.begin(), scan.step_s.end());
  if (!released.ok()) out.warnings.push_back("scan: releasing the objects failed: " + released.message());
  for (gift::PerceivedObject& p : scan.objects) {
    gift::SceneObject o;
    o.label = p.label;
    o.mesh_W = std::move(p.mesh_W);
    if (camera.cloud_spacing_m > 0.0 && o.mesh_W.num_faces() > 0) {
      const int n = std::max(camera.cloud_min_points, gift::samples_for_spacing(o.mesh_W, camera.cloud_spacing_m));
      gift::SurfaceSamples s = gift::sample_surface(o.mesh_W, n, camera.cloud_seed, gift::SampleNormals::kSmooth);
      o.points_W = std::move(s.points);
      o.normals_W = std::move(s.normals);
    } else {
      o.points_W = std::move(p.points_W);
      o.normals_W = std::move(p.normals_W);
    }
    o.X_WO = p.X_WO;
    for (const std::string& w : p.warnings) out.warnings.push_back(o.label + ": " + w);
    out.objects.push_back(std::move(o));
  }
  return out;
}

}  // namespace

gift::SceneObjects truth_scan_from_poses(const std::vector<PlacedPose>& placed, const std::string& objects_dir) {
  gift::SceneObjects out;
  for (const PlacedPose& p : placed) {
    const gift::GeneratedObject g = gift::read_generated_object(objects_dir, p.category, p.name);
    const gift::DualQuaternion X_WO = p.X_WO();
    gift::SceneObject o;
    o.label = p.name;
    o.X_WO = X_WO;
    o.mesh_W = g.mesh;
    o.mesh_W.name = p.name;
    const Eigen::Matrix3d R = X_WO.rotation().toRotationMatrix();
    o.mesh_W.V = (g.mesh.V * R.transpose()).rowwise() + X_WO.translation().transpose();
    o.points_W = o.mesh_W.V.transpose();
    o.normals_W = gift::vertex_normals(o.mesh_W).transpose();
    out.objects.push_back(std::move(o));
  }
  return out;
}

gift::SceneObjects scan_for_pipeline(TrialWorld& world, const std::string& perception,
                                     const std::string& objects_dir,
                                     const PipelineScanOptions& camera) {
  if (perception == "oracle") return truth_scan_from_poses(world.placed(), objects_dir);
  if (perception == "camera") return camera_scan(world, camera);
  throw gift::InputError("perception '" + perception + "'", "is not camera or oracle");
}

gift::SceneObjects scan_for_pipeline(MujocoRobot& robot, const BuiltScene& scene,
                                     const std::string& perception, const std::string& objects_dir) {
  MujocoTrialWorld world(robot, scene);
  return scan_for_pipeline(world, perception, objects_dir);
}

std::string nearest_placed_object(const std::vector<PlacedPose>& placed, const gift::SceneObject& object) {
  const Eigen::Vector3d c = object.mesh_W.V.colwise().mean().transpose();
  std::string best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const PlacedPose& p : placed) {
    const double dist = (Eigen::Vector2d(p.p_WO.x(), p.p_WO.y()) - Eigen::Vector2d(c.x(), c.y())).norm();
    if (dist < best_d) best_d = dist, best = p.name;
  }
  return best;
}

std::string nearest_placed_object(const BuiltScene& scene, const mjData* d, const gift::SceneObject& object) {
  return nearest_placed_object(placed_poses(scene, d), object);
}

}  // namespace sim
