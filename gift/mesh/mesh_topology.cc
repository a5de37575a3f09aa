#include "gift/mesh/mesh_topology.h"

#include <algorithm>
#include <array>
#include <utility>

#include "gift/mesh/disjoint_sets.h"

namespace gift {

EdgeTopology edge_topology(const TriangleMesh& mesh) {
  const int nF = mesh.num_faces();
  // (lo, hi, face, corner) half-edge records, sorted to group equal edges.
  std::vector<std::array<int, 4>> half;
  half.reserve(size_t(3 * nF));
  for (int f = 0; f < nF; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if (a == b) continue;
      half.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  }
  std::sort(half.begin(), half.end());
  EdgeTopology topo;
  topo.face_edges = Eigen::MatrixX3i::Constant(nF, 3, -1);
  std::vector<std::pair<int, int>> edges;
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    const int e = int(edges.size());
    edges.emplace_back(half[i][0], half[i][1]);
    topo.faces.emplace_back();
    while (j < half.size() && half[j][0] == half[i][0] && half[j][1] == half[i][1]) {
      topo.face_edges(half[j][2], half[j][3]) = e;
      // A face holding the same edge twice (e.g. a,b,a) is listed once.
      if (topo.faces.back().empty() || topo.faces.back().back() != half[j][2])
        topo.faces.back().push_back(half[j][2]);
      ++j;
    }
    i = j;
  }
  topo.edges.resize(Eigen::Index(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e)
    topo.edges.row(Eigen::Index(e)) << edges[e].first, edges[e].second;
  return topo;
}

Eigen::MatrixX2i edge_list(const TriangleMesh& mesh) { return edge_topology(mesh).edges; }

std::vector<std::vector<int>> vertex_adjacency(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> adj(size_t(mesh.num_vertices()));
  const Eigen::MatrixX2i E = edge_list(mesh);
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    adj[size_t(E(e, 0))].push_back(E(e, 1));
    adj[size_t(E(e, 1))].push_back(E(e, 0));
  }
  for (auto& a : adj) std::sort(a.begin(), a.end());
  return adj;
}

std::vector<std::vector<int>> vertex_faces(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> vf(size_t(mesh.num_vertices()));
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      auto& list = vf[size_t(mesh.F(f, k))];
      if (list.empty() || list.back() != f) list.push_back(f);
    }
  }
  return vf;
}

int face_components(const TriangleMesh& mesh, std::vector<int>* face_component) {
  const int nF = mesh.num_faces();
  DisjointSets sets(size_t(mesh.num_vertices()));
  for (int f = 0; f < nF; ++f) {
    sets.unite(mesh.F(f, 0), mesh.F(f, 1));
    sets.unite(mesh.F(f, 0), mesh.F(f, 2));
  }
  std::vector<int> label(size_t(mesh.num_vertices()), -1);
  int count = 0;
  if (face_component) face_component->assign(size_t(nF), -1);
  for (int f = 0; f < nF; ++f) {
    const int root = sets.find(mesh.F(f, 0));
    if (label[size_t(root)] < 0) label[size_t(root)] = count++;
    if (face_component) (*face_component)[size_t(f)] = label[size_t(root)];
  }
  return count;
}

int euler_characteristic(const TriangleMesh& mesh) {
  std::vector<char> used(size_t(mesh.num_vertices()), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) used[size_t(mesh.F(f, k))] = 1;
  const int nV = int(std::count(used.begin(), used.end(), 1));
  return nV - edge_list(mesh).rows() + mesh.num_faces();
}

}  // namespace gift
