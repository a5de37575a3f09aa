#include "gift/mesh/mesh_validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/mesh/mesh_topology.h"
#include "gift/mesh/disjoint_sets.h"

namespace gift {
namespace {

std::string plural(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Number of vertices within `tol` of an earlier vertex (finite ones only).
int count_duplicates(const Eigen::MatrixX3d& V, const std::vector<char>& finite, double tol) {
  int dups = 0;
  if (tol <= 0) {
    std::map<std::array<double, 3>, int> seen;
    for (int v = 0; v < V.rows(); ++v) {
      if (!finite[size_t(v)]) continue;
      if (!seen.emplace(std::array<double, 3>{V(v, 0), V(v, 1), V(v, 2)}, v).second) ++dups;
    }
    return dups;
  }
  // Uniform grid of cell size tol: a neighbour within tol is in the 27 cells.
  struct Hash {
    size_t operator()(const std::array<long long, 3>& k) const {
      return size_t((unsigned long long)k[0] * 73856093ULL ^ (unsigned long long)k[1] * 19349663ULL ^
                    (unsigned long long)k[2] * 83492791ULL);
    }
  };
  // Cells counted from the box corner, so the keys stay small integers.
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(INFINITY);
  for (int v = 0; v < V.rows(); ++v)
    if (finite[size_t(v)]) lo = lo.cwiseMin(V.row(v));
  std::unordered_map<std::array<long long, 3>, std::vector<int>, Hash> grid;
  for (int v = 0; v < V.rows(); ++v) {
    if (!finite[size_t(v)]) continue;
    std::array<long long, 3> c;
    for (int k = 0; k < 3; ++k) c[size_t(k)] = (long long)std::floor((V(v, k) - lo[k]) / tol);
    bool dup = false;
    for (long long dx = -1; dx <= 1 && !dup; ++dx)
      for (long long dy = -1; dy <= 1 && !dup; ++dy)
        for (long long dz = -1; dz <= 1 && !dup; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int w : it->second)
            if ((V.row(v) - V.row(w)).norm() <= tol) {
              dup = true;
              break;
            }
        }
    if (dup) ++dups;
    grid[c].push_back(v);
  }
  return dups;
}

}  // namespace

MeshReport validate_mesh(const TriangleMesh& mesh, const ValidationOptions& options) {
  MeshReport r;
  r.name = mesh.name;
  r.vertices = mesh.num_vertices();
  r.faces = mesh.num_faces();
  const int nV = r.vertices;

  std::vector<char> finite(static_cast<size_t>(nV));
  for (int v = 0; v < nV; ++v) {
    finite[size_t(v)] = mesh.V.row(v).allFinite();
    r.non_finite_vertices += !finite[size_t(v)];
  }
  {  // bounding box of finite vertices
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (int v = 0; v < nV; ++v)
      if (finite[size_t(v)]) {
        lo = lo.cwiseMin(mesh.V.row(v).transpose());
        hi = hi.cwiseMax(mesh.V.row(v).transpose());
      }
    r.bbox_diagonal = (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 0.0;
  }
  const double diag = r.bbox_diagonal;

  // Faces used by the topology below: indices in range and distinct (a face
  // repeating an index is degenerate and has no proper edges).
  std::vector<int> valid;
  std::vector<char> referenced(size_t(nV), 0);
  valid.reserve(size_t(r.faces));
  for (int f = 0; f < r.faces; ++f) {
    bool ok = true;
    for (int k = 0; k < 3; ++k) ok = ok && mesh.F(f, k) >= 0 && mesh.F(f, k) < nV;
    if (!ok) {
      ++r.invalid_faces;
      continue;
    }
    for (int k = 0; k < 3; ++k) referenced[size_t(mesh.F(f, k))] = 1;
    if (mesh.F(f, 0) == mesh.F(f, 1) || mesh.F(f, 1) == mesh.F(f, 2) || mesh.F(f, 0) == mesh.F(f, 2))
      ++r.degenerate_faces;
    else
      valid.push_back(f);
  }
  TriangleMesh m;  // valid faces only; same vertices
  m.V = mesh.V;
  m.F.resize(Eigen::Index(valid.size()), 3);
  for (size_t i = 0; i < valid.size(); ++i) m.F.row(Eigen::Index(i)) = mesh.F.row(valid[i]);
  const int nF = m.num_faces();

  const double area_tol = options.degenerate_area_rel * diag * diag;
  for (int f = 0; f < nF; ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const Eigen::Vector3d pa = m.V.row(a), pb = m.V.row(b), pc = m.V.row(c);
    const double area = 0.5 * (pb - pa).cross(pc - pa).norm();
    if (!std::isfinite(area)) continue;  // counted as non-finite vertices
    r.area += area;
    if (area <= area_tol) ++r.degenerate_faces;
  }
  for (int v = 0; v < nV; ++v) r.unreferenced_vertices += !referenced[size_t(v)];
  // Below 1e-12 of the diagonal: exact comparison (see count_duplicates).
  r.duplicate_vertices = count_duplicates(
      mesh.V, finite, options.duplicate_tolerance_rel >= 1e-12 ? options.duplicate_tolerance_rel * diag : 0.0);

  const EdgeTopology topo = edge_topology(m);
  r.edges = topo.num_edges();
  // Corners (f, k) = face f at its k-th vertex; corners of one vertex joined
  // across each shared edge. Fans = distinct groups per vertex.
  DisjointSets corners{static_cast<size_t>(3 * nF)};
  auto corner_of = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == v) return 3 * f + k;
    return -1;
  };
  DisjointSets boundary_graph{static_cast<size_t>(nV)};
  std::vector<char> on_boundary(size_t(nV), 0);
  for (int e = 0; e < r.edges; ++e) {
    const int a = topo.edges(e, 0), b = topo.edges(e, 1);
    const std::vector<int>& fs = topo.faces[size_t(e)];
    if (fs.size() == 1) {
      ++r.boundary_edges;
      boundary_graph.unite(a, b);
      on_boundary[size_t(a)] = on_boundary[size_t(b)] = 1;
    } else if (fs.size() > 2) {
      ++r.non_manifold_edges;
    }
    if (fs.size() == 2) {
      // Consistent orientation: the two faces traverse a->b in opposite ways.
      auto forward = [&](int f) {
        for (int k = 0; k < 3; ++k)
          if (m.F(f, k) == a && m.F(f, (k + 1) % 3) == b) return true;
        return false;
      };
      if (forward(fs[0]) == forward(fs[1])) ++r.inconsistent_orientation_edges;
    }
    for (size_t i = 1; i < fs.size(); ++i) {
      corners.unite(corner_of(fs[0], a), corner_of(fs[i], a));
      corners.unite(corner_of(fs[0], b), corner_of(fs[i], b));
    }
  }
  {
    std::vector<int> first_root(size_t(nV), -1);
    std::vector<char> counted(size_t(nV), 0);
    for (int f = 0; f < nF; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int v = m.F(f, k);
        const int root = corners.find(3 * f + k);
        if (first_root[size_t(v)] < 0) first_root[size_t(v)] = root;
        else if (first_root[size_t(v)] != root && !counted[size_t(v)]) {
          counted[size_t(v)] = 1;
          ++r.non_manifold_vertices;
        }
      }
    }
  }
  {
    std::vector<char> seen(size_t(nV), 0);
    for (int v = 0; v < nV; ++v) {
      if (!on_boundary[size_t(v)]) continue;
      const int root = boundary_graph.find(v);
      if (!seen[size_t(root)]) {
        seen[size_t(root)] = 1;
        ++r.boundary_loops;
      }
    }
  }
  r.components = face_components(m);
  const int used = int(std::count(referenced.begin(), referenced.end(), 1));
  r.euler_characteristic = used - r.edges + nF;
  return r;
}

bool MeshReport::is_valid_for_spectral() const { return problems().empty(); }

std::vector<std::string> MeshReport::problems() const {
  std::vector<std::string> p;
  if (faces == 0) p.push_back("no faces");
  if (non_finite_vertices) p.push_back(plural(non_finite_vertices, "NaN/Inf vertex", "NaN/Inf vertices"));
  if (invalid_faces) p.push_back(plural(invalid_faces, "face with out-of-range indices", "faces with out-of-range indices"));
  if (non_manifold_edges) p.push_back(plural(non_manifold_edges, "non-manifold edge", "non-manifold edges"));
  if (non_manifold_vertices) p.push_back(plural(non_manifold_vertices, "non-manifold vertex", "non-manifold vertices"));
  if (degenerate_faces) p.push_back(plural(degenerate_faces, "degenerate face", "degenerate faces"));
  if (components > 1) p.push_back(plural(components, "component", "components"));
  if (unreferenced_vertices) p.push_back(plural(unreferenced_vertices, "unreferenced vertex", "unreferenced vertices"));
  return p;
}

std::vector<std::string> MeshReport::notes() const {
  std::vector<std::string> n;
  if (boundary_loops) n.push_back(plural(boundary_loops, "boundary loop", "boundary loops") + " (" +
                                  plural(boundary_edges, "edge", "edges") + ")");
  if (duplicate_vertices) n.push_back(plural(duplicate_vertices, "duplicate vertex", "duplicate vertices"));
  if (inconsistent_orientation_edges)
    n.push_back(plural(inconsistent_orientation_edges, "inconsistently oriented edge", "inconsistently oriented edges"));
  return n;
}

void require_valid_for_spectral(const TriangleMesh& mesh, const ValidationOptions& options) {
  const MeshReport r = validate_mesh(mesh, options);
  const std::vector<std::string> p = r.problems();
  if (p.empty()) return;
  std::string joined;
  for (const std::string& s : p) joined += (joined.empty() ? "" : ", ") + s;
  const std::string name = mesh.name.empty() ? "<unnamed>" : mesh.name;
  throw InputError("mesh '" + name + "'", joined,
                   "run `gift mesh repair " + name + " --out repaired.ply` (and use the result)");
}

std::string format_report(const MeshReport& r) {
  std::ostringstream s;
  s << "mesh '" << r.name << "'\n";
  auto line = [&](const char* key, double v) { s << "  " << key << ": " << v << "\n"; };
  line("vertices", r.vertices);
  line("faces", r.faces);
  line("edges", r.edges);
  line("area", r.area);
  line("bbox_diagonal", r.bbox_diagonal);
  line("euler_characteristic", r.euler_characteristic);
  line("components", r.components);
  line("boundary_loops", r.boundary_loops);
  line("boundary_edges", r.boundary_edges);
  line("non_manifold_edges", r.non_manifold_edges);
  line("non_manifold_vertices", r.non_manifold_vertices);
  line("degenerate_faces", r.degenerate_faces);
  line("duplicate_vertices", r.duplicate_vertices);
  line("unreferenced_vertices", r.unreferenced_vertices);
  line("non_finite_vertices", r.non_finite_vertices);
  line("invalid_faces", r.invalid_faces);
  line("inconsistent_orientation_edges", r.inconsistent_orientation_edges);
  const auto p = r.problems();
  const auto n = r.notes();
  if (p.empty()) {
    s << "valid for spectral use";
  } else {
    s << "NOT valid for spectral use:";
    for (size_t i = 0; i < p.size(); ++i) s << (i ? "," : "") << " " << p[i];
  }
  s << "\n";
  if (!n.empty()) {
    s << "notes:";
    for (size_t i = 0; i < n.size(); ++i) s << (i ? "," : "") << " " << n[i];
    s << "\n";
  }
  return s.str();
}

}  // namespace gift
