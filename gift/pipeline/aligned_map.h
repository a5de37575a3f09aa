// A point map demo -> object initialised from the shapes' principal axes and
// refined by ZoomOut: the bench's default map for imitation.
//
// Why (measured with `gift fmap` on button_boxes_demo -> button_boxes_01):
// the paper's fit from WKS descriptors alone cannot
// tell the symmetric copies of box-like objects apart, and on button boxes
// it returns maps whose mapped coordinates barely correlate with the true
// ones (corr(z) 0.2), which puts the transferred button RIF on the walls.
// Here the functional map is still what carries the functions, but its
// initial point map comes from the geometry:
//  1. principal frames of both meshes (centroid and axes of the
//     area-weighted vertex covariance, right-handed), per-axis scales
//     (standard deviations);
//  2. the four proper sign choices of the axes (det +1) map the demo onto
//     the object (anisotropic scaling per axis); each is scored by the
//     symmetric mean nearest-neighbour (chamfer) distance;
//  3. among candidates within tie_fraction of the best chamfer, the one
//     with the smallest rotation wins (both objects rest upright on a
//     table, so a near-tie between a shape and its upside-down copy is
//     decided by keeping up up);
//     With up_W given (default: +z_W), both frames are upright instead: z =
//     up_W, x and y the principal axes of the horizontal covariance, and
//     only the sign choices that keep z are candidates (2): both objects
//     rest on the table, so up maps to up. (The 3-D principal axes of a block
//     as high as it is wide are near-degenerate and came out tilted, which
//     carried the demo's bottom, the wiping EIF, onto a side face.)
//  4. with profile (off by default): the same sign choices once more, but the
//     long axis (largest extent) through the profile warp of
//     profile_warp.h, which follows the parts (a bottle's body to its body)
//     instead of the fraction of the extent; these candidates join the
//     chamfer choice of 3 (same rotation as their affine twin: the lower
//     chamfer of the two). Table I (session 9): D2 total MAE 0.049 ->
//     0.040, D3 0.034 -> 0.035, D1 and D4 unchanged; but D2 with the
//     camera (d2_draw, 5 trials) 4/20 against 11/20 without it (5 "EIF"
//     and 4 "off the region" failures the affine map did not have), D3
//     unchanged (oracle 4/8, camera 5/20): off until that is understood;
//  5. C0 = the functional map of that point map at k_init, ZoomOut to
//     k_final; the point map of the final C.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/fmap/zoomout.h"
#include "gift/mesh/triangle_mesh.h"
#include "gift/pipeline/profile_warp.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

struct AlignedMapOptions {
  int k_init = 20;            // size of the functional map of the initial point map
  ZoomOutOptions zoomout;     // k_final 200
  double tie_fraction = 0.15; // chamfer within this fraction of the best counts as a tie
  Eigen::Vector3d up_W{0.0, 0.0, 1.0};  // world up (both meshes in W); zero: plain principal frames, 4 candidates
  bool profile = false;                 // add the profile-warped candidates (step 4; D2 camera regressed with them)
  ProfileWarpOptions profile_warp;
};

struct AlignedMapResult {
  std::vector<int> dst_to_src;       // n_dst, matched SRC vertex
  std::vector<int> init_dst_to_src;  // n_dst, the chosen candidate's nearest SRC vertex (before ZoomOut)
  std::vector<double> chamfer_m;     // per candidate: the affine ones (4, or 2 upright), then as many warped
  std::vector<bool> warped;          // per candidate: follows the profile (step 4)
  int chosen = -1;
  double rotation_rad = 0.0;         // of the chosen candidate
};

// Meshes in any common frame (W); bases with >= zoomout.k_final eigenpairs.
// Throws InputError for mismatched bases.
AlignedMapResult aligned_point_map(const TriangleMesh& src, const LaplaceBasis& src_basis,
                                   const TriangleMesh& dst, const LaplaceBasis& dst_basis,
                                   const AlignedMapOptions& options = {});

}  // namespace gift
