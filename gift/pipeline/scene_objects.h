// What the pipeline needs to know about one object of a scanned scene.
//
// Filled from the perception's gift::SceneScan (gift/perception/scene_scan.h,
// the camera) or, as an ablation, from the simulator's true geometry
// (sim/pipeline/truth_scan.h). Frame W; metres.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct SceneObject {
  std::string label;            // "object_0", ... (perception) or the body name (oracle)
  TriangleMesh mesh_W;          // watertight, one component
  Eigen::Matrix3Xd points_W;    // 3 x n, cloud of the object (mesh vertices when there is none)
  Eigen::Matrix3Xd normals_W;   // 3 x n, unit outward normals
  DualQuaternion X_WO;          // centroid + principal axes (perception) or the body pose (oracle)
};

struct SceneObjects {
  std::vector<SceneObject> objects;
  Eigen::Vector4d table_plane_W = Eigen::Vector4d(0, 0, 1, 0);  // n·p + d = 0, n up
  std::vector<std::string> warnings;
  // Where the scan's time went (benchmarks, trial profiles; camera only,
  // empty for the oracle): "render" (moving to the views and capturing, wall
  // s), "process" (wall s), "process_cpu" (CPU s, all threads), then the
  // perception's steps (gift::SceneScan::step_s: "fuse", ..., "mesh.remesh", wall s).
  std::vector<std::pair<std::string, double>> timing_s;
};

}  // namespace gift
