#include "sim/pipeline/pipeline_scan.h"

#include <limits>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "sim/pipeline/truth_scan.h"

namespace sim {

gift::SceneObjects scan_for_pipeline(MujocoRobot& robot, const BuiltScene& scene,
                                     const std::string& perception, const std::string& objects_dir) {
  if (perception == "oracle") return truth_scan(scene, robot.data(), objects_dir);
  if (perception == "camera")
    throw gift::InputError("perception 'camera'", "is not available in this build (branch percep not merged)",
                           "use --perception oracle");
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
