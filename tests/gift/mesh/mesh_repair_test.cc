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
using testing::append_meshes;

bool has_note(const RepairResult& r, const std::string& fragment) {
  for (const auto& n : r.notes)
    if (n.find(fragment) != std::string::npos) return true;
  return false;
}

std::string notes(const RepairResult& r) {
  std::string s;
  for (const auto& n : r.notes) s += n + "; ";
  return s;
}

void expect_valid(const RepairResult& r) {
  const MeshReport rep = validate_mesh(r.mesh);
  EXPECT_TRUE(rep.is_valid_for_spectral()) << format_report(rep) << notes(r);
  EXPECT_EQ(rep.inconsistent_orientation_edges, 0) << format_report(rep);
}

TEST(MeshRepair, CleanMeshIsUnchanged) {
  const TriangleMesh m = make_icosphere(2, 1.0);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(r.mesh.num_vertices(), m.num_vertices());
  EXPECT_EQ(r.mesh.num_faces(), m.num_faces());
  EXPECT_TRUE(has_note(r, "nothing to repair")) << notes(r);
  EXPECT_NEAR(total_area(r.mesh), total_area(m), 1e-12);
}

TEST(MeshRepair, NonManifoldEdge) {
  // A closed box plus a fin hanging on one of its edges.
  TriangleMesh box = make_box(1, 1, 1, 2);
  // Box edge between (0.5,-0.5,0.5)... find any edge: use face 0's first edge.
  const int a = box.F(0, 0), b = box.F(0, 1);
  TriangleMesh m = box;
  m.V.conservativeResize(m.num_vertices() + 1, 3);
  m.V.row(m.num_vertices() - 1) = 0.5 * (box.V.row(a) + box.V.row(b)) + Eigen::RowVector3d(3, 3, 3);
  m.F.conservativeResize(m.num_faces() + 1, 3);
  m.F.row(m.num_faces() - 1) << a, b, m.num_vertices() - 1;
  m.name = "fin.obj";
  ASSERT_EQ(validate_mesh(m).non_manifold_edges, 1);
  const RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_TRUE(validate_mesh(r.mesh).is_closed()) << notes(r);  // the fin is the dropped component
  EXPECT_TRUE(has_note(r, "warning: kept the largest")) << notes(r);
  EXPECT_NEAR(signed_volume(r.mesh), 1.0, 1e-12);
}

TEST(MeshRepair, BowTie) {
  TriangleMesh a = make_grid_square(3, 1.0);
  TriangleMesh b = make_grid_square(2, 0.5);
  // b's corner 0 placed on a's corner (1,1): then merged into one vertex.
  b.V.rowwise() += Eigen::RowVector3d(1, 1, 0);
  TriangleMesh m = append_meshes(a, b);
  ASSERT_EQ(validate_mesh(m).duplicate_vertices, 1);
  const RepairResult merged_only = repair_mesh(m);
  expect_valid(merged_only);
  EXPECT_EQ(merged_only.mesh.num_vertices(), a.num_vertices());  // larger square kept
  EXPECT_NEAR(total_area(merged_only.mesh), 1.0, 1e-12);
}

TEST(MeshRepair, BowTieByIndex) {
  const TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -2, 0}}, {{0, 1, 2}, {0, 3, 4}});
  ASSERT_EQ(validate_mesh(m).non_manifold_vertices, 1);
  const RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_EQ(r.mesh.num_faces(), 1);
  EXPECT_NEAR(total_area(r.mesh), 1.0, 1e-12);  // the larger triangle
}

TEST(MeshRepair, ZeroAreaFaceInsideAGrid) {
  // Split edge (a, b) of a grid with its midpoint m on one side only and
  // close the crack with the zero-area face (a, b, m).
  TriangleMesh g = make_grid_square(4, 1.0);
  int fa = -1, a = -1, b = -1;
  for (int f = 0; f < g.num_faces() && fa < 0; ++f)
    for (int k = 0; k < 3 && fa < 0; ++k) {
      const int u = g.F(f, k), v = g.F(f, (k + 1) % 3);
      for (int h = 0; h < g.num_faces(); ++h)
        for (int j = 0; j < 3; ++j)
          if (h != f && g.F(h, j) == v && g.F(h, (j + 1) % 3) == u) {
            fa = f, a = u, b = v;
          }
    }
  ASSERT_GE(fa, 0);
  int c = -1;
  for (int k = 0; k < 3; ++k)
    if (g.F(fa, k) != a && g.F(fa, k) != b) c = g.F(fa, k);
  TriangleMesh m = g;
  const int mid = m.num_vertices();
  m.V.conservativeResize(mid + 1, 3);
  m.V.row(mid) = 0.5 * (g.V.row(a) + g.V.row(b));
  m.F.row(fa) << a, mid, c;
  m.F.conservativeResize(m.num_faces() + 2, 3);
  m.F.row(m.num_faces() - 2) << mid, b, c;
  m.F.row(m.num_faces() - 1) << a, b, mid;
  const MeshReport before = validate_mesh(m);
  ASSERT_EQ(before.degenerate_faces, 1) << format_report(before);
  ASSERT_TRUE(before.is_manifold()) << format_report(before);
  const RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_NEAR(total_area(r.mesh), 1.0, 1e-12);
  EXPECT_EQ(validate_mesh(r.mesh).boundary_loops, 1);
}

TEST(MeshRepair, DuplicateVerticesAlongASeam) {
  // The same grid with the right half given its own copies of the seam vertices.
  const int n = 4;
  TriangleMesh g = make_grid_square(n, 1.0);
  TriangleMesh m = g;
  std::vector<int> copy_of(std::size_t(g.num_vertices()), -1);
  for (int f = 0; f < g.num_faces(); ++f) {
    const double cx = (g.V(g.F(f, 0), 0) + g.V(g.F(f, 1), 0) + g.V(g.F(f, 2), 0)) / 3;
    if (cx < 0.5) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = g.F(f, k);
      if (std::abs(g.V(v, 0) - 0.5) > 1e-12) continue;
      if (copy_of[std::size_t(v)] < 0) {
        copy_of[std::size_t(v)] = m.num_vertices();
        m.V.conservativeResize(m.num_vertices() + 1, 3);
        m.V.row(m.num_vertices() - 1) = g.V.row(v);
      }
      m.F(f, k) = copy_of[std::size_t(v)];
    }
  }
  const MeshReport before = validate_mesh(m);
  ASSERT_EQ(before.duplicate_vertices, n + 1);
  ASSERT_EQ(before.components, 2);
  const RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_EQ(r.mesh.num_vertices(), g.num_vertices()) << notes(r);
  EXPECT_EQ(validate_mesh(r.mesh).boundary_loops, 1);
  EXPECT_TRUE(has_note(r, "merged 5 duplicate vertices")) << notes(r);
}

TEST(MeshRepair, TwoComponentsKeepLargestWithWarning) {
  TriangleMesh big = make_icosphere(2, 1.0), small = make_icosphere(1, 0.3);
  small.V.rowwise() += Eigen::RowVector3d(4, 0, 0);
  const TriangleMesh m = append_meshes(big, small);
  const RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_EQ(r.mesh.num_vertices(), big.num_vertices());
  EXPECT_TRUE(has_note(r, "warning: kept the largest of 2 components")) << notes(r);
  RepairOptions keep_all;
  keep_all.keep_largest_component = false;
  const RepairResult both = repair_mesh(m, keep_all);
  EXPECT_EQ(validate_mesh(both.mesh).components, 2);
}

TEST(MeshRepair, NanVertexFacesAreDropped) {
  TriangleMesh m = make_grid_square(3, 1.0);
  m.V(0, 0) = NAN;  // corner: its faces go, the rest stays a disk
  const RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_EQ(r.mesh.num_vertices(), m.num_vertices() - 1);
  EXPECT_TRUE(r.mesh.V.allFinite());
}

TEST(MeshRepair, OrientationMadeConsistentAndOutward) {
  TriangleMesh m = make_icosphere(2, 1.0);
  std::swap(m.F(5, 1), m.F(5, 2));
  std::swap(m.F(77, 1), m.F(77, 2));
  RepairResult r = repair_mesh(m);
  expect_valid(r);
  EXPECT_GT(signed_volume(r.mesh), 0.0);
  TriangleMesh inward = make_icosphere(2, 1.0);
  inward.F.col(1).swap(inward.F.col(2));
  r = repair_mesh(inward);
  EXPECT_GT(signed_volume(r.mesh), 0.0);
  EXPECT_TRUE(has_note(r, "outward")) << notes(r);
}

TEST(MeshRepair, FillsSmallHolesOnlyWhenAsked) {
  TriangleMesh m = make_icosphere(2, 1.0);
  m.F.row(3) = m.F.row(m.num_faces() - 1);
  m.F.conservativeResize(m.num_faces() - 1, 3);  // one triangular hole
  EXPECT_EQ(validate_mesh(repair_mesh(m).mesh).boundary_loops, 1);
  RepairOptions fill;
  fill.fill_holes_max_edges = 10;
  const RepairResult r = repair_mesh(m, fill);
  expect_valid(r);
  EXPECT_TRUE(validate_mesh(r.mesh).is_closed()) << notes(r);
  EXPECT_TRUE(has_note(r, "filled 1 hole")) << notes(r);
}

TEST(MeshRepair, NothingUsableIsAnError) {
  const TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 2, 2}});
  EXPECT_THROW(repair_mesh(m), InputError);
}

}  // namespace
}  // namespace gift
