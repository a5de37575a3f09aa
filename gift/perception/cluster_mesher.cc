#include "gift/perception/cluster_mesher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_set>

#include <Eigen/Geometry>

#include "gift/core/convex_hull_2d.h"
#include "gift/core/error.h"
#include "gift/mesh/mesh_repair.h"
#include "gift/mesh/mesh_validation.h"
#include "gift/perception/point_tree.h"

namespace gift {
namespace {

bool inside_ccw(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  for (size_t i = 0; i < hull.size(); ++i)
    if (cross_2d(hull[i], hull[(i + 1) % hull.size()], q) < 0) return false;
  return true;
}

// How many of the first n_data columns of P (the data, not the added
// bottom) lie farther than distance_m from every vertex of mesh.
int points_far_from(const TriangleMesh& mesh, const Eigen::Matrix3Xd& P, Eigen::Index n_data, double distance_m) {
  const PointTree surface(mesh.V.transpose());
  std::vector<int> idx;
  std::vector<double> d2;
  int far = 0;
  for (Eigen::Index i = 0; i < n_data; ++i) {
    surface.nearest(P.col(i), 1, idx, d2);
    far += (d2.empty() || d2[0] > distance_m * distance_m) ? 1 : 0;
  }
  return far;
}

// Remeshing of a cluster's closed surface to target_vertices.
RemeshOptions cluster_remesh_options(int target_vertices) {
  RemeshOptions remesh;
  remesh.target_vertices = target_vertices;
  remesh.sharp_edge_deg = 0.0;  // Poisson surfaces are smooth: no feature lines
  remesh.max_attempts = 3;      // (each run costs ~0.2 s per object)
  return remesh;
}

}  // namespace

Eigen::Matrix3Xd footprint_points(const Eigen::Matrix3Xd& points_W, const Eigen::Vector4d& plane_W,
                                  double clearance_m, double band_m, double spacing_m) {
  const Eigen::Vector3d n = plane_W.head<3>();
  // In-plane basis e1, e2 (any, right-handed with n).
  const Eigen::Vector3d e1 = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
                                 .cross(n)
                                 .normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  const Eigen::Vector3d origin = -plane_W[3] * n;  // the plane point nearest the world origin
  std::vector<Eigen::Vector2d> low, all;
  for (Eigen::Index i = 0; i < points_W.cols(); ++i) {
    const Eigen::Vector3d p = points_W.col(i);
    const Eigen::Vector2d q((p - origin).dot(e1), (p - origin).dot(e2));
    all.push_back(q);
    if (n.dot(p) + plane_W[3] < clearance_m + band_m) low.push_back(q);
  }
  const std::vector<Eigen::Vector2d> hull = convex_hull_2d(low.size() >= 3 ? low : all);
  if (hull.size() < 3) return Eigen::Matrix3Xd(3, 0);
  Eigen::Vector2d lo = hull[0], hi = hull[0];
  for (const auto& h : hull) {
    lo = lo.cwiseMin(h);
    hi = hi.cwiseMax(h);
  }
  std::vector<Eigen::Vector3d> out;
  for (double a = lo.x() + 0.5 * spacing_m; a < hi.x(); a += spacing_m)
    for (double b = lo.y() + 0.5 * spacing_m; b < hi.y(); b += spacing_m)
      if (inside_ccw(hull, Eigen::Vector2d(a, b))) out.push_back(origin + a * e1 + b * e2);
  Eigen::Matrix3Xd m(3, Eigen::Index(out.size()));
  for (size_t i = 0; i < out.size(); ++i) m.col(Eigen::Index(i)) = out[i];
  return m;
}

ClusterMesh mesh_cluster(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                         const Eigen::Vector4d& plane_W, const ClusterMeshOptions& options) {
  ClusterMesh out;
  Eigen::Matrix3Xd P = points_W, N = normals_W;
  const bool have_plane = plane_W.head<3>().norm() > 0.5;
  if (options.close_bottom && have_plane) {
    const Eigen::Matrix3Xd bottom = footprint_points(points_W, plane_W, options.table_clearance_m,
                                                     options.footprint_band_m, options.bottom_spacing_m);
    out.bottom_points = int(bottom.cols());
    if (bottom.cols() > 0) {
      P.conservativeResize(3, points_W.cols() + bottom.cols());
      N.conservativeResize(3, points_W.cols() + bottom.cols());
      P.rightCols(bottom.cols()) = bottom;
      N.rightCols(bottom.cols()).colwise() = Eigen::Vector3d(-plane_W.head<3>());
    }
    out.notes.push_back("closed the bottom with " + std::to_string(bottom.cols()) +
                        " table-plane points under the footprint");
  } else if (options.close_bottom) {
    out.notes.push_back("no table plane: the bottom is Poisson's guess");
  }
  using Clock = std::chrono::steady_clock;
  auto t = Clock::now();
  auto took = [&t, &out](const char* stage) {
    const double s = std::chrono::duration<double>(Clock::now() - t).count();
    t = Clock::now();
    out.stage_s.emplace_back(stage, s);
    char buf[32];
    std::snprintf(buf, sizeof buf, " (%.3f s)", s);
    return std::string(buf);
  };
  try {
    // Thinned Poisson input (deterministic: first point per voxel).
    Eigen::Matrix3Xd P_in = P, N_in = N;
    if (options.poisson_voxel_m > 0) {
      std::unordered_set<std::uint64_t> taken;
      std::vector<Eigen::Index> keep;
      for (Eigen::Index i = 0; i < P.cols(); ++i) {
        const Eigen::Vector3d c = (P.col(i) / options.poisson_voxel_m).array().floor();
        // 21 bits per axis: unique within +-2^20 voxels (+-3 km at 3 mm).
        const std::uint64_t key = (std::uint64_t(std::int64_t(c.x()) & 0x1FFFFF) << 42) |
                                  (std::uint64_t(std::int64_t(c.y()) & 0x1FFFFF) << 21) |
                                  std::uint64_t(std::int64_t(c.z()) & 0x1FFFFF);
        if (taken.insert(key).second) keep.push_back(i);
      }
      P_in.resize(3, Eigen::Index(keep.size()));
      N_in.resize(3, Eigen::Index(keep.size()));
      for (size_t k = 0; k < keep.size(); ++k) {
        P_in.col(Eigen::Index(k)) = P.col(keep[k]);
        N_in.col(Eigen::Index(k)) = N.col(keep[k]);
      }
    }
    RepairOptions repair;
    repair.keep_largest_component = true;
    repair.fill_holes_max_edges = 200;
    const PointTree tree(P);
    TriangleMesh mesh;
    std::vector<char> far;
    int n_far = 0;
    int n_uncovered = 0;    // points farther than trim_distance_m from every surface vertex
    bool uncovered = false;
    // Poisson, repaired, and its vertices farther than trim_distance_m from
    // every point; a surface mostly that far (a thin object the octree does
    // not resolve) is redone one depth finer, up to poisson_max_depth.
    for (PoissonOptions po = options.poisson;; ++po.depth) {
      double wait_s = 0.0;
      TriangleMesh raw = poisson_surface(P_in, N_in, po, &wait_s);
      out.stage_s.emplace_back("poisson_wait", wait_s);
      if (raw.num_faces() == 0) {
        out.notes.push_back("failed: Poisson produced no surface");
        return out;
      }
      out.notes.push_back("Poisson (depth " + std::to_string(po.depth) + "): " + std::to_string(P_in.cols()) + " of " +
                          std::to_string(P.cols()) + " points -> " + std::to_string(raw.num_vertices()) + " vertices" +
                          took("poisson"));
      out.stage_s.back().second -= wait_s;  // the reconstruction itself
      RepairResult repaired = repair_mesh(raw, repair);
      mesh = std::move(repaired.mesh);
      out.notes.push_back("repaired" + took("repair"));
      if (!(options.trim_distance_m > 0)) break;
      far.assign(size_t(mesh.num_vertices()), 0);
      n_far = 0;
      std::vector<int> idx;
      std::vector<double> d2;
      for (int v = 0; v < mesh.num_vertices(); ++v) {
        tree.nearest(mesh.V.row(v).transpose(), 1, idx, d2);
        far[size_t(v)] = d2.empty() || d2[0] > options.trim_distance_m * options.trim_distance_m;
        n_far += far[size_t(v)];
      }
      // Data the surface does not come near (distance to its vertices).
      n_uncovered = options.uncovered_max_fraction < 1.0
                        ? points_far_from(mesh, P, points_W.cols(), options.trim_distance_m)
                        : 0;
      uncovered = n_uncovered > options.uncovered_max_fraction * double(points_W.cols());
      const bool rejected = n_far > 0 && n_far > options.trim_max_fraction * mesh.num_vertices();
      if (po.depth >= options.poisson_max_depth) break;
      if (uncovered) {
        out.notes.push_back(std::to_string(n_uncovered) + " of " + std::to_string(points_W.cols()) +
                            " points far from the surface: one depth finer");
        continue;
      }
      if (!rejected || n_far <= options.retry_far_fraction * mesh.num_vertices()) break;
      out.notes.push_back(std::to_string(n_far) + " of " + std::to_string(mesh.num_vertices()) +
                          " vertices far from the data: one depth finer");
    }
    if (options.trim_distance_m > 0) {
      // Only a modest cut is refilled (hole filling over most of a surface
      // gives meshes the remesher cannot handle); otherwise keep Poisson's.
      if (uncovered || (n_far > 0 && n_far > options.trim_max_fraction * mesh.num_vertices())) {
        // Poisson left the data behind (an open, incomplete cloud): the convex
        // hull of the points is the closed surface the data support.
        RepairResult hull = repair_mesh(convex_hull_surface(P), repair);
        mesh = std::move(hull.mesh);
        out.used_convex_hull = true;
        out.notes.push_back("Poisson surface rejected (" + std::to_string(n_far) + " of " +
                            std::to_string(tree.size() > 0 ? int(far.size()) : 0) +
                            " vertices far from the data, " + std::to_string(n_uncovered) + " of " +
                            std::to_string(points_W.cols()) +
                            " points far from it): convex hull of the points instead" + took("trim"));
      } else if (n_far > 0) {
        TriangleMesh trimmed;
        trimmed.name = mesh.name;
        trimmed.V = mesh.V;
        std::vector<Eigen::Vector3i> faces;
        for (int f = 0; f < mesh.num_faces(); ++f)
          if (!far[size_t(mesh.F(f, 0))] && !far[size_t(mesh.F(f, 1))] && !far[size_t(mesh.F(f, 2))])
            faces.push_back(mesh.F.row(f).transpose());
        trimmed.F.resize(Eigen::Index(faces.size()), 3);
        for (size_t f = 0; f < faces.size(); ++f) trimmed.F.row(Eigen::Index(f)) = faces[f].transpose();
        RepairOptions fill = repair;
        fill.fill_holes_max_edges = 100000;
        bool used = false;
        if (trimmed.num_faces() > 0) {
          try {
            RepairResult r = repair_mesh(trimmed, fill);
            const MeshReport rep = validate_mesh(r.mesh);
            if (rep.is_closed() && rep.is_valid_for_spectral()) {
              mesh = std::move(r.mesh);
              used = true;
            }
          } catch (const InputError&) {
          }
        }
        out.notes.push_back(std::string(used ? "trimmed " : "trimming failed, kept untrimmed: ") +
                            std::to_string(n_far) + " vertices farther than " +
                            std::to_string(int(std::lround(1000 * options.trim_distance_m))) +
                            " mm from the data" + took("trim"));
      }
    }
    if (options.target_vertices > 0) {
      // Poisson and hole filling can fold faces back onto their neighbours:
      // cut and refill them first; the result is kept only if it is one
      // closed manifold without self-intersections (else the folded mesh
      // is remeshed as it is, with a warning).
      if (const std::size_t crossing = count_self_intersections(mesh)) {
        RepairOptions unfold = repair;
        unfold.remove_self_intersections_rounds = 3;
        bool used = false;
        try {
          RepairResult r = repair_mesh(mesh, unfold);
          const MeshReport rep = validate_mesh(r.mesh);
          if (rep.is_closed() && rep.is_valid_for_spectral() && count_self_intersections(r.mesh) == 0) {
            mesh = std::move(r.mesh);
            used = true;
          }
        } catch (const InputError&) {
        }
        out.notes.push_back(std::string(used ? "" : "warning: ") + std::to_string(crossing) +
                            " pairs of self-intersecting faces: " +
                            (used ? "cut and refilled" : "cutting and refilling failed, kept them") + took("unfold"));
      }
      RemeshResult r = remesh_to_vertex_count(mesh, cluster_remesh_options(options.target_vertices));
      mesh = std::move(r.mesh);
      std::string how;
      for (const std::string& n : r.notes) how += (how.empty() ? "" : "; ") + n;
      out.notes.push_back("remesh: " + how + took("remesh"));
    }
    if (!out.used_convex_hull && options.uncovered_max_fraction < 1.0 && mesh.num_vertices() > 0) {
      // Trimming, refilling and unfolding can still cut a part of the object
      // away (a thin top): the data far from the final surface decide.
      const int lost = points_far_from(mesh, P, points_W.cols(), options.trim_distance_m);
      if (lost > options.uncovered_max_fraction * double(points_W.cols())) {
        RepairResult hull = repair_mesh(convex_hull_surface(P), repair);
        mesh = std::move(hull.mesh);
        out.used_convex_hull = true;
        if (options.target_vertices > 0)
          mesh = remesh_to_vertex_count(mesh, cluster_remesh_options(options.target_vertices)).mesh;
        out.notes.push_back("the surface left " + std::to_string(lost) + " of " + std::to_string(points_W.cols()) +
                            " points farther than " + std::to_string(int(std::lround(1000 * options.trim_distance_m))) +
                            " mm: convex hull of the points instead" + took("hull"));
      }
    }
    const MeshReport report = validate_mesh(mesh);
    if (!report.is_valid_for_spectral() || !report.is_closed()) {
      std::string why;
      for (const std::string& p : report.problems()) why += (why.empty() ? "" : ", ") + p;
      if (!report.is_closed()) why += (why.empty() ? "" : ", ") + std::to_string(report.boundary_loops) + " boundary loops";
      out.notes.push_back("failed: the mesh is not one watertight manifold component (" + why + ")");
      return out;
    }
    out.mesh = std::move(mesh);
  } catch (const std::exception& e) {
    out.notes.push_back(std::string("failed: ") + e.what());
    out.mesh = TriangleMesh();
  }
  return out;
}

}  // namespace gift
