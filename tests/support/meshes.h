// Small hand-written meshes for mesh tests: vertices and faces as literals.
#pragma once

#include <array>
#include <initializer_list>
#include <string>

#include "gift/mesh/triangle_mesh.h"

namespace gift::testing {

// A mesh from vertex coordinates and 0-based triangles, as written.
inline TriangleMesh make_mesh(std::initializer_list<std::array<double, 3>> vertices,
                              std::initializer_list<std::array<int, 3>> faces,
                              const std::string& name = "hand.obj") {
  TriangleMesh m;
  m.V.resize(Eigen::Index(vertices.size()), 3);
  int i = 0;
  for (const auto& p : vertices) m.V.row(i++) << p[0], p[1], p[2];
  m.F.resize(Eigen::Index(faces.size()), 3);
  i = 0;
  for (const auto& t : faces) m.F.row(i++) << t[0], t[1], t[2];
  m.name = name;
  return m;
}

// Both meshes in one (b's faces renumbered after a's vertices), named after a.
inline TriangleMesh append_meshes(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m;
  m.V.resize(a.num_vertices() + b.num_vertices(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.num_faces() + b.num_faces(), 3);
  m.F << a.F, (b.F.array() + a.num_vertices()).matrix();
  m.name = a.name;
  return m;
}

}  // namespace gift::testing
