// The side of an object no view saw, completed by mirroring what the views
// did see (Bohg et al., "Mind the gap - robotic grasping under incomplete
// observation", ICRA 2011, simplified): most household objects are
// symmetric about a vertical plane, and a wrist camera on a fixed arm sees
// an object at the edge of its reach from the front and above only. Without
// it the screened Poisson surface closes the far side tightly behind the
// measured points: a 62 mm bottle came out 52 mm deep with its axis 5-8 mm
// off, a 12 mm lying marker 8.5 mm wide, and grasp contacts, symmetry
// tests and maps all saw that.
//
// The plane: vertical (normal d along the table, d = the mean horizontal
// direction from the cameras to the object's points), at a signed offset s
// along d. Each candidate s (from the object's front to its farthest
// measured point plus its width, step_m apart) mirrors a subsample of the
// points, p' = p - 2 (d.p - s) d, and counts the mirrored points some view
// contradicts: the view saw farther than p' + free_space_margin_m along
// its ray at p''s pixel (the nearest depth of the 3 x 3 pixels, so that a
// silhouette's edge does not count), i.e. p' would lie in space seen empty.
// The chosen s is the farthest one with at most max_contradicted_fraction
// of the subsample more contradicted than the best plane (a plane too near puts mirrored points in front of the seen
// surface, one too far beyond the object over the seen table). Every point
// is mirrored about it; the mirrored points no view contradicts and farther
// than min_distance_m from every measured point are added, normals
// mirrored too.
//
// Frames: W (the views' X_WC), metres.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/robot/depth_image.h"

namespace gift {

struct MirrorCompletionOptions {
  // The cameras' horizontal directions to the points must agree at least
  // this much (|mean of unit directions|, 0..1): cameras all around an
  // object saw its far side already, and there is nothing to mirror.
  // Measured: 0.28 and 0.37 for clutter.xml's bottle and block (seen from
  // around, chamfer p95 ~2 mm), 0.47 for D3's bottles at the reach's edge
  // (far side 6-12 mm too flat).
  double min_view_agreement = 0.4;
  double step_m = 0.001;                     // spacing of the candidate plane offsets
  double free_space_margin_m = 0.004;        // a view must see this far beyond a mirrored point (m)
  double max_contradicted_fraction = 0.01;   // of the subsample, above the fewest of any plane, for a plane to be accepted
  int subsample = 600;                       // points mirrored per candidate plane (at most)
  double min_distance_m = 0.002;             // mirrored points nearer a measured point are not added (m)
  int min_points = 30;                       // fewer measured points: nothing is done
  // Points spanning less than this along up_W (a lying 12 mm marker):
  // nothing is done. Mirrored points a few mm above the table lie within
  // the free-space margin of the table behind them, so no view refutes a
  // plane too far back: on D2's markers it made them fat and their maps
  // useless (0 antipodal pairs among 500 region samples).
  double min_height_m = 0.03;
  // The mirrored points must move the object's far end back by at least
  // this much, else the views saw its whole depth and nothing is added
  // (measured gains: 10.8 mm on a D3 bottle at the reach's edge, 5.1 mm on
  // clutter's can; 2.5-2.7 mm on clutter's standing marker and box, where
  // adding them cost the marker its top; 0 on a box seen end-on).
  double min_depth_gain_m = 0.003;
  // ... and by at most this much: a larger gain means the plane was put far
  // behind an object whose far side the views could not refute (Table I's
  // single-object scans of button_boxes_04 and 06: their poses moved
  // > 50 mm), not a hidden far side. 20 mm was too tight: it lost D3's
  // camera success on bottles_05 (a 62 mm bottle seen from the front).
  double max_depth_gain_m = 0.04;
};

struct MirrorCompletion {
  Eigen::Matrix3Xd points_W;     // 3 x m, the added points (none when not applied)
  Eigen::Matrix3Xd normals_W;    // 3 x m, their mirrored normals
  bool applied = false;
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();  // the plane's normal (horizontal, away from the cameras)
  double offset_m = 0.0;         // the plane d . p = offset_m
  double depth_gain_m = 0.0;     // how far the farthest point along d moved back (m)
  // Not applied because the farthest plane the views do not refute lies
  // more than max_depth_gain_m back: no view saw the free space behind the
  // object (its far side and the table behind it lie outside every view or
  // in its shadow). A view from beyond d (scan_scene's far-side look) can.
  bool far_side_open = false;
  std::string note;              // what was done or why not
};

// points_W, normals_W, viewpoints_W: 3 x n (viewpoints: the mean camera
// position that saw each point); up_W: the table normal; views: the depth
// images the points came from. Throws InputError on mismatched sizes or a
// zero up_W; never fails otherwise (applied = false with a note).
MirrorCompletion mirror_completion(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                                   const Eigen::Matrix3Xd& viewpoints_W, const Eigen::Vector3d& up_W,
                                   const std::vector<DepthImage>& views,
                                   const MirrorCompletionOptions& options = {});

// The side the views saw the points from: d_W, the normalised sum of the
// horizontal (normal to up_W) unit directions from each point's viewpoint to
// the point, and agreement = |sum| / count in [0, 1] (1: every view from one
// side; near 0: the views surround the points). d_W is zero when no
// direction has a horizontal part. points_W, viewpoints_W: 3 x n; up_W
// non-zero (not checked here).
struct ViewDirection {
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();
  double agreement = 0.0;
};
ViewDirection mean_view_direction(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& viewpoints_W,
                                  const Eigen::Vector3d& up_W);

// True when some view saw farther than p_W + margin_m along its ray (the
// nearest depth of the 3 x 3 pixels around p_W's projection): p_W lies in
// space the views saw empty.
bool seen_empty(const Eigen::Vector3d& p_W, const std::vector<DepthImage>& views, double margin_m);

}  // namespace gift
