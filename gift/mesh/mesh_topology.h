// Edges and adjacency of a triangle mesh (combinatorics only, no geometry).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

// Unique undirected edges with the faces around each.
struct EdgeTopology {
  Eigen::MatrixX2i edges;                // nE x 2, vertex indices, edges(e,0) < edges(e,1)
  std::vector<std::vector<int>> faces;   // nE lists: faces containing edge e
  Eigen::MatrixX3i face_edges;           // nF x 3: face_edges(f,k) = index of the edge
                                         // (F(f,k), F(f,(k+1)%3)), -1 if degenerate
  int num_edges() const { return int(edges.rows()); }
};

// Builds the unique edge list. Faces must index into [0, nV); faces with a
// repeated vertex contribute their non-degenerate edges only (face_edges = -1
// for the degenerate ones). O(nF log nF).
EdgeTopology edge_topology(const TriangleMesh& mesh);

// Just the unique edges, nE x 2 (lo, hi), sorted.
Eigen::MatrixX2i edge_list(const TriangleMesh& mesh);

// For each vertex, its neighbours through an edge, sorted ascending.
std::vector<std::vector<int>> vertex_adjacency(const TriangleMesh& mesh);

// For each vertex, the faces that contain it (ascending).
std::vector<std::vector<int>> vertex_faces(const TriangleMesh& mesh);

// Connected components through shared vertices of faces. Returns the number
// of components; face_component (nF) gets each face's component id, numbered
// in order of first face. Vertices in no face are not counted.
int face_components(const TriangleMesh& mesh, std::vector<int>* face_component = nullptr);

// V - E + F counting only vertices referenced by a face.
int euler_characteristic(const TriangleMesh& mesh);

}  // namespace gift
