#include "gift/mesh/mesh_validation.h"

#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "tests/support/meshes.h"

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"

namespace gift {
namespace {

using testing::make_mesh;

TEST(MeshValidation, ClosedIcosphereIsValid) {
  const MeshReport r = validate_mesh(make_icosphere(3, 1.0));
  EXPECT_TRUE(r.is_valid_for_spectral()) << format_report(r);
  EXPECT_TRUE(r.is_closed());
  EXPECT_TRUE(r.is_manifold());
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.boundary_loops, 0);
  EXPECT_EQ(r.duplicate_vertices, 0);
  EXPECT_EQ(r.inconsistent_orientation_edges, 0);
  EXPECT_EQ(r.edges, 3 * r.faces / 2);
  EXPECT_TRUE(r.problems().empty());
  EXPECT_TRUE(r.notes().empty());
}

TEST(MeshValidation, OpenSquareHasOneBoundaryLoopAndIsValid) {
  const MeshReport r = validate_mesh(make_grid_square(5, 1.0));
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_EQ(r.boundary_edges, 20);
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_TRUE(r.is_valid_for_spectral());  // boundaries are allowed ...
  ASSERT_EQ(r.notes().size(), 1u);         // ... but reported
  EXPECT_EQ(r.notes()[0], "1 boundary loop (20 edges)");
}

TEST(MeshValidation, NonManifoldEdge) {
  // Three triangles on the edge 0-1.
  const TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                              {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.non_manifold_vertices, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_FALSE(r.is_valid_for_spectral());
  EXPECT_EQ(r.problems().at(0), "1 non-manifold edge");
}

TEST(MeshValidation, BowTieVertex) {
  const TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}},
                              {{0, 1, 2}, {0, 3, 4}});
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.components, 1);  // connected through the vertex
  EXPECT_FALSE(r.is_valid_for_spectral());
}

TEST(MeshValidation, DegenerateFaces) {
  // A collinear (zero-area) triangle and one repeating an index, attached to
  // a good one.
  const TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}},
                              {{0, 1, 2}, {0, 3, 1}, {1, 1, 2}});
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.degenerate_faces, 2);
  EXPECT_FALSE(r.is_valid_for_spectral());
  EXPECT_NEAR(r.area, 0.5, 1e-15);
}

TEST(MeshValidation, DuplicateVerticesExactAndWithinTolerance) {
  // Two triangles sharing an edge geometrically but not by index.
  const TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 1e-13}, {1, 1, 0}},
                              {{0, 1, 2}, {3, 5, 4}});
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.duplicate_vertices, 2);
  EXPECT_EQ(r.components, 2);
  ValidationOptions exact;
  exact.duplicate_tolerance_rel = 0;
  EXPECT_EQ(validate_mesh(m, exact).duplicate_vertices, 1);
}

TEST(MeshValidation, DuplicatesFarFromOriginAndTinyTolerances) {
  // Grid keys are relative to the box corner: no overflow 1e12 m away, and a
  // tolerance below 1e-12 of the diagonal falls back to exact comparison.
  TriangleMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1, 2}, {3, 4, 2}});
  m.V.rowwise() += Eigen::RowVector3d(1e12, -1e12, 1e12);
  EXPECT_EQ(validate_mesh(m).duplicate_vertices, 1);
  ValidationOptions tiny;
  tiny.duplicate_tolerance_rel = 1e-15;
  EXPECT_EQ(validate_mesh(m, tiny).duplicate_vertices, 1);
  m.V(4, 0) = NAN;
  EXPECT_EQ(validate_mesh(m).duplicate_vertices, 1);
}

TEST(MeshValidation, TwoComponents) {
  TriangleMesh a = make_icosphere(1, 1.0), b = make_icosphere(1, 0.5);
  TriangleMesh m;
  m.V.resize(a.num_vertices() + b.num_vertices(), 3);
  m.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(3, 0, 0));
  m.F.resize(a.num_faces() + b.num_faces(), 3);
  m.F << a.F, (b.F.array() + a.num_vertices()).matrix();
  m.name = "two.obj";
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.euler_characteristic, 4);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_FALSE(r.is_valid_for_spectral());
}

TEST(MeshValidation, NanVertexUnreferencedAndOutOfRange) {
  TriangleMesh m = make_grid_square(3, 1.0);
  m.V(5, 1) = NAN;
  EXPECT_EQ(validate_mesh(m).non_finite_vertices, 1);
  EXPECT_FALSE(validate_mesh(m).is_valid_for_spectral());

  TriangleMesh u = make_grid_square(3, 1.0);
  u.V.conservativeResize(u.num_vertices() + 1, 3);
  u.V.row(u.num_vertices() - 1) << 9, 9, 9;
  EXPECT_EQ(validate_mesh(u).unreferenced_vertices, 1);
  EXPECT_FALSE(validate_mesh(u).is_valid_for_spectral());

  TriangleMesh o = make_grid_square(3, 1.0);
  o.F(2, 1) = 1000;
  o.F(3, 0) = -1;
  const MeshReport r = validate_mesh(o);  // must not crash
  EXPECT_EQ(r.invalid_faces, 2);
  EXPECT_FALSE(r.is_valid_for_spectral());
}

TEST(MeshValidation, FlippedFaceIsReportedAsOrientationNote) {
  TriangleMesh m = make_icosphere(2, 1.0);
  std::swap(m.F(7, 1), m.F(7, 2));
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.inconsistent_orientation_edges, 3);
  EXPECT_TRUE(r.is_valid_for_spectral());
  EXPECT_FALSE(r.notes().empty());
}

TEST(MeshValidation, InvariantUnderVertexPermutationAndRigidMotion) {
  // Property: the report depends on the shape, not on numbering or pose.
  TriangleMesh base = make_icosphere(2, 1.0);
  base.V.conservativeResize(base.num_vertices() + 1, 3);  // plus defects
  base.V.row(base.num_vertices() - 1) = base.V.row(0);  // duplicate, unreferenced
  std::swap(base.F(3, 1), base.F(3, 2));
  const MeshReport r0 = validate_mesh(base);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<int> perm(size_t(base.num_vertices()));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.3 + trial, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    TriangleMesh m = base;
    for (int v = 0; v < base.num_vertices(); ++v)
      m.V.row(perm[size_t(v)]) = (R * base.V.row(v).transpose() + Eigen::Vector3d(5, -2, 1)).transpose();
    for (int f = 0; f < base.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) m.F(f, k) = perm[size_t(base.F(f, k))];
    const MeshReport r = validate_mesh(m);
    EXPECT_EQ(r.duplicate_vertices, r0.duplicate_vertices);
    EXPECT_EQ(r.unreferenced_vertices, r0.unreferenced_vertices);
    EXPECT_EQ(r.inconsistent_orientation_edges, r0.inconsistent_orientation_edges);
    EXPECT_EQ(r.components, r0.components);
    EXPECT_EQ(r.edges, r0.edges);
    EXPECT_NEAR(r.area, r0.area, 1e-12);
  }
}

TEST(MeshValidation, RequireValidThrowsWithNameCountsAndHint) {
  TriangleMesh a = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}},
                        {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {5, 6, 7}}, "x.obj");
  try {
    require_valid_for_spectral(a);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("mesh 'x.obj'"), std::string::npos) << w;
    EXPECT_NE(w.find("1 non-manifold edge"), std::string::npos) << w;
    EXPECT_NE(w.find("2 components"), std::string::npos) << w;
    EXPECT_NE(w.find("gift mesh repair"), std::string::npos) << w;
  }
  EXPECT_NO_THROW(require_valid_for_spectral(make_icosphere(1, 1.0)));
  const std::string text = format_report(validate_mesh(a));
  EXPECT_NE(text.find("non_manifold_edges: 1"), std::string::npos) << text;
  EXPECT_NE(text.find("NOT valid"), std::string::npos) << text;
}

}  // namespace
}  // namespace gift
