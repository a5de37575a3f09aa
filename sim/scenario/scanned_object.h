// A category object as Table I sees it on the "scanned" meshes: the object
// alone on the bench table in a MuJoCo scene, scanned through the simulated
// wrist camera by the perception pipeline (gift::scan_scene, the code of
// `gift perceive`: the same default views, depth noise on, objects held
// still during the scan as `gift perceive` does), and the reconstructed mesh
// kept in the world frame W, with ground truth attached from the true
// surface:
//
//   X_WO   = the object's body pose read from MuJoCo after the scan (the
//            true pose, not the placement: a body that settled or slid is
//            scored where it really is);
//   for each reconstructed vertex v (p_W):
//     p_O  = X_WO^-1 p_W;
//     q_O  = the nearest point of the true (generated) surface to p_O
//            (exact point-triangle distance over the triangles around the
//            `surface_candidates` nearest true vertices);
//     canon(v) = barycentric interpolation at q_O of the canonical
//            coordinates of that triangle's corners; for a revolution
//            category phi is replaced by atan2(q_O.y, q_O.x) (exact on the
//            category's bodies of revolution, no wrap-around blending),
//            except on the axis (phi of the nearest corner).
// Ground-truth functions on the scanned mesh are then carry_function()
// from the (scanned or generated) demo, as on the clean meshes.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gift/mesh/triangle_mesh.h"
#include "gift/objects/generated_object.h"
#include "gift/perception/scene_scan.h"
#include "sim/backend/mujoco_robot.h"

namespace sim {

struct ScannedObjectOptions {
  // Where the object's bottom centre is placed (m, world; z = 0 is the table
  // top), turned yaw_rad about z: the bench's workspace centre.
  Eigen::Vector2d position_W{0.55, 0.0};
  double yaw_rad = 0.0;
  gift::ScanOptions scan;     // `gift perceive`'s defaults (4 views + start view, 2200 vertices)
  MujocoRobotOptions robot;   // 640 x 480 camera, depth noise on (seed robot.depth_noise.seed)
  // Directory with models/ and scenes/ (the scene is composed under
  // <source_dir>/scenes so its includes resolve); "" = this build's source tree.
  std::string source_dir;
  int surface_candidates = 8;  // true vertices whose incident triangles are searched
};

struct ScannedObject {
  bool ok = false;                 // a mesh was reconstructed near the placement
  std::vector<std::string> warnings;
  // mesh = the reconstructed mesh in W, canon from the true surface (above);
  // name = the true object's name, shape = "<shape> (scanned)".
  gift::GeneratedObject object;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // true pose after the scan
  double moved_m = 0.0;            // |p_WO after - p_WO placed| (the hold keeps it ~0)
  // Distances (m): reconstructed vertices -> true surface (bulges, noise),
  // and true vertices -> reconstructed surface (missing or flattened parts).
  double recon_to_true_mean_m = 0.0, recon_to_true_p95_m = 0.0;
  double true_to_recon_mean_m = 0.0, true_to_recon_p95_m = 0.0, true_to_recon_max_m = 0.0;
  double scan_s = 0.0;             // wall s: scene build, views, perception
  int views_used = 0;
};

// Scans `object` (a generated object with canonical coordinates) as above.
// Throws gift::InputError for bad options or an object without canonical
// coordinates; a failed scan returns ok = false with the reason in warnings.
ScannedObject scan_generated_object(const gift::GeneratedObject& object,
                                    const ScannedObjectOptions& options = {});

// Canonical coordinates on mesh_O (any mesh of the same physical object in
// the reference's object frame O) from the nearest point of the reference's
// true surface (see the top). distance_m (optional, nV of mesh_O): the
// distance of each vertex to that surface. Throws gift::InputError for an
// empty mesh or a reference without canonical coordinates.
Eigen::MatrixXd canonical_from_surface(const gift::GeneratedObject& reference, const Eigen::MatrixX3d& V_O,
                                       int candidates = 8, Eigen::VectorXd* distance_m = nullptr);

// Distance (m) of each point (n x 3) to the surface of mesh (exact
// point-triangle distance, triangles around the `candidates` nearest vertices).
Eigen::VectorXd distances_to_surface(const gift::TriangleMesh& mesh, const Eigen::MatrixX3d& points,
                                     int candidates = 8);

}  // namespace sim
