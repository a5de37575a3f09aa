// What is wrong with a mesh, by name and count, and whether the spectral
// pipeline (cotangent Laplacian, lumped mass, eigenbasis) can use it.
//
// Plain C++/Eigen, O(nF log nF). Works on any TriangleMesh, including ones
// with NaN coordinates or out-of-range indices (those faces are counted and
// left out of the other checks).
#pragma once

#include <string>
#include <vector>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct ValidationOptions {
  // Two vertices are duplicates when closer than this fraction of the
  // bounding-box diagonal (0, or below 1e-12: bit-identical positions only).
  double duplicate_tolerance_rel = 1e-10;
  // A face is degenerate when it repeats a vertex index or its area is at
  // most this fraction of diagonal^2 (sliver faces of zero area).
  double degenerate_area_rel = 1e-14;
};

struct MeshReport {
  std::string name;
  int vertices = 0;
  int faces = 0;
  int edges = 0;                     // unique undirected edges of valid faces
  int non_finite_vertices = 0;       // NaN/Inf coordinate
  int invalid_faces = 0;             // index outside [0, nV)
  int degenerate_faces = 0;          // repeated index or (near) zero area
  int duplicate_vertices = 0;        // vertices within tolerance of an earlier one
  int unreferenced_vertices = 0;     // in no face (zero mass: singular mass matrix)
  int non_manifold_edges = 0;        // edges shared by more than 2 faces
  int non_manifold_vertices = 0;     // faces around the vertex form > 1 fan (bow-tie)
  int inconsistent_orientation_edges = 0;  // 2-face edges traversed the same way by both
  int boundary_edges = 0;            // edges of exactly 1 face
  int boundary_loops = 0;            // connected pieces of the boundary-edge graph
  int components = 0;                // face components through shared vertices
  int euler_characteristic = 0;      // V - E + F over referenced vertices
  double area = 0.0;                 // total area of valid, finite faces
  double bbox_diagonal = 0.0;

  bool is_manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  bool is_closed() const { return boundary_edges == 0; }
  // One component, manifold, no degenerate or invalid faces, finite, every
  // vertex referenced. Boundaries, duplicate vertices (seams) and
  // orientation are allowed (reported as notes).
  bool is_valid_for_spectral() const;
  // Defects that make is_valid_for_spectral() false, e.g. "12 non-manifold
  // edges", "3 components". Empty when valid.
  std::vector<std::string> problems() const;
  // Reported facts that do not block spectral use ("1 boundary loop").
  std::vector<std::string> notes() const;
};

MeshReport validate_mesh(const TriangleMesh& mesh, const ValidationOptions& options = {});

// Throws gift::InputError("mesh '<name>'", "<problems, comma separated>",
// "run `gift mesh repair ...`") unless the mesh is valid for spectral use.
void require_valid_for_spectral(const TriangleMesh& mesh, const ValidationOptions& options = {});

// Multi-line human-readable report (one "name: count" per line).
std::string format_report(const MeshReport& report);

}  // namespace gift
