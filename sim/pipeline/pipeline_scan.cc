#include "sim/pipeline/pipeline_scan.h"

#include <limits>
#include <utility>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/perception/scene_scan.h"
#include "sim/perception/hold_free_bodies.h"
#include "sim/pipeline/truth_scan.h"

namespace sim {
namespace {

// The wrist-camera scan (gift/perception/scene_scan.h) in the pipeline's
// terms. The free bodies are held still while the arm moves the camera
// around, as `gift perceive` does (hold_free_bodies.h), and let go afterwards.
gift::SceneObjects camera_scan(MujocoRobot& robot) {
  hold_free_bodies(robot);
  gift::SceneScan scan;
  try {
    scan = gift::scan_scene(robot, gift::ScanOptions{});
  } catch (...) {
    robot.set_pre_step(nullptr);
    throw;
  }
  robot.set_pre_step(nullptr);

  gift::SceneObjects out;
  out.table_plane_W = scan.table_plane_W;
  if (scan.table_plane_W.head<3>().norm() == 0.0) out.table_plane_W = Eigen::Vector4d(0, 0, 1, 0);
  out.warnings = scan.warnings;
  for (gift::PerceivedObject& p : scan.objects) {
    gift::SceneObject o;
    o.label = p.label;
    o.mesh_W = std::move(p.mesh_W);
    o.points_W = std::move(p.points_W);
    o.normals_W = std::move(p.normals_W);
    o.X_WO = p.X_WO;
    for (const std::string& w : p.warnings) out.warnings.push_back(o.label + ": " + w);
    out.objects.push_back(std::move(o));
  }
  return out;
}

}  // namespace

gift::SceneObjects scan_for_pipeline(MujocoRobot& robot, const BuiltScene& scene,
                                     const std::string& perception, const std::string& objects_dir) {
  if (perception == "oracle") return truth_scan(scene, robot.data(), objects_dir);
  if (perception == "camera") return camera_scan(robot);
  throw gift::InputError("perception '" + perception + "'", "is not camera or oracle");
}

std::string nearest_placed_object(const BuiltScene& scene, const mjData* d, const gift::SceneObject& object) {
  const Eigen::Vector3d c = object.mesh_W.V.colwise().mean().transpose();
  std::string best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const PlacedObject& p : scene.objects) {
    const Eigen::Vector3d x(d->xpos[3 * p.body_id], d->xpos[3 * p.body_id + 1], d->xpos[3 * p.body_id + 2]);
    const double dist = (Eigen::Vector2d(x.x(), x.y()) - Eigen::Vector2d(c.x(), c.y())).norm();
    if (dist < best_d) best_d = dist, best = p.name;
  }
  return best;
}

}  // namespace sim
