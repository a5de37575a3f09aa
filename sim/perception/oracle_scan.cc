#include "sim/perception/oracle_scan.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/perception/object_frame.h"
#include "gift/perception/surface_sampling.h"

namespace sim {
namespace {

int table_geom_id(const mjModel* m, const OracleScanOptions& options) {
  const int g = mj_name2id(m, mjOBJ_GEOM, options.table_geom.c_str());
  if (g < 0) {
    throw gift::InputError("table geom '" + options.table_geom + "'", "is not in the model",
                           "scenes include scenes/table_world.xml, whose table top is 'table_top'");
  }
  return g;
}

Eigen::Isometry3d geom_pose(const mjData* d, int g) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
  X.linear() = R;
  X.translation() = Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  return X;
}

// The geom's surface in its own frame (metres), or an empty mesh if it is
// not a closed solid we can mesh.
gift::TriangleMesh geom_mesh_local(const mjModel* m, int g, double edge_m) {
  const double* s = m->geom_size + 3 * g;
  auto count = [&](double length) { return std::max(1, int(std::ceil(length / edge_m))); };
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return gift::make_box(2 * s[0], 2 * s[1], 2 * s[2], count(2 * std::max({s[0], s[1], s[2]})));
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID: {
      const double r = m->geom_type[g] == mjGEOM_SPHERE ? s[0] : std::max({s[0], s[1], s[2]});
      // Icosahedron edge ~1.05 r, halved by every subdivision.
      const int sub = std::clamp(int(std::ceil(std::log2(1.05 * r / edge_m))), 0, 6);
      gift::TriangleMesh mesh = gift::make_icosphere(sub, 1.0);
      const Eigen::RowVector3d scale = m->geom_type[g] == mjGEOM_SPHERE
                                           ? Eigen::RowVector3d(s[0], s[0], s[0])
                                           : Eigen::RowVector3d(s[0], s[1], s[2]);
      mesh.V = mesh.V.array().rowwise() * scale.array();
      return mesh;
    }
    case mjGEOM_CYLINDER:
      return gift::make_cylinder(s[0], 2 * s[1], std::max(8, count(2 * M_PI * s[0])), count(2 * s[1]),
                                 count(s[0]));
    case mjGEOM_CAPSULE:
      return gift::make_capsule(s[0], 2 * s[1], std::max(8, count(2 * M_PI * s[0])),
                                count(2 * s[1]), std::max(2, count(M_PI * s[0] / 2)));
    case mjGEOM_MESH: {
      const int id = m->geom_dataid[g];
      gift::TriangleMesh mesh;
      const int v0 = m->mesh_vertadr[id], nv = m->mesh_vertnum[id];
      const int f0 = m->mesh_faceadr[id], nf = m->mesh_facenum[id];
      mesh.V.resize(nv, 3);
      for (int i = 0; i < nv; ++i)
        for (int k = 0; k < 3; ++k) mesh.V(i, k) = m->mesh_vert[3 * (v0 + i) + k];
      mesh.F.resize(nf, 3);
      for (int i = 0; i < nf; ++i)
        for (int k = 0; k < 3; ++k) mesh.F(i, k) = m->mesh_face[3 * (f0 + i) + k];
      return mesh;
    }
    default:
      return {};
  }
}

void append(gift::TriangleMesh& to, const gift::TriangleMesh& piece, const Eigen::Isometry3d& X) {
  const int offset = to.num_vertices();
  to.V.conservativeResize(offset + piece.num_vertices(), 3);
  for (int i = 0; i < piece.num_vertices(); ++i)
    to.V.row(offset + i) = (X * Eigen::Vector3d(piece.V.row(i).transpose())).transpose();
  const int f0 = to.num_faces();
  to.F.conservativeResize(f0 + piece.num_faces(), 3);
  to.F.bottomRows(piece.num_faces()) = piece.F.array() + offset;
}

bool in_subtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == root) return true;
  return false;
}

}  // namespace

std::vector<int> objects_on_table(const mjModel* m, const mjData* d, const OracleScanOptions& options) {
  const int table = table_geom_id(m, options);
  const Eigen::Isometry3d X_WT = geom_pose(d, table);
  const double* half = m->geom_size + 3 * table;
  std::vector<int> bodies;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const int b = m->jnt_bodyid[j];
    // Body origin in the table geom's frame; the top face is z = half[2].
    const Eigen::Vector3d p_T =
        X_WT.inverse() * Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    const double height = p_T.z() - half[2];
    if (std::abs(p_T.x()) <= half[0] && std::abs(p_T.y()) <= half[1] && height >= -0.01 &&
        height <= options.max_height_m) {
      bodies.push_back(b);
    }
  }
  std::sort(bodies.begin(), bodies.end());
  bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
  return bodies;
}

gift::SceneScan oracle_scan(const mjModel* m, const mjData* d, const OracleScanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(options.sample_spacing_m > 0) || !(options.primitive_edge_m > 0)) {
    throw gift::InputError("oracle scan options", "sample_spacing_m and primitive_edge_m must be positive");
  }
  gift::SceneScan scan;
  const int table = table_geom_id(m, options);
  const Eigen::Isometry3d X_WT = geom_pose(d, table);
  const Eigen::Vector3d n_W = X_WT.linear().col(2);
  const Eigen::Vector3d p_top_W = X_WT * Eigen::Vector3d(0, 0, m->geom_size[3 * table + 2]);
  scan.table_plane_W << n_W, -n_W.dot(p_top_W);

  for (int b : objects_on_table(m, d, options)) {
    gift::PerceivedObject object;
    object.label = mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "body_" + std::to_string(b);
    object.mesh_W.name = object.label + " (true geometry)";
    int geoms = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (!in_subtree(m, m->geom_bodyid[g], b)) continue;
      const gift::TriangleMesh local = geom_mesh_local(m, g, options.primitive_edge_m);
      if (local.num_faces() == 0) {
        const char* name = mj_id2name(m, mjOBJ_GEOM, g);
        scan.warnings.push_back("object '" + object.label + "': geom '" +
                                std::string(name ? name : std::to_string(g)) +
                                "' has a type the oracle cannot mesh; left out");
        continue;
      }
      append(object.mesh_W, local, geom_pose(d, g));
      ++geoms;
    }
    if (geoms == 0) {
      scan.warnings.push_back("object '" + object.label + "': no geometry; left out");
      continue;
    }
    if (geoms > 1) {
      object.warnings.push_back(std::to_string(geoms) +
                                " geoms: the mesh is their union (several components)");
    }
    const gift::SurfaceSamples samples = gift::sample_surface(
        object.mesh_W, gift::samples_for_spacing(object.mesh_W, options.sample_spacing_m),
        options.seed + std::uint64_t(b));
    object.points_W = samples.points;
    object.normals_W = samples.normals;
    object.measured_points = int(object.points_W.cols());  // the true surface: all "measured"
    const gift::ObjectFrame frame = gift::object_frame(object.mesh_W, n_W);
    object.X_WO = frame.X_WO;
    object.size_m = frame.size_m;
    scan.objects.push_back(std::move(object));
  }
  if (scan.objects.empty()) scan.warnings.push_back("no free object on the table");
  scan.process_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return scan;
}

}  // namespace sim
