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
//   2. slices slice_m long along a; in each, a circle fitted to the points'
//      (t = e.p, h) (algebraic fit, then Gauss-Newton on the geometric
//      distances): accepted when the RMS residual <= max(max_rms_m,
//      max_rms_fraction x r), the points cover >= min_arc_deg of its round,
//      and its bottom h_c - r is not below the table by more than
//      table_tolerance_m (the table bounds a lying body);
//   3. the axis: straight lines t_c(a), h_c(a) fitted to the accepted
//      slices' centres (least squares weighted by the slice's points),
//      then refined with the slices' radii on all their points at once
//      (Gauss-Newton on the geometric residuals);
//      a body of revolution is symmetric about every plane through its
//      axis, so each measured point is reflected about the vertical and the
//      horizontal plane through the axis and through the axis itself
//      (v = (t - t_c, h - h_c) -> (-v_t, v_h), (v_t, -v_h), (-v_t, -v_h);
//      normals alike);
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
  double max_rms_m = 0.0006;       // circle fit RMS residual accepted (m) ...
  double max_rms_fraction = 0.08;  // ... or this fraction of its radius, whichever is larger
  double min_arc_deg = 120.0;      // of the round the slice's points must cover (the demo marker's: 140-160)
  double min_radius_m = 0.002;     // fitted radii outside [min, max] reject the slice (m)
  double max_radius_m = 0.03;
  double table_tolerance_m = 0.002;  // circle bottom allowed this far below the table (m)
  double min_accepted_fraction = 0.6;  // of the fitted slices' points, in accepted slices
  int min_accepted_slices = 3;
  double max_axis_residual_m = 0.002;  // accepted slice centres farther from the axis lines are dropped (m)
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
