// Geometric quantities of a triangle mesh: areas, normals, bounds, volume.
// Units follow the vertex positions (metres -> m^2, m^3).
#pragma once

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

// Area of each face, nF, |(b - a) x (c - a)| / 2.
Eigen::VectorXd face_areas(const TriangleMesh& mesh);

// Unit normal of each face, nF x 3, right-handed from the vertex order
// (outward for counter-clockwise faces). Zero-area faces get (0, 0, 0).
Eigen::MatrixX3d face_normals(const TriangleMesh& mesh);

// Unit normal of each vertex, nV x 3: the area-weighted sum of the normals of
// its faces (i.e. the sum of the unnormalised face cross products),
// normalised. Vertices in no face, or whose sum vanishes, get (0, 0, 0).
Eigen::MatrixX3d vertex_normals(const TriangleMesh& mesh);

// Lumped (barycentric) vertex areas, nV: a third of the area of every face
// around the vertex. Sums to the total area. A geometric utility; the
// spectral module builds its own mass matrix.
Eigen::VectorXd lumped_vertex_areas(const TriangleMesh& mesh);

double total_area(const TriangleMesh& mesh);

// Area-weighted centroid of the surface (the centre of mass of a thin shell).
Eigen::Vector3d surface_centroid(const TriangleMesh& mesh);

// Signed enclosed volume (divergence theorem, sum of det[a b c] / 6):
// positive for a closed mesh with outward faces; meaningless if open.
double signed_volume(const TriangleMesh& mesh);

struct BoundingBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent() const { return max - min; }
  double diagonal() const { return extent().norm(); }
};

// Axis-aligned bounds of all vertices (zero box for an empty mesh).
BoundingBox bounding_box(const TriangleMesh& mesh);

}  // namespace gift
