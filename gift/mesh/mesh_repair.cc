// The only file that includes CGAL: repair and remeshing.
#include "gift/mesh/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/helpers.h>
#include <boost/property_map/function_property_map.hpp>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"

namespace gift {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

std::string what(const TriangleMesh& m) { return "mesh '" + (m.name.empty() ? std::string("<unnamed>") : m.name) + "'"; }

std::string count(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Cluster vertices within tol (grid of cell tol, 27 neighbours) onto the
// first vertex of each cluster; returns the representative of every vertex.
// Non-finite points stay alone (their faces are already dropped). Cells
// are counted from the box corner lo, so they stay small integers.
std::vector<std::size_t> merge_close(const std::vector<Point>& pts, const std::vector<char>& finite,
                                     double tol, const Point& lo, std::size_t* merged) {
  std::vector<std::size_t> rep(pts.size());
  *merged = 0;
  struct Hash {
    size_t operator()(const std::array<long long, 3>& k) const {
      return size_t((unsigned long long)k[0] * 73856093ULL ^ (unsigned long long)k[1] * 19349663ULL ^
                    (unsigned long long)k[2] * 83492791ULL);
    }
  };
  if (tol <= 0) {
    std::map<std::array<double, 3>, std::size_t> seen;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      rep[i] = i;
      if (!finite[i]) continue;
      auto [it, fresh] = seen.emplace(std::array<double, 3>{pts[i].x(), pts[i].y(), pts[i].z()}, i);
      rep[i] = it->second;
      *merged += !fresh;
    }
    return rep;
  }
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, Hash> grid;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    rep[i] = i;
    if (!finite[i]) continue;
    const std::array<long long, 3> c = {(long long)std::floor((pts[i].x() - lo.x()) / tol),
                                        (long long)std::floor((pts[i].y() - lo.y()) / tol),
                                        (long long)std::floor((pts[i].z() - lo.z()) / tol)};
    for (long long dx = -1; dx <= 1 && rep[i] == i; ++dx)
      for (long long dy = -1; dy <= 1 && rep[i] == i; ++dy)
        for (long long dz = -1; dz <= 1 && rep[i] == i; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second)
            if (CGAL::squared_distance(pts[i], pts[j]) <= tol * tol) {
              rep[i] = j;
              break;
            }
        }
    if (rep[i] == i) grid[c].push_back(i);
    else ++*merged;
  }
  return rep;
}

TriangleMesh to_triangle_mesh(Mesh& sm, const std::string& name) {
  sm.collect_garbage();
  TriangleMesh out;
  out.name = name;
  out.V.resize(Eigen::Index(sm.number_of_vertices()), 3);
  for (Mesh::Vertex_index v : sm.vertices()) {
    const Point& p = sm.point(v);
    out.V.row(Eigen::Index(std::size_t(v))) << p.x(), p.y(), p.z();
  }
  out.F.resize(Eigen::Index(sm.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (Mesh::Face_index f : sm.faces()) {
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) out.F(row, k) = int(std::size_t(v));
      ++k;
    }
    if (k != 3) throw std::runtime_error("mesh repair produced a non-triangle face");
    ++row;
  }
  return out;
}

// Builds a halfedge mesh from a TriangleMesh that must already be a
// consistently orientable manifold (throws InputError naming it otherwise).
Mesh to_surface_mesh(const TriangleMesh& m) {
  std::vector<Point> pts;
  pts.reserve(std::size_t(m.num_vertices()));
  for (int v = 0; v < m.num_vertices(); ++v) pts.emplace_back(m.V(v, 0), m.V(v, 1), m.V(v, 2));
  std::vector<Polygon> polys;
  polys.reserve(std::size_t(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f)
    polys.push_back({std::size_t(m.F(f, 0)), std::size_t(m.F(f, 1)), std::size_t(m.F(f, 2))});
  PMP::remove_isolated_points_in_polygon_soup(pts, polys);  // unreferenced vertices
  if (!PMP::is_polygon_soup_a_polygon_mesh(polys))
    throw InputError(what(m), "is not an oriented manifold triangle mesh",
                     "run `gift mesh repair` on it first");
  Mesh sm;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
  return sm;
}

// One isotropic remeshing run at edge length L. Edges with a dihedral angle
// above sharp_deg are constrained (kept as feature lines, still split and
// collapsed along themselves); corners are pinned: border vertices where the
// border turns by more than sharp_deg and vertices on other than 2 feature
// edges (box corners, ends of feature lines).
void remesh_once(Mesh& sm, double L, int iterations, double sharp_deg) {
  auto is_feature = sm.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  auto is_corner = sm.add_property_map<Mesh::Vertex_index, bool>("v:corner", false).first;
  if (sharp_deg > 0) {
    PMP::detect_sharp_edges(sm, sharp_deg, is_feature);
    const double cos_sharp = std::cos(sharp_deg * M_PI / 180.0);
    for (Mesh::Vertex_index v : sm.vertices()) {
      int features = 0;
      for (Mesh::Halfedge_index h : CGAL::halfedges_around_target(v, sm))
        features += is_feature[sm.edge(h)];
      if (features != 0 && features != 2) is_corner[v] = true;
      const Mesh::Halfedge_index h = sm.halfedge(v);  // border halfedge if v is on the border
      if (h != Mesh::null_halfedge() && sm.is_border(v)) {
        Mesh::Halfedge_index in = h;
        for (Mesh::Halfedge_index g : CGAL::halfedges_around_target(v, sm))
          if (sm.is_border(g)) in = g;
        const Mesh::Halfedge_index out = sm.next(in);
        const Kernel::Vector_3 a = sm.point(v) - sm.point(sm.source(in));
        const Kernel::Vector_3 b = sm.point(sm.target(out)) - sm.point(v);
        const double c = a * b / std::sqrt(a.squared_length() * b.squared_length());
        if (c < cos_sharp) is_corner[v] = true;
      }
    }
  }
  // CGAL 5.5's relaxation inside isotropic_remeshing segfaults when every
  // face around a moved vertex is degenerate (its check_normals() then reads
  // the constraint status of edge(null_halfedge), CGAL issue #7345; seen on
  // Poisson scans with needle faces). So each iteration remeshes without
  // relaxation and then relaxes through the public tangential_relaxation()
  // with a constraint map that answers false for such an out-of-range edge.
  auto safe_feature = boost::make_function_property_map<Mesh::Edge_index>([&sm, &is_feature](Mesh::Edge_index e) {
    return std::size_t(e) < sm.num_edges() && is_feature[e];
  });
  for (int it = 0; it < iterations; ++it) {
    PMP::isotropic_remeshing(faces(sm), L, sm,
                             CGAL::parameters::number_of_iterations(1)
                                 .number_of_relaxation_steps(0)
                                 .edge_is_constrained_map(is_feature)
                                 .vertex_is_constrained_map(is_corner)
                                 .protect_constraints(false));
    PMP::tangential_relaxation(vertices(sm), sm,
                               CGAL::parameters::number_of_iterations(1)
                                   .edge_is_constrained_map(safe_feature)
                                   .vertex_is_constrained_map(is_corner));
  }
  sm.remove_property_map(is_feature);
  sm.remove_property_map(is_corner);
  sm.collect_garbage();
}

}  // namespace

RepairResult repair_mesh(const TriangleMesh& mesh, const RepairOptions& options) {
  RepairResult result;
  auto note = [&](const std::string& s) { result.notes.push_back(s); };
  const int nV = mesh.num_vertices();

  // 1. Soup of valid faces over finite vertices.
  std::vector<Point> pts;
  pts.reserve(std::size_t(nV));
  std::vector<char> finite(static_cast<std::size_t>(nV));
  for (int v = 0; v < nV; ++v) {
    finite[std::size_t(v)] = mesh.V.row(v).allFinite();
    pts.emplace_back(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  }
  std::vector<Polygon> polys;
  std::size_t bad_faces = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      ok = ok && mesh.F(f, k) >= 0 && mesh.F(f, k) < nV && finite[std::size_t(mesh.F(f, k))];
    if (ok) polys.push_back({std::size_t(mesh.F(f, 0)), std::size_t(mesh.F(f, 1)), std::size_t(mesh.F(f, 2))});
    else ++bad_faces;
  }
  if (bad_faces) note("removed " + count(bad_faces, "face", "faces") + " with NaN/Inf vertices or bad indices");
  if (polys.empty()) throw InputError(what(mesh), "has no usable faces", "check the file");

  // 2. Merge duplicate vertices within tolerance (relative to the diagonal
  //    of the finite vertices' box).
  {
    CGAL::Bbox_3 box;
    for (int v = 0; v < nV; ++v)
      if (finite[std::size_t(v)]) box += pts[std::size_t(v)].bbox();
    const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                  CGAL::square(box.zmax() - box.zmin()));
    std::size_t merged = 0;
    // Tolerances below 1e-12 of the diagonal are treated as exact (grid cells
    // would exceed what the integer cell keys hold comfortably).
    const double tol = options.merge_tolerance_rel >= 1e-12 ? options.merge_tolerance_rel * diag : 0.0;
    const std::vector<std::size_t> rep =
        merge_close(pts, finite, tol, Point(box.xmin(), box.ymin(), box.zmin()), &merged);
    for (Polygon& p : polys)
      for (std::size_t& i : p) i = rep[i];
    if (merged) note("merged " + count(merged, "duplicate vertex", "duplicate vertices"));
  }

  // 3. Soup repair: faces repeating a vertex, duplicate faces, isolated points.
  {
    const std::size_t before = polys.size();
    polys.erase(std::remove_if(polys.begin(), polys.end(),
                               [](const Polygon& p) { return p[0] == p[1] || p[1] == p[2] || p[0] == p[2]; }),
                polys.end());
    if (before != polys.size())
      note("removed " + count(before - polys.size(), "face", "faces") + " repeating a vertex");
    const std::size_t dup = PMP::merge_duplicate_polygons_in_polygon_soup(pts, polys);
    if (dup) note("removed " + count(dup, "duplicate face", "duplicate faces"));
    const std::size_t isolated = PMP::remove_isolated_points_in_polygon_soup(pts, polys);
    if (isolated) note("removed " + count(isolated, "unreferenced vertex", "unreferenced vertices"));
    PMP::repair_polygon_soup(pts, polys);  // anything left (no-op normally)
  }
  if (polys.empty()) throw InputError(what(mesh), "has no usable faces after removing degenerate ones");

  // 4. Orient; non-manifold edges/vertices are split by duplicating points.
  {
    const std::size_t before = pts.size();
    PMP::orient_polygon_soup(pts, polys);
    if (pts.size() > before)
      note("split non-manifold edges/vertices (" + count(pts.size() - before, "vertex", "vertices") +
           " duplicated)");
  }
  Mesh sm;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);

  // 5. Zero-area faces (collinear corners): collapses and flips.
  {
    const std::size_t before = sm.number_of_faces();
    if (!PMP::remove_degenerate_faces(sm))
      note("warning: some degenerate faces could not be removed");
    sm.collect_garbage();
    if (sm.number_of_faces() != before)
      note("removed " + count(before - sm.number_of_faces(), "degenerate face", "degenerate faces") +
           " (net, after collapses)");
  }

  // 6. Stitch borders that coincide geometrically (seams).
  {
    const std::size_t stitched = PMP::stitch_borders(sm);
    if (stitched) note("stitched " + count(stitched, "border edge pair", "border edge pairs"));
    const std::size_t nm = PMP::duplicate_non_manifold_vertices(sm);
    if (nm) note("split " + count(nm, "non-manifold vertex", "non-manifold vertices"));
    sm.collect_garbage();
  }

  // 7. Largest component by area.
  {
    auto fcc = sm.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
    const std::size_t ncc = PMP::connected_components(sm, fcc);
    if (ncc > 1) {
      std::vector<double> area(ncc, 0.0);
      for (Mesh::Face_index f : sm.faces()) area[fcc[f]] += PMP::face_area(f, sm);
      const std::size_t best = std::size_t(std::max_element(area.begin(), area.end()) - area.begin());
      double total = 0;
      for (double a : area) total += a;
      if (options.keep_largest_component) {
        std::ostringstream s;
        s.precision(3);
        s << "warning: kept the largest of " << ncc << " components (" << 100.0 * area[best] / total
          << "% of the area), dropped the others";
        note(s.str());
        PMP::keep_connected_components(sm, std::vector<std::size_t>{best}, fcc);
        sm.collect_garbage();
      } else {
        note("warning: " + std::to_string(ncc) + " components kept (not valid for spectral use)");
      }
    }
    sm.remove_property_map(fcc);
  }

  // 8. Small holes.
  if (options.fill_holes_max_edges > 0) {
    std::vector<Mesh::Halfedge_index> borders;
    PMP::extract_boundary_cycles(sm, std::back_inserter(borders));
    std::size_t filled = 0, kept = 0;
    for (Mesh::Halfedge_index h : borders) {
      std::size_t n = 0;
      for (Mesh::Halfedge_index g : CGAL::halfedges_around_face(h, sm)) {
        (void)g;
        ++n;
      }
      if (int(n) > options.fill_holes_max_edges) {
        ++kept;
        continue;
      }
      std::vector<Mesh::Face_index> new_faces;
      std::vector<Mesh::Vertex_index> new_vertices;
      PMP::triangulate_and_refine_hole(sm, h, std::back_inserter(new_faces), std::back_inserter(new_vertices));
      ++filled;
    }
    if (filled) note("filled " + count(filled, "hole", "holes") + " of at most " +
                     std::to_string(options.fill_holes_max_edges) + " edges");
    if (kept) note(count(kept, "larger hole", "larger holes") + " kept as boundary");
  }

  // 8b. Self-intersections and folds (faces folded back onto a neighbour):
  //     cut the crossing/folded faces and
  //     their 1-ring out, refill the holes (triangulate, refine, fair);
  //     a few rounds, since a refill can fold again.
  if (options.remove_self_intersections_rounds > 0) {
    std::size_t removed = 0;
    int round = 0;
    for (; round < options.remove_self_intersections_rounds; ++round) {
      std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
      PMP::self_intersections(sm, std::back_inserter(pairs));
      // Folds: neighbours whose normals turn by more than ~155 deg (cos <
      // -0.9) touch without crossing; the remesher crashes on them too.
      for (Mesh::Edge_index e : sm.edges()) {
        if (sm.is_border(e)) continue;
        const Mesh::Face_index f0 = sm.face(sm.halfedge(e, 0)), f1 = sm.face(sm.halfedge(e, 1));
        const Kernel::Vector_3 n0 = PMP::compute_face_normal(f0, sm), n1 = PMP::compute_face_normal(f1, sm);
        if (n0 * n1 < -0.9) pairs.emplace_back(f0, f1);
      }
      if (pairs.empty()) break;
      std::set<Mesh::Face_index> cut;
      for (const auto& p : pairs)
        for (Mesh::Face_index f : {p.first, p.second})
          for (Mesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm))
            for (Mesh::Face_index g : CGAL::faces_around_target(sm.halfedge(v), sm))
              if (g != Mesh::null_face()) cut.insert(g);
      for (Mesh::Face_index f : cut) CGAL::Euler::remove_face(sm.halfedge(f), sm);
      removed += cut.size();
      sm.collect_garbage();
      PMP::duplicate_non_manifold_vertices(sm);
      std::vector<Mesh::Halfedge_index> borders;
      PMP::extract_boundary_cycles(sm, std::back_inserter(borders));
      for (Mesh::Halfedge_index h : borders) {
        std::vector<Mesh::Face_index> new_faces;
        std::vector<Mesh::Vertex_index> new_vertices;
        PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(new_faces),
                                              std::back_inserter(new_vertices));
      }
      sm.collect_garbage();
    }
    if (removed) {
      const bool still = PMP::does_self_intersect(sm);
      note(std::string(still ? "warning: " : "") + "cut " + count(removed, "face", "faces") +
           " around self-intersections and folds and refilled the holes (" + std::to_string(round) + " rounds)" +
           (still ? "; the mesh still self-intersects" : ""));
    }
  }

  // 9. Outward orientation for closed meshes (open ones are already
  //    consistent from step 4; their side is arbitrary).
  if (CGAL::is_closed(sm)) {
    const bool was_outward = PMP::is_outward_oriented(sm);
    PMP::orient(sm);
    if (!was_outward) note("reversed faces to point outward");
  }
  sm.collect_garbage();
  if (sm.number_of_faces() == 0) throw InputError(what(mesh), "has nothing left after repair");
  result.mesh = to_triangle_mesh(sm, mesh.name);
  if (result.notes.empty()) note("nothing to repair");
  return result;
}

std::size_t count_self_intersections(const TriangleMesh& mesh) {
  Mesh sm = to_surface_mesh(mesh);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  return pairs.size();
}

RemeshResult remesh_to_vertex_count(const TriangleMesh& mesh, const RemeshOptions& options) {
  if (options.target_vertices < 12)
    throw InputError("remesh target vertex count", "must be at least 12, got " + std::to_string(options.target_vertices));
  if (!(options.tolerance > 0) || options.max_attempts < 1 || options.iterations < 1)
    throw InputError("remesh options", "need tolerance > 0, max_attempts >= 1, iterations >= 1");
  RemeshResult result;
  Mesh input = to_surface_mesh(mesh);
  const double area = PMP::area(input);
  if (!(area > 0) || !std::isfinite(area)) throw InputError(what(mesh), "has zero or non-finite area");
  const double target = options.target_vertices;
  // Self-intersections (faces folded back onto neighbours, seen on
  // hole-filled Poisson scans) are remeshed as they are, with a warning:
  // the remesher keeps them (repair_mesh can cut and refill them first).
  {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(input, std::back_inserter(pairs));
    if (!pairs.empty())
      result.notes.push_back("warning: the input self-intersects (" + count(pairs.size(), "pair", "pairs") +
                             " of faces cross); remeshed as it is");
  }

  if (double(input.number_of_vertices()) > options.simplify_above_ratio * target) {
    const std::size_t before = input.number_of_vertices();
    Mesh simplified = input;
    // Stop at ~2x the target vertices: F ~ 2V, E ~ 3V.
    SMS::Count_stop_predicate<Mesh> stop(std::size_t(3 * 2 * target));
    SMS::edge_collapse(simplified, stop);
    simplified.collect_garbage();
    // Collapses can fold faces over (same crash as above): then remesh the
    // unsimplified input (slower, same result).
    if (PMP::does_self_intersect(simplified)) {
      result.notes.push_back("edge-collapse simplification made the mesh self-intersect: remeshing the " +
                             std::to_string(before) + " input vertices directly");
    } else {
      input = std::move(simplified);
      result.notes.push_back("simplified by edge collapse from " + std::to_string(before) + " to " +
                             std::to_string(input.number_of_vertices()) + " vertices before remeshing");
    }
  }

  // Equilateral estimate, times 1.12: first runs with the bare estimate gave
  // 1.21-1.28x the target vertices on spheres (remeshed edges average more
  // than L), and nV ~ 1 / L^2, so sqrt(1.25) ~ 1.12 saves a run.
  double L = 1.12 * std::sqrt(2.0 * area / (std::sqrt(3.0) * target));

  // Isotropic remeshing only splits edges longer than 4/3 L and collapses
  // edges shorter than 4/5 L: an input whose edges already lie in that band
  // is left as it is, and the vertex count does not respond to L. So unless
  // the input is clearly finer than the target, remesh it once at 0.6 L
  // first (edges <= 0.8 L, ~3x the target vertices); every run then
  // coarsens that base, and the count follows L smoothly (~ 1 / L^2).
  Mesh base = input;
  {
    double mean_edge = 0;
    for (Mesh::Edge_index e : base.edges()) mean_edge += PMP::edge_length(e, base);
    mean_edge /= double(std::max<std::size_t>(1, base.number_of_edges()));
    if (mean_edge > 0.6 * L) {
      remesh_once(base, 0.6 * L, 1, options.sharp_edge_deg);
      result.notes.push_back("refined to " + std::to_string(base.number_of_vertices()) +
                             " vertices first (input edges were not clearly shorter than the target)");
    }
  }
  Mesh best;
  double best_err = INFINITY, best_L = L;
  double L_small = -1, n_small = 0, L_large = -1, n_large = 0;
  std::ostringstream runs;  // "L -> nV" of every run, for the notes
  runs.precision(4);
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    Mesh sm = base;
    remesh_once(sm, L, options.iterations, options.sharp_edge_deg);
    result.attempts = attempt;
    const double n = double(sm.number_of_vertices());
    const double err = std::abs(n - target) / target;
    runs << (attempt > 1 ? ", " : "") << L << " -> " << n;
    if (err < best_err) {
      best_err = err;
      best = sm;
      best_L = L;
    }
    if (err <= options.tolerance) break;
    // Bracket the target: (L_small, too many vertices), (L_large, too few).
    if (n > target && (L_small < 0 || L > L_small)) L_small = L, n_small = n;
    if (n < target && (L_large < 0 || L < L_large)) L_large = L, n_large = n;
    if (L_small > 0 && L_large > 0) {
      // Interpolate log L on log nV (the count responds in steps near the
      // base's own resolution), kept inside the bracket's middle 60% so the
      // bracket always shrinks.
      double t = std::log(target / n_small) / std::log(n_large / n_small);
      t = std::clamp(t, 0.2, 0.8);
      L = std::exp(std::log(L_small) + t * (std::log(L_large) - std::log(L_small)));
    } else {
      L *= std::sqrt(n / target);  // vertex density ~ 1 / L^2
    }
  }
  result.target_edge_length = best_L;
  std::ostringstream s;
  s.precision(4);
  s << "remeshed to " << best.number_of_vertices() << " vertices (target " << options.target_vertices
    << ", edge length " << best_L << "; runs: edge length -> vertices " << runs.str() << ")";
  result.notes.push_back(s.str());
  if (best_err > options.tolerance) {
    std::ostringstream w;
    w.precision(3);
    w << "warning: vertex count misses the target by " << 100 * best_err << "% (tolerance "
      << 100 * options.tolerance << "%)";
    result.notes.push_back(w.str());
  }
  result.mesh = to_triangle_mesh(best, mesh.name);
  return result;
}

}  // namespace gift
