// Area normalisation: scale a mesh about its surface centroid so that its
// total area is 1 (spectral quantities then compare across objects; the
// eigenvalues of a surface of area A scale as 1/A).
#pragma once

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct AreaNormalization {
  double scale = 1.0;                                   // s = 1 / sqrt(area), unitless factor
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();   // area-weighted centroid c, mesh units
  // p' = c + s (p - c)
  Eigen::MatrixX3d apply(const Eigen::MatrixX3d& points) const;
  // p = c + (p' - c) / s
  Eigen::MatrixX3d undo(const Eigen::MatrixX3d& points) const;
};

// Scales mesh in place to area 1 about its centroid and returns how. Throws
// InputError (naming the mesh) if the area is zero or not finite.
AreaNormalization normalize_area(TriangleMesh& mesh);

}  // namespace gift
