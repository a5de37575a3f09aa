// Meshes a rounded box standing on z = 0 (optionally tapered, grooved,
// domed, or carrying a blended cylindrical button on top) with canonical
// coordinates (u, v, w) on the unit cube at every vertex
// (generated_object.h).
//
// Construction: a grid on the surface of the unit cube (per-axis node
// counts from the extents, so cells are near-square, interior nodes
// jittered per seed, each cell split along a random diagonal) is mapped to
// the solid: canonical u -> pre-rounding coordinate (piecewise linear, the
// band 1 - kBoxEdgeBand <= |u| <= 1 -> the rounded edge of radius r_x), then
// the clamp-and-normalise map of a box with ellipsoidal rounding: inner =
// clamp(x, -(a - r), a - r), p = inner + r .* normalize((x - inner) ./ r).
// Faces are flat, edges and corners smooth (C1).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

// Canonical band of the rounded edges: 1 - kBoxEdgeBand <= |u| <= 1.
constexpr double kBoxEdgeBand = 0.15;
// Button boxes: canonical radius on the top face of the button's flat top
// and of the outer end of its blended wall.
constexpr double kButtonTopRadius = 0.30;
constexpr double kButtonWallRadius = 0.50;

struct RoundedBoxSpec {
  Eigen::Vector3d size{0.1, 0.06, 0.04};       // full extents x, y, z (m) of the box
  Eigen::Vector3d rounding{0.005, 0.005, 0.004};  // edge radii per axis (m), 0 < r <= size / 2
  double top_scale = 1.0;     // taper: x, y scale of the top face (the bottom keeps 1)
  double top_bulge = 0.0;     // m, smooth dome over the flat top (a pillowed sponge)
  double groove_depth = 0.0;  // fraction of x, y pulled in by a horizontal groove
  double groove_height = 0.5; // groove centre, fraction of the height
  double groove_sigma = 0.003;  // m, Gaussian half-width of the groove
  // Button (centred on the top face): radius 0 = none.
  double button_radius = 0.0;  // m, radius of the button's flat top
  double button_height = 0.0;  // m, above the top face
  double button_blend = 0.004; // m, horizontal width of the blended wall
  double button_dome = 0.0;    // m, extra dome on the button's top
};

struct BoxMeshOptions {
  int target_vertices = 2500;  // approximate
  std::uint64_t seed = 1;      // node jitter and cell diagonals
};

struct BoxMesh {
  TriangleMesh mesh;      // closed, outward counter-clockwise faces, bottom face at z = 0
  Eigen::MatrixXd canon;  // nV x 3: (u, v, w) on the unit cube surface
};

// Throws std::invalid_argument on an impossible spec (a generator bug).
BoxMesh mesh_rounded_box(const RoundedBoxSpec& spec, const BoxMeshOptions& options);

// The surface point (object frame, m) of canonical (u, v, w) on the unit
// cube surface for this spec: the map the mesher uses.
Eigen::Vector3d rounded_box_point(const RoundedBoxSpec& spec, const Eigen::Vector3d& uvw);

}  // namespace gift
