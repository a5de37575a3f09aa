#include "gift/spectral/laplacian.h"

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/error.h"

namespace gift {
namespace {

std::string mesh_label(const TriangleMesh& mesh) {
  return "mesh '" + (mesh.name.empty() ? std::string("<unnamed>") : mesh.name) + "'";
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

void check_mesh_for_laplacian(const TriangleMesh& mesh) {
  const int n = mesh.num_vertices();
  if (n == 0 || mesh.num_faces() == 0)
    throw InputError(mesh_label(mesh), "has no vertices or no faces", "check the file");
  if (!mesh.V.allFinite()) {
    int bad = 0;
    for (int i = 0; i < n; ++i) bad += !mesh.V.row(i).allFinite();
    throw InputError(mesh_label(mesh), std::to_string(bad) + " vertices with NaN/Inf coordinates",
                     "run `gift mesh check` and repair the mesh");
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= n)
        throw InputError(mesh_label(mesh),
                         "face " + std::to_string(f) + " refers to vertex " +
                             std::to_string(mesh.F(f, c)) + " of " + std::to_string(n),
                         "the file is corrupt");
  // Zero-area faces make cotangents infinite. "Zero" is relative to the mesh
  // scale (squared bounding-box diagonal).
  const double diag2 = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).squaredNorm();
  int degenerate = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                          c = mesh.V.row(mesh.F(f, 2));
    if ((b - a).cross(c - a).norm() <= 1e-14 * diag2) ++degenerate;
  }
  if (degenerate > 0)
    throw InputError(mesh_label(mesh), std::to_string(degenerate) + " zero-area faces",
                     "run `gift mesh repair` to remove degenerate faces");
}

Eigen::SparseMatrix<double> cotangent_laplacian(const TriangleMesh& mesh) {
  check_mesh_for_laplacian(mesh);
  const int n = mesh.num_vertices();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(size_t(mesh.num_faces()) * 12);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      // Angle at corner k, opposite edge (i, j).
      const int k = mesh.F(f, c), i = mesh.F(f, (c + 1) % 3), j = mesh.F(f, (c + 2) % 3);
      const Eigen::Vector3d u = mesh.V.row(i) - mesh.V.row(k);
      const Eigen::Vector3d v = mesh.V.row(j) - mesh.V.row(k);
      const double half_cot = 0.5 * u.dot(v) / u.cross(v).norm();
      t.emplace_back(i, j, -half_cot);
      t.emplace_back(j, i, -half_cot);
      t.emplace_back(i, i, half_cot);
      t.emplace_back(j, j, half_cot);
    }
  }
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(t.begin(), t.end());
  W.makeCompressed();
  return W;
}

Eigen::VectorXd lumped_mass(const TriangleMesh& mesh) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                          c = mesh.V.row(mesh.F(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) m[mesh.F(f, k)] += third;
  }
  return m;
}

double surface_area(const TriangleMesh& mesh) { return lumped_mass(mesh).sum(); }

int count_connected_components(const TriangleMesh& mesh) {
  const int n = mesh.num_vertices();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      if (a < 0 || b < 0 || a >= n || b >= n) continue;
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  int components = 0;
  for (int i = 0; i < n; ++i) components += find_root(parent, i) == i;
  return components;
}

}  // namespace gift
