// Regression: a Poisson surface from the camera scan of `gift imitate ...
// d2_draw.yaml --object markers_04 --seed 4` (the third mesh of the scan
// that mesh_cluster() handed to the remesher, tests/data/meshes/
// folded_poisson_markers.ply, 3107 vertices) crashed CGAL 5.5's isotropic
// remeshing (segfault in tangential_relaxation: faces folded back onto
// their neighbours, needle faces of ~1e-12 m^2, CGAL issue #7345: every
// face around a relaxed vertex degenerate). It must now remesh as it is
// (with a warning) and, repaired, without self-intersections.
#include <gtest/gtest.h>

#include <string>

#include "gift/core/error.h"
#include "gift/mesh/mesh_io.h"
#include "gift/mesh/mesh_repair.h"
#include "gift/mesh/mesh_validation.h"

namespace gift {
namespace {

const std::string kFolded = std::string(GIFT_SOURCE_DIR) + "/tests/data/meshes/folded_poisson_markers.ply";

RemeshOptions cluster_mesher_remesh() {  // as mesh_cluster() calls it
  RemeshOptions o;
  o.target_vertices = 2200;
  o.sharp_edge_deg = 0.0;
  o.max_attempts = 3;
  return o;
}

TEST(RemeshRegression, FixtureIsTheDefectiveMesh) {
  const TriangleMesh m = read_mesh(kFolded);
  const MeshReport rep = validate_mesh(m);
  // Passes the spectral checks (closed, manifold) yet self-intersects.
  EXPECT_TRUE(rep.is_valid_for_spectral());
  EXPECT_TRUE(rep.is_closed());
  EXPECT_GT(count_self_intersections(m), 0u);
}

TEST(RemeshRegression, DefectiveMeshRemeshesWithAWarningNotACrash) {
  // This call segfaulted before the fix.
  const RemeshResult r = remesh_to_vertex_count(read_mesh(kFolded), cluster_mesher_remesh());
  const MeshReport rep = validate_mesh(r.mesh);
  EXPECT_TRUE(rep.is_closed());
  EXPECT_TRUE(rep.is_manifold());
  EXPECT_NEAR(r.mesh.num_vertices(), 2200, 0.15 * 2200);
  bool warned = false;
  for (const std::string& n : r.notes) warned = warned || n.find("warning: the input self-intersects") == 0;
  EXPECT_TRUE(warned);
}

TEST(RemeshRegression, RepairedFoldsRemeshToAValidClosedMesh) {
  RepairOptions ro;
  ro.fill_holes_max_edges = 200;
  ro.remove_self_intersections_rounds = 3;
  const RepairResult rr = repair_mesh(read_mesh(kFolded), ro);
  ASSERT_EQ(count_self_intersections(rr.mesh), 0u);
  // Before the fix this remesh (of the unfolded mesh) still segfaulted.
  const RemeshResult r = remesh_to_vertex_count(rr.mesh, cluster_mesher_remesh());
  const MeshReport rep = validate_mesh(r.mesh);
  EXPECT_TRUE(rep.is_valid_for_spectral());
  EXPECT_TRUE(rep.is_closed());
  EXPECT_NEAR(r.mesh.num_vertices(), 2200, 0.15 * 2200);
  // Area preserved within a few percent (remeshing moves vertices tangentially).
  EXPECT_NEAR(validate_mesh(r.mesh).area, validate_mesh(rr.mesh).area, 0.05 * validate_mesh(rr.mesh).area);
}

}  // namespace
}  // namespace gift
