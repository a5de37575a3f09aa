#include "sim/pipeline/truth_scan.h"

#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/object_files.h"

namespace sim {

gift::SceneObjects truth_scan(const BuiltScene& scene, const mjData* d, const std::string& objects_dir) {
  gift::SceneObjects out;
  for (const PlacedObject& p : scene.objects) {
    const gift::GeneratedObject g = gift::read_generated_object(objects_dir, p.category, p.name);
    const mjtNum* x = d->xpos + 3 * p.body_id;
    const mjtNum* q = d->xquat + 4 * p.body_id;
    const gift::DualQuaternion X_WO = gift::DualQuaternion::from_position_quaternion(
        Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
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

}  // namespace sim
