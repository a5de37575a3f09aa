// Geometry of the Schunk PG70 in its TCP frame G, for grasp planning and
// collision checks (values from models/generate_models.py, models/README.md).
//
// Frame G: z_G = approach direction, the jaws move along ±y_G (left finger
// +y_G), x_G across the jaw faces; G sits midway between the pads at the
// pads' centre. The flange is at z_G = -tcp_offset_m. Each pad's inner face
// is at |y_G| = opening/2.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gift {

struct GripperModel {
  double max_opening_m = 0.07;        // pad distance fully open (2 x 35 mm stroke)
  double pad_width_m = 0.030;         // pad size along x_G
  double pad_thickness_m = 0.006;     // pad size along y_G
  double pad_length_m = 0.040;        // pad size along z_G
  double finger_thickness_m = 0.010;  // finger plate behind the pad, along y_G
  double finger_length_m = 0.10;      // fingers reach beyond the palm face (z_G): long custom jaws (models/README.md)
  Eigen::Vector3d palm_size_m{0.08, 0.10, 0.09};  // x, y, z (z along the approach)
  double tcp_offset_m = 0.17;         // flange -> G along z_G (palm 0.09 + fingers 0.10 - half a pad 0.02)
  // Wrist camera housing (box on the +x side of the palm), in the flange frame.
  Eigen::Vector3d camera_center_F{0.06, 0.0, 0.055};
  Eigen::Vector3d camera_half_size_m{0.02, 0.05, 0.035};
};

// An axis-aligned box in G.
struct GripperBox {
  Eigen::Vector3d min_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_G = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p_G) const {
    return (p_G.array() >= min_G.array()).all() && (p_G.array() <= max_G.array()).all();
  }
};

// The solid parts of the gripper in G with the jaws at `opening_m` (pad
// inner faces at ±opening/2): palm, camera housing, and each finger
// (plate + pad as one box), all extended by approach_m towards -z_G (the
// volume swept on a straight approach along +z_G). 4 boxes.
std::vector<GripperBox> gripper_boxes(const GripperModel& gripper, double opening_m,
                                      double approach_m = 0.0);

// The closing volume between the pads (|x| <= pad width/2, |y| < opening/2,
// |z| <= pad length/2): where the grasped object goes.
GripperBox closing_volume(const GripperModel& gripper, double opening_m);

// Radius of a sphere about G containing every box of gripper_boxes (m).
double gripper_bounding_radius(const GripperModel& gripper, double opening_m, double approach_m);

}  // namespace gift
