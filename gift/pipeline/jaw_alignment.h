// The grasp's jaw axis turned onto the normals of two flat, parallel faces.
//
// The grasp planner accepts a jaw axis y_G anywhere inside the friction cones
// of its two contact points (a point-contact model), and it takes y_G along
// the contact normals it sampled: on the pillowed sides of a block (the faces
// bulge, the contacts lie at different heights on the bulge) that left every
// planner grasp on blocks_03 with its jaw axis 3.8-5.9 deg off the horizontal
// faces' normals. Flat pads closing on flat faces turn the object until its
// faces lie on the pads: the block rolled by the same angle about its long
// axis when lifted (seed 2: 4.8 deg), so the wipe pressed one long edge on
// the table and swept a strip 2 cm narrower than the block (84 %), the pose
// the task path was rebuilt for (the block flat in the jaws) never reached.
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
// X_WG is returned unchanged with `applied` false and the reason in `note`.
// The TCP, hence the contact pair's centre, stays where the planner put it.
#pragma once

#include <string>

#include <Eigen/Core>

#include "gift/core/dual_quaternion.h"

namespace gift {

struct JawAlignOptions {
  double parallel_max_deg = 5.0;  // deg: the faces' normals antiparallel within this
  double max_turn_deg = 10.0;     // deg: larger corrections are left to the planner's grasp
};

struct JawAlignment {
  DualQuaternion X_WG;     // the turned grasp (the input when !applied)
  bool applied = false;
  double turn_deg = 0.0;   // angle between y_G and n (deg), also when not applied
  std::string note;        // why not applied, or empty
};

// n_left_W, n_right_W: the faces' outward normals (any length > 0). Throws
// InputError when a normal is zero or not finite, or an option is negative
// or not finite.
JawAlignment align_jaw_with_faces(const DualQuaternion& X_WG, const Eigen::Vector3d& n_left_W,
                                  const Eigen::Vector3d& n_right_W, const JawAlignOptions& options = {});

}  // namespace gift
