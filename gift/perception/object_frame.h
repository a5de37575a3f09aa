// The pose frame and size of an object from its mesh (perceived or true),
// the same convention for both so that frames can be compared.
#pragma once

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct ObjectFrame {
  DualQuaternion X_WO;                       // see PerceivedObject::X_WO (scene_scan.h)
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // extents of the mesh along O's axes
};

// Origin: the centroid of the enclosed volume (a closed mesh; if the signed
// volume is not positive, the area-weighted surface centroid). Axes: z =
// up_W (the table normal: objects stand on the table); x along the longer
// side of the minimum-area rectangle around the footprint (the vertices
// projected along z; for an elongated object its principal horizontal axis,
// and well defined for square or round ones where principal axes are not),
// sign: its first non-negligible coordinate positive; y = z x x.
// Throws InputError if the mesh has no faces of positive area.
ObjectFrame object_frame(const TriangleMesh& mesh_W,
                         const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());

}  // namespace gift
