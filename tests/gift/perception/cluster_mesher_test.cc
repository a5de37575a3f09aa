// mesh_cluster on synthetic oriented clouds of what the wrist camera sees:
// the unseen far side of an upright can is closed under the object's whole
// shadow (not a half footprint), a thin lying marker the first octree depth
// cannot resolve is retried finer instead of falling back to the convex
// hull, and the results are watertight whatever the seen part.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gift/mesh/mesh_validation.h"
#include "gift/perception/cluster_mesher.h"
#include "gift/perception/scene_scan.h"

namespace {

const Eigen::Vector4d kTable(0, 0, 1, 0);  // z = 0, normal up

struct Cloud {
  std::vector<Eigen::Vector3d> p, n;
  void add(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
    p.push_back(point);
    n.push_back(normal.normalized());
  }
  Eigen::Matrix3Xd points() const {
    Eigen::Matrix3Xd m(3, Eigen::Index(p.size()));
    for (size_t i = 0; i < p.size(); ++i) m.col(Eigen::Index(i)) = p[i];
    return m;
  }
  Eigen::Matrix3Xd normals() const {
    Eigen::Matrix3Xd m(3, Eigen::Index(n.size()));
    for (size_t i = 0; i < n.size(); ++i) m.col(Eigen::Index(i)) = n[i];
    return m;
  }
};

// Upright can (axis z through centre_W, radius r, height h) seen from the
// robot's side: its wall except a gap of gap_deg around +x (the far side),
// and the whole top disc (every view looks down on it). 2 mm spacing.
Cloud half_seen_can(const Eigen::Vector3d& centre_W, double r, double h, double gap_deg) {
  Cloud c;
  const double step = 0.002;
  const int around = int(std::ceil(2 * M_PI * r / step));
  for (int k = 0; k < around; ++k) {
    const double a = 2 * M_PI * k / around - M_PI;  // (-pi, pi], 0 = +x
    if (std::abs(a) < 0.5 * gap_deg * M_PI / 180.0) continue;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
    for (double z = 0.006; z <= h; z += step) c.add(centre_W + r * radial + Eigen::Vector3d(0, 0, z), radial);
  }
  for (double x = -r; x <= r; x += step)
    for (double y = -r; y <= r; y += step)
      if (x * x + y * y < (r - 0.001) * (r - 0.001)) c.add(centre_W + Eigen::Vector3d(x, y, h), Eigen::Vector3d::UnitZ());
  return c;
}

// The fused cloud of a lying 10 mm marker from a wrist-camera scan
// (tests/data/clouds/markers_03_lying_scan.ply, x y z nx ny nz per line).
Cloud read_oriented_ply(const std::string& path) {
  std::ifstream in(path);
  Cloud c;
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
  }
  double x, y, z, nx, ny, nz;
  while (in >> x >> y >> z >> nx >> ny >> nz) c.add({x, y, z}, {nx, ny, nz});
  return c;
}

void expect_watertight(const gift::ClusterMesh& m) {
  ASSERT_TRUE(m.ok());
  const gift::MeshReport report = gift::validate_mesh(m.mesh);
  EXPECT_TRUE(report.is_closed());
  EXPECT_TRUE(report.is_valid_for_spectral());
}

// Largest |distance to the axis - r| of the mesh vertices in the unseen
// gap (|angle| < 30 deg about +x) between 1 cm and h - 1 cm high.
double worst_radius_error_in_gap(const gift::TriangleMesh& mesh, const Eigen::Vector3d& centre_W, double r,
                                 double h) {
  double worst = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d q = mesh.V.row(v).transpose() - centre_W;
    if (q.z() < 0.01 || q.z() > h - 0.01) continue;
    if (std::abs(std::atan2(q.y(), q.x())) > M_PI / 6) continue;
    worst = std::max(worst, std::abs(std::hypot(q.x(), q.y()) - r));
  }
  return worst;
}

TEST(MeshCluster, UnseenFarSideIsClosedUnderTheWholeShadow) {
  const Eigen::Vector3d centre(0.6, -0.07, 0.0);
  const double r = 0.033, h = 0.122;
  const Cloud cloud = half_seen_can(centre, r, h, 90.0);
  gift::ClusterMeshOptions o;
  o.poisson.depth = gift::PerceptionOptions{}.poisson_depth;
  o.target_vertices = 0;  // the closure is Poisson's; remeshing only resamples it
  const gift::ClusterMesh shadow = gift::mesh_cluster(cloud.points(), cloud.normals(), kTable, o);
  expect_watertight(shadow);
  EXPECT_FALSE(shadow.used_convex_hull);
  const double err_shadow = worst_radius_error_in_gap(shadow.mesh, centre, r, h);
  // The old 12 mm band: the footprint is only the seen part of the base.
  o.footprint_band_m = 0.012;
  const gift::ClusterMesh band = gift::mesh_cluster(cloud.points(), cloud.normals(), kTable, o);
  ASSERT_TRUE(band.ok());
  const double err_band = worst_radius_error_in_gap(band.mesh, centre, r, h);
  EXPECT_LT(err_shadow, 0.004) << "band: " << err_band;
  EXPECT_LT(err_shadow, err_band);
  // The bottom closure covers the whole disc: ~pi r^2 / (2 mm)^2 points.
  EXPECT_GT(shadow.bottom_points, int(0.8 * M_PI * r * r / (0.002 * 0.002)));
  EXPECT_GT(shadow.bottom_points, band.bottom_points);
}

// A rigid motion of the cloud (and the table with it) moves the mesh by the
// same motion: the footprint, the retries and the trimming use no fixed axis.
TEST(MeshCluster, MovingTheCloudMovesTheMesh) {
  const Eigen::Vector3d centre(0.6, -0.07, 0.0);
  const Cloud cloud = half_seen_can(centre, 0.033, 0.122, 90.0);
  gift::ClusterMeshOptions o;
  o.poisson.depth = gift::PerceptionOptions{}.poisson_depth;
  o.target_vertices = 0;  // compare Poisson's own surfaces (remeshing is not equivariant)
  const gift::ClusterMesh a = gift::mesh_cluster(cloud.points(), cloud.normals(), kTable, o);
  ASSERT_TRUE(a.ok());
  // Poisson's octree is fitted to the bounding box, so the surfaces are not
  // vertex for vertex the same: compare their centroids.
  const Eigen::Vector3d shift(0.05, 0.03, 0.0);
  const gift::ClusterMesh b =
      gift::mesh_cluster(cloud.points().colwise() + shift, cloud.normals(), kTable, o);
  ASSERT_TRUE(b.ok());
  const Eigen::Vector3d ca = a.mesh.V.colwise().mean().transpose(), cb = b.mesh.V.colwise().mean().transpose();
  EXPECT_LT((cb - ca - shift).norm(), 0.001);
  EXPECT_EQ(a.used_convex_hull, b.used_convex_hull);
  EXPECT_EQ(a.bottom_points, b.bottom_points);
}

TEST(MeshCluster, ThinLyingMarkerIsRetriedFinerNotTakenAsItsHull) {
  const Cloud cloud = read_oriented_ply(std::string(GIFT_SOURCE_DIR) + "/tests/data/clouds/markers_03_lying_scan.ply");
  ASSERT_EQ(cloud.p.size(), 761u);
  // The table plane that scan measured (n up, d in m).
  const Eigen::Vector4d plane(3.437e-06, -5.343e-05, 1.0, 1.518e-05);
  gift::ClusterMeshOptions o;
  o.poisson.depth = gift::PerceptionOptions{}.poisson_depth;  // as process_views meshes it
  const gift::ClusterMesh m = gift::mesh_cluster(cloud.points(), cloud.normals(), plane, o);
  expect_watertight(m);
  std::string how;
  for (const std::string& n : m.notes) how += n + "; ";
  EXPECT_FALSE(m.used_convex_hull) << how;
  // The marker's true axis: along x at y ~ 0.32, z = r = 5 mm (the cloud's
  // own middle); the mesh stays within 3 mm of that cylinder along its middle.
  const Eigen::Vector3d mid = cloud.points().rowwise().mean();
  const double r = 0.005;
  double worst = 0;
  const double x_lo = cloud.points().row(0).minCoeff() + 0.015, x_hi = cloud.points().row(0).maxCoeff() - 0.015;
  for (int v = 0; v < m.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d q = m.mesh.V.row(v).transpose();
    if (q.x() < x_lo || q.x() > x_hi) continue;
    worst = std::max(worst, std::abs(std::hypot(q.y() - mid.y(), q.z() - r) - r));
  }
  EXPECT_LT(worst, 0.003);
  // Without the finer retry the same cloud ends as its convex hull.
  o.poisson_max_depth = o.poisson.depth;
  const gift::ClusterMesh no_retry = gift::mesh_cluster(cloud.points(), cloud.normals(), plane, o);
  std::string notes;
  for (const std::string& n : no_retry.notes) notes += n + "; ";
  EXPECT_TRUE(!no_retry.ok() || no_retry.used_convex_hull) << notes;
}

}  // namespace
