// A block's flat bottom as an extra box collision geom (its "foot").
//
// MuJoCo 2.2.2 collides a mesh with the table box as two convex shapes: one
// contact point per step (libccd MPR, object_rest.h). On a block's flat
// bottom that point jumped between the bottom's corners from step to step,
// so the block rocked (0.7 rad/s about horizontal axes at 5-step samples)
// and walked: every D1 block turned 9-22 deg on the table, untouched, in the
// 4-6 s between the scan and the grasp, and moved up to 2 cm (blocks_03 seed
// 3002: the pads closed 18 mm off the ground-truth region; seed 2002: a
// finger landed on the turned 140 mm block and flipped it). Condim 4
// (torsional friction) did not change it (21.4 vs 21.8 deg).
// A box-box contact is analytic with up to 8 points: a box over the bottom's
// flat face (the xy extent of the mesh vertices within flat_tol_m of the
// lowest one, thickness_m thick, its underside on that lowest vertex's
// plane, inside the mesh's volume), massless, invisible (group 3, alpha 0),
// with the mesh geom's contact parameters, carries the block on the table
// at rest and through the wipe. The mesh keeps colliding (the pads, the
// judge's footprint and every perception path see the same mesh).
#pragma once

#include <string>

#include "gift/objects/generated_object.h"

namespace sim {

struct BlockFootOptions {
  double flat_tol_m = 0.0005;  // m: bottom vertices this close to the lowest one form the flat face
  double thickness_m = 0.001;  // m: the foot's height
  int min_vertices = 8;        // fewer flat-bottom vertices: no foot
};

// The MJCF geom element (a line, for the object's body) of an upright
// block's foot in O, or "" for every other category or when the bottom has
// fewer than min_vertices flat vertices. contact_attrs: the mesh geom's
// contact attributes (priority, solref, solimp), pasted as they are.
std::string block_foot_geom(const gift::GeneratedObject& object, const std::string& contact_attrs,
                            const BlockFootOptions& options = {});

}  // namespace sim
