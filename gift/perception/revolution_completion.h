// The unseen underside of a low, elongated body of revolution lying on the
// table (a marker, pen, screwdriver, a bottle on its side), completed from
// the round the views did see. Mirror completion (mirror_completion.h) is
// not applied to objects this low (nothing refutes a plane behind them), and
// without a completion Poisson closed a lying 12 mm marker with whatever
// joins the seen upper half to the table footprint: a flat-bottomed loaf
// ~5 mm wider than the marker, whose antipodal pairs sat low on the sides.
//
// Method (frames: W, metres; h = height above the table plane):
//   1. the cluster's principal horizontal axis a (PCA of the points
//      projected on the table), e = n x a across it (n the table normal);
//      elongated (length >= min_elongation x width) and low
//      (h_max <= max_height_m), else nothing is done;
//   2. slices slice_m long along a, a circle fitted to each slice's
//      (t = e.p, h) (algebraic fit, then Gauss-Newton on the geometric
//      distances) to start:
//   3. the joint fit: one straight axis t_c(s), h_c(s) and a radius per
//      slice, Gauss-Newton on all points' geometric residuals, with the
//      body resting on the table (the lowest slice's circle touches it);
//      slices it explains (RMS residual <= max(max_rms_m,
//      max_rms_fraction x r), >= min_arc_deg of the round seen) are kept
//      and the fit redone on them (at least min_accepted_fraction of the
//      points, else nothing is done). A body of revolution is symmetric
//      about every plane through its axis, so each measured point is
//      reflected about the vertical and the horizontal plane through the
//      axis and through the axis itself (v = (t - t_c, h - h_c) ->
//      (-v_t, v_h), (v_t, -v_h), (-v_t, -v_h); normals alike);
//   4. a reflected point is added when it is above the table (h >= 0), in
//      no space a view saw empty (seen_empty, free_space_margin_m), and
//      farther than min_distance_m from every measured point and every
//      point added before it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/robot/depth_image.h"

namespace gift {

struct RevolutionCompletionOptions {
  double max_height_m = 0.03;      // only objects whose highest point is at most this above the table
  double min_elongation = 3.0;     // length / width along / across the principal horizontal axis
  double slice_m = 0.01;           // slice length along the axis (m)
  int min_slice_points = 20;       // fewer points: the slice is not fitted
  double max_rms_m = 0.0008;       // a slice's RMS residual to the fitted body accepted (m) ...
  double max_rms_fraction = 0.12;  // ... or this fraction of its radius, whichever is larger (noise ~0.5 mm, flutes)
  double min_arc_deg = 90.0;       // of the round the slice's points must cover about the fitted axis (the top only on a fluted 15 mm handle)
  double min_radius_m = 0.002;     // fitted radii outside [min, max] reject the slice (m)
  double max_radius_m = 0.03;
  double min_accepted_fraction = 0.45;  // of the fitted slices' points, in accepted slices (a rescanned 22 mm highlighter: 0.49)
  int min_accepted_slices = 3;
  double free_space_margin_m = 0.004;  // as mirror_completion.h (m)
  double min_distance_m = 0.002;       // added points nearer a measured or added point are dropped (m)
};

struct RevolutionCompletion {
  Eigen::Matrix3Xd points_W;   // 3 x m, the added points (none when not applied)
  Eigen::Matrix3Xd normals_W;  // 3 x m, their reflected normals
  bool applied = false;
  Eigen::Vector3d axis_point_W = Eigen::Vector3d::Zero();  // a point of the fitted axis (the slices' mid-length)
  Eigen::Vector3d axis_dir_W = Eigen::Vector3d::Zero();    // unit, horizontal principal direction a
  double radius_m = 0.0;       // median of the accepted slices' radii
  int slices_fitted = 0, slices_accepted = 0;
  std::string note;            // what was done or why not
};

// points_W, normals_W: 3 x n (normals outward); plane_W: the table
// (n_x, n_y, n_z, d), n up, |n| = 1; views: the depth images the points came
// from (empty = no free-space test). Throws InputError on mismatched sizes
// or a plane with a zero normal; never fails otherwise (applied = false and
// a note).
RevolutionCompletion revolution_completion(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                                           const Eigen::Vector4d& plane_W, const std::vector<DepthImage>& views,
                                           const RevolutionCompletionOptions& options = {});

// Circle through 2-D points (2 x n, n >= 3) in the least-squares sense of the
// geometric distance: centre, radius, RMS residual (m). Returns false when
// the points are degenerate (collinear, too few).
bool fit_circle_2d(const Eigen::Matrix2Xd& points, Eigen::Vector2d* centre, double* radius, double* rms);

}  // namespace gift
