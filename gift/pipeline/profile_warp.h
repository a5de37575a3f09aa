// A map of one elongated body onto another that follows their PARTS along
// the long axis instead of the fraction of the extent.
//
// Why: the affine init of aligned_map puts a function at the demo's
// fraction of each axis' extent; where two bodies split their length
// differently among their parts (a long body and a short neck against the
// reverse) that fraction lands on another part. The parts show in the
// cross-section profile (radius per slice): the body is wide, the shoulder
// falls, the neck is thin.
// Measured (session 9): on a generated pair with body/neck 150/95 mm against
// 200/45 mm the test body's middle comes from the demo's body middle within
// 8 mm (affine: 25 mm off, aligned_map_test). On the catalog's bottles the
// warp moves the init little (their parts take similar shares of the
// height; bottles_06, oracle seed 0: transferred RIF pads at z 33/35 mm,
// affine 29/34 mm, the ground-truth pads at z ~54-65 mm):
// the gap to the ground truth there is in the canonical s, not in the
// geometry (see the session-9 report of branch axis).
//  1. axis_profile: both meshes in a common frame (axes paired, signs
//     chosen), slices along the long axis; per slice the area-weighted
//     centre and RMS half-width along each other axis (empty slices are
//     interpolated);
//  2. profile_warp: the profiles (half-widths normalised by their maximum)
//     are aligned by dynamic time warping with a penalty on off-diagonal
//     steps; the warp is then refitted with weights = the profiles' slope
//     (where the profile changes the DTW match is reliable, on constant
//     stretches it is arbitrary) and a first-difference penalty, so
//     constant stretches map linearly between the features; its local
//     slope is bounded (max_stretch); monotone, ends pinned (first slice to
//     first slice, last to last);
//  3. map_along_profile: the long coordinate through the warp, the other
//     coordinates about the slice centre scaled by the LOCAL half-width
//     ratio (clamped to [1/3, 3] x the global ratio).
#pragma once

#include <Eigen/Core>

namespace gift {

struct AxisProfile {
  int axis = 0;           // frame axis along which the slices are cut
  double lo = 0, hi = 0;  // extent along it (m)
  Eigen::MatrixX3d centre;      // per slice: area-weighted mean of the coordinates (m)
  Eigen::MatrixX3d half_width;  // per slice: RMS deviation from the centre per axis (m; the axis' own column unused)
  int bins() const { return int(centre.rows()); }
};

struct ProfileWarpOptions {
  int bins = 48;                  // slices along the long axis
  double off_diagonal_cost = 0.03;  // DTW penalty per non-diagonal step (profile units: max half-width 1)
  double smoothness = 1e-3;       // weight of the first difference against the slope-weighted fit
  double max_stretch = 2.0;       // local slope of the warp within [1/max_stretch, max_stretch] x the identity's
};

// U: vertex coordinates in the common frame (n x 3), a: vertex areas (n).
// Throws InputError for empty or mismatched input, bins < 4, or a flat extent.
AxisProfile axis_profile(const Eigen::MatrixX3d& U, const Eigen::VectorXd& a, int axis, int bins);

// warp[i] = the (fractional) DST slice index matched to SRC slice i;
// monotone non-decreasing, warp[0] = 0, warp[bins-1] = bins-1.
// Both profiles need the same axis and bin count (InputError otherwise).
Eigen::VectorXd profile_warp(const AxisProfile& src, const AxisProfile& dst, const ProfileWarpOptions& o = {});

// SRC coordinates U_src (common frame) -> DST coordinates through the warp.
// global_ratio: per-axis fallback scale (DST / SRC standard deviation) that
// bounds the local half-width ratios.
Eigen::MatrixX3d map_along_profile(const Eigen::MatrixX3d& U_src, const AxisProfile& src, const AxisProfile& dst,
                                   const Eigen::VectorXd& warp, const Eigen::Vector3d& global_ratio);

}  // namespace gift
