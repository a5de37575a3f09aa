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

// Collision proxies of a body of revolution lying on the table: a chain of
// capsules along z_O inscribed in the convex hull of its profile. MuJoCo
// 2.2.2 collides a mesh as its convex hull with one contact point per geom
// pair (libccd MPR), so a lying marker rocked between its two resting rings
// (one table contact at a time: 4-17 mm/s, 0.2 rad/s, never at rest) and,
// squeezed by the pads, got contact normals up to 90 deg off the jaw axis
// and was pushed out of the jaws. Capsule-box contacts are analytic (up to
// two points each). Sphere k is centred on the axis at a_k (spacing_m apart),
// its radius rho_k the distance from (a_k, 0) to the profile (upper convex
// hull of (z_O, |xy|), closed down to the axis at both ends); capsule k
// joins spheres k and k+1 with radius min(rho_k, rho_k+1). The profile is
// that of the vertices: the mesh's flat facets between them lie up to
// r (1 - cos(pi / segments)) inside it (below 0.1 mm on the smooth markers, 0.41 mm between the flutes of markers_05). The first and
// last sphere are centred where the side is as far as the end face, so they
// reach the end faces (a pointed end: dropped when thinner than
// min_radius_m); they come last, as proxies with from == to (spheres).
// Capsules thinner than min_radius_m are dropped. O frame, m.
struct CapsuleProxy {
  Eigen::Vector3d from_O = Eigen::Vector3d::Zero(), to_O = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};
// Throws gift::InputError when the object is not a body of revolution.
std::vector<CapsuleProxy> revolution_capsules(const gift::GeneratedObject& object, double spacing_m = 0.004,
                                              double min_radius_m = 0.0005);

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
