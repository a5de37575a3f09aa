// Synthetic demonstrations for the skill tests: a 4 x 6 x 10 cm box on the
// table (z = 0) at (0.5, 0, 0), grasped from above across y, lifted, put
// down 10 cm further along x, released; or pressed from above (touch).
#pragma once

#include <Eigen/Geometry>

#include "gift/mesh/mesh_generators.h"
#include "gift/skill/skill_builder.h"

namespace gift::testing {

inline SceneObjects box_scene(const Eigen::Vector3d& p_WO = Eigen::Vector3d(0.5, 0, 0)) {
  SceneObject o;
  o.label = "box";
  o.mesh_W = make_box(0.04, 0.06, 0.10, 4);
  o.mesh_W.V.rowwise() += (p_WO + Eigen::Vector3d(0, 0, 0.05)).transpose();
  o.points_W = o.mesh_W.V.transpose();
  o.normals_W = o.points_W;
  o.X_WO = DualQuaternion::from_translation(p_WO);
  SceneObject far = o;
  far.label = "far_box";
  far.mesh_W.V.rowwise() += Eigen::RowVector3d(0.0, 0.3, 0.0);
  SceneObjects s;
  s.objects = {o, far};
  return s;
}

// TCP pointing down (z_G = -z_W), jaws along y_W.
inline DualQuaternion down_pose(const Eigen::Vector3d& p) {
  return DualQuaternion::from_position_quaternion(p, Eigen::Quaterniond(0, 1, 0, 0));
}

// 100 Hz linear interpolation between key positions (s, m), with width and held flags.
struct Key {
  double t;
  Eigen::Vector3d p;
  double width;
  bool held;
};
inline DemoRecording record(const std::vector<Key>& keys) {
  DemoRecording r;
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    const Key& a = keys[k];
    const Key& b = keys[k + 1];
    const int steps = int(std::lround((b.t - a.t) * 100));
    for (int i = 0; i < steps; ++i) {
      const double u = double(i) / steps;
      r.poses.push_back({a.t + i * 0.01, down_pose(a.p + u * (b.p - a.p))});
      r.gripper_width_m.push_back(a.width + u * (b.width - a.width));
      r.object_held.push_back(char(a.held));
    }
  }
  const Key& z = keys.back();
  r.poses.push_back({z.t, down_pose(z.p)});
  r.gripper_width_m.push_back(z.width);
  r.object_held.push_back(char(z.held));
  return r;
}

// Grasp across y at mid-height (TCP z = 0.05), lift 5 cm, move 10 cm along
// x, put down, release, retreat.
inline DemoRecording grasp_demo() {
  const Eigen::Vector3d above(0.5, 0, 0.25), at(0.5, 0, 0.05), lift(0.5, 0, 0.10), over(0.6, 0, 0.10),
      down(0.6, 0, 0.05), up(0.6, 0, 0.25);
  DemoRecording r = record({{0.0, above, 0.07, false},
                            {1.0, at, 0.07, false},
                            {1.2, at, 0.06, false},
                            {1.5, at, 0.06, true},
                            {2.0, lift, 0.06, true},
                            {2.5, over, 0.06, true},
                            {3.0, down, 0.06, true},
                            {3.2, down, 0.06, true},
                            {3.3, down, 0.07, false},
                            {4.0, up, 0.07, false}});
  r.events = {{1.0, SkillGripperEvent::kClose}, {3.2, SkillGripperEvent::kOpen}};
  return r;
}

// The closed gripper's fingertips (TCP + 2 cm along z_G) press 5 mm into the top (z = 0.1).
inline DemoRecording touch_demo() {
  const Eigen::Vector3d above(0.5, 0.0, 0.25), press(0.5, 0.0, 0.1 + 0.02 - 0.005);
  return record({{0.0, above, 0.0, false}, {1.0, press, 0.0, false}, {1.5, press, 0.0, false}, {2.5, above, 0.0, false}});
}

inline SkillBuildOptions small_basis() {
  SkillBuildOptions o;
  o.basis_size = 12;
  return o;
}

}  // namespace gift::testing
