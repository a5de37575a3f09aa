// Meshes a closed surface of revolution about z from a tagged profile, with
// canonical coordinates (s, phi) at every vertex (generated_object.h).
//
// The profile is a polyline in (r, z) from a point on the axis (the bottom
// centre) to a point on the axis (the top centre, or the inside floor of a
// cup), smoothed by Chaikin corner cutting at the knots not marked sharp.
// Rings are placed along the profile at arc-length spacing ~0.87 h (a ring
// exactly at every sharp knot, so creases stay crisp); ring i gets
// round(2 pi r_i / h) vertices (at least 6) at a random angular offset, and
// neighbouring rings are zipped by angle. So two instances never share
// connectivity, and the triangles are near-isotropic, edge ~h, with
// h chosen from the surface area for a target vertex count.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/objects/object_category.h"

namespace gift {

struct ProfileKnot {
  double r = 0.0;  // m, >= 0
  double z = 0.0;  // m
  bool sharp = false;  // kept as a crease (the first and last knots always are)
};

struct RevolutionProfile {
  std::vector<ProfileKnot> knots;  // >= 3; knots.front().r == knots.back().r == 0
  std::vector<int> edge_part;      // knots.size() - 1: index into the category's parts of
                                   // each edge, non-decreasing, every part present
  int smoothing_iterations = 4;    // Chaikin corner cutting passes
};

// Optional radial modulation r(s, phi) = r(s) (1 + depth w(s) cos(count (phi - phase)))
// over one part (w = sin^2 window over the part's s-interval): flutes of a
// screwdriver handle (count 6, depth 0.08), a rounded hexagonal pencil
// (count 6, depth 0.03).
struct ProfileFlutes {
  int count = 0;      // 0 = none
  double depth = 0.0; // fraction of the radius, in [0, 0.5)
  int part = -1;      // index into the category's parts
  double phase = 0.0; // rad
};

struct RevolutionMeshOptions {
  int target_vertices = 2500;  // approximate (the result is within ~10 %)
  std::uint64_t seed = 1;      // ring angular offsets
};

struct RevolutionMesh {
  TriangleMesh mesh;      // closed, outward counter-clockwise faces
  Eigen::MatrixXd canon;  // nV x 2: (s, phi), phi in [0, 2 pi)
};

// parts: the category's parts (object_category.h). Throws std::invalid_argument
// on a malformed profile (a bug of the generator, not user input).
RevolutionMesh mesh_revolution(const RevolutionProfile& profile,
                               const std::vector<ProfilePart>& parts,
                               const ProfileFlutes& flutes, const RevolutionMeshOptions& options);

// A smoothed profile sampled densely: points (r, z), canonical s, sharp flags.
struct DenseProfile {
  std::vector<double> r, z, s, arc;  // arc = cumulative arc length (m)
  std::vector<bool> sharp;
};
DenseProfile densify_profile(const RevolutionProfile& profile,
                             const std::vector<ProfilePart>& parts);

}  // namespace gift
