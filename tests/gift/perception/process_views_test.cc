// process_views on exact ray-cast depth images of boxes on a table: the
// reconstruction is close to the true surface, watertight, and moves with
// the scene; bad input gives InputError or a result that says what is missing.
#include <cmath>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_validation.h"
#include "gift/perception/scene_scan.h"
#include "gift/perception/surface_sampling.h"
#include "tests/gift/perception/synthetic_views.h"
#include "tests/support/errors.h"

namespace {

using test_views::Box;
using test_views::World;

// Four views around (0.55, 0, 0.04) plus one from straight above.
std::vector<gift::DepthImage> scan(const World& world, const Eigen::Vector3d& look_at_W) {
  gift::ViewPlanOptions plan;
  plan.look_at_W = look_at_W;
  std::vector<gift::DepthImage> views = test_views::render_views(world, plan);
  gift::ViewPlanOptions top = plan;
  top.views = 1;
  top.azimuths_deg.clear();
  top.elevation_deg = 90.0;
  top.radius_m = 0.45;
  views.push_back(test_views::render_views(world, top).front());
  return views;
}

World table_world(const Eigen::Isometry3d& X_WT = Eigen::Isometry3d(Eigen::Translation3d(0.55, 0, 0))) {
  World w;
  w.X_WT = X_WT;
  return w;
}

// Cheaper meshing for the tests that do not check the vertex count (they
// run under the sanitizers in CI).
gift::PerceptionOptions quick() {
  gift::PerceptionOptions o;
  o.target_vertices = 800;
  return o;
}

bool any_contains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v)
    if (x.find(s) != std::string::npos) return true;
  return false;
}

TEST(ProcessViews, BoxOnTableGivesAWatertightMeshNearTheTrueSurface) {
  World w = table_world();
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.0, 0.3, {0.03, 0.02, 0.05}));
  const gift::SceneScan s = gift::process_views(scan(w, {0.55, 0, 0.04}));
  ASSERT_EQ(s.objects.size(), 1u);
  const gift::PerceivedObject& o = s.objects[0];
  const gift::MeshReport r = gift::validate_mesh(o.mesh_W);
  EXPECT_TRUE(r.is_valid_for_spectral()) << gift::format_report(r);
  EXPECT_TRUE(r.is_closed());
  EXPECT_EQ(r.components, 1);
  EXPECT_NEAR(o.mesh_W.num_vertices(), 2200, 220);
  const Eigen::VectorXd d = gift::symmetric_surface_distances(o.mesh_W, test_views::box_mesh(w.boxes[0]), 4000);
  EXPECT_LT(d.mean(), 0.0015) << "mean surface distance (m)";
  // Size along the frame's axes: 60 x 40 x 100 mm (Poisson rounds the edges
  // and the footprint closure may bulge by a few mm at the bottom).
  EXPECT_NEAR(o.size_m.x(), 0.06, 0.006);
  EXPECT_NEAR(o.size_m.y(), 0.04, 0.006);
  EXPECT_NEAR(o.size_m.z(), 0.10, 0.004);
  EXPECT_NEAR(o.X_WO.translation().z(), 0.05, 0.003);
  // The table plane z = 0, normal up.
  EXPECT_NEAR(s.table_plane_W[2], 1.0, 1e-3);
  EXPECT_NEAR(s.table_plane_W[3], 0.0, 5e-4);
  EXPECT_EQ(o.points_W.cols(), o.normals_W.cols());
  EXPECT_FALSE(o.cut_by_border);
  EXPECT_EQ(s.views_used, 5);
}

// The cloud handed on is the measured one plus the mesh vertices the views
// never came near (here the bottom on the table): each added point is a mesh
// vertex farther than complete_min_distance_m from every measured point,
// with a unit outward normal; switched off, the cloud is the measured one.
TEST(ProcessViews, CloudIsCompletedWithTheUnseenMeshSurfaceOnly) {
  World w = table_world();
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.0, 0.3, {0.03, 0.02, 0.05}));
  const std::vector<gift::DepthImage> views = scan(w, {0.55, 0, 0.04});
  gift::PerceptionOptions o = quick();
  const gift::SceneScan s = gift::process_views(views, o);
  ASSERT_EQ(s.objects.size(), 1u);
  const gift::PerceivedObject& obj = s.objects[0];
  const Eigen::Index m = obj.measured_points, n = obj.points_W.cols();
  ASSERT_GT(m, 100);
  ASSERT_GT(n, m);
  ASSERT_EQ(obj.normals_W.cols(), n);
  int bottom = 0;
  for (Eigen::Index i = m; i < n; ++i) {
    const Eigen::Vector3d p = obj.points_W.col(i);
    double nearest_vertex = 1e9, nearest_measured = 1e9;
    for (int v = 0; v < obj.mesh_W.num_vertices(); ++v)
      nearest_vertex = std::min(nearest_vertex, (obj.mesh_W.V.row(v).transpose() - p).norm());
    for (Eigen::Index j = 0; j < m; ++j) nearest_measured = std::min(nearest_measured, (obj.points_W.col(j) - p).norm());
    EXPECT_LT(nearest_vertex, 1e-12);
    EXPECT_GT(nearest_measured, o.complete_min_distance_m);
    EXPECT_NEAR(obj.normals_W.col(i).norm(), 1.0, 1e-9);
    bottom += p.z() < 0.004 && obj.normals_W(2, i) < -0.9;
  }
  EXPECT_GT(bottom, 20);  // the unseen bottom face is in
  o.complete_cloud = false;
  const gift::SceneScan plain = gift::process_views(views, o);
  ASSERT_EQ(plain.objects.size(), 1u);
  EXPECT_EQ(plain.objects[0].points_W.cols(), plain.objects[0].measured_points);
  EXPECT_EQ(plain.objects[0].measured_points, m);
}

TEST(ProcessViews, MovingTheSceneMovesThePoseBySameMotion) {
  World a = table_world();
  a.boxes.push_back(test_views::box_on_table(a, 0.0, 0.0, 0.0, {0.035, 0.02, 0.04}));
  // The same world moved by a rigid motion about z (the table stays horizontal).
  const Eigen::Isometry3d M = Eigen::Translation3d(0.03, -0.04, 0.0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  World b = a;
  b.X_WT = M * a.X_WT;
  b.boxes[0].X_WB = M * a.boxes[0].X_WB;
  const gift::SceneScan sa = gift::process_views(scan(a, {0.55, 0, 0.04}), quick());
  const gift::SceneScan sb = gift::process_views(scan(b, M * Eigen::Vector3d(0.55, 0, 0.04)), quick());
  ASSERT_EQ(sa.objects.size(), 1u);
  ASSERT_EQ(sb.objects.size(), 1u);
  const Eigen::Isometry3d Xa = sa.objects[0].X_WO.isometry(), Xb = sb.objects[0].X_WO.isometry();
  EXPECT_LT(((M * Xa).translation() - Xb.translation()).norm(), 0.002);
  // Axes: z identical; x up to the sign a box's symmetry leaves open.
  const Eigen::Matrix3d Ra = M.linear() * Xa.linear(), Rb = Xb.linear();
  EXPECT_GT(Ra.col(2).dot(Rb.col(2)), std::cos(2.0 * M_PI / 180));
  EXPECT_GT(std::abs(Ra.col(0).dot(Rb.col(0))), std::cos(2.0 * M_PI / 180));
  EXPECT_LT((sa.objects[0].size_m - sb.objects[0].size_m).norm(), 0.002);
}

TEST(ProcessViews, ObjectsOneCentimetreApartStaySeparate) {
  World w = table_world();
  w.boxes.push_back(test_views::box_on_table(w, 0.0, -0.025, 0.0, {0.03, 0.015, 0.04}));
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.025, 0.0, {0.03, 0.015, 0.03}));
  const std::vector<gift::DepthImage> views = scan(w, {0.55, 0, 0.04});
  const gift::SceneScan s = gift::process_views(views, quick());
  ASSERT_EQ(s.objects.size(), 2u);
  // Determinism: the same images give the same meshes bit for bit, with the
  // objects meshed on two threads (PCL's threaded Poisson did not: issue 8).
  gift::PerceptionOptions two_threads = quick();
  two_threads.threads = 2;
  const gift::SceneScan again = gift::process_views(views, two_threads);
  ASSERT_EQ(again.objects.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(again.objects[i].mesh_W.V == s.objects[i].mesh_W.V) << "object " << i;
    EXPECT_TRUE(again.objects[i].mesh_W.F == s.objects[i].mesh_W.F) << "object " << i;
  }
  // The -y box is the 80 mm tall one, the +y box 60 mm.
  const bool first_is_minus_y = s.objects[0].X_WO.translation().y() < s.objects[1].X_WO.translation().y();
  const gift::PerceivedObject& minus_y = s.objects[first_is_minus_y ? 0 : 1];
  const gift::PerceivedObject& plus_y = s.objects[first_is_minus_y ? 1 : 0];
  EXPECT_NEAR(minus_y.X_WO.translation().y(), -0.025, 0.003);
  EXPECT_NEAR(plus_y.X_WO.translation().y(), 0.025, 0.003);
  EXPECT_NEAR(minus_y.size_m.z(), 0.08, 0.005);
  EXPECT_NEAR(plus_y.size_m.z(), 0.06, 0.005);
}

TEST(ProcessViews, ASmallFragmentNearAnObjectJoinsItAFarOneIsDropped) {
  // A 6 x 6 x 10 mm fragment 12 mm from a box (a thin part of it that fell
  // apart) and another 80 mm from it: both far below min_cluster_points.
  World w = table_world();
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.0, 0.0, {0.03, 0.02, 0.04}));
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.035, 0.0, {0.003, 0.003, 0.005}));
  w.boxes.push_back(test_views::box_on_table(w, 0.0, -0.10, 0.0, {0.003, 0.003, 0.005}));
  const std::vector<gift::DepthImage> views = scan(w, {0.55, 0, 0.04});
  const gift::SceneScan joined = gift::process_views(views, quick());
  ASSERT_EQ(joined.objects.size(), 1u);
  int dropped_joined = 0;
  for (const auto& m : joined.warnings) dropped_joined += m.find("dropped a cluster") != std::string::npos;
  gift::PerceptionOptions never = quick();
  never.attach_small_within_m = 0.0;
  const gift::SceneScan apart = gift::process_views(views, never);
  ASSERT_EQ(apart.objects.size(), 1u);
  int dropped_apart = 0;
  for (const auto& m : apart.warnings) dropped_apart += m.find("dropped a cluster") != std::string::npos;
  EXPECT_EQ(dropped_apart, dropped_joined + 1) << "the near fragment is joined, the far one still dropped";
  EXPECT_GE(dropped_joined, 1);
  // Joined, the box's cloud reaches the fragment (y up to ~0.038).
  EXPECT_GT(joined.objects[0].points_W.row(1).head(joined.objects[0].measured_points).maxCoeff(), 0.032);
  EXPECT_LT(apart.objects[0].points_W.row(1).head(apart.objects[0].measured_points).maxCoeff(), 0.025);
}

TEST(ProcessViews, NoImagesOrMalformedImagesAreInputErrors) {
  EXPECT_THROW(gift::process_views({}), gift::InputError);
  World w = table_world();
  gift::DepthImage im = test_views::render(w, gift::plan_views({}).front());
  gift::DepthImage short_image = im;
  short_image.depth_m.pop_back();
  const std::string msg = gift::testing::input_error_message([&] { gift::process_views({short_image}); });
  EXPECT_NE(msg.find("depth view 0"), std::string::npos) << msg;
  gift::DepthImage bad_pose = im;
  bad_pose.X_WC = gift::DualQuaternion(Eigen::Quaterniond(2, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0));
  EXPECT_THROW(gift::process_views({bad_pose}), gift::InputError);
  gift::PerceptionOptions o;
  o.voxel_m = 0;
  EXPECT_THROW(gift::process_views({im}, o), gift::InputError);
}

TEST(ProcessViews, EmptyAndAllInvalidDepthSayWhatIsMissing) {
  World w = table_world();
  gift::DepthImage im = test_views::render(w, gift::plan_views({}).front());
  std::fill(im.depth_m.begin(), im.depth_m.end(), 0.0f);
  gift::DepthImage nan_image = im;
  std::fill(nan_image.depth_m.begin(), nan_image.depth_m.end(), std::nanf(""));
  const gift::SceneScan s = gift::process_views({im, nan_image});
  EXPECT_TRUE(s.objects.empty());
  EXPECT_EQ(s.views_used, 0);
  EXPECT_TRUE(any_contains(s.warnings, "view 0: no valid depth")) << s.warnings.size();
  EXPECT_TRUE(any_contains(s.warnings, "view 1: no valid depth"));
  EXPECT_TRUE(any_contains(s.warnings, "no points in the workspace"));
}

TEST(ProcessViews, CameraLookingAtNothingSaysSo) {
  World w = table_world();
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.0, 0.0, {0.03, 0.03, 0.03}));
  // Looking up at the sky: every ray misses.
  // Optical z = +z_W: the camera looks straight up.
  const gift::DualQuaternion up =
      gift::DualQuaternion::from_position_quaternion({0.55, 0, 0.4}, Eigen::Quaterniond::Identity());
  const gift::SceneScan s = gift::process_views({test_views::render(w, up)});
  EXPECT_TRUE(s.objects.empty());
  EXPECT_TRUE(any_contains(s.warnings, "no valid depth"));
  // Looking at the table from far outside the workspace box.
  gift::ViewPlanOptions far;
  far.look_at_W = {3.0, 3.0, 0.0};
  World far_world = table_world(Eigen::Isometry3d(Eigen::Translation3d(3.0, 3.0, 0.0)));
  const gift::SceneScan s2 = gift::process_views({test_views::render(far_world, gift::plan_views(far).front())});
  EXPECT_TRUE(s2.objects.empty());
  EXPECT_TRUE(any_contains(s2.warnings, "sees nothing inside the workspace"));
}

TEST(ProcessViews, OnePointCloudGivesNoObjectAndSaysWhy) {
  World w = table_world();
  gift::DepthImage im = test_views::render(w, gift::plan_views({}).front());
  const size_t keep = im.depth_m.size() / 2 + 100;
  for (size_t i = 0; i < im.depth_m.size(); ++i)
    if (i != keep) im.depth_m[i] = 0.0f;
  ASSERT_GT(im.depth_m[keep], 0.0f);
  const gift::SceneScan s = gift::process_views({im});
  EXPECT_TRUE(s.objects.empty());
  EXPECT_EQ(s.views_used, 1);
  EXPECT_TRUE(any_contains(s.warnings, "no table plane"));
  EXPECT_TRUE(any_contains(s.warnings, "no objects"));
}

TEST(ProcessViews, ObjectCutByTheImageBorderIsFlagged) {
  World w = table_world();
  // One top view; the box sits partly outside its image (image right = +y_W;
  // 320 px at fx 290 px span +-0.215 m at the box top, 0.39 m away).
  w.boxes.push_back(test_views::box_on_table(w, 0.0, 0.21, 0.0, {0.03, 0.04, 0.03}));
  gift::ViewPlanOptions top;
  top.views = 1;
  top.azimuths_deg.clear();
  top.elevation_deg = 90.0;
  top.radius_m = 0.45;
  top.look_at_W = {0.55, 0, 0};
  const gift::SceneScan s = gift::process_views(test_views::render_views(w, top), quick());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_TRUE(s.objects[0].cut_by_border);
  EXPECT_TRUE(any_contains(s.warnings, "cut by the image border"));
  EXPECT_TRUE(gift::validate_mesh(s.objects[0].mesh_W).is_valid_for_spectral());
  // Seen whole from the planned views it is not cut.
  World inside = table_world();
  inside.boxes.push_back(test_views::box_on_table(inside, 0.0, 0.0, 0.0, {0.03, 0.04, 0.03}));
  const gift::SceneScan s2 = gift::process_views(test_views::render_views(inside, top), quick());
  ASSERT_EQ(s2.objects.size(), 1u);
  EXPECT_FALSE(s2.objects[0].cut_by_border);
}

TEST(PlanViews, CamerasLookAtTheCentreFromTheGivenDistanceAndElevation) {
  gift::ViewPlanOptions o;
  EXPECT_EQ(gift::plan_views(o).size(), 4u);  // the default azimuths
  o.azimuths_deg.clear();
  o.views = 5;
  const auto poses = gift::plan_views(o);
  ASSERT_EQ(poses.size(), 5u);
  for (const auto& X : poses) {
    const Eigen::Vector3d p = X.translation();
    const Eigen::Vector3d z = X.rotation() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR((p - o.look_at_W).norm(), o.radius_m, 1e-9);
    EXPECT_GT(z.dot((o.look_at_W - p).normalized()), 1 - 1e-9);
    EXPECT_NEAR(std::asin((p - o.look_at_W).z() / o.radius_m) * 180 / M_PI, o.elevation_deg, 1e-6);
    // Image x axis horizontal.
    EXPECT_NEAR((X.rotation() * Eigen::Vector3d::UnitX()).z(), 0.0, 1e-9);
  }
  o.views = 0;
  EXPECT_THROW(gift::plan_views(o), gift::InputError);
  o.views = 3;
  o.elevation_deg = 95;
  EXPECT_THROW(gift::plan_views(o), gift::InputError);
}

}  // namespace
