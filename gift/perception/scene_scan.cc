#include "gift/perception/scene_scan.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <cstdio>
#include <ctime>
#include <thread>

#include "gift/core/error.h"
#include "gift/perception/cloud_steps.h"
#include "gift/perception/cluster_mesher.h"
#include "gift/perception/dbscan.h"
#include "gift/perception/far_side_check.h"
#include "gift/perception/object_frame.h"
#include "gift/perception/point_tree.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/perception/view_fusion.h"
#include "gift/grasp/reachability.h"
#include "gift/robot/move_to.h"

namespace gift {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

Eigen::Matrix3Xd select(const Eigen::Matrix3Xd& m, const std::vector<int>& index) {
  Eigen::Matrix3Xd out(3, Eigen::Index(index.size()));
  for (size_t i = 0; i < index.size(); ++i) out.col(Eigen::Index(i)) = m.col(index[i]);
  return out;
}

template <class T>
std::vector<T> select(const std::vector<T>& v, const std::vector<int>& index) {
  std::vector<T> out;
  out.reserve(index.size());
  for (int i : index) out.push_back(v[size_t(i)]);
  return out;
}

void check_options(const PerceptionOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(std::string("perception option ") + name, "must be positive and finite");
  };
  positive(o.voxel_m, "voxel_m");
  positive(o.dbscan_eps_m, "dbscan_eps_m");
  positive(o.plane_distance_m, "plane_distance_m");
  if (o.table_clearance_m < 0) throw InputError("perception option table_clearance_m", "must be >= 0");
  if (o.dbscan_min_points < 1) throw InputError("perception option dbscan_min_points", "must be >= 1");
  if (o.min_cluster_points < 10) throw InputError("perception option min_cluster_points", "must be >= 10");
  if (!(o.attach_small_within_m >= 0) || !std::isfinite(o.attach_small_within_m))
    throw InputError("perception option attach_small_within_m", "must be >= 0 and finite (0 = drop small clusters)");
  if (o.target_vertices != 0 && o.target_vertices < 12)
    throw InputError("perception option target_vertices", "must be 0 (keep) or >= 12");
  if (o.poisson_depth < 4 || o.poisson_depth > 12)
    throw InputError("perception option poisson_depth", "must be in [4, 12]");
  if (o.poisson_max_depth > 12) throw InputError("perception option poisson_max_depth", "must be <= 12");
  if (o.poisson_min_depth < 1 || o.poisson_min_depth > o.poisson_depth)
    throw InputError("perception option poisson_min_depth", "must be in [1, poisson_depth]");
  if (!(o.poisson_voxel_m >= 0) || !std::isfinite(o.poisson_voxel_m))
    throw InputError("perception option poisson_voxel_m", "must be >= 0 and finite (0 = every point)");
  if (!(o.complete_min_distance_m > 0) || !std::isfinite(o.complete_min_distance_m))
    throw InputError("perception option complete_min_distance_m", "must be positive and finite");
  if (!(o.table_normal_hint_W.norm() > 0)) throw InputError("perception option table_normal_hint_W", "must be non-zero");
}

// One cluster: indices into the object cloud.
struct Cluster {
  std::vector<int> index;
};

// DBSCAN, then (optionally) each cluster split where it falls apart at a
// smaller eps into several large parts (two objects touching through a
// narrow bridge of points).
std::vector<Cluster> cluster_points(const Eigen::Matrix3Xd& points, const PerceptionOptions& o,
                                    std::vector<std::string>& warnings) {
  int count = 0;
  const std::vector<int> label = dbscan(points, {o.dbscan_eps_m, o.dbscan_min_points}, &count);
  std::vector<Cluster> clusters(static_cast<size_t>(count));
  for (size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0) clusters[size_t(label[i])].index.push_back(int(i));
  std::vector<Cluster> out;
  for (Cluster& c : clusters) {
    if (o.split_touching && int(c.index.size()) >= 2 * o.min_cluster_points) {
      const Eigen::Matrix3Xd sub = select(points, c.index);
      int parts = 0;
      const std::vector<int> sub_label =
          dbscan(sub, {0.6 * o.dbscan_eps_m, o.dbscan_min_points}, &parts);
      std::vector<std::vector<int>> groups(static_cast<size_t>(parts));
      for (size_t i = 0; i < sub_label.size(); ++i)
        if (sub_label[i] >= 0) groups[size_t(sub_label[i])].push_back(c.index[i]);
      std::vector<std::vector<int>> large;
      size_t in_large = 0;
      for (auto& g : groups) {
        if (double(g.size()) >= o.split_min_fraction * double(c.index.size())) {
          in_large += g.size();
          large.push_back(std::move(g));
        }
      }
      // Accept only a clean split: >= 2 large parts that hold nearly all points.
      if (large.size() >= 2 && double(in_large) >= 0.9 * double(c.index.size())) {
        warnings.push_back("a cluster of " + std::to_string(c.index.size()) + " points was split into " +
                           std::to_string(large.size()) + " touching objects");
        for (auto& g : large) out.push_back({std::move(g)});
        continue;
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::vector<DualQuaternion> plan_views(const ViewPlanOptions& o) {
  if (o.views < 1 || o.views > 63) throw InputError("--views " + std::to_string(o.views), "must be in [1, 63]");
  if (!(o.radius_m > 0.05) || !std::isfinite(o.radius_m))
    throw InputError("view radius", "must be > 0.05 m", "the camera needs distance to see");
  if (!(o.elevation_deg > 0) || !(o.elevation_deg <= 90))
    throw InputError("view elevation", "must be in (0, 90] deg");
  if (!o.look_at_W.allFinite()) throw InputError("view look-at point", "must be finite");
  if (!(o.arc_deg >= 0) || !(o.arc_deg <= 360)) throw InputError("view arc", "must be in [0, 360] deg");
  const int n = o.azimuths_deg.empty() ? o.views : int(o.azimuths_deg.size());
  if (!o.elevations_deg.empty() && int(o.elevations_deg.size()) != n) {
    throw InputError("view elevations", std::to_string(o.elevations_deg.size()) + " given for " +
                                            std::to_string(n) + " views", "give one per view or none");
  }
  for (double e : o.elevations_deg)
    if (!(e > 0) || !(e <= 90)) throw InputError("view elevation", "must be in (0, 90] deg");
  std::vector<DualQuaternion> out;
  for (int k = 0; k < n; ++k) {
    const double el = (o.elevations_deg.empty() ? o.elevation_deg : o.elevations_deg[size_t(k)]) * M_PI / 180.0;
    double az_deg = 0.0;
    if (!o.azimuths_deg.empty()) {
      az_deg = o.azimuths_deg[size_t(k)];
    } else if (n == 1) {
      az_deg = o.azimuth_centre_deg;
    } else if (o.arc_deg >= 360.0) {
      az_deg = o.azimuth_centre_deg + 360.0 * k / n;
    } else {
      az_deg = o.azimuth_centre_deg - 0.5 * o.arc_deg + o.arc_deg * k / (n - 1);
    }
    if (!std::isfinite(az_deg)) throw InputError("view azimuth", "must be finite");
    const double az = az_deg * M_PI / 180.0;
    const Eigen::Vector3d rho(std::cos(az), std::sin(az), 0.0);  // horizontal, centre -> camera
    const Eigen::Vector3d p = o.look_at_W + o.radius_m * (std::cos(el) * rho + std::sin(el) * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d z = (o.look_at_W - p).normalized();
    // Image down (y_C) in the vertical plane of the view, away from the
    // camera's side: at the home view (camera above, robot side) it is +x_W.
    Eigen::Vector3d y = -std::sin(el) * rho + std::cos(el) * Eigen::Vector3d::UnitZ();
    y = (y - y.dot(z) * z).normalized();
    const Eigen::Vector3d x = y.cross(z);
    Eigen::Matrix3d R;
    R << x, y, z;
    out.push_back(DualQuaternion::from_position_quaternion(p, Eigen::Quaterniond(R).normalized()));
  }
  return out;
}

namespace {

// process_views in two halves, so that scan_scene can decide its second look
// from the clusters before any object is meshed: steps 1-5 (cluster_views)
// and 6-7 (mesh_clusters). Together they are process_views.
struct ClusteredViews {
  SceneScan scan;        // warnings, table plane, views used, step times so far
  bool done = false;     // nothing to mesh (no points, no objects): `scan` is the result
  bool plane_found = false;
  Eigen::Matrix3Xd object_points, object_normals, object_viewpoints;  // 3 x n, above the table, inliers
  std::vector<std::uint64_t> seen, border;  // per point: bit v = seen in view v / on its border band
  std::vector<Cluster> kept;                // clusters of >= min_cluster_points
  Clock::time_point t0, t_step;             // start of process_views, of the current step
  std::clock_t c0 = 0;                      // CPU at the start
};

void finish_scan(ClusteredViews& c) {
  c.scan.process_s = seconds_since(c.t0);
  c.scan.process_cpu_s = double(std::clock() - c.c0) / CLOCKS_PER_SEC;
}

// Deterministic object order: by position, x then y (ties within 1e-9 m).
bool before_in_scan_order(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() < b.x() - 1e-9 || (std::abs(a.x() - b.x()) <= 1e-9 && a.y() < b.y());
}

// Cut by the image border in most of the views that see it: worth a second look.
bool mostly_cut(int views_cut, int views_seeing) { return views_cut >= 2 && 2 * views_cut >= views_seeing; }

// Image border: seen in a view = >= 2 % of the cluster's points (and >= 10);
// cut in that view = >= 3 of its points on the border band.
void count_views(const ClusteredViews& c, const Cluster& cluster, size_t views, int* seeing, int* cut) {
  *seeing = *cut = 0;
  for (size_t v = 0; v < views; ++v) {
    const std::uint64_t bit = std::uint64_t(1) << v;
    int n_seen = 0, n_border = 0;
    for (int k : cluster.index) {
      n_seen += (c.seen[size_t(k)] & bit) != 0;
      n_border += (c.border[size_t(k)] & bit) != 0;
    }
    if (n_seen >= std::max(10, int(0.02 * double(cluster.index.size())))) {
      ++*seeing;
      *cut += n_border >= 3;
    }
  }
}

ClusteredViews cluster_views(const std::vector<DepthImage>& views, const PerceptionOptions& o) {
  ClusteredViews out;
  out.t0 = Clock::now();
  out.c0 = std::clock();
  check_options(o);
  if (views.empty()) throw InputError("depth views", "none given", "capture at least one depth image");
  SceneScan& scan = out.scan;
  FusionOptions fo;
  fo.min_depth_m = o.min_depth_m;
  fo.max_depth_m = o.max_depth_m;
  fo.pixel_stride = o.pixel_stride;
  fo.workspace_min_W = o.workspace_min_W;
  fo.workspace_max_W = o.workspace_max_W;
  fo.border_margin_px = o.border_margin_px;
  fo.voxel_m = o.voxel_m;
  out.t_step = Clock::now();
  auto step = [&](const char* name) {
    scan.step_s.emplace_back(name, seconds_since(out.t_step));
    out.t_step = Clock::now();
  };
  const FusedCloud fused = fuse_views(views, fo);
  step("fuse");
  for (size_t v = 0; v < views.size(); ++v) {
    if (fused.valid_pixels[v] == 0) {
      scan.warnings.push_back("view " + std::to_string(v) + ": no valid depth (every pixel empty or out of range)");
    } else if (fused.kept_pixels[v] == 0) {
      scan.warnings.push_back("view " + std::to_string(v) + ": sees nothing inside the workspace box");
    } else {
      ++scan.views_used;
    }
  }
  auto finish = [&]() {
    out.done = true;
    return std::move(out);
  };
  if (fused.size() == 0) {
    scan.warnings.push_back("no points in the workspace: no table, no objects");
    return finish();
  }

  // Table: RANSAC on the whole cloud (robust to outliers by construction).
  const PlaneFit plane = fit_plane_ransac(fused.points_W, o.table_normal_hint_W, o.table_max_tilt_deg,
                                          o.plane_distance_m, o.plane_max_iterations);
  std::vector<int> above;
  out.plane_found = plane.found;
  if (plane.found) {
    scan.table_plane_W = plane.plane_W;
    for (Eigen::Index i = 0; i < fused.points_W.cols(); ++i)
      if (plane.plane_W.head<3>().dot(fused.points_W.col(i)) + plane.plane_W[3] > o.table_clearance_m)
        above.push_back(int(i));
  } else {
    scan.warnings.push_back("no table plane found in " + std::to_string(fused.points_W.cols()) +
                            " points: objects are not separated from a support and have no closed bottom");
    for (Eigen::Index i = 0; i < fused.points_W.cols(); ++i) above.push_back(int(i));
  }
  step("plane");
  // Fusion, continued: statistical outlier removal on what is above the table.
  const Eigen::Matrix3Xd above_points = select(fused.points_W, above);
  const std::vector<int> inliers = statistical_inliers(above_points, o.outlier_neighbours, o.outlier_std_ratio);
  std::vector<int> keep;
  keep.reserve(inliers.size());
  for (int i : inliers) keep.push_back(above[size_t(i)]);
  out.object_points = select(fused.points_W, keep);
  out.object_viewpoints = select(fused.viewpoints_W, keep);
  out.seen = select(fused.seen_by, keep);
  out.border = select(fused.on_border, keep);
  const Eigen::Matrix3Xd& object_points = out.object_points;
  step("outliers");
  if (int(object_points.cols()) < o.min_cluster_points) {
    scan.warnings.push_back("no objects: " + std::to_string(object_points.cols()) +
                            " points above the table (fewer than min_cluster_points = " +
                            std::to_string(o.min_cluster_points) + ")");
    return finish();
  }
  out.object_normals = estimate_normals(object_points, out.object_viewpoints, o.normal_neighbours, o.threads);
  step("normals");

  // Clustering.
  std::vector<Cluster> clusters = cluster_points(object_points, o, scan.warnings);
  std::vector<Cluster>& kept = out.kept;
  std::vector<Cluster> small;
  for (Cluster& c : clusters) (int(c.index.size()) < o.min_cluster_points ? small : kept).push_back(std::move(c));
  // Small clusters near a kept one are its thin parts fallen apart (a
  // precision screwdriver's 3.6 mm shaft lying on the table came in
  // fragments of 10-42 points 15-25 mm apart): joined to the nearest kept
  // cluster within attach_small_within_m, repeatedly (a chain of fragments).
  if (o.attach_small_within_m > 0) {
    const double d2_max = o.attach_small_within_m * o.attach_small_within_m;
    for (bool merged = true; merged && !small.empty();) {
      merged = false;
      for (size_t k = 0; k < small.size(); ++k) {
        double best = d2_max;
        int best_c = -1;
        for (size_t c = 0; c < kept.size(); ++c)
          for (const int i : small[k].index)
            for (const int j : kept[c].index) {
              const double d2 = (object_points.col(i) - object_points.col(j)).squaredNorm();
              if (d2 < best) best = d2, best_c = int(c);
            }
        if (best_c < 0) continue;
        std::vector<int>& into = kept[size_t(best_c)].index;
        into.insert(into.end(), small[k].index.begin(), small[k].index.end());
        std::sort(into.begin(), into.end());
        small.erase(small.begin() + long(k));
        merged = true;
        break;
      }
    }
  }
  for (const Cluster& c : small) {
    Eigen::Vector3d centre = select(object_points, c.index).rowwise().mean();
    scan.warnings.push_back("dropped a cluster of " + std::to_string(c.index.size()) +
                            fmt(" points at (%.3f, %.3f, %.3f) m: too small for an object", centre.x(),
                                centre.y(), centre.z()));
  }

  step("cluster");
  return out;
}

// reuse: empty, or per kept cluster the object it is given as instead of
// being meshed (nullptr: meshed), see ScanOptions::remesh_looked_at_only.
SceneScan mesh_clusters(ClusteredViews in, const std::vector<DepthImage>& views, const PerceptionOptions& o,
                        const std::vector<const PerceivedObject*>& reuse = {}) {
  if (in.done) {
    finish_scan(in);
    return std::move(in.scan);
  }
  SceneScan& scan = in.scan;
  const std::vector<Cluster>& kept = in.kept;
  const Eigen::Matrix3Xd &object_points = in.object_points, &object_normals = in.object_normals,
                        &object_viewpoints = in.object_viewpoints;
  const bool plane_found = in.plane_found;
  // Meshing, objects in parallel.
  ClusterMeshOptions mo;
  mo.close_bottom = o.close_bottom;
  mo.footprint_band_m = o.footprint_band_m;
  mo.table_clearance_m = o.table_clearance_m;
  mo.bottom_spacing_m = o.voxel_m;
  mo.poisson.depth = o.poisson_depth;
  mo.poisson.min_depth = o.poisson_min_depth;
  mo.poisson_max_depth = o.poisson_max_depth;
  mo.poisson_voxel_m = o.poisson_voxel_m;
  mo.poisson.point_weight = o.poisson_point_weight;
  mo.poisson.samples_per_node = o.poisson_samples_per_node;
  mo.target_vertices = o.target_vertices;
  mo.trim_distance_m = o.trim_distance_m;
  std::vector<ClusterMesh> meshes(kept.size());
  std::vector<std::string> mirror_notes(kept.size());
  std::vector<Eigen::Vector3d> far_side_open(kept.size(), Eigen::Vector3d::Zero());
  const Eigen::Vector3d up_W =
      plane_found ? Eigen::Vector3d(scan.table_plane_W.head<3>()) : o.table_normal_hint_W.normalized();
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t i = next++; i < kept.size(); i = next++) {
      if (!reuse.empty() && reuse[i]) continue;
      Eigen::Matrix3Xd P = select(object_points, kept[i].index), N = select(object_normals, kept[i].index);
      const auto append = [&P, &N](const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& nr) {
        const Eigen::Index n0 = P.cols();
        P.conservativeResize(3, n0 + p.cols());
        N.conservativeResize(3, n0 + p.cols());
        P.rightCols(p.cols()) = p;
        N.rightCols(p.cols()) = nr;
      };
      bool mirrored = false, revolved = false;
      if (o.mirror_complete) {
        const MirrorCompletion mc =
            mirror_completion(P, N, select(object_viewpoints, kept[i].index), up_W, views, o.mirror);
        mirror_notes[i] = mc.note;
        if (mc.applied) append(mc.points_W, mc.normals_W);
        mirrored = mc.applied;
        if (mc.far_side_open) far_side_open[i] = mc.d_W;
      }
      if (o.check_far_side && !mirrored && far_side_open[i].squaredNorm() == 0.0) {
        const FarSideCheck fc = check_far_side(select(object_points, kept[i].index),
                                               select(object_viewpoints, kept[i].index), up_W, views, o.far_side);
        mirror_notes[i] += (mirror_notes[i].empty() ? "" : "; ") + fc.note;
        if (fc.open) far_side_open[i] = fc.d_W;
      }
      if (o.revolution_complete && !mirrored && plane_found) {
        const RevolutionCompletion rc = revolution_completion(P, N, scan.table_plane_W, views, o.revolution);
        mirror_notes[i] += (mirror_notes[i].empty() ? "" : "; ") + rc.note;
        if (rc.applied) append(rc.points_W, rc.normals_W);
        revolved = rc.applied;
      }
      ClusterMeshOptions mo_i = mo;
      if (revolved) mo_i.close_bottom = false;  // the round is closed: no flat table bottom under it
      meshes[i] = mesh_cluster(P, N, scan.table_plane_W, mo_i);
    }
  };
  const int threads = std::max(1, std::min<int>(o.threads, int(kept.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  scan.step_s.emplace_back("mesh", seconds_since(in.t_step));
  {
    std::vector<std::pair<std::string, double>> parts;  // first-seen order
    for (const ClusterMesh& m : meshes)
      for (const auto& [name, sec] : m.stage_s) {
        auto it = std::find_if(parts.begin(), parts.end(), [&](const auto& p) { return p.first == "mesh." + name; });
        if (it == parts.end()) parts.emplace_back("mesh." + name, sec);
        else it->second += sec;
      }
    scan.step_s.insert(scan.step_s.end(), parts.begin(), parts.end());
  }

  const Eigen::Vector3d up = up_W;
  for (size_t i = 0; i < kept.size(); ++i) {
    const Cluster& c = kept[i];
    if (!reuse.empty() && reuse[i]) {
      PerceivedObject obj = *reuse[i];
      obj.notes.push_back("kept from the first look: no far-side view was aimed at it");
      scan.objects.push_back(std::move(obj));
      continue;
    }
    const Eigen::Vector3d centre = select(object_points, c.index).rowwise().mean();
    if (!meshes[i].ok()) {
      std::string why;
      for (const auto& n : meshes[i].notes) why += (why.empty() ? "" : "; ") + n;
      scan.warnings.push_back(fmt("object at (%.3f, %.3f, %.3f) m left out: ", centre.x(), centre.y(), centre.z()) +
                              why);
      continue;
    }
    PerceivedObject obj;
    obj.mesh_W = std::move(meshes[i].mesh);
    obj.notes = meshes[i].notes;
    if (!mirror_notes[i].empty()) obj.notes.push_back(mirror_notes[i]);
    obj.points_W = select(object_points, c.index);
    obj.normals_W = select(object_normals, c.index);
    obj.measured_points = int(obj.points_W.cols());
    if (o.complete_cloud) {
      // Mesh vertices away from every measured point: the unseen surface.
      const PointTree tree(obj.points_W);
      const Eigen::MatrixX3d vn = vertex_normals(obj.mesh_W);  // nV x 3
      std::vector<int> add, idx;
      std::vector<double> d2;
      for (int v = 0; v < obj.mesh_W.num_vertices(); ++v) {
        tree.nearest(obj.mesh_W.V.row(v).transpose(), 1, idx, d2);
        if (vn.row(v).squaredNorm() > 0.5 &&
            (d2.empty() || d2[0] > o.complete_min_distance_m * o.complete_min_distance_m))
          add.push_back(v);
      }
      const Eigen::Index n0 = obj.points_W.cols(), n = n0 + Eigen::Index(add.size());
      obj.points_W.conservativeResize(3, n);
      obj.normals_W.conservativeResize(3, n);
      for (size_t k = 0; k < add.size(); ++k) {
        obj.points_W.col(n0 + Eigen::Index(k)) = obj.mesh_W.V.row(add[k]).transpose();
        obj.normals_W.col(n0 + Eigen::Index(k)) = vn.row(add[k]).transpose().normalized();
      }
      obj.notes.push_back("cloud completed with " + std::to_string(add.size()) + " mesh vertices farther than " +
                          fmt("%.1f", 1000 * o.complete_min_distance_m) + " mm from the " + std::to_string(n0) +
                          " measured points");
    }
    const ObjectFrame frame = object_frame(obj.mesh_W, up);
    obj.X_WO = frame.X_WO;
    obj.size_m = frame.size_m;
    int views_seeing = 0, views_cut = 0;
    count_views(in, c, views.size(), &views_seeing, &views_cut);
    obj.views_seeing = views_seeing;
    obj.views_cut = views_cut;
    obj.far_side_open_W = far_side_open[i];
    if (views_seeing > 0 && views_cut == views_seeing) {
      obj.cut_by_border = true;
      obj.warnings.push_back("cut by the image border in every view that sees it (" +
                             std::to_string(views_seeing) + "): the part outside is Poisson's guess");
    }
    if (!plane_found) obj.warnings.push_back("no table plane: the bottom is not closed from data");
    if (meshes[i].used_convex_hull)
      obj.warnings.push_back("cloud too incomplete for Poisson (" + std::to_string(c.index.size()) +
                             " points): the mesh is their convex hull");
    scan.objects.push_back(std::move(obj));
  }
  // Deterministic order: by the pose origin, x then y.
  std::sort(scan.objects.begin(), scan.objects.end(), [](const PerceivedObject& a, const PerceivedObject& b) {
    return before_in_scan_order(a.X_WO.translation(), b.X_WO.translation());
  });
  for (size_t i = 0; i < scan.objects.size(); ++i) {
    scan.objects[i].label = "object_" + std::to_string(i);
    scan.objects[i].mesh_W.name = scan.objects[i].label;
    for (const std::string& w : scan.objects[i].warnings) scan.warnings.push_back(scan.objects[i].label + ": " + w);
  }
  if (scan.objects.empty()) scan.warnings.push_back("no objects detected");
  finish_scan(in);
  return std::move(in.scan);
}

// An object of the first look, as the second look sees it.
struct CutObject {
  Eigen::Vector3d lo, hi, mean;  // box and mean of its points, W
  Eigen::Vector3d open_W = Eigen::Vector3d::Zero();  // far_side_open_W (far-side looks only)
};

// ScanOptions::remesh_looked_at_only: per cluster of all the views, the
// first-look object it stays (nullptr: meshed again). A cluster whose mean
// lies in an aimed-at object's box (xy, grown by 10 mm) is meshed again; the
// others take the first-look object whose box (its completed cloud, xy,
// grown by 20 mm) holds the cluster's whole box, the nearest by mean when
// several, each object once. Two objects that merged in the new views, or
// one that fell apart, do not fit one box once: meshed again.
std::vector<const PerceivedObject*> first_look_reuse(const ClusteredViews& all, const SceneScan& first,
                                                     const std::vector<CutObject>& aimed_at) {
  std::vector<const PerceivedObject*> reuse(all.kept.size(), nullptr);
  if (all.done) return reuse;
  const auto inside_xy = [](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& p,
                            double grow_m) {
    return p.x() >= lo.x() - grow_m && p.x() <= hi.x() + grow_m && p.y() >= lo.y() - grow_m &&
           p.y() <= hi.y() + grow_m;
  };
  std::vector<bool> used(first.objects.size(), false);
  for (size_t i = 0; i < all.kept.size(); ++i) {
    const Eigen::Matrix3Xd P = select(all.object_points, all.kept[i].index);
    const Eigen::Vector3d lo = P.rowwise().minCoeff(), hi = P.rowwise().maxCoeff(), mean = P.rowwise().mean();
    if (std::any_of(aimed_at.begin(), aimed_at.end(),
                    [&](const CutObject& a) { return inside_xy(a.lo, a.hi, mean, 0.010); }))
      continue;
    int best = -1;
    double best_m = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < first.objects.size(); ++j) {
      const Eigen::Matrix3Xd& F = first.objects[j].points_W;
      if (used[j] || F.cols() == 0) continue;
      const Eigen::Vector3d flo = F.rowwise().minCoeff(), fhi = F.rowwise().maxCoeff();
      if (!inside_xy(flo, fhi, lo, 0.020) || !inside_xy(flo, fhi, hi, 0.020)) continue;
      const double d_m = (mean - first.objects[j].X_WO.translation()).head<2>().norm();
      if (d_m < best_m) best_m = d_m, best = int(j);
    }
    if (best >= 0) used[size_t(best)] = true, reuse[i] = &first.objects[size_t(best)];
  }
  return reuse;
}

}  // namespace

SceneScan process_views(const std::vector<DepthImage>& views, const PerceptionOptions& o) {
  return mesh_clusters(cluster_views(views, o), views, o);
}

SceneScan scan_scene(RobotInterface& robot, const ScanOptions& options) {
  check_options(options.perception);
  const std::vector<DualQuaternion> targets = plan_views(options.views);
  if (!(options.views.move_duration_s > 0)) throw InputError("view move duration", "must be positive");
  if (options.far_look_azimuths_deg.size() != options.far_look_elevations_deg.size())
    throw InputError("scan far-look candidates", std::to_string(options.far_look_azimuths_deg.size()) +
                                                     " azimuths for " +
                                                     std::to_string(options.far_look_elevations_deg.size()) +
                                                     " elevations", "give one elevation per azimuth");
  if (!(options.far_look_radius_m > 0.05) || !std::isfinite(options.far_look_radius_m))
    throw InputError("scan far_look_radius_m", "must be > 0.05 m and finite");
  const auto t0 = Clock::now();
  std::vector<std::string> warnings;
  std::vector<DepthImage> images;
  RobotState start;
  Status s = robot.read_state(start);
  SceneScan failed;
  if (!s.ok()) {
    failed.warnings.push_back("cannot read the robot state: " + s.message());
    return failed;
  }
  DepthImage first;
  s = robot.capture_depth(first);
  if (!s.ok()) {
    failed.warnings.push_back("cannot capture a depth image at the start pose: " + s.message());
    return failed;
  }
  // Camera mount in the TCP frame, measured: X_GC = X_WG^-1 X_WC.
  const DualQuaternion X_GC = (start.X_WG.conjugate() * first.X_WC).normalized();
  const DualQuaternion X_CG = X_GC.conjugate();
  if (options.views.include_start_view) images.push_back(first);
  if (options.kinematics && options.kinematics->dof() != int(start.joints.q.size()))
    throw InputError("scan kinematics", "has " + std::to_string(options.kinematics->dof()) + " joints, the robot " +
                                            std::to_string(start.joints.q.size()), "give the arm's chain to the TCP");
  if (options.roll_steps < 1) throw InputError("scan roll_steps", "must be >= 1");
  const Eigen::Isometry3d X_BW = options.X_WB.inverse();
  Eigen::VectorXd q_now = start.joints.q;  // joints at the last reached view (IK seed)
  // Moves to one target and captures: true with the image appended, else
  // false and why ("skipped: ..." or "capture failed: ...").
  auto reach_and_capture = [&](const DualQuaternion& target, std::string* why) -> bool {
    Status s_move;
    TrackingReport report;
    if (options.kinematics) {
      // Rolls by IK: the reachable one nearest the current joints.
      IkOptions ik;
      ik.random_seeds = 2;
      ik.position_tolerance_m = 0.002;
      ik.rotation_tolerance_rad = 0.01;
      double best_cost = 1e9;
      Eigen::VectorXd q_goal;
      for (int r = 0; r < options.roll_steps; ++r) {
        const DualQuaternion roll = DualQuaternion::from_rotation(Eigen::Quaterniond(
            Eigen::AngleAxisd(2.0 * M_PI * r / options.roll_steps, Eigen::Vector3d::UnitZ())));
        const Eigen::Isometry3d X_BG = X_BW * (target * roll * X_CG).normalized().isometry();
        const IkResult sol = solve_ik(*options.kinematics, X_BG, q_now, ik);
        if (!sol.success) continue;
        const double cost = (sol.q - q_now).cwiseAbs().maxCoeff();
        if (cost < best_cost) {
          best_cost = cost;
          q_goal = sol.q;
        }
      }
      if (q_goal.size() == 0) {
        *why = "skipped: no camera roll (of " + std::to_string(options.roll_steps) +
               ") is reachable inside the joint limits";
        return false;
      }
      // Joint-space move, slower for a long swing (<= 1 rad per move_duration_s).
      const double duration = options.views.move_duration_s * std::max(1.0, best_cost);
      RobotState now;
      s_move = robot.read_state(now);
      if (s_move.ok()) s_move = robot.follow_joint_trajectory({{0.0, now.joints.q}, {duration, q_goal}});
      if (!s_move.ok()) {
        *why = "skipped: " + s_move.message();
        return false;
      }
      q_now = q_goal;
    } else {
      // Any roll about the optical axis sees the same: take the one whose TCP
      // orientation is closest to the start (keeps the wrist joints mid-range).
      DualQuaternion X_WG_goal;
      double best_angle = 1e9;
      for (int r = 0; r < 36; ++r) {
        const DualQuaternion roll = DualQuaternion::from_rotation(
            Eigen::Quaterniond(Eigen::AngleAxisd(r * M_PI / 18.0, Eigen::Vector3d::UnitZ())));
        const DualQuaternion candidate = (target * roll * X_CG).normalized();
        const double angle = rotation_angle_between(candidate, start.X_WG);
        if (angle < best_angle) {
          best_angle = angle;
          X_WG_goal = candidate;
        }
      }
      s_move = move_to_pose(robot, X_WG_goal, options.views.move_duration_s, &report);
      const bool close_enough =
          s_move.code == StatusCode::kTimeout && report.final_position_error_m <= options.views.accept_position_m &&
          report.final_rotation_error_rad <= options.views.accept_rotation_deg * M_PI / 180.0;
      if (!s_move.ok() && !close_enough) {
        *why = "skipped: " + s_move.message();
        // Back to the start joints (a joint-space move cannot get stuck at a
        // task-space singularity or limit) before the next view.
        RobotState now;
        if (robot.read_state(now).ok() && now.joints.q.size() == start.joints.q.size()) {
          const Status back = robot.follow_joint_trajectory(
              {{0.0, now.joints.q}, {options.views.move_duration_s, start.joints.q}});
          if (!back.ok()) warnings.push_back("could not return to the start joints: " + back.message());
        }
        return false;
      }
    }
    if (options.views.settle_s > 0) robot.wait(options.views.settle_s);
    DepthImage image;
    s = robot.capture_depth(image);
    if (!s.ok()) {
      *why = "capture failed: " + s.message();
      return false;
    }
    images.push_back(std::move(image));
    return true;
  };
  // Each target in turn; skipped views say why (named "<what> k").
  auto visit = [&](const std::vector<DualQuaternion>& targets, const std::string& what) {
    for (size_t k = 0; k < targets.size(); ++k) {
      std::string why;
      if (!reach_and_capture(targets[k], &why)) warnings.push_back(what + " " + std::to_string(k) + " " + why);
    }
  };
  // One view per group: its first candidate reached and captured. Returns
  // the candidate's index per group (-1: none, and then a warning saying why
  // the last one failed).
  auto visit_first_reachable = [&](const std::vector<std::vector<DualQuaternion>>& groups, const std::string& what) {
    std::vector<int> reached(groups.size(), -1);
    for (size_t g = 0; g < groups.size(); ++g) {
      std::string why;
      for (size_t j = 0; j < groups[g].size() && reached[g] < 0; ++j)
        if (reach_and_capture(groups[g][j], &why)) reached[g] = int(j);
      if (reached[g] < 0)
        warnings.push_back(what + " " + std::to_string(g) + ": none of its " + std::to_string(groups[g].size()) +
                           " candidate views was captured (the last: " +
                           (why.rfind("skipped: ", 0) == 0 ? why.substr(9) : why) + ")");
    }
    return reached;
  };
  visit(targets, "view");
  if (options.return_to_start) {
    RobotState now;
    s = robot.read_state(now);
    if (s.ok() && now.joints.q.size() == start.joints.q.size())
      s = robot.follow_joint_trajectory({{0.0, now.joints.q}, {options.views.move_duration_s, start.joints.q}});
    if (!s.ok()) warnings.push_back("could not return to the start pose: " + s.message());
  }
  double render_s = seconds_since(t0);
  // Objects cut by the image border (a tall bottle): look again at each
  // from farther away, aimed at its middle, so all of it fits in the image
  // (its bounding sphere inside the narrower field of view), then process
  // every view together. Which objects and where they are: from the first
  // views' objects (mesh_first_look, their completed clouds), or from the
  // first views' clusters, measured points plus the mirrored far side
  // (mirror_completion.h), without meshing views that are meshed again
  // with the second look.
  const PerceptionOptions& po = options.perception;
  ClusteredViews look = cluster_views(images, po);
  std::vector<CutObject> cut_objects;  // in the objects' order (x, then y)
  std::vector<CutObject> open_objects; // far side unseen (PerceivedObject::far_side_open_W), same order
  SceneScan first_scan;
  const bool have_first = options.mesh_first_look;
  if (have_first) {
    first_scan = mesh_clusters(std::move(look), images, po);
    for (const PerceivedObject& o : first_scan.objects) {
      const CutObject box{o.points_W.rowwise().minCoeff(), o.points_W.rowwise().maxCoeff(), o.X_WO.translation(),
                          o.far_side_open_W};
      if (mostly_cut(o.views_cut, o.views_seeing)) cut_objects.push_back(box);
      if (o.far_side_open_W.squaredNorm() > 0.5) open_objects.push_back(box);
    }
  } else {
    const Eigen::Vector3d up_W = look.plane_found ? Eigen::Vector3d(look.scan.table_plane_W.head<3>())
                                                  : po.table_normal_hint_W.normalized();
    const bool find_open = (po.mirror_complete || po.check_far_side) && options.rescan_far_sides > 0;
    for (size_t i = 0; !look.done && i < look.kept.size(); ++i) {
      int seeing = 0, cut = 0;
      count_views(look, look.kept[i], images.size(), &seeing, &cut);
      const bool is_cut = mostly_cut(cut, seeing);
      if (!is_cut && !find_open) continue;
      Eigen::Matrix3Xd P = select(look.object_points, look.kept[i].index);
      Eigen::Vector3d open_W = Eigen::Vector3d::Zero();
      if (po.mirror_complete) {
        const MirrorCompletion mc = mirror_completion(P, select(look.object_normals, look.kept[i].index),
                                                      select(look.object_viewpoints, look.kept[i].index), up_W,
                                                      images, po.mirror);
        if (mc.applied) {
          const Eigen::Index n0 = P.cols();
          P.conservativeResize(3, n0 + mc.points_W.cols());
          P.rightCols(mc.points_W.cols()) = mc.points_W;
        }
        if (mc.far_side_open) open_W = mc.d_W;
      }
      if (po.check_far_side && open_W.squaredNorm() == 0.0 && options.rescan_far_sides > 0) {
        const FarSideCheck fc = check_far_side(select(look.object_points, look.kept[i].index),
                                               select(look.object_viewpoints, look.kept[i].index), up_W, images,
                                               po.far_side);
        if (fc.open) open_W = fc.d_W;
      }
      const CutObject box{P.rowwise().minCoeff(), P.rowwise().maxCoeff(), P.rowwise().mean(), open_W};
      if (is_cut) cut_objects.push_back(box);
      if (open_W.squaredNorm() > 0.5) open_objects.push_back(box);
    }
    const auto in_order = [](const CutObject& a, const CutObject& b) { return before_in_scan_order(a.mean, b.mean); };
    std::sort(cut_objects.begin(), cut_objects.end(), in_order);
    std::sort(open_objects.begin(), open_objects.end(), in_order);
  }
  const Eigen::Vector4d table_plane_W = have_first ? first_scan.table_plane_W : look.scan.table_plane_W;
  const CameraIntrinsics& intrinsics = first.intrinsics;
  const double half_fov =
      std::min(std::atan(0.5 * intrinsics.height / intrinsics.fy), std::atan(0.5 * intrinsics.width / intrinsics.fx));
  // Look-at point (the box's middle, from the table up) and the distance at
  // which its bounding sphere (+ rescan_margin_m) fits the narrower field of view.
  const auto aim = [&](const CutObject& o, double* table_z, double* fit_radius_m) {
    const Eigen::Vector3d lo = o.lo, hi = o.hi;
    *table_z = table_plane_W.head<3>().norm() > 0.5 ? -table_plane_W[3] : lo.z();
    const double sphere_m = 0.5 * (hi - Eigen::Vector3d(lo.x(), lo.y(), *table_z)).norm() + options.rescan_margin_m;
    *fit_radius_m = sphere_m / std::sin(half_fov);
    return Eigen::Vector3d(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.5 * (*table_z + hi.z()));
  };
  std::vector<DualQuaternion> more;
  std::string rescanned;
  int cut_seen = 0;
  for (const CutObject& o : cut_objects) {
    if (cut_seen >= options.rescan_cut_objects) continue;
    ++cut_seen;
    double table_z = 0.0, fit_radius_m = 0.0;
    ViewPlanOptions again = options.views;
    again.look_at_W = aim(o, &table_z, &fit_radius_m);
    again.radius_m = std::max(options.views.radius_m, fit_radius_m);
    const std::vector<DualQuaternion> t = plan_views(again);
    more.insert(more.end(), t.begin(), t.end());
    char buf[160];
    std::snprintf(buf, sizeof buf, "%sthe object at (%.3f, %.3f) m (%.0f mm tall; %zu views at %.2f m)",
                  rescanned.empty() ? "" : ", ", o.mean.x(), o.mean.y(), 1000 * (o.hi.z() - table_z), t.size(),
                  again.radius_m);
    rescanned += buf;
  }
  // Far-side looks: per object, the candidate views from beyond the open
  // side (azimuth of d plus the offsets) to above it.
  std::vector<std::vector<DualQuaternion>> far_looks;
  std::vector<CutObject> far_looked;
  for (const CutObject& o : open_objects) {
    if (int(far_looks.size()) >= options.rescan_far_sides || options.far_look_azimuths_deg.empty()) break;
    double table_z = 0.0, fit_radius_m = 0.0;
    ViewPlanOptions beyond = options.views;
    beyond.look_at_W = aim(o, &table_z, &fit_radius_m);
    beyond.radius_m = std::max(options.far_look_radius_m, fit_radius_m);
    beyond.azimuths_deg.clear();
    const double az_open_deg = std::atan2(o.open_W.y(), o.open_W.x()) * 180.0 / M_PI;
    for (const double offset_deg : options.far_look_azimuths_deg) beyond.azimuths_deg.push_back(az_open_deg + offset_deg);
    beyond.elevations_deg = options.far_look_elevations_deg;
    far_looks.push_back(plan_views(beyond));
    far_looked.push_back(o);
  }
  // The first views' objects, when there is no second look to mesh with them.
  const auto first_views_objects = [&]() {
    return have_first ? std::move(first_scan) : mesh_clusters(std::move(look), images, po);
  };
  SceneScan scan;
  if (more.empty() && far_looks.empty()) {
    scan = first_views_objects();
  } else {
    const double first_process_s = have_first ? first_scan.process_s : seconds_since(look.t0);
    const double first_cpu_s =
        have_first ? first_scan.process_cpu_s : double(std::clock() - look.c0) / CLOCKS_PER_SEC;
    const size_t before = images.size();
    const auto t1 = Clock::now();
    RobotState now;
    if (robot.read_state(now).ok()) q_now = now.joints.q;
    visit(more, "rescan view");
    const size_t cut_views = images.size() - before;
    const std::vector<int> reached = visit_first_reachable(far_looks, "far-side look");
    if (options.return_to_start) {
      RobotState at;
      s = robot.read_state(at);
      if (s.ok() && at.joints.q.size() == start.joints.q.size())
        s = robot.follow_joint_trajectory({{0.0, at.joints.q}, {options.views.move_duration_s, start.joints.q}});
      if (!s.ok()) warnings.push_back("could not return to the start pose: " + s.message());
    }
    render_s += seconds_since(t1);
    if (!more.empty())
      warnings.push_back("cut by the image border in most views, looked at again: " + rescanned + "; " +
                         std::to_string(cut_views) + " views captured");
    std::vector<CutObject> aimed_at;  // far-looked objects whose view was reached
    for (size_t g = 0; g < far_looked.size(); ++g) {
      const CutObject& o = far_looked[g];
      const int j = reached[g];
      if (j >= 0) aimed_at.push_back(o);
      char buf[240];
      if (j >= 0)
        std::snprintf(buf, sizeof buf,
                      "far side of the object at (%.3f, %.3f) m unseen, looked at from beyond it: candidate %d "
                      "(azimuth %+.0f deg from the open side, elevation %.0f deg)",
                      o.mean.x(), o.mean.y(), j, options.far_look_azimuths_deg[size_t(j)],
                      options.far_look_elevations_deg[size_t(j)]);
      else
        std::snprintf(buf, sizeof buf, "far side of the object at (%.3f, %.3f) m unseen: no far-side view reachable",
                      o.mean.x(), o.mean.y());
      warnings.push_back(buf);
    }
    if (images.size() > before) {
      if (have_first && options.remesh_looked_at_only && cut_views == 0) {
        ClusteredViews all = cluster_views(images, po);
        const std::vector<const PerceivedObject*> reuse = first_look_reuse(all, first_scan, aimed_at);
        scan = mesh_clusters(std::move(all), images, po, reuse);
      } else {
        scan = process_views(images, po);
      }
      scan.process_s += first_process_s;  // both passes are the pipeline's time
      scan.process_cpu_s += first_cpu_s;
    } else {
      scan = first_views_objects();  // no second view was reachable
    }
  }
  scan.render_s = render_s;
  scan.warnings.insert(scan.warnings.begin(), warnings.begin(), warnings.end());
  if (options.keep_views) scan.views = std::move(images);
  return scan;
}

}  // namespace gift
