// Small shapes for the functional-map tests (a few hundred to ~2.5k vertices).
#pragma once

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "gift/mesh/mesh_generators.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift::testing {

// Smooth asymmetric radial field on unit directions (no symmetry plane).
inline Eigen::Vector3d bumpy(const Eigen::Vector3d& u, double extra = 0.0) {
  const double r = 1.0 + 0.15 * std::sin(2 * u.x() + 0.3) * std::cos(3 * u.y() + 0.5) +
                   0.1 * u.z() * u.z() + 0.08 * u.y() * u.z() + 0.05 * u.x() * u.y() * u.z() +
                   extra * std::sin(4 * u.z() + 1.0);
  return r * Eigen::Vector3d(1.3 * u.x(), u.y(), 0.8 * u.z());
}

// Applies bumpy() to the directions of a sphere mesh's vertices.
inline TriangleMesh deformed(TriangleMesh m, double extra = 0.0, const char* name = "bumpy") {
  for (int i = 0; i < m.num_vertices(); ++i)
    m.V.row(i) = bumpy(m.V.row(i).transpose().normalized(), extra).transpose();
  m.name = name;
  return m;
}

// A rigidly moved copy with shuffled vertices: copy vertex i is original perm[i].
inline TriangleMesh moved_and_shuffled(const TriangleMesh& m, std::vector<int>* perm_out,
                                       unsigned seed = 5) {
  const int n = m.num_vertices();
  std::vector<int> perm(n), inverse(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(seed));
  for (int i = 0; i < n; ++i) inverse[perm[i]] = i;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 2).normalized()).matrix();
  TriangleMesh out = m;
  out.name = m.name + "-moved";
  for (int i = 0; i < n; ++i)
    out.V.row(i) = (R * m.V.row(perm[i]).transpose() + Eigen::Vector3d(0.5, -2, 1)).transpose();
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) out.F(f, c) = inverse[m.F(f, c)];
  if (perm_out) *perm_out = perm;
  return out;
}

}  // namespace gift::testing
