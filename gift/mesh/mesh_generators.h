// Generators of simple test meshes (closed or with a known boundary).
//
// All outputs are consistently oriented: faces counter-clockwise seen from
// outside (for the open square: seen from +z), no duplicate vertices, one
// connected component. Lengths in metres.
#pragma once

#include "gift/mesh/triangle_mesh.h"

namespace gift {

// Subdivided icosahedron projected to the sphere: closed, genus 0
// (V - E + F = 2). subdivisions >= 0; each one splits every triangle into 4.
// nV = 10 * 4^s + 2, nF = 20 * 4^s. Centred at the origin.
TriangleMesh make_icosphere(int subdivisions, double radius = 1.0);

// Latitude/longitude sphere: `stacks` >= 2 bands, `slices` >= 3 sectors,
// one vertex at each pole. Closed, genus 0. nV = (stacks-1)*slices + 2.
TriangleMesh make_uv_sphere(int stacks, int slices, double radius = 1.0);

// Flat square [0, side] x [0, side] in z = 0 with (n+1) x (n+1) vertices on a
// regular grid, each cell split into 2 triangles along alternating diagonals
// (so the mesh has no preferred direction). n >= 1. One boundary loop.
// Vertex (i, j) (x = i*side/n, y = j*side/n) has index j*(n+1) + i.
TriangleMesh make_grid_square(int n, double side = 1.0);

// Axis-aligned box with extents (sx, sy, sz) centred at the origin, each face
// split into n x n cells (n >= 1). Closed, genus 0.
TriangleMesh make_box(double sx, double sy, double sz, int n = 1);

// Closed cylinder about the z axis, z in [-height/2, height/2]: `slices` >= 3
// sectors, `stacks` >= 1 bands on the side, caps closed by a centre vertex
// with `rings` >= 1 concentric rings. Closed, genus 0.
TriangleMesh make_cylinder(double radius, double height, int slices, int stacks, int rings = 1);

// Capsule about the z axis: a cylinder of length `height` (the straight
// part, >= 0) closed by two hemispheres of `radius`; `hemi_stacks` >= 1
// bands per hemisphere. Closed, genus 0.
TriangleMesh make_capsule(double radius, double height, int slices, int stacks, int hemi_stacks);

}  // namespace gift
