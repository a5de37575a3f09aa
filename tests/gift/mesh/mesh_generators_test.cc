#include "gift/mesh/mesh_generators.h"

#include <array>
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/mesh/mesh_topology.h"

namespace gift {
namespace {

// Closed and consistently oriented: every directed edge appears exactly once
// and its reverse exactly once.
void expect_closed_oriented(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) ++directed[{m.F(f, k), m.F(f, (k + 1) % 3)}];
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << m.name << " edge " << e.first << "-" << e.second;
    auto rev = directed.find({e.second, e.first});
    ASSERT_NE(rev, directed.end()) << m.name << " boundary edge " << e.first << "-" << e.second;
    EXPECT_EQ(rev->second, 1);
  }
}

void expect_no_duplicate_vertices(const TriangleMesh& m) {
  std::map<std::array<double, 3>, int> seen;
  for (int v = 0; v < m.num_vertices(); ++v)
    EXPECT_TRUE(seen.emplace(std::array<double, 3>{m.V(v, 0), m.V(v, 1), m.V(v, 2)}, v).second)
        << m.name << " vertex " << v;
}

void expect_genus0_closed(const TriangleMesh& m) {
  EXPECT_EQ(euler_characteristic(m), 2) << m.name;
  EXPECT_EQ(face_components(m), 1) << m.name;
  expect_closed_oriented(m);
  expect_no_duplicate_vertices(m);
  EXPECT_GT(face_areas(m).minCoeff(), 0.0) << m.name;
  EXPECT_GT(signed_volume(m), 0.0) << m.name << ": faces must point outward";
}

TEST(MeshGenerators, IcosphereCountsAndRadius) {
  for (int s = 0; s <= 4; ++s) {
    const TriangleMesh m = make_icosphere(s, 2.5);
    int p = 1;
    for (int i = 0; i < s; ++i) p *= 4;
    EXPECT_EQ(m.num_vertices(), 10 * p + 2);
    EXPECT_EQ(m.num_faces(), 20 * p);
    expect_genus0_closed(m);
    EXPECT_NEAR(m.V.rowwise().norm().minCoeff(), 2.5, 1e-12);
    EXPECT_NEAR(m.V.rowwise().norm().maxCoeff(), 2.5, 1e-12);
  }
  // Area converges to 4 pi r^2 from below.
  const double a3 = total_area(make_icosphere(3, 1.0)), a5 = total_area(make_icosphere(5, 1.0));
  EXPECT_LT(a3, a5);
  EXPECT_LT(a5, 4 * M_PI);
  EXPECT_NEAR(a5, 4 * M_PI, 4 * M_PI * 2e-3);
}

TEST(MeshGenerators, UvSphere) {
  const TriangleMesh m = make_uv_sphere(12, 20, 0.5);
  EXPECT_EQ(m.num_vertices(), 11 * 20 + 2);
  expect_genus0_closed(m);
  EXPECT_NEAR(m.V.rowwise().norm().maxCoeff(), 0.5, 1e-12);
  EXPECT_NEAR(signed_volume(make_uv_sphere(80, 160, 1.0)), 4.0 / 3.0 * M_PI, 0.01);
}

TEST(MeshGenerators, GridSquareHasOneBoundaryAndUnitArea) {
  for (int n : {1, 2, 7}) {
    const TriangleMesh m = make_grid_square(n, 2.0);
    EXPECT_EQ(m.num_vertices(), (n + 1) * (n + 1));
    EXPECT_EQ(m.num_faces(), 2 * n * n);
    EXPECT_EQ(euler_characteristic(m), 1);  // a disk
    EXPECT_EQ(face_components(m), 1);
    EXPECT_NEAR(total_area(m), 4.0, 1e-12);
    expect_no_duplicate_vertices(m);
    // Every face faces +z.
    const Eigen::MatrixX3d N = face_normals(m);
    EXPECT_NEAR(N.col(2).minCoeff(), 1.0, 1e-12);
    // Index layout as documented.
    EXPECT_DOUBLE_EQ(m.V(n + 2, 0), 2.0 / n);
    EXPECT_DOUBLE_EQ(m.V(n + 2, 1), 2.0 / n);
    // Boundary edges (one face) number 4n.
    const EdgeTopology t = edge_topology(m);
    int boundary = 0;
    for (const auto& fs : t.faces) boundary += fs.size() == 1;
    EXPECT_EQ(boundary, 4 * n);
  }
}

TEST(MeshGenerators, BoxAreaVolume) {
  for (int n : {1, 3}) {
    const TriangleMesh m = make_box(1.0, 2.0, 3.0, n);
    expect_genus0_closed(m);
    EXPECT_EQ(m.num_vertices(), 6 * n * n + 2);
    EXPECT_NEAR(total_area(m), 2 * (2.0 + 3.0 + 6.0), 1e-12);
    EXPECT_NEAR(signed_volume(m), 6.0, 1e-12);
    const BoundingBox b = bounding_box(m);
    EXPECT_TRUE(b.extent().isApprox(Eigen::Vector3d(1, 2, 3)));
  }
}

TEST(MeshGenerators, CylinderAndCapsule) {
  const TriangleMesh c = make_cylinder(0.5, 2.0, 24, 4, 2);
  expect_genus0_closed(c);
  EXPECT_EQ(c.num_vertices(), 2 + 24 * (2 * 2 + 4 - 1));
  EXPECT_NEAR(bounding_box(c).extent().z(), 2.0, 1e-12);
  const TriangleMesh fine = make_cylinder(1.0, 1.0, 400, 1, 1);
  EXPECT_NEAR(signed_volume(fine), M_PI, 1e-3);
  for (double h : {0.0, 1.0}) {
    const TriangleMesh k = make_capsule(0.5, h, 16, 3, 4);
    expect_genus0_closed(k);
    EXPECT_NEAR(bounding_box(k).extent().z(), h + 1.0, 1e-12);
  }
}

TEST(MeshGenerators, RejectsBadArguments) {
  EXPECT_THROW(make_icosphere(-1, 1.0), InputError);
  EXPECT_THROW(make_icosphere(2, 0.0), InputError);
  EXPECT_THROW(make_grid_square(0, 1.0), InputError);
  EXPECT_THROW(make_uv_sphere(1, 8), InputError);
  EXPECT_THROW(make_box(1, -1, 1), InputError);
  EXPECT_THROW(make_cylinder(1, 1, 2, 1), InputError);
  EXPECT_THROW(make_capsule(1, -1, 8, 1, 1), InputError);
}

}  // namespace
}  // namespace gift
