// Repair and remeshing (CGAL Polygon Mesh Processing behind this header; the
// only CGAL user is mesh_repair.cc).
//
// Both return a NEW mesh: its vertex indices are its own, not the input's.
// Use them to prepare meshes (scans, Poisson reconstructions) once, save the
// result, and give that file to fmap/transfer, which use meshes as given.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct RepairOptions {
  // Vertices closer than this fraction of the bounding-box diagonal are
  // merged (0, or below 1e-12: only bit-identical positions).
  double merge_tolerance_rel = 1e-10;
  // Keep only the component of largest area (the others are dropped with a
  // note). If false, several components stay and the result is not valid
  // for spectral use.
  bool keep_largest_component = true;
  // Fill holes whose boundary has at most this many edges (triangulate,
  // refine and fair); 0 = keep all holes (boundaries are fine for spectral use).
  int fill_holes_max_edges = 0;
  // Rounds of cutting out faces that intersect other faces (with their
  // 1-ring) and refilling the holes (triangulate, refine, fair); 0 = leave
  // self-intersections alone. The remesher needs an embedded surface.
  int remove_self_intersections_rounds = 0;
};

struct RepairResult {
  TriangleMesh mesh;
  std::vector<std::string> notes;  // what was done, one sentence each; warnings start "warning:"
};

// Steps, in order: drop faces with NaN/Inf vertices or bad indices; merge
// duplicate vertices (tolerance); polygon-soup repair (degenerate index
// triples, duplicate faces, isolated vertices); orient the soup, splitting
// non-manifold edges and vertices; build a halfedge mesh; remove zero-area
// faces (edge collapses/flips); stitch duplicated borders; duplicate any
// remaining non-manifold vertex; keep the largest component; fill small
// holes (if asked); cut and refill self-intersections (if asked); orient
// closed meshes outward.
// Throws InputError (naming mesh.name) if nothing usable is left.
RepairResult repair_mesh(const TriangleMesh& mesh, const RepairOptions& options = {});

// Pairs of faces that intersect other than along a shared edge or vertex
// (exact predicates); 0 = the surface is embedded. The mesh must be a
// manifold triangle mesh (throws InputError otherwise).
std::size_t count_self_intersections(const TriangleMesh& mesh);

struct RemeshOptions {
  int target_vertices = 0;       // wanted vertex count, >= 12
  double tolerance = 0.10;       // accept |nV - target| <= tolerance * target
  int max_attempts = 5;          // remesh runs adjusting the edge length
  int iterations = 3;            // isotropic remeshing iterations per run
  // Edges with a dihedral angle above this are kept as feature lines
  // (box edges, rims); <= 0 disables.
  double sharp_edge_deg = 60.0;
  // If the input has more than this many times the target vertices, it is
  // first simplified by edge collapse (Lindstrom-Turk) to ~2x the target,
  // which is much faster than remeshing a dense scan directly.
  double simplify_above_ratio = 4.0;
};

struct RemeshResult {
  TriangleMesh mesh;
  std::vector<std::string> notes;
  double target_edge_length = 0.0;  // of the accepted run, in mesh units
  int attempts = 0;                 // remesh runs made
};

// Isotropic remeshing to about target_vertices. The first edge length is the
// side of equilateral triangles tiling the area with that many vertices,
//   F ~ 2 V,  A = F * (sqrt(3) / 4) L^2   =>   L = sqrt(2 A / (sqrt(3) V)),
// times an empirical 1.12. Each run remeshes a fixed base (the input, first
// refined at 0.6 L unless clearly finer than the target, because the
// remesher leaves edges within [4/5 L, 4/3 L] alone). L is then scaled by
// sqrt(nV / target) until the target is bracketed, then interpolated in log
// space inside the bracket, until nV is within tolerance (the closest run
// is returned, with a warning note if it missed). Unreferenced vertices are
// dropped. The input must be a
// manifold triangle mesh (run repair_mesh first); throws InputError
// otherwise. A self-intersecting input gets a warning note (it stays so).
RemeshResult remesh_to_vertex_count(const TriangleMesh& mesh, const RemeshOptions& options);

}  // namespace gift
