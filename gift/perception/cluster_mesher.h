// One object's cloud -> one watertight manifold mesh (step 6 of
// scene_scan.h): bottom closure on the table plane, screened Poisson,
// repair, isotropic remeshing.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/perception/poisson_mesher.h"

namespace gift {

struct ClusterMeshOptions {
  bool close_bottom = true;
  double footprint_band_m = 1.0;    // points this low above the clearance give the footprint (scene_scan.h)
  double table_clearance_m = 0.004;
  double bottom_spacing_m = 0.002;  // grid pitch of the added bottom points
  PoissonOptions poisson;
  // Poisson's input is thinned to one point per voxel of this edge (the
  // first in cloud order, with its normal; 0 = every point). Poisson's cost
  // grows with the points (6500 -> 2000: 0.42 -> 0.09 s CPU); the trimming
  // still measures the surface against every point.
  double poisson_voxel_m = 0.0;
  // Trimming: Poisson faces with a corner farther than this from every input
  // point (bottom points included) are cut away, the holes filled (CGAL
  // fairing) and the result kept if it is closed; 0 = no trimming.
  double trim_distance_m = 0.004;
  double trim_max_fraction = 0.3;   // trim only if at most this fraction of vertices is cut
  // A Poisson surface with more than retry_far_fraction of its vertices far
  // from the data (Poisson missed the object: a lying 10 mm marker is 4
  // cells across at depth 6, and all 111 vertices of what came out were
  // far) is redone one octree depth finer, up to poisson_max_depth, before
  // the convex hull is taken instead (<= poisson.depth = no retry). A
  // surface only partly far (47 % on the half-seen standing marker of
  // clutter.xml: its unseen half) is not retried: finer depths gave the same.
  int poisson_max_depth = 8;
  double retry_far_fraction = 0.6;
  // The other way round: a surface that leaves more than
  // uncovered_max_fraction of the points farther than trim_distance_m from
  // its vertices lost part of the object (the top 30 mm of clutter's
  // standing 22 mm marker once its unseen half was mirrored in): it is
  // redone one depth finer up to poisson_max_depth, then replaced by the
  // convex hull of the points. 1 = no check.
  double uncovered_max_fraction = 0.02;
  int target_vertices = 2200;       // 0 = keep the repaired Poisson mesh
};

struct ClusterMesh {
  TriangleMesh mesh;                // empty when it failed
  std::vector<std::string> notes;   // what was done; failures start "failed:"
  int bottom_points = 0;            // points added under the footprint
  bool used_convex_hull = false;    // Poisson was rejected for the convex hull of the points
  // Wall seconds of each step, in order: "poisson_wait" (for the Poisson
  // lock: one reconstruction at a time), "poisson", "repair", "trim",
  // "unfold", "remesh" (the steps that ran).
  std::vector<std::pair<std::string, double>> stage_s;
  bool ok() const { return mesh.num_faces() > 0; }
};

// The footprint: the 2-D convex hull, in the plane, of the points lower
// than clearance + band above it (all points if fewer than 3 are that low),
// filled with a grid of points on the plane whose normals point down (-n).
// Returns 3 x m points.
Eigen::Matrix3Xd footprint_points(const Eigen::Matrix3Xd& points_W, const Eigen::Vector4d& plane_W,
                                  double clearance_m, double band_m, double spacing_m);

// points, normals: 3 x n (normals outward). plane_W: the table (n up);
// (0, 0, 0, 0) = none (no bottom closure). Never throws on bad geometry: a
// failure returns an empty mesh and says why in notes; the result is
// otherwise closed, manifold, one component (gift::validate_mesh checked).
ClusterMesh mesh_cluster(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                         const Eigen::Vector4d& plane_W, const ClusterMeshOptions& options);

}  // namespace gift
