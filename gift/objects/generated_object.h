// A generated category object: its mesh, its canonical coordinates (the
// ground-truth correspondence) and its physical properties.
//
// Object frame O: origin at the centre of the bottom face (the face that
// stands on the table), z up, metres. Every vertex carries canonical
// coordinates in its category's parametrisation, identical in meaning for
// every instance of the category, so corresponding points of two instances
// are the points with equal canonical coordinates:
//   revolution (markers, bottles, cups, cans): canon = (s, phi), nV x 2.
//     s in [0, 1] runs along the profile from the bottom centre (s = 0) to
//     the top centre (s = 1, for cups: the centre of the inside floor),
//     piecewise: each named profile part (bottom, body, shoulder, neck, ...)
//     owns a fixed s-interval of its category (object_category.h) and s is
//     proportional to arc length inside the part. phi in [0, 2 pi) is the
//     angle about z from +x.
//   box (blocks, button boxes, boxes): canon = (u, v, w), nV x 3, a point on
//     the surface of the unit cube [-1, 1]^3 (max |.| = 1): w = -1 bottom,
//     w = +1 top, u along x (the long side), v along y. The rounded edges
//     occupy the fixed band 1 - 0.15 <= |.| <= 1 of every instance; button
//     boxes carry the button over canonical radius |(u, v)| <= 0.3 of the top
//     and its blended wall over 0.3 .. 0.5.
// canonical_embedding() puts both on a surface in R^3 where Euclidean
// distance is meaningful (revolution: the unit sphere, polar angle pi*s;
// box: the cube point itself).
#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/objects/object_category.h"

namespace gift {

struct GeneratedObject {
  ObjectCategory category = ObjectCategory::kBlocks;
  std::string name;           // "<category>_demo" or "<category>_NN", unique, a file stem
  std::string shape;          // what it is ("wine bottle", "fluted screwdriver")
  bool demonstration = false; // the category's demonstration object (one per skill category)
  TriangleMesh mesh;          // object frame O, metres
  Eigen::MatrixXd canon;      // nV x 2 (s, phi) or nV x 3 (u, v, w), see above
  // Width across the grasp (m): the largest diameter over the grasp parts of
  // a body of revolution, the y extent of a block; NaN when no grasp is
  // needed (button boxes, distractors).
  double grasp_width = std::numeric_limits<double>::quiet_NaN();
};

// nV x 3 points of the canonical surface for canon (nV x 2 or nV x 3):
// revolution (s, phi) -> (sin(pi s) cos(phi), sin(pi s) sin(phi), -cos(pi s));
// box (u, v, w) -> (u, v, w).
Eigen::MatrixX3d canonical_embedding(Parametrisation parametrisation, const Eigen::MatrixXd& canon);
Eigen::MatrixX3d canonical_embedding(const GeneratedObject& object);

}  // namespace gift
