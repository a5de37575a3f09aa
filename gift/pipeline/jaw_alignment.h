// The grasp's jaw axis turned onto the normals of two flat, parallel faces.
//
// The grasp planner accepts a jaw axis y_G anywhere inside the friction cones
// of its two contact points (a point-contact model), and it takes y_G along
// the contact normals it sampled: on blocks_03 (a two-layer sponge, a groove
// round its sides at 30 % of its height; contacts near the groove's flanks)
// every planner grasp had its jaw axis 3.8 deg (oracle) to 4.8-5.9 deg
// (camera) off the horizontal faces' normals. Flat pads closing on flat
// faces turn the object until its faces lie on the pads: the block rolled
// by the same angle about its long axis when lifted (seed 2: 4.8 deg), so
// the wipe pressed one long edge on the table and swept a strip 2 cm
// narrower than the block (84 %): the pose the task path was rebuilt for
// (the block flat in the jaws) was never reached. Aligned: seed 2 100 %
// (camera and oracle), and blocks_03 1002/2002/3002 pass too.
//
// align_jaw_with_faces turns X_WG about its TCP by the smallest rotation that
// takes y_G onto the faces' common normal
//   n = (n_left - n_right) / |.|  (sign: n . y_G > 0),
//   X'_WG = (p_G, R(y_G -> n) R_WG),
// where n_left, n_right are the mean outward normals of the two transferred
// finger regions (goal_pose.h: WeightedRegion::normal_W, averaged over the
// region, so that one bulging or noisy contact does not tilt it). Applied
// only when the two faces are parallel (n_left . -n_right >= cos
// parallel_max_deg: a box's opposite sides, not a wedge) and the turn is
// small (<= max_turn_deg: a planner's slack, not a different grasp); else
// X_WG is returned unchanged with `applied` false and the reason in `note`;
// and only on flat faces (normal_spread_deg <= flat_max_deg on both regions).
// The TCP, hence the contact pair's centre, stays where the planner put it.
#pragma once

#include <string>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct JawAlignOptions {
  // deg: the faces' normals antiparallel within this. Measured on the
  // transferred regions: camera-scanned blocks_03/04 5.3-6.2 deg (noise),
  // the tapered blocks_01 10.5 deg (its sides lean 5 deg each: pads cannot
  // lie on both).
  double parallel_max_deg = 8.0;
  double max_turn_deg = 10.0;     // deg: larger corrections are left to the planner's grasp
  // deg: both finger regions' normal spread (normal_spread_deg) at most this:
  // flat faces. Curved ones are left alone: pads on a thin cylinder do not
  // turn it onto them, and on D2's lying markers_05 the turned grasps lost
  // the arm's joint margin (oracle seed 5 failed: d2_draw --trials 1 4/4 ->
  // 3/4 with no bound). Measured: blocks 0-2 deg (oracle), 7.5-11 deg
  // (camera); D3's bottles_05 9.3 deg (a 60 mm body: kept in, ci unchanged);
  // D2's markers 34-36 deg.
  double flat_max_deg = 20.0;
};

struct JawAlignment {
  DualQuaternion X_WG;     // the turned grasp (the input when !applied)
  bool applied = false;
  double turn_deg = 0.0;   // angle between y_G and n (deg), also when not applied
  std::string note;        // why not applied, or empty
};

// n_left_W, n_right_W: the faces' outward normals (any length > 0);
// spread_deg: the larger of the two regions' normal spreads (deg, 0 = flat).
// Throws InputError when a normal is zero or not finite, the spread is
// negative or NaN, or an option is negative or not finite.
JawAlignment align_jaw_with_faces(const DualQuaternion& X_WG, const Eigen::Vector3d& n_left_W,
                                  const Eigen::Vector3d& n_right_W, double spread_deg = 0.0,
                                  const JawAlignOptions& options = {});

// How curved a region is: the f-weighted RMS angle (deg) between the unit
// vertex normals of the region (vertices with f >= delta) and their
// weighted mean; 0 on a flat face, ~w/(r sqrt 3) rad on a cylinder of radius
// r across a region of half-width w. 0 for an empty region. Throws
// InputError when f has the wrong size.
double normal_spread_deg(const TriangleMesh& mesh_W, const Eigen::VectorXd& f, double delta);

}  // namespace gift
