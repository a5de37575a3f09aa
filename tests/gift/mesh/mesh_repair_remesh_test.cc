// Remeshing (remesh_to_vertex_count in gift/mesh/mesh_repair.cc). Not
// labelled fast: CGAL remeshing takes seconds, far more under sanitizers.
#include "gift/mesh/mesh_repair.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/meshes.h"

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_validation.h"

namespace gift {
namespace {

using testing::make_mesh;

// ---- remeshing ------------------------------------------------------------

void expect_remesh_ok(const TriangleMesh& in, int target, bool closed, double area_tol, double vol_tol) {
  RemeshOptions o;
  o.target_vertices = target;
  const RemeshResult r = remesh_to_vertex_count(in, o);
  const MeshReport rep = validate_mesh(r.mesh);
  std::string all;
  for (const auto& n : r.notes) all += n + "; ";
  EXPECT_NEAR(r.mesh.num_vertices(), target, 0.1 * target) << in.name << ": " << all;
  EXPECT_TRUE(rep.is_valid_for_spectral()) << format_report(rep);
  EXPECT_EQ(rep.components, 1);
  EXPECT_EQ(rep.is_closed(), closed) << format_report(rep);
  EXPECT_NEAR(total_area(r.mesh), total_area(in), area_tol * total_area(in)) << in.name;
  if (closed) {
    EXPECT_NEAR(signed_volume(r.mesh), signed_volume(in), vol_tol * signed_volume(in)) << in.name;
  }
  EXPECT_GE(r.attempts, 1);
  EXPECT_GT(r.target_edge_length, 0.0);
}

TEST(MeshRemesh, SphereCoarserAndFiner) {
  const TriangleMesh s = make_icosphere(4, 1.0);  // 2562 vertices
  expect_remesh_ok(s, 800, true, 0.02, 0.03);
  expect_remesh_ok(s, 4000, true, 0.01, 0.01);
}

TEST(MeshRemesh, BoxKeepsItsEdges) {
  expect_remesh_ok(make_box(1.0, 2.0, 0.5, 6), 900, true, 0.01, 0.01);
}

TEST(MeshRemesh, OpenSquareKeepsItsBoundary) {
  expect_remesh_ok(make_grid_square(30, 1.0), 400, false, 1e-6, 0.0);
}

TEST(MeshRemesh, DenseInputIsSimplifiedFirst) {
  RemeshOptions o;
  o.target_vertices = 500;
  const RemeshResult r = remesh_to_vertex_count(make_icosphere(5, 1.0), o);  // 10242 vertices
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("simplified"), std::string::npos) << r.notes[0];
  EXPECT_NEAR(r.mesh.num_vertices(), 500, 50);
  EXPECT_TRUE(validate_mesh(r.mesh).is_valid_for_spectral());
  EXPECT_NEAR(signed_volume(r.mesh), 4.0 / 3.0 * M_PI, 0.05 * 4.0 / 3.0 * M_PI);
}

TEST(MeshRemesh, BadInput) {
  RemeshOptions o;
  o.target_vertices = 5;
  EXPECT_THROW(remesh_to_vertex_count(make_icosphere(2, 1.0), o), InputError);
  o.target_vertices = 100;
  const TriangleMesh nm = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                               {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  EXPECT_THROW(remesh_to_vertex_count(nm, o), InputError);
}

}  // namespace
}  // namespace gift
