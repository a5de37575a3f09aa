// Was the space behind an object ever seen? An object at the edge of the
// wrist camera's views (D1: blocks at the far edge of the placement area) is
// seen from the front and above only, and often not even the table behind
// it is inside a view: its far half is then neither measured nor refuted,
// and the mesh closes it tightly behind the seen points (a 62 mm block came
// out as an 11 mm sliver, a 45 mm one 34.5 mm deep). The mirror completion
// cannot help there (mirror_completion.h: no plane is refuted, or the
// object is too low to check one).
//
// The check: d = the mean horizontal direction from the cameras to the
// points (as the mirror's); if the cameras agree (|mean| >= min_view_agreement:
// seen from one side), every subsampled point p is moved just behind the
// farthest measured point along d, q = p + (back - d.p + behind) d for each
// probe distance, and q is asked whether some view saw beyond it
// (seen_empty). Points of a seen-through far side (a block whose top is
// seen to its far edge) give probes over the table behind that the views
// saw empty; when fewer than min_seen_fraction do, the far side is open:
// worth a look from beyond it (scan_scene's far-side look).
//
// Frames: W (the views' X_WC), metres.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gift/robot/depth_image.h"

namespace gift {

struct FarSideCheckOptions {
  double min_view_agreement = 0.4;   // as MirrorCompletionOptions: below, the views surround the object
  std::vector<double> probe_behind_m{0.01, 0.02};  // probe distances behind the farthest point (m)
  double free_space_margin_m = 0.004;  // a view must see this far beyond a probe (m)
  double min_seen_fraction = 0.1;      // of the probes seen empty, else open
  int subsample = 300;                 // points probed (at most, evenly through the order)
  int min_points = 30;                 // fewer: nothing is said (not open)
};

struct FarSideCheck {
  bool open = false;
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();  // horizontal unit, away from the cameras (zero: not checked)
  double seen_fraction = 0.0;  // of the probes, seen empty by some view
  std::string note;
};

// points_W, viewpoints_W: 3 x n (viewpoints: the mean camera position that
// saw each point); up_W: the table normal. Throws InputError on mismatched
// sizes, a zero up_W or bad options.
FarSideCheck check_far_side(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& viewpoints_W,
                            const Eigen::Vector3d& up_W, const std::vector<DepthImage>& views,
                            const FarSideCheckOptions& options = {});

}  // namespace gift
