// Revolution completion of a lying body's unseen underside
// (gift/perception/revolution_completion.h) on exact ray-cast depth images of
// a cylinder lying on a table, seen from the robot's side and above.
#include <cmath>
#include <fstream>
#include <string>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/perception/cluster_mesher.h"
#include "gift/perception/mirror_completion.h"
#include "gift/perception/point_tree.h"
#include "gift/perception/revolution_completion.h"
#include "synthetic_views.h"

namespace {

// A cylinder lying on the table z = 0: axis through (x, y, r), along
// (cos yaw, sin yaw, 0), half length half_m, closed by flat caps.
struct LyingCylinder {
  Eigen::Vector3d centre_W;
  Eigen::Vector3d axis_W;
  double radius_m = 0.006, half_m = 0.065;
};

LyingCylinder lying(double x, double y, double yaw, double r, double half) {
  return {Eigen::Vector3d(x, y, r), Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0), r, half};
}

// First hit (t > 0) of p + t d with the cylinder, or -1; the outward normal in *n.
double hit_cylinder(const LyingCylinder& c, const Eigen::Vector3d& p, const Eigen::Vector3d& d, Eigen::Vector3d* n) {
  const Eigen::Vector3d q = p - c.centre_W;
  const double qa = q.dot(c.axis_W), da = d.dot(c.axis_W);
  const Eigen::Vector3d qp = q - qa * c.axis_W, dp = d - da * c.axis_W;
  double best = std::numeric_limits<double>::infinity();
  const double A = dp.squaredNorm(), B = 2 * qp.dot(dp), C = qp.squaredNorm() - c.radius_m * c.radius_m;
  const double disc = B * B - 4 * A * C;
  if (A > 1e-15 && disc >= 0) {
    for (double t : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)})
      if (t > 0 && std::abs(qa + t * da) <= c.half_m && t < best) {
        best = t;
        *n = (qp + t * dp).normalized();
      }
  }
  if (std::abs(da) > 1e-15)
    for (double side : {-1.0, 1.0}) {
      const double t = (side * c.half_m - qa) / da;
      if (t > 0 && t < best && (qp + t * dp).norm() <= c.radius_m) {
        best = t;
        *n = side * c.axis_W;
      }
    }
  return std::isfinite(best) ? best : -1.0;
}

struct Seen {
  Eigen::Matrix3Xd points_W, normals_W;  // 3 x n
  std::vector<gift::DepthImage> views;
};

// Depth images of the cylinder on an unbounded table from the given
// azimuths (45 deg up, 0.4 m away, 180 = -x), and the cylinder's pixels
// back-projected higher than min_height_m (the scan's table clearance) with
// their true normals; noise_m: Gaussian noise along each point's ray.
Seen scan(const LyingCylinder& cyl, const std::vector<double>& azimuths_deg, double noise_m = 0.0,
          double min_height_m = 0.004) {
  gift::ViewPlanOptions plan;
  plan.azimuths_deg = azimuths_deg;
  plan.look_at_W = Eigen::Vector3d(cyl.centre_W.x(), cyl.centre_W.y(), 0.01);
  const gift::CameraIntrinsics K = test_views::intrinsics(320, 240);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  Seen s;
  std::vector<Eigen::Vector3d> p, nr;
  for (const gift::DualQuaternion& X_WC : gift::plan_views(plan)) {
    gift::DepthImage im;
    im.intrinsics = K;
    im.X_WC = X_WC;
    im.depth_m.assign(size_t(K.width) * size_t(K.height), 0.0f);
    const Eigen::Isometry3d T = X_WC.isometry();
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
        const Eigen::Vector3d o = T.translation();
        Eigen::Vector3d n;
        const double tc = hit_cylinder(cyl, o, d, &n);
        const double tt = d.z() < -1e-12 ? -o.z() / d.z() : -1.0;
        double t = tt;
        if (tc > 0 && (tt < 0 || tc < tt)) {
          t = tc + (noise_m > 0 ? noise_m * noise(rng) : 0.0);
          const Eigen::Vector3d q = o + t * d;
          if (q.z() > min_height_m) p.push_back(q), nr.push_back(n);
        }
        if (t > 0) im.depth_m[size_t(v) * size_t(K.width) + size_t(u)] = float(t);
      }
    s.views.push_back(std::move(im));
  }
  s.points_W.resize(3, Eigen::Index(p.size()));
  s.normals_W.resize(3, Eigen::Index(p.size()));
  for (size_t i = 0; i < p.size(); ++i) {
    s.points_W.col(Eigen::Index(i)) = p[i];
    s.normals_W.col(Eigen::Index(i)) = nr[i];
  }
  return s;
}

const Eigen::Vector4d kTable(0.0, 0.0, 1.0, 0.0);

// Distance of p to the cylinder's round surface (|radial| - r; caps ignored).
double off_surface(const LyingCylinder& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p - c.centre_W;
  return (q - q.dot(c.axis_W) * c.axis_W).norm() - c.radius_m;
}

// The robot-side views of the scan (the default plan's azimuths and the start view's side).
const std::vector<double> kRobotSide = {90.0, 135.0, 225.0, 270.0};

TEST(FitCircle2d, RecoversACircleFromAnArcAndRejectsALine) {
  Eigen::Matrix2Xd P(2, 40);
  for (int i = 0; i < 40; ++i) {
    const double a = -0.3 + 3.4 * i / 39.0;  // ~195 deg of arc
    P.col(i) = Eigen::Vector2d(0.01 + 0.006 * std::cos(a), 0.02 + 0.006 * std::sin(a));
  }
  Eigen::Vector2d c;
  double r = 0, rms = 0;
  ASSERT_TRUE(gift::fit_circle_2d(P, &c, &r, &rms));
  EXPECT_NEAR(c.x(), 0.01, 1e-9);
  EXPECT_NEAR(c.y(), 0.02, 1e-9);
  EXPECT_NEAR(r, 0.006, 1e-9);
  EXPECT_LT(rms, 1e-9);
  Eigen::Matrix2Xd L(2, 10);
  for (int i = 0; i < 10; ++i) L.col(i) = Eigen::Vector2d(0.001 * i, 0.002 * i);
  EXPECT_FALSE(gift::fit_circle_2d(L, &c, &r, &rms));
}

TEST(RevolutionCompletion, AHalfSeenLyingCylinderComesOutRound) {
  for (const double radius : {0.005, 0.0084, 0.012}) {
    const LyingCylinder cyl = lying(0.50, 0.22, -1.4, radius, 0.065);
    const Seen s = scan(cyl, kRobotSide);
    ASSERT_GT(s.points_W.cols(), 500);
    // The views do not see the underside: true surface points with a
    // downward normal (n_z < -0.5) have no measured point within 2 mm.
    const gift::RevolutionCompletion rc = gift::revolution_completion(s.points_W, s.normals_W, kTable, s.views);
    ASSERT_TRUE(rc.applied) << rc.note;
    EXPECT_NEAR(rc.radius_m, radius, 0.001) << rc.note;
    EXPECT_GT(std::abs(rc.axis_dir_W.dot(cyl.axis_W)), std::cos(2.0 * M_PI / 180.0));
    const Eigen::Vector3d dq = rc.axis_point_W - cyl.centre_W;
    EXPECT_LT((dq - dq.dot(cyl.axis_W) * cyl.axis_W).norm(), 0.001) << "axis off: " << dq.transpose();
    // The added points lie on the true round (90 % within 1 mm), above the
    // table, in no space seen empty, with unit normals.
    int near = 0;
    for (Eigen::Index i = 0; i < rc.points_W.cols(); ++i) {
      near += std::abs(off_surface(cyl, rc.points_W.col(i))) < 0.001 ? 1 : 0;
      EXPECT_GE(rc.points_W(2, i), -1e-12);
      EXPECT_NEAR(rc.normals_W.col(i).norm(), 1.0, 1e-9);
    }
    EXPECT_GT(near, 0.9 * double(rc.points_W.cols())) << rc.note;
    for (Eigen::Index i = 0; i < rc.points_W.cols(); i += 17)
      EXPECT_FALSE(gift::seen_empty(rc.points_W.col(i), s.views, gift::RevolutionCompletionOptions{}.free_space_margin_m));
    // The underside is covered now: samples of the true round's lower half
    // (angles below the axis, away from the caps) with a point within 2 mm.
    Eigen::Matrix3Xd both(3, s.points_W.cols() + rc.points_W.cols());
    both << s.points_W, rc.points_W;
    const gift::PointTree seen(s.points_W), completed(both);
    const Eigen::Vector3d e = Eigen::Vector3d::UnitZ().cross(cyl.axis_W);
    int under = 0, under_seen = 0, under_done = 0;
    std::vector<int> idx;
    std::vector<double> d2;
    for (int k = 0; k < 40; ++k)
      for (int j = 0; j < 24; ++j) {
        const double ang = -M_PI * (0.1 + 0.8 * j / 23.0);  // lower half, 4 mm clear of the table line
        const Eigen::Vector3d q = cyl.centre_W + (-0.055 + 0.11 * k / 39.0) * cyl.axis_W +
                                  radius * (std::cos(ang) * e + std::sin(ang) * Eigen::Vector3d::UnitZ());
        ++under;
        seen.nearest(q, 1, idx, d2);
        under_seen += d2[0] < 4e-6 ? 1 : 0;
        completed.nearest(q, 1, idx, d2);
        under_done += d2[0] < 4e-6 ? 1 : 0;
      }
    EXPECT_LT(under_seen, 0.6 * under) << "the views should not see the underside (r " << radius << ")";
    EXPECT_GT(under_done, 0.95 * under) << rc.note;
  }
}

TEST(RevolutionCompletion, NoisyDepthStillGivesTheRadiusWithinAMillimetre) {
  const LyingCylinder cyl = lying(0.45, 0.30, -1.75, 0.006, 0.07);
  const Seen s = scan(cyl, kRobotSide, 0.0005);
  const gift::RevolutionCompletion rc = gift::revolution_completion(s.points_W, s.normals_W, kTable, s.views);
  ASSERT_TRUE(rc.applied) << rc.note;
  EXPECT_NEAR(rc.radius_m, 0.006, 0.001) << rc.note;
  int near = 0;
  for (Eigen::Index i = 0; i < rc.points_W.cols(); ++i) near += std::abs(off_surface(cyl, rc.points_W.col(i))) < 0.0015;
  EXPECT_GT(near, 0.85 * double(rc.points_W.cols())) << rc.note;
}

TEST(RevolutionCompletion, MovingTheSceneMovesTheResultAlong) {
  // Property: translating the table scene (points, views) in the plane and
  // turning it about z gives the same radius and the moved axis.
  const LyingCylinder a = lying(0.50, 0.20, -1.5, 0.007, 0.06);
  const Seen sa = scan(a, kRobotSide);
  const gift::RevolutionCompletion ra = gift::revolution_completion(sa.points_W, sa.normals_W, kTable, sa.views);
  ASSERT_TRUE(ra.applied) << ra.note;
  const Eigen::Isometry3d X = Eigen::Translation3d(0.03, -0.05, 0.0) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ());
  Seen sb = sa;
  sb.points_W = X * sa.points_W;
  sb.normals_W = X.linear() * sa.normals_W;
  for (gift::DepthImage& im : sb.views)
    im.X_WC = gift::DualQuaternion::from_isometry(X * im.X_WC.isometry());
  const gift::RevolutionCompletion rb = gift::revolution_completion(sb.points_W, sb.normals_W, kTable, sb.views);
  ASSERT_TRUE(rb.applied) << rb.note;
  EXPECT_NEAR(rb.radius_m, ra.radius_m, 1e-6);
  EXPECT_NEAR(std::abs(rb.axis_dir_W.dot(X.linear() * ra.axis_dir_W)), 1.0, 1e-6);
  const Eigen::Vector3d dq = rb.axis_point_W - X * ra.axis_point_W;
  EXPECT_LT((dq - dq.dot(rb.axis_dir_W) * rb.axis_dir_W).norm(), 1e-6);
  // Within a voxel of each other: the same number of points, give or take the dedup grid.
  EXPECT_NEAR(double(rb.points_W.cols()), double(ra.points_W.cols()), 0.1 * double(ra.points_W.cols()));
}

TEST(RevolutionCompletion, ARealLyingMarkerScanComesOutRoundAndMeshesNearTheTruth) {
  // markers_03 (r 5 mm) lying along x, as `gift perceive` fused it from the
  // wrist camera, noise on (tests/data/clouds/markers_03_lying_scan.ply:
  // x y z nx ny nz after the header); the table plane that scan measured.
  std::ifstream in(std::string(GIFT_SOURCE_DIR) + "/tests/data/clouds/markers_03_lying_scan.ply");
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
  }
  std::vector<Eigen::Vector3d> p, nr;
  double x, y, z, nx, ny, nz;
  while (in >> x >> y >> z >> nx >> ny >> nz) p.emplace_back(x, y, z), nr.emplace_back(nx, ny, nz);
  ASSERT_EQ(p.size(), 761u);
  Eigen::Matrix3Xd P(3, Eigen::Index(p.size())), N(3, Eigen::Index(p.size()));
  for (size_t i = 0; i < p.size(); ++i) P.col(Eigen::Index(i)) = p[i], N.col(Eigen::Index(i)) = nr[i];
  const Eigen::Vector4d plane(3.437e-06, -5.343e-05, 1.0, 1.518e-05);
  const gift::RevolutionCompletion rc = gift::revolution_completion(P, N, plane, {});
  ASSERT_TRUE(rc.applied) << rc.note;
  EXPECT_NEAR(rc.radius_m, 0.005, 0.001) << rc.note;
  EXPECT_NEAR(rc.axis_point_W.z(), 0.005, 0.001) << rc.note;  // resting on the table
  EXPECT_NEAR(rc.axis_dir_W.z(), 0.0, 1e-3);  // in the table plane (the scan's marker lies ~10 deg off y_W)
  // Meshed as scene_scan does with the completion (no table points under
  // it): the middle of the mesh within 1.5 mm of the true cylinder (the
  // mesher alone, with the table bottom, is held to 3 mm:
  // cluster_mesher_test ThinLyingMarkerIsRetriedFinerNotTakenAsItsHull).
  Eigen::Matrix3Xd PP(3, P.cols() + rc.points_W.cols()), NN(3, P.cols() + rc.points_W.cols());
  PP << P, rc.points_W;
  NN << N, rc.normals_W;
  gift::ClusterMeshOptions mo;
  mo.close_bottom = false;
  mo.poisson.depth = 6;
  mo.target_vertices = 800;
  const gift::ClusterMesh m = gift::mesh_cluster(PP, NN, plane, mo);
  ASSERT_TRUE(m.ok());
  EXPECT_FALSE(m.used_convex_hull);
  // The true cylinder: r 5 mm about a horizontal axis 5 mm up, through the
  // fitted axis' horizontal line (checked above); the middle 100 mm.
  const Eigen::Vector3d a = rc.axis_dir_W, c(rc.axis_point_W.x(), rc.axis_point_W.y(), 0.005);
  double worst = 0, lowest = 1.0;
  for (int v = 0; v < m.mesh.num_vertices(); ++v) {
    const Eigen::Vector3d q = m.mesh.V.row(v).transpose() - c;
    if (std::abs(q.dot(a)) > 0.05) continue;
    worst = std::max(worst, std::abs((q - q.dot(a) * a).norm() - 0.005));
    lowest = std::min(lowest, q.z() + 0.005);
  }
  EXPECT_LT(worst, 0.0015) << rc.note;
  EXPECT_LT(lowest, 0.0015) << "the underside reaches down to the table";
}

TEST(RevolutionCompletion, LeavesAloneTallShortAndNonRoundObjects) {
  // A standing tall box, a low square tile, and a lying flat plank (its
  // cross-section 40 x 8 mm is no circle): nothing is added.
  test_views::World w;
  w.table_half_m = Eigen::Vector2d(1.5, 1.5);
  for (const Eigen::Vector3d& half : {Eigen::Vector3d(0.03, 0.03, 0.05), Eigen::Vector3d(0.03, 0.03, 0.005),
                                     Eigen::Vector3d(0.02, 0.07, 0.004 + 0.001)}) {
    w.boxes = {test_views::box_on_table(w, 0.55, 0.0, 0.0, half)};
    gift::ViewPlanOptions plan;
    plan.azimuths_deg = kRobotSide;
    plan.look_at_W = Eigen::Vector3d(0.55, 0.0, 0.02);
    const std::vector<gift::DepthImage> views = test_views::render_views(w, plan, test_views::intrinsics(320, 240));
    const Eigen::Matrix3Xd P = test_views::seen_above_table(views, 0.004).points_W;
    Eigen::Matrix3Xd N(3, P.cols());
    N.colwise() = Eigen::Vector3d::UnitZ();
    const gift::RevolutionCompletion rc = gift::revolution_completion(P, N, kTable, views);
    EXPECT_FALSE(rc.applied) << half.transpose() << ": " << rc.note;
    EXPECT_EQ(rc.points_W.cols(), 0);
  }
  const LyingCylinder cyl = lying(0.50, 0.22, -1.4, 0.006, 0.065);
  const Seen s = scan(cyl, kRobotSide);
  EXPECT_THROW(gift::revolution_completion(s.points_W, s.normals_W.leftCols(3), kTable, s.views), gift::InputError);
  EXPECT_THROW(gift::revolution_completion(s.points_W, s.normals_W, Eigen::Vector4d::Zero(), s.views), gift::InputError);
}

}  // namespace
