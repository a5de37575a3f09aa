#include "gift/mesh/mesh_normalization.h"

#include <cmath>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"

namespace gift {

Eigen::MatrixX3d AreaNormalization::apply(const Eigen::MatrixX3d& points) const {
  return ((points.rowwise() - centroid.transpose()) * scale).rowwise() + centroid.transpose();
}

Eigen::MatrixX3d AreaNormalization::undo(const Eigen::MatrixX3d& points) const {
  return ((points.rowwise() - centroid.transpose()) / scale).rowwise() + centroid.transpose();
}

AreaNormalization normalize_area(TriangleMesh& mesh) {
  const double area = total_area(mesh);
  if (!(area > 0.0) || !std::isfinite(area))
    throw InputError("mesh '" + mesh.name + "'", "has area " + std::to_string(area) + ", cannot normalise",
                     "check the mesh with `gift mesh check`");
  AreaNormalization n;
  n.scale = 1.0 / std::sqrt(area);
  n.centroid = surface_centroid(mesh);
  mesh.V = n.apply(mesh.V);
  return n;
}

}  // namespace gift
