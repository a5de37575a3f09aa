// Perception: wrist depth views -> per-object meshes, clouds, poses, sizes.
//
// The paper's acquisition (NOTES.md, demonstration step 1): several scans
// stitched with the camera poses from forward kinematics, the table plane
// removed, the rest split with DBSCAN, each cluster meshed with screened
// Poisson. Pipeline of process_views (every step an option below):
//   1. each view's valid pixels -> p_W = X_WC p_C (depth_image.h), cropped
//      to the workspace box;
//   2. fusion: voxel filter (centroid per voxel; the voxel also keeps the
//      mean position of the cameras that saw it), statistical outlier
//      removal (PCL);
//   3. table: RANSAC plane (PCL) near the expected normal; points within
//      table_clearance_m above it and everything below are removed;
//   4. normals (PCL, PCA over k neighbours), each flipped towards the mean
//      camera position of its voxel (normals point out of the objects);
//   5. DBSCAN (eps, min points; nanoflann radius search); clusters that
//      split into several large parts at eps / 2 are split there (objects
//      touching each other are kept apart where a narrow gap allows);
//   6. per cluster: the unseen far side mirrored from the seen side
//      (mirror_completion.h, mirror_complete), or, for a low elongated
//      body of revolution lying on the table, its underside reflected about
//      the fitted axis (revolution_completion.h, revolution_complete: no
//      table points are then added under it); when neither the mirror nor
//      the views saw the space behind it, PerceivedObject::far_side_open_W
//      says so (far_side_check.h); otherwise points on the table plane under its footprint (its
//      whole shadow on the table by default, footprint_band_m) are
//      added (normal pointing down: the data never see the bottom; this
//      closes the surface the way the paper's Dirichlet boundary does, and
//      under the far side the arm cannot see from),
//      screened Poisson (PCL), repair (largest component, closed, outward),
//      trimming of the surface farther than trim_distance_m from every point
//      (holes refilled by CGAL fairing; when most of the surface is that far
//      -- a thin or half-seen object -- the convex hull of the points is used
//      instead, with a warning) and isotropic remeshing to target_vertices
//      (gift/mesh), so each
//      mesh is one watertight manifold component ready for a Laplace-
//      Beltrami basis; pose frame and size from the mesh (a surface that
//      misses a thin object is first redone one octree depth finer);
//   7. each object's cloud completed with the mesh vertices no view came
//      near (complete_cloud), for planners that sample the cloud.
// scan_scene adds a second look at objects cut by the image border, and a
// far-side look at objects whose far side and the table behind it no view saw.
// Nothing here knows MuJoCo: the same code runs on a real camera's frames.
//
// Frames: W world (z up, the table roughly horizontal), C a camera's optical
// frame (depth_image.h), O an object's pose frame (below). Units: metres.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gift/core/dual_quaternion.h"
#include "gift/mesh/triangle_mesh.h"
#include "gift/perception/far_side_check.h"
#include "gift/perception/mirror_completion.h"
#include "gift/perception/revolution_completion.h"
#include "gift/robot/depth_image.h"
#include "gift/robot/robot_interface.h"
#include "gift/robot/urdf_kinematics.h"

namespace gift {

// One perceived object.
struct PerceivedObject {
  std::string label;                 // "object_<i>" (perception) or the body name (oracle)
  TriangleMesh mesh_W;               // world frame, watertight, manifold, 1 component
  // 3 x n: the fused cloud of this object (no table points), then, with
  // PerceptionOptions::complete_cloud (default), the mesh vertices farther
  // than complete_min_distance_m from it: the surface the views never saw
  // (far side, bottom), as the mesh guesses it, so that a grasp planner
  // sampling the cloud finds the opposite faces (a block seen from the
  // robot's side has no measured far face: 0 antipodal pairs).
  Eigen::Matrix3Xd points_W;
  Eigen::Matrix3Xd normals_W;        // 3 x n, unit, pointing out of the object
  int measured_points = 0;           // the first measured_points columns are measured, the rest from the mesh
  // Pose frame O (gift/perception/object_frame.h): origin at the centroid of
  // the enclosed volume of mesh_W; z the table normal (up); x along the
  // longer side of the minimum-area rectangle around the footprint (the
  // principal horizontal axis of an elongated object); y = z x x.
  DualQuaternion X_WO;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // extents of mesh_W along X_WO's x, y, z
  // What is missing or doubtful about this object ("cut by the image border
  // in every view that sees it: its far side is a guess"). Empty when fine.
  std::vector<std::string> warnings;
  bool cut_by_border = false;        // touches the image border in every view that sees it
  int views_seeing = 0;              // views with >= 2 % of its points (and >= 10)
  int views_cut = 0;                 // ... of which its points touch the image border (>= 3 points)
  // The horizontal direction (unit, away from the cameras) in which no view
  // saw the free space behind the object: mirror completion refused a plane
  // that far back (MirrorCompletion::far_side_open), or the probes behind it
  // were not seen empty (far_side_check.h). Zero otherwise.
  Eigen::Vector3d far_side_open_W = Eigen::Vector3d::Zero();
  std::vector<std::string> notes;    // how the mesh was made (steps, sizes, seconds)
};

struct SceneScan {
  std::vector<PerceivedObject> objects;
  // Table plane n . p_W + d = 0 as (n_x, n_y, n_z, d), |n| = 1, n pointing up
  // (towards the cameras). (0, 0, 0, 0) when no plane was found.
  Eigen::Vector4d table_plane_W = Eigen::Vector4d::Zero();
  // What is missing: skipped views, dropped clusters, no plane, no objects.
  std::vector<std::string> warnings;
  int views_used = 0;     // views that contributed points
  double render_s = 0.0;  // wall time capturing the views (scan_scene: incl. moving to them)
  double process_s = 0.0; // wall time of process_views
  double process_cpu_s = 0.0;  // CPU time of process_views, all threads (load-independent-ish)
  // Wall time of each step of process_views ("fuse", "plane", "outliers",
  // "normals", "cluster", "mesh"), in order, for benchmarks; then the mesh
  // step's parts summed over the objects ("mesh.poisson_wait", "mesh.poisson",
  // "mesh.repair", "mesh.trim", "mesh.unfold", "mesh.remesh": seconds on the
  // meshing threads, so they add up to about threads x "mesh").
  std::vector<std::pair<std::string, double>> step_s;
  // The captured views (scan_scene with ScanOptions::keep_views only; else
  // empty): to re-run process_views on the same frames (benchmarks).
  std::vector<DepthImage> views;
};

struct PerceptionOptions {
  // 1. Depth -> cloud.
  double min_depth_m = 0.15;  // nearer pixels are ignored (the gripper's own fingers)
  double max_depth_m = 1.5;   // farther pixels are ignored
  int pixel_stride = 1;       // use every n-th row and column (1 = all pixels)
  // Workspace crop box in W (m): points outside are dropped. The default is
  // the bench's table area in front of the robot (scenes/README.md).
  Eigen::Vector3d workspace_min_W{0.15, -0.45, -0.05};
  Eigen::Vector3d workspace_max_W{0.95, 0.45, 0.40};
  // Pixels within this many px of the image border count as "on the
  // border" (an object whose points reach it in every view is cut).
  int border_margin_px = 3;

  // 2. Fusion.
  double voxel_m = 0.002;            // voxel edge; one point (the centroid) per voxel
  int outlier_neighbours = 16;       // statistical outlier removal: k
  double outlier_std_ratio = 2.5;    // drop mean k-NN distance > mean + ratio * std

  // 3. Table.
  Eigen::Vector3d table_normal_hint_W{0.0, 0.0, 1.0};  // expected plane normal
  double table_max_tilt_deg = 15.0;    // plane normal within this of the hint
  double plane_distance_m = 0.003;     // RANSAC inlier distance
  int plane_max_iterations = 300;
  double table_clearance_m = 0.004;    // points lower than this above the plane are table

  // 4. Normals.
  int normal_neighbours = 20;          // k of the PCA normal estimate

  // 5. Clustering (DBSCAN). A point with >= dbscan_min_points neighbours
  // (itself included) within dbscan_eps_m is a core point; clusters are the
  // connected core points plus their neighbours. eps 2.5 voxels joins a
  // surface sampled at the voxel pitch and stays below the ~1 cm gaps
  // between objects set close together.
  double dbscan_eps_m = 0.005;
  int dbscan_min_points = 6;
  int min_cluster_points = 150;        // smaller clusters are dropped (warning) ...
  // ... unless within this of a larger cluster's points: then they join the
  // nearest (thin parts of an object that fell apart; 0 = always dropped).
  double attach_small_within_m = 0.02;
  bool split_touching = true;          // re-run DBSCAN at eps / 2 on each cluster
  double split_min_fraction = 0.15;    // ... and split if >= 2 parts hold this fraction each

  // 6. Meshing.
  bool close_bottom = true;            // add table points under the footprint
  // Points lower than table_clearance_m + this above the table give the
  // footprint (its 2-D convex hull). 1 m = every point: the object's shadow
  // on the table. The far side of an object is never seen from the robot's
  // side (far-side views are out of the arm's reach: no camera roll has an
  // IK solution), but its top is, so the shadow closes the bottom under the
  // unseen side too and Poisson joins top and bottom there (clutter: chamfer
  // p95 8.0 -> 3.8 mm; a 12 mm band closed only the seen half). Overhangs
  // (a cup wider at its rim) get a bottom as wide as their shadow.
  double footprint_band_m = 1.0;
  // Before meshing: the side no view saw, mirrored from the seen side about
  // a vertical plane the views do not contradict (mirror_completion.h).
  // Objects at the edge of the arm's reach are seen from the front and
  // above only, and Poisson closed their far side tightly behind the
  // measured points (a D3 bottle 52 instead of 62 mm deep).
  bool mirror_complete = true;
  MirrorCompletionOptions mirror;
  // Objects too low for the mirror (a marker, pen or screwdriver lying on
  // the table): the underside reflected about the planes through the axis
  // of a body of revolution fitted to the seen round (revolution_completion.h);
  // when applied, the round is closed and no table points are added under it
  // (they flattened the bottom into a loaf as wide as the shadow).
  bool revolution_complete = true;
  RevolutionCompletionOptions revolution;
  // Whether the space behind each object was seen (far_side_check.h), when
  // the mirror did not already say it was not: sets
  // PerceivedObject::far_side_open_W (the mesh is not changed; scan_scene's
  // far-side look reads it). Covers objects too low for the mirror (a 30 mm
  // block: 27 mm of measured points).
  bool check_far_side = true;
  FarSideCheckOptions far_side;
  // Octree depth of the Poisson solve: cells of 1.1 x the object's largest
  // extent / 2^depth (~2.6 mm for a 15 cm bottle). 6 against 7: 40 % less
  // CPU (Poisson and remeshing a 4x smaller surface), the same chamfer on
  // the clutter scene (0.81 against 0.85 mm on the bottle).
  int poisson_depth = 6;
  int poisson_min_depth = 3;           // octree complete down to here (poisson_mesher.h)
  int poisson_max_depth = 8;           // finer retries of a surface far from the data (cluster_mesher.h)
  // Poisson input thinned to one point per voxel (0 = all; cluster_mesher.h).
  // 3 mm on clutter: process CPU 3.1 -> 2.2 s, but chamfer p95 3.2 -> 4.1 mm
  // (cans_01 4.3 -> 6.4 mm): off by default, quality first.
  double poisson_voxel_m = 0.0;
  double poisson_point_weight = 4.0;   // screening weight (0 = unscreened Poisson)
  double poisson_samples_per_node = 2.0;
  double trim_distance_m = 0.004;      // cut Poisson surface this far from the data, refill (0 = off)
  int target_vertices = 2200;          // remeshed vertex count (0 = keep the Poisson mesh)

  // 7. Cloud completion (PerceivedObject::points_W).
  bool complete_cloud = true;
  double complete_min_distance_m = 0.003;
  int threads = 2;                     // objects meshed in parallel
};

// Views around and above a look-at point, for the wrist camera.
// Views around and above a look-at point, for the wrist camera. Default:
// four views on the robot's side of the objects (azimuths 90, 135, 225,
// 270 deg) at 45 deg elevation: low enough that vertical walls are seen
// under less than the sensor's 60 deg grazing limit (depth_noise.h), and
// reachable by the iiwa at the bench's workspace centre (views from the far
// side need joint 6 past its limit, views straight from the robot's side
// (150..210 deg) joint 4) -- plus the start (home) view from above.
struct ViewPlanOptions {
  int views = 4;                        // number of views (>= 1)
  // Views spread evenly over an arc of azimuths (deg, about the look-at
  // point's vertical; 180 = the robot's side, -x of the centre), both ends
  // included; one view sits at the centre. arc 360 = a full circle (no end repeated).
  double azimuth_centre_deg = 180.0;
  double arc_deg = 180.0;
  // Explicit view azimuths (deg), used when not empty (then `views` and the
  // arc are ignored); elevations_deg optionally one per view (else elevation_deg).
  std::vector<double> azimuths_deg{90.0, 135.0, 225.0, 270.0};
  std::vector<double> elevations_deg;
  double radius_m = 0.40;               // camera distance from the look-at point
  double elevation_deg = 45.0;          // camera above the look-at point's horizontal plane
  Eigen::Vector3d look_at_W{0.55, 0.0, 0.04};  // m, the workspace centre
  bool include_start_view = true;       // also capture where the robot is when the scan starts
  double move_duration_s = 1.5;         // robot time per move between views
  double settle_s = 0.1;                // robot time to hold before each capture
  // A move that ends in kTimeout (did not settle) still gives a view when the
  // TCP is this close to the goal (the image carries its own measured X_WC).
  double accept_position_m = 0.005;
  double accept_rotation_deg = 2.0;
};

struct ScanOptions {
  ViewPlanOptions views;
  PerceptionOptions perception;
  bool return_to_start = true;          // move back to the start pose after the scan
  // Arm kinematics, chain base B -> TCP G (e.g. iiwa_link0 -> pg70_tcp; null
  // = off). When given, each view's roll about the optical axis (any roll
  // sees the same) is chosen by inverse kinematics inside the joint limits:
  // of the roll_steps rolls, the reachable one nearest the current joints
  // (max |dq|); the arm goes there by a joint-space move, and a view no roll
  // reaches is skipped with a warning before any motion. Without: the roll
  // whose TCP orientation is closest to the start, by a TCP screw motion
  // (far-side views then often fail on a wrist joint limit).
  std::shared_ptr<const UrdfKinematics> kinematics;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // the chain's base in W
  int roll_steps = 24;                  // rolls tried per view, 360 / roll_steps deg apart
  // Objects cut by the image border in at least half of the views that see
  // them, and in two or more (a wine bottle taller than the image at radius_m:
  // only the view from above sees all of it) are looked at again: the same azimuths and
  // elevations, aimed at the object's middle, from the distance at which its
  // bounding sphere (+ rescan_margin_m) fits the narrower field of view;
  // then all views are processed together (process_s counts both passes;
  // every object is meshed again, see remesh_looked_at_only). At most this
  // many objects (0 = off).
  int rescan_cut_objects = 2;
  // How the second look is decided. true: from the objects of the first
  // views, meshed (the box of an object: its cloud completed with the mesh,
  // PerceptionOptions::complete_cloud); those meshes are thrown away when
  // there is a second look. false: from the first views' clusters only
  // (steps 1-5 of process_views; the box: measured points plus the mirrored
  // far side), the first views meshed only when there is no second look.
  // Measured (session 7, camera trials): false cuts a trial's scan CPU by
  // ~2.7 s (process CPU 10.3 -> 7.6 s, D4 button_boxes_01 s4) but aims the
  // second look slightly elsewhere: in the 80-trial paper sweep 8 verdicts
  // changed (6 to failure, 2 to success; D4 19 -> 17 of 20), so the default
  // keeps the first views' meshes until that is understood.
  bool mesh_first_look = true;
  // With mesh_first_look, after far-side looks alone (below) only the
  // objects a far-side view was aimed at are meshed again from all the
  // views; the others keep their first-look object (cluster matched by its
  // box). Why: a far-side look for one object changed its neighbour's mesh
  // (D4 button_boxes_01 s2004: 148 x 104 mm scanned for a 90 x 90 mm box,
  // the button pressed 9.6 mm off centre), and meshing them again costs CPU
  // for nothing aimed at them. After a border-cut second look (views of the
  // whole arc from farther away, which see the neighbours too) every object
  // is meshed again: keeping the D3 distractors' first-look meshes there
  // lost 2 of 20 paper-seed trials (bottles_01 s2003, bottles_06 s6).
  // false: every object meshed again after any second look.
  bool remesh_looked_at_only = true;
  double rescan_margin_m = 0.02;
  // Objects whose far side no view saw, nor the table behind it
  // (PerceivedObject::far_side_open_W: at the edge of the views, a block's
  // far half was Poisson's guess, 34.5 instead of 45 mm deep) get a
  // far-side look: one view aimed at the object's middle from the first
  // reachable of these candidates, in order: azimuth offsets (deg, from the
  // open direction d: 0 = the camera beyond the far side, looking back) and
  // elevations, at far_look_radius_m (or farther, for the bounding sphere to
  // fit the field of view). A view from beyond sees the far face; the last,
  // from above, at least the table right behind it, so that the mirror
  // completion finds its plane. At most this many objects (0 = off); then
  // all views are processed together, as with the second look above (and
  // remesh_looked_at_only).
  int rescan_far_sides = 2;
  std::vector<double> far_look_azimuths_deg{0.0, -45.0, 45.0, 0.0, 0.0};
  std::vector<double> far_look_elevations_deg{45.0, 45.0, 45.0, 65.0, 89.0};
  double far_look_radius_m = 0.30;
  bool keep_views = false;              // return the captured images in SceneScan::views
};

// Camera poses X_WC of the planned views (optical frame: z towards the
// look-at point, x horizontal), in visiting order. Throws InputError on bad
// options.
std::vector<DualQuaternion> plan_views(const ViewPlanOptions& options);

// Runs the pipeline on depth images (any number, any camera, each with its
// intrinsics and X_WC). Throws InputError when the images are malformed
// (size not matching the intrinsics, non-finite pose, no images at all);
// an image with no valid pixel, a view of nothing or a scene without objects
// is not an error: the result then has no objects and says why in warnings.
// Objects whose mesh could not be made are left out, with a warning; no
// object with an empty or invalid mesh is ever returned.
SceneScan process_views(const std::vector<DepthImage>& views, const PerceptionOptions& options = {});

// Plans the views, moves the camera to each through the robot (gift/robot/
// move_to.h; the TCP goal is X_WC_goal * X_CG with X_CG measured from a
// first capture at the start pose), captures, and runs process_views.
// Views the robot cannot reach (any non-ok Status but a timeout close to
// the goal) are skipped with a warning, and the arm goes back to its start
// joint configuration (joint-space move) before the next view; failed
// captures are skipped too. Throws InputError on bad options only: a
// robot that gives no usable view yields a result without objects whose
// warnings say so.
SceneScan scan_scene(RobotInterface& robot, const ScanOptions& options = {});

}  // namespace gift
