// The scan a perfect sensor would give: every free object on the table with
// its true geometry from the MuJoCo model, in the same result type as the
// camera pipeline (gift/perception/scene_scan.h). Used as the chamfer ground
// truth of `gift perceive` and as the `--perception oracle` ablation; the
// default everywhere stays the camera.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "gift/perception/scene_scan.h"

namespace sim {

struct OracleScanOptions {
  // The static geom whose top face is the table (scenes/table_world.xml).
  std::string table_geom = "table_top";
  // A free body counts as "on the table" when its origin lies over the
  // table top (x, y inside the geom's extent) and between the top and
  // max_height_m above it.
  double max_height_m = 0.5;
  // points_W / normals_W: one surface sample per spacing^2 (m).
  double sample_spacing_m = 0.002;
  std::uint64_t seed = 1;
  // Primitive geoms (box, sphere, capsule, cylinder, ellipsoid) are meshed
  // at about this edge length (m); mesh geoms use the model's own mesh.
  double primitive_edge_m = 0.004;
};

// Free bodies on the table (their body ids, model order): what
// `objects_present` counts. Throws gift::InputError if there is no geom
// options.table_geom.
std::vector<int> objects_on_table(const mjModel* m, const mjData* d,
                                  const OracleScanOptions& options = {});

// One PerceivedObject per free body on the table, label = the body name,
// mesh_W = the union of the body's geoms at the state d (needs mj_kinematics
// or mj_forward run on d), points_W / normals_W sampled on it, X_WO / size_m
// by gift::object_frame. table_plane_W from the table geom's top face.
// Geoms MuJoCo cannot mesh here (planes, height fields) are skipped with a
// warning. views_used = 0, render_s = 0, process_s = the time taken.
gift::SceneScan oracle_scan(const mjModel* m, const mjData* d,
                            const OracleScanOptions& options = {});

}  // namespace sim
