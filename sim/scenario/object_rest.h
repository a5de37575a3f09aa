// Physical facts of generated objects the scenario layer needs: how an object
// rests on the table, and the button of a button box.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gift/objects/generated_object.h"
#include "sim/scenario/scenario_spec.h"

namespace sim {

struct ObjectRest {
  Eigen::Quaterniond q_rest = Eigen::Quaterniond::Identity();  // orientation at rest, yaw 0
  double z_rest_m = 0.0;  // height of O's origin: the lowest vertex touches z = 0
};

// Upright: identity, z = -min z. Lying (bodies of revolution): the axis
// (z_O) along +x_W tilted in the x-z plane, R = R_y(theta), theta =
// atan2(1, m) with m the slope r'(z) of the edge of the upper convex hull of
// the profile (z_O, |xy|) under the centre of mass (the two rings the body
// lies on), the +x_O side down. Throws gift::InputError for lying with a
// box category.
ObjectRest rest_pose_of(const gift::GeneratedObject& object, RestPose rest);

// Centre of mass of the solid enclosed by the mesh (uniform density), O frame.
Eigen::Vector3d solid_centroid(const gift::GeneratedObject& object);

// The button of a button box, from the mesh and its canonical coordinates
// (box_mesher.h: flat button top over canonical radius <= 0.3 of the top
// face, blended wall to 0.5).
struct ButtonGeometry {
  double top_z_O = 0.0;       // m, highest point of the button top
  double top_face_z_O = 0.0;  // m, the box's flat top face around the button
  double radius_m = 0.0;      // m, radius of the button's flat top
  std::vector<Eigen::Vector3d> hull_vertices_O;  // the mesh without the button and its wall
};
// Throws gift::InputError if the object is not a button box.
ButtonGeometry button_geometry(const gift::GeneratedObject& object);

}  // namespace sim
