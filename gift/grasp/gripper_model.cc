#include "gift/grasp/gripper_model.h"

#include <algorithm>
#include <cmath>

namespace gift {

std::vector<GripperBox> gripper_boxes(const GripperModel& g, double opening_m, double approach_m) {
  const double half = 0.5 * opening_m;
  // Flange at z_G = -tcp_offset; palm face at z_G = -tcp_offset + palm_z.
  const double z_flange = -g.tcp_offset_m;
  const double z_face = z_flange + g.palm_size_m.z();
  const double z_tip = z_face + g.finger_length_m;
  std::vector<GripperBox> boxes;
  GripperBox palm;
  palm.min_G = Eigen::Vector3d(-0.5 * g.palm_size_m.x(), -0.5 * g.palm_size_m.y(), z_flange);
  palm.max_G = Eigen::Vector3d(0.5 * g.palm_size_m.x(), 0.5 * g.palm_size_m.y(), z_face);
  boxes.push_back(palm);
  GripperBox camera;
  const Eigen::Vector3d c_G = g.camera_center_F + Eigen::Vector3d(0, 0, z_flange);
  camera.min_G = c_G - g.camera_half_size_m;
  camera.max_G = c_G + g.camera_half_size_m;
  boxes.push_back(camera);
  // Fingers: pad (inner face at ±half) and plate behind it, from the palm
  // face to the tip.
  const double t = g.pad_thickness_m + g.finger_thickness_m;
  for (int side : {1, -1}) {
    GripperBox f;
    const double y0 = side * half, y1 = side * (half + t);
    f.min_G = Eigen::Vector3d(-0.5 * g.pad_width_m, std::min(y0, y1), z_face);
    f.max_G = Eigen::Vector3d(0.5 * g.pad_width_m, std::max(y0, y1), z_tip);
    boxes.push_back(f);
  }
  for (GripperBox& b : boxes) b.min_G.z() -= std::max(0.0, approach_m);
  return boxes;
}

GripperBox closing_volume(const GripperModel& g, double opening_m) {
  GripperBox b;
  b.min_G = Eigen::Vector3d(-0.5 * g.pad_width_m, -0.5 * opening_m, -0.5 * g.pad_length_m);
  b.max_G = Eigen::Vector3d(0.5 * g.pad_width_m, 0.5 * opening_m, 0.5 * g.pad_length_m);
  return b;
}

double gripper_bounding_radius(const GripperModel& g, double opening_m, double approach_m) {
  double r = 0.0;
  for (const GripperBox& b : gripper_boxes(g, opening_m, approach_m))
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p((c & 1) ? b.max_G.x() : b.min_G.x(), (c & 2) ? b.max_G.y() : b.min_G.y(),
                              (c & 4) ? b.max_G.z() : b.min_G.z());
      r = std::max(r, p.norm());
    }
  return r;
}

}  // namespace gift
