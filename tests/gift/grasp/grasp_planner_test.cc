// Properties of the LoCoMo-style planner: equivariance under rigid motions,
// antipodal grasps on boxes, the stroke limit, collision freedom, regions,
// input errors.
#include "gift/grasp/grasp_planner.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gift/grasp/grasp_filters.h"
#include "gift/grasp/oriented_cloud.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/objects/object_catalog.h"
#include "tests/support/errors.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

OrientedCloud box_cloud(double sx, double sy, double sz, int n, std::uint64_t seed = 3) {
  return sample_oriented_cloud(make_box(sx, sy, sz, 4), n, seed);
}

OrientedCloud moved(const OrientedCloud& c, const DualQuaternion& X) {
  OrientedCloud out = c;
  const Eigen::Isometry3d T = X.isometry();
  for (int i = 0; i < c.points.cols(); ++i) {
    out.points.col(i) = T * Eigen::Vector3d(c.points.col(i));
    out.normals.col(i) = T.linear() * c.normals.col(i);
  }
  return out;
}

// No point of the cloud inside the gripper (palm, camera, open fingers
// swept back by the approach clearance) at any returned grasp.
void expect_collision_free(const std::vector<GraspCandidate>& grasps, const Eigen::Matrix3Xd& P,
                           const GraspPlannerOptions& o) {
  const std::vector<GripperBox> boxes =
      gripper_boxes(o.gripper, o.gripper.max_opening_m, o.approach_clearance_m);
  for (size_t k = 0; k < grasps.size(); ++k) {
    const Eigen::Isometry3d X_GW = grasps[k].X_WG.isometry().inverse();
    for (int i = 0; i < P.cols(); ++i) {
      const Eigen::Vector3d p_G = X_GW * Eigen::Vector3d(P.col(i));
      for (const GripperBox& b : boxes) ASSERT_FALSE(b.contains(p_G)) << "grasp " << k << " point " << i;
    }
  }
}

TEST(GraspPlanner, BoxGraspsAreAntipodalAcrossParallelFaces) {
  const double sx = 0.05, sy = 0.04, sz = 0.10;
  const OrientedCloud c = box_cloud(sx, sy, sz, 3000);
  const GraspPlannerOptions o;
  const std::vector<GraspCandidate> grasps = plan_grasps(c.points, c.normals, o);
  ASSERT_GE(grasps.size(), 5u);
  for (size_t k = 0; k < grasps.size(); ++k) {
    const GraspCandidate& g = grasps[k];
    EXPECT_LT(g.opening_m, 0.07);
    EXPECT_GT(g.score, 0.0);
    EXPECT_LE(g.score, 1.0);
    if (k > 0) {
      EXPECT_LE(g.score, grasps[k - 1].score);
    }
    const Eigen::Vector3d y_G = g.X_WG.transform_vector(Eigen::Vector3d::UnitY());
    // The jaw axis is along x or y of the box (z is 0.1 m, beyond the stroke).
    const int axis = std::abs(y_G.x()) > std::abs(y_G.y()) ? 0 : 1;
    const double extent = axis == 0 ? sx : sy;
    EXPECT_GT(std::abs(y_G[axis]), std::cos(0.3)) << "grasp " << k;
    // Contacts on the two opposite faces, the left pad on the +y_G side.
    EXPECT_NEAR(std::abs(g.contact_a_W[axis]), extent / 2, 0.0025) << "grasp " << k;
    EXPECT_NEAR(std::abs(g.contact_b_W[axis]), extent / 2, 0.0025) << "grasp " << k;
    EXPECT_LT(g.contact_a_W[axis] * g.contact_b_W[axis], 0.0);
    EXPECT_GT((g.contact_a_W - g.contact_b_W).dot(y_G), 0.0);
    EXPECT_NEAR(g.opening_m, extent, 0.0025);
    // G midway between the contacts along the jaw axis.
    EXPECT_NEAR((g.X_WG.translation() - 0.5 * (g.contact_a_W + g.contact_b_W)).dot(y_G), 0.0, 1e-3);
  }
  expect_collision_free(grasps, c.points, o);
}

TEST(GraspPlanner, RigidMotionMovesEveryGraspByTheSameMotion) {
  const GeneratedObject bottle = generate_demo_object(ObjectCategory::kBottles);
  const OrientedCloud c = sample_oriented_cloud(bottle.mesh, 3000, 5);
  std::mt19937_64 rng(11);
  const DualQuaternion X = testing::random_pose(rng, 0.5);
  const std::vector<GraspCandidate> a = plan_grasps(c.points, c.normals);
  const OrientedCloud cm = moved(c, X);
  const std::vector<GraspCandidate> b = plan_grasps(cm.points, cm.normals);
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(testing::PoseNear(X * a[k].X_WG, b[k].X_WG, 1e-7)) << "grasp " << k;
    EXPECT_NEAR(a[k].score, b[k].score, 1e-9);
    EXPECT_NEAR(a[k].opening_m, b[k].opening_m, 1e-9);
    EXPECT_LT((X.transform_point(a[k].contact_a_W) - b[k].contact_a_W).norm(), 1e-7);
    EXPECT_LT((X.transform_point(a[k].contact_b_W) - b[k].contact_b_W).norm(), 1e-7);
  }
}

TEST(GraspPlanner, ApproachConeKeepsGraspsNearTheReferenceAndMovesWithTheCloud) {
  const GeneratedObject bottle = generate_demo_object(ObjectCategory::kBottles);
  const OrientedCloud c = sample_oriented_cloud(bottle.mesh, 3000, 5);
  GraspPlannerOptions o;
  o.approach_W = Eigen::Vector3d(0.1, 0.0, -1.0);  // from above, slightly tilted
  o.approach_max_angle_rad = 0.35;
  const GraspPlan plan = plan_grasps_report(c.points, c.normals, o);
  ASSERT_FALSE(plan.grasps.empty()) << plan.message;
  EXPECT_GT(plan.stats.outside_cone, 0);
  for (const GraspCandidate& g : plan.grasps) {
    const Eigen::Vector3d z_G = g.X_WG.transform_vector(Eigen::Vector3d::UnitZ());
    EXPECT_LE(std::acos(z_G.dot(o.approach_W.normalized())), 0.35 + 1e-9);
  }
  expect_collision_free(plan.grasps, c.points, o);
  // The same after a rigid motion of the cloud and of the reference.
  std::mt19937_64 rng(4);
  const DualQuaternion X = testing::random_pose(rng, 0.3);
  GraspPlannerOptions om = o;
  om.approach_W = X.transform_vector(o.approach_W);
  const OrientedCloud cm = moved(c, X);
  const std::vector<GraspCandidate> b = plan_grasps(cm.points, cm.normals, om);
  ASSERT_EQ(b.size(), plan.grasps.size());
  for (size_t k = 0; k < b.size(); ++k) EXPECT_TRUE(testing::PoseNear(X * plan.grasps[k].X_WG, b[k].X_WG, 1e-7));
}

TEST(GraspPlanner, TablePlaneKeepsTheGripperAboveTheTable) {
  // A flat sponge on the table (object frame: bottom at z = 0).
  const GeneratedObject block = generate_demo_object(ObjectCategory::kBlocks);
  const OrientedCloud c = sample_oriented_cloud(block.mesh, 3000, 8);
  GraspPlannerOptions o;
  o.max_grasps = 40;
  const std::vector<GraspCandidate> free_grasps = plan_grasps(c.points, c.normals, o);
  const Eigen::Vector4d table(0, 0, 1, 0);
  SceneCollisionOptions so;
  so.approach_clearance_m = o.approach_clearance_m;
  // Unconstrained, some grasps put the palm or fingers through the table ...
  EXPECT_LT(filter_by_plane(free_grasps, table, so).size(), free_grasps.size());
  // ... with the plane, none does, and grasps remain.
  o.table_plane_W = table;
  const GraspPlan plan = plan_grasps_report(c.points, c.normals, o);
  ASSERT_FALSE(plan.grasps.empty()) << plan.message;
  EXPECT_GT(plan.stats.below_table, 0);
  EXPECT_EQ(filter_by_plane(plan.grasps, table, so).size(), plan.grasps.size());
  expect_collision_free(plan.grasps, c.points, o);
}

// A marker-like cylinder (r 6 mm) lying on the table: centred on the contact
// axis (6 mm up) the 40 mm pads reach 14 mm below the table top, so every
// top grasp slides G up the fingers; the contacts stay on the axis's height
// and on the pads, the gripper clears the table by table_clearance_m.
TEST(GraspPlanner, LyingCylinderIsGraspedHigherUpThePads) {
  const double r = 0.006;
  TriangleMesh cyl = make_cylinder(r, 0.12, 48, 40);  // axis z, centred
  // Axis along x_W at height r: (x, y, z) -> (z, y, r - x), a turn about y_W.
  Eigen::MatrixX3d V = cyl.V;
  for (int i = 0; i < V.rows(); ++i) V.row(i) = Eigen::RowVector3d(cyl.V(i, 2), cyl.V(i, 1), r - cyl.V(i, 0));
  cyl.V = V;
  const OrientedCloud c = sample_oriented_cloud(cyl, 3000, 4);
  GraspPlannerOptions o;
  o.table_plane_W = Eigen::Vector4d(0, 0, 1, 0);
  o.approach_W = Eigen::Vector3d(0, 0, -1);
  o.approach_max_angle_rad = 30.0 * M_PI / 180.0;
  const GraspPlan plan = plan_grasps_report(c.points, c.normals, o);
  ASSERT_FALSE(plan.grasps.empty()) << plan.message;
  EXPECT_GT(plan.stats.lifted, 0);
  // Clear of the table plane raised by the clearance.
  EXPECT_EQ(filter_by_plane(plan.grasps, Eigen::Vector4d(0, 0, 1, -o.table_clearance_m + 1e-4), {}).size(),
            plan.grasps.size());
  const double hl = 0.5 * o.gripper.pad_length_m;
  for (const GraspCandidate& g : plan.grasps) {
    // The jaws normal to the cylinder's axis (x_W); each contact on its
    // surface (r from the axis, patch centroids sit a little inside), at the
    // equator or above it by at most the friction cone's reach (a pair of
    // samples up the sides whose normals are within the cone of the jaw line:
    // the pads, slid up from the table, stop on them).
    const Eigen::Vector3d y_G = g.X_WG.transform_vector(Eigen::Vector3d::UnitY());
    EXPECT_LT(std::abs(y_G.x()), 0.02);
    for (const Eigen::Vector3d& p : {g.contact_a_W, g.contact_b_W}) {
      EXPECT_NEAR(Eigen::Vector2d(p.y(), p.z() - r).norm(), r, 0.001);
      EXPECT_GE(p.z(), r - 0.002);
      EXPECT_LE(p.z(), r + r * std::sin(std::atan(o.friction_coefficient)) + 0.0005);
      // On the pad, towards its far end: z_G of the contact in (0, hl].
      const Eigen::Vector3d p_G = g.X_WG.conjugate().transform_point(p);
      EXPECT_GT(p_G.z(), 0.5 * hl);
      EXPECT_LE(p_G.z(), hl);
      EXPECT_LE(std::abs(p_G.x()), 0.5 * o.gripper.pad_width_m);
    }
    EXPECT_GE(g.X_WG.translation().z(), hl + o.table_clearance_m - 1e-6);
  }
  expect_collision_free(plan.grasps, c.points, o);
  // A rigid motion of the cloud, the table and the approach moves every grasp by it.
  std::mt19937_64 rng(21);
  const DualQuaternion X = testing::random_pose(rng, 0.3);
  GraspPlannerOptions om = o;
  om.approach_W = X.transform_vector(o.approach_W);
  const Eigen::Vector3d n_m = X.transform_vector(Eigen::Vector3d::UnitZ());
  om.table_plane_W = Eigen::Vector4d(n_m.x(), n_m.y(), n_m.z(), -n_m.dot(X.translation()));
  const OrientedCloud cm = moved(c, X);
  const std::vector<GraspCandidate> b = plan_grasps(cm.points, cm.normals, om);
  ASSERT_EQ(b.size(), plan.grasps.size());
  for (size_t k = 0; k < b.size(); ++k) EXPECT_TRUE(testing::PoseNear(X * plan.grasps[k].X_WG, b[k].X_WG, 1e-7)) << k;
  // Without room to slide on the pads, nothing is left.
  GraspPlannerOptions no_slide = o;
  no_slide.pad_edge_margin_m = hl;
  EXPECT_TRUE(plan_grasps(c.points, c.normals, no_slide).empty());
}

// Closing pads turn a cylinder until its contact normals face them: every
// grasp's jaw axis y_G is normal to the axis (the pose it settles in), for a
// lying cylinder in any pose; from the line between the contact samples it
// may be skewed within the friction cone.
TEST(GraspPlanner, JawAxisIsNormalToACylindersAxis) {
  const double r = 0.006;
  const TriangleMesh cyl = make_cylinder(r, 0.12, 48, 40);  // axis z
  const OrientedCloud c = sample_oriented_cloud(cyl, 3000, 5);
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 3; ++trial) {
    const DualQuaternion X = trial == 0 ? DualQuaternion() : testing::random_pose(rng, 0.3);
    const OrientedCloud cm = moved(c, X);
    const Eigen::Vector3d axis_W = X.transform_vector(Eigen::Vector3d::UnitZ());
    GraspPlannerOptions o;
    const std::vector<GraspCandidate> grasps = plan_grasps(cm.points, cm.normals, o);
    ASSERT_FALSE(grasps.empty());
    for (const GraspCandidate& g : grasps) {
      const Eigen::Vector3d y_G = g.X_WG.transform_vector(Eigen::Vector3d::UnitY());
      EXPECT_LT(std::abs(y_G.dot(axis_W)), std::sin(1.0 * M_PI / 180.0)) << "trial " << trial;
    }
    // From the sample line: within the friction cone, not necessarily normal.
    o.jaw_axis_from_normals = false;
    for (const GraspCandidate& g : plan_grasps(cm.points, cm.normals, o)) {
      const Eigen::Vector3d y_G = g.X_WG.transform_vector(Eigen::Vector3d::UnitY());
      EXPECT_LT(std::abs(y_G.dot(axis_W)), std::sin(std::atan(o.friction_coefficient)) + 1e-9);
    }
  }
}

// With a 30 deg approach cone the approaches spread over the cone (the full
// circle's 30 deg grid leaves one of them, the reference itself).
TEST(GraspPlanner, ApproachConeIsSampledInside) {
  const GeneratedObject bottle = generate_demo_object(ObjectCategory::kBottles);
  const OrientedCloud c = sample_oriented_cloud(bottle.mesh, 3000, 5);
  GraspPlannerOptions o;
  o.approach_W = Eigen::Vector3d(1, 0, 0);  // from the side
  o.approach_max_angle_rad = 30.0 * M_PI / 180.0;
  o.max_grasps = 60;
  const std::vector<GraspCandidate> grasps = plan_grasps(c.points, c.normals, o);
  ASSERT_FALSE(grasps.empty());
  double widest = 0.0;
  for (const GraspCandidate& g : grasps) {
    const double a = std::acos(std::clamp(g.X_WG.transform_vector(Eigen::Vector3d::UnitZ()).x(), -1.0, 1.0));
    EXPECT_LE(a, o.approach_max_angle_rad + 1e-9);
    widest = std::max(widest, a);
  }
  EXPECT_GT(widest, 5.0 * M_PI / 180.0);
}

TEST(GraspPlanner, SameSeedSameGraspsOtherSeedStillValid) {
  const OrientedCloud c = box_cloud(0.05, 0.03, 0.08, 2000);
  GraspPlannerOptions o;
  const std::vector<GraspCandidate> a = plan_grasps(c.points, c.normals, o);
  const std::vector<GraspCandidate> b = plan_grasps(c.points, c.normals, o);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(testing::PoseNear(a[k].X_WG, b[k].X_WG, 0.0));
  o.seed = 99;
  const std::vector<GraspCandidate> c2 = plan_grasps(c.points, c.normals, o);
  EXPECT_FALSE(c2.empty());
  expect_collision_free(c2, c.points, o);
}

TEST(GraspPlanner, ObjectWiderThanTheStrokeHasNoGrasp) {
  const OrientedCloud c = box_cloud(0.12, 0.10, 0.09, 3000);
  const GraspPlan plan = plan_grasps_report(c.points, c.normals);
  EXPECT_TRUE(plan.grasps.empty());
  EXPECT_NE(plan.message.find("wider than the gripper's stroke"), std::string::npos) << plan.message;
}

TEST(GraspPlanner, EveryGraspIsCollisionFreeOnCategoryObjects) {
  for (ObjectCategory cat : {ObjectCategory::kCups, ObjectCategory::kMarkers, ObjectCategory::kBlocks}) {
    const GeneratedObject obj = generate_category(cat).front();
    const OrientedCloud c = sample_oriented_cloud(obj.mesh, 2500, 7);
    GraspPlannerOptions o;
    const GraspPlan plan = plan_grasps_report(c.points, c.normals, o);
    EXPECT_FALSE(plan.grasps.empty()) << obj.name << ": " << plan.message;
    expect_collision_free(plan.grasps, c.points, o);
    for (const GraspCandidate& g : plan.grasps) {
      EXPECT_LE(g.opening_m, o.gripper.max_opening_m - 2 * o.clearance_m);
      EXPECT_TRUE(g.X_WG.is_unit(1e-9));
    }
  }
}

TEST(GraspPlanner, RegionRestrictsBothContacts) {
  const GeneratedObject bottle = generate_demo_object(ObjectCategory::kBottles);
  const OrientedCloud c = sample_oriented_cloud(bottle.mesh, 3000, 9);
  // Region: the upper part of the bottle (the neck and shoulder).
  const double z_max = c.points.row(2).maxCoeff(), z_min = c.points.row(2).minCoeff();
  const double z_cut = z_min + 0.6 * (z_max - z_min);
  Eigen::VectorXd w(c.points.cols());
  for (int i = 0; i < w.size(); ++i) w[i] = c.points(2, i) > z_cut ? 0.9 : 0.1;
  GraspPlannerOptions o;
  o.region_weights = w;
  o.region_threshold = 0.5;
  const std::vector<GraspCandidate> in_region = plan_grasps(c.points, c.normals, o);
  ASSERT_FALSE(in_region.empty());
  // The region filter agrees: every planned contact is within 6 mm of the region.
  EXPECT_EQ(filter_by_region(in_region, c.points, w, 0.5, 0.006).size(), in_region.size());
  for (const GraspCandidate& g : in_region) {
    EXPECT_GT(g.contact_a_W.z(), z_cut - 0.004);
    EXPECT_GT(g.contact_b_W.z(), z_cut - 0.004);
  }
  // On an unrestricted plan the filter keeps exactly the grasps whose two
  // contacts are near region points (brute force).
  const std::vector<GraspCandidate> all = plan_grasps(c.points, c.normals);
  const std::vector<GraspCandidate> kept = filter_by_region(all, c.points, w, 0.5, 0.004);
  size_t expected = 0;
  for (const GraspCandidate& g : all) {
    auto near_region = [&](const Eigen::Vector3d& p) {
      for (int i = 0; i < w.size(); ++i)
        if (w[i] >= 0.5 && (c.points.col(i) - p).norm() <= 0.004) return true;
      return false;
    };
    expected += near_region(g.contact_a_W) && near_region(g.contact_b_W);
  }
  EXPECT_EQ(kept.size(), expected);
  EXPECT_LT(kept.size(), all.size());  // the bottle's lower body grasps are dropped
}

// A small region (two pad-sized spots) gets a finer sample spacing, down to
// a quarter, until min_samples samples are drawn.
TEST(GraspPlanner, SmallRegionIsSampledFiner) {
  const GeneratedObject bottle = generate_demo_object(ObjectCategory::kBottles);
  const OrientedCloud c = sample_oriented_cloud(bottle.mesh, 5000, 9);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(c.points.cols());
  const Eigen::Vector3d spots[2] = {{0.0325, 0.0, 0.06}, {-0.0325, 0.0, 0.06}};
  for (int i = 0; i < w.size(); ++i)
    for (const Eigen::Vector3d& p : spots)
      if ((c.points.col(i) - p).norm() < 0.012) w[i] = 1.0;
  GraspPlannerOptions o;
  o.region_weights = w;
  o.min_samples = 0;
  const GraspPlan coarse = plan_grasps_report(c.points, c.normals, o);
  o.min_samples = 60;
  const GraspPlan fine = plan_grasps_report(c.points, c.normals, o);
  EXPECT_LT(coarse.stats.samples, 60);
  EXPECT_GT(fine.stats.samples, coarse.stats.samples);
  EXPECT_GE(fine.stats.pairs, coarse.stats.pairs);
  EXPECT_FALSE(fine.grasps.empty()) << fine.message;
}

TEST(GraspPlanner, BadInputNamesTheInput) {
  using testing::input_error_message;
  const OrientedCloud c = box_cloud(0.05, 0.04, 0.1, 200);
  EXPECT_NE(input_error_message([] { plan_grasps(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0)); })
                .find("points_W: is empty"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { plan_grasps(c.points.leftCols(1), c.normals.leftCols(1)); })
                .find("points_W: has 1 point"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { plan_grasps(c.points, Eigen::Matrix3Xd(3, 0)); })
                .find("normals_W: missing"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { plan_grasps(c.points, c.normals.leftCols(10)); })
                .find("normals_W: has 10 normals for 200 points"),
            std::string::npos);
  Eigen::Matrix3Xd nan_points = c.points;
  nan_points(1, 17) = std::nan("");
  EXPECT_NE(input_error_message([&] { plan_grasps(nan_points, c.normals); }).find("points_W: point 17 is NaN"),
            std::string::npos);
  Eigen::Matrix3Xd zero_normals = c.normals;
  zero_normals.col(3).setZero();
  EXPECT_NE(input_error_message([&] { plan_grasps(c.points, zero_normals); }).find("normal 3 is zero"),
            std::string::npos);
  GraspPlannerOptions o;
  o.friction_coefficient = -1;
  EXPECT_NE(input_error_message([&] { plan_grasps(c.points, c.normals, o); }).find("options.friction_coefficient"),
            std::string::npos);
  o = {};
  o.region_weights = Eigen::VectorXd::Ones(5);
  EXPECT_NE(input_error_message([&] { plan_grasps(c.points, c.normals, o); }).find("options.region_weights"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
