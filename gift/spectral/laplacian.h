// Discrete Laplace–Beltrami operator of a triangle mesh: cotangent stiffness
// and lumped (barycentric) mass.
//
// Sign convention: W is the positive semi-definite "stiffness" matrix,
//   W_ij = -(cot a_ij + cot b_ij) / 2  (i != j, a/b the angles opposite edge ij),
//   W_ii = -sum_{j != i} W_ij,
// so W·1 = 0, f^T W f = ∫|∇f|² >= 0, and the Laplace–Beltrami eigenproblem is
//   W φ = λ M φ,  λ >= 0  (λ = l(l+1) on the unit sphere).
// W is dimensionless (cotangents): scaling the mesh by s leaves W unchanged and
// scales M by s².
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

// nV x nV, symmetric PSD, both triangles stored. Throws InputError naming the
// mesh for out-of-range face indices, NaN/Inf coordinates or zero-area faces.
Eigen::SparseMatrix<double> cotangent_laplacian(const TriangleMesh& mesh);

// nV, barycentric lumped mass: each vertex gets a third of the area of each
// incident face (m², for a mesh in metres). Sum = total surface area.
Eigen::VectorXd lumped_mass(const TriangleMesh& mesh);

// Total surface area (m²).
double surface_area(const TriangleMesh& mesh);

// Number of connected components of the vertex graph, counting vertices
// that belong to no face as components of their own.
int count_connected_components(const TriangleMesh& mesh);

// Checks that make the Laplacian meaningful (face indices in range, finite
// coordinates, no zero-area face); throws InputError naming the mesh.
void check_mesh_for_laplacian(const TriangleMesh& mesh);

}  // namespace gift
