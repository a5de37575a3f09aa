// scan_scene through the MuJoCo robot (OSMesa renders: not `fast`): the block of
// scenes/table.xml is found and meshed close to its true surface; views the
// arm cannot reach are skipped with a warning, not a crash.
#include <algorithm>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gift/mesh/mesh_validation.h"
#include "gift/perception/scene_scan.h"
#include "sim/backend/mujoco_robot.h"
#include "gift/objects/object_catalog.h"
#include "gift/perception/surface_sampling.h"
#include "sim/perception/object_reconstruction.h"
#include "sim/perception/oracle_scan.h"
#include "sim/perception/scan_evaluation.h"
#include "sim/perception/hold_free_bodies.h"
#include "sim/perception/scene_loader.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/scenario/scene_builder.h"
#include "sim/world/mjcf_model.h"

namespace {

std::string source(const std::string& rel) { return std::string(GIFT_SOURCE_DIR) + "/" + rel; }

// The bench robot on scenes/table.xml (one block on the table) with a small
// wrist camera, started; and the check that a scan found that block close to
// its true surface (the oracle's mesh at the state the scan ended in).
class ScanScene : public ::testing::Test {
 protected:
  void start_robot(int width_px = 320, int height_px = 240) {
    model_ = sim::load_mjcf_file(source("scenes/table.xml"));
    sim::MujocoRobotOptions options;
    options.camera_options.width = width_px;
    options.camera_options.height = height_px;
    robot_ = std::make_unique<sim::MujocoRobot>(model_, options);
    ASSERT_TRUE(robot_->start().ok());
  }

  void expect_the_block_found(const gift::SceneScan& scan) {
    ASSERT_EQ(scan.objects.size(), 1u) << (scan.warnings.empty() ? "" : scan.warnings.front());
    mj_forward(model_.get(), robot_->data());
    const sim::ScanEvaluation ev = sim::evaluate_scan(scan, sim::oracle_scan(model_.get(), robot_->data()));
    EXPECT_EQ(ev.objects_matched, 1);
    EXPECT_LT(ev.chamfer_mean_m, 0.002);
    EXPECT_LT(ev.chamfer_p95_m, 0.005);
  }

  sim::ModelPtr model_;
  std::unique_ptr<sim::MujocoRobot> robot_;
};

TEST_F(ScanScene, FindsTheTableBlockWithNoiseOn) {
  ASSERT_NO_FATAL_FAILURE(start_robot());
  gift::ScanOptions scan_options;
  scan_options.views.azimuths_deg = {90, 135, 270};
  scan_options.views.look_at_W = {0.5, 0.08, 0.05};
  const gift::SceneScan scan = gift::scan_scene(*robot_, scan_options);
  EXPECT_GE(scan.views_used, 3);
  ASSERT_NO_FATAL_FAILURE(expect_the_block_found(scan));
  EXPECT_TRUE(gift::validate_mesh(scan.objects[0].mesh_W).is_valid_for_spectral());
  // Back at the start pose.
  gift::RobotState state;
  ASSERT_TRUE(robot_->read_state(state).ok());
  EXPECT_LT((state.X_WG.translation() - Eigen::Vector3d(0.55, 0, 0.41)).norm(), 0.003);  // home TCP (models/README.md)
}

TEST_F(ScanScene, UnreachableViewsAreSkippedWithAWarning) {
  ASSERT_NO_FATAL_FAILURE(start_robot(160, 120));  // only the start view renders
  gift::ScanOptions scan_options;
  scan_options.views.azimuths_deg = {90, 270};
  scan_options.views.radius_m = 2.5;  // far beyond the arm's reach
  scan_options.views.move_duration_s = 0.5;
  const gift::SceneScan scan = gift::scan_scene(*robot_, scan_options);
  int skipped = 0;
  for (const std::string& w : scan.warnings) skipped += w.find("skipped") != std::string::npos;
  EXPECT_EQ(skipped, 2);
  EXPECT_EQ(scan.views_used, 1);  // the start view only
}

// Rolls by IK: a far-side view (azimuth 0, beyond the objects: the wrist
// would have to reach ~0.87 m from the shoulder) is skipped before any motion
// with a clear reason; views on the robot's side are reached by joint moves
// and give the block as well as the TCP-motion scan does.
TEST_F(ScanScene, IkRollsSkipFarSideViewsBeforeMovingAndReachTheOthers) {
  ASSERT_NO_FATAL_FAILURE(start_robot());
  gift::ScanOptions scan_options;
  scan_options.kinematics = sim::bench_arm_kinematics(source("scenes/table.xml"));
  ASSERT_TRUE(scan_options.kinematics);
  scan_options.views.azimuths_deg = {0, 90, 135, 270};
  scan_options.views.look_at_W = {0.5, 0.08, 0.05};
  gift::RobotState before;
  ASSERT_TRUE(robot_->read_state(before).ok());
  const gift::SceneScan scan = gift::scan_scene(*robot_, scan_options);
  int no_roll = 0, skipped = 0;
  for (const std::string& w : scan.warnings) {
    skipped += w.find("skipped") != std::string::npos;
    no_roll += w.find("view 0 skipped: no camera roll") != std::string::npos;
  }
  EXPECT_EQ(no_roll, 1);
  EXPECT_EQ(skipped, 1);
  EXPECT_EQ(scan.views_used, 4);  // start + 3 reached
  ASSERT_NO_FATAL_FAILURE(expect_the_block_found(scan));
  gift::RobotState after;
  ASSERT_TRUE(robot_->read_state(after).ok());
  EXPECT_LT((after.X_WG.translation() - before.X_WG.translation()).norm(), 0.003);  // back at the start
  // A scene away from the bench's models/ directory: no kinematics (the caller scans without IK).
  EXPECT_FALSE(sim::bench_arm_kinematics("/nonexistent/scenes/x.xml"));
}

TEST(ReconstructFromRenders, ACategoryObjectComesBackInItsOwnFrame) {
  // The cube box of the distractors (60 mm), alone on the table, turned 0.4 rad.
  const std::vector<gift::GeneratedObject> boxes = gift::generate_category(gift::ObjectCategory::kBoxes);
  const gift::GeneratedObject* cube = nullptr;
  for (const auto& o : boxes)
    if (o.name == "boxes_04") cube = &o;
  ASSERT_NE(cube, nullptr);
  sim::ObjectReconstructionOptions options;
  options.yaw_rad = 0.4;
  options.robot.camera_options.width = 320;
  options.robot.camera_options.height = 240;
  const sim::ObjectReconstruction r = sim::reconstruct_from_renders(*cube, options);
  ASSERT_TRUE(r.ok()) << (r.scan.warnings.empty() ? "" : r.scan.warnings.back());
  EXPECT_TRUE(gift::validate_mesh(r.mesh_O).is_valid_for_spectral());
  // In O the reconstruction lies on the clean mesh.
  const Eigen::VectorXd d = gift::symmetric_surface_distances(r.mesh_O, cube->mesh, 3000);
  EXPECT_LT(d.mean(), 0.003);
}

// The wine bottle (30 cm) is taller than the image at the views' 0.4 m: cut
// by the border in most views, it is looked at again from farther away and
// comes back at its full height, close to its clean mesh.
TEST(ReconstructFromRenders, ATallBottleCutByTheImageIsLookedAtAgainWhole) {
  const std::vector<gift::GeneratedObject> bottles = gift::generate_category(gift::ObjectCategory::kBottles);
  const gift::GeneratedObject* wine = nullptr;
  for (const auto& o : bottles)
    if (o.name == "bottles_demo") wine = &o;
  ASSERT_NE(wine, nullptr);
  const double true_height = wine->mesh.V.col(2).maxCoeff() - wine->mesh.V.col(2).minCoeff();
  ASSERT_GT(true_height, 0.25);
  sim::ObjectReconstructionOptions options;
  options.robot.camera_options.width = 320;
  options.robot.camera_options.height = 240;
  sim::ObjectReconstruction once;
  {
    sim::ObjectReconstructionOptions no_rescan = options;
    no_rescan.scan.rescan_cut_objects = 0;
    once = sim::reconstruct_from_renders(*wine, no_rescan);
  }
  const sim::ObjectReconstruction r = sim::reconstruct_from_renders(*wine, options);
  ASSERT_TRUE(r.ok()) << (r.scan.warnings.empty() ? "" : r.scan.warnings.back());
  int looked_again = 0;
  for (const std::string& w : r.scan.warnings) looked_again += w.find("looked at again") != std::string::npos;
  EXPECT_EQ(looked_again, 1);
  EXPECT_GT(r.scan.views_used, once.scan.views_used);
  const double height = r.mesh_O.V.col(2).maxCoeff() - r.mesh_O.V.col(2).minCoeff();
  EXPECT_NEAR(height, true_height, 0.01);
  const Eigen::VectorXd d = gift::symmetric_surface_distances(r.mesh_O, wine->mesh, 3000);
  EXPECT_LT(d.mean(), 0.002);
  if (once.ok()) {  // the single pass lost the top
    const double height_once = once.mesh_O.V.col(2).maxCoeff() - once.mesh_O.V.col(2).minCoeff();
    EXPECT_LT(height_once, height - 0.01);
  }
  // Deciding the second look from the first views' clusters (no meshes of
  // the first views) finds the same cut object and brings it back whole too.
  sim::ObjectReconstructionOptions from_clusters = options;
  from_clusters.scan.mesh_first_look = false;
  const sim::ObjectReconstruction c = sim::reconstruct_from_renders(*wine, from_clusters);
  ASSERT_TRUE(c.ok()) << (c.scan.warnings.empty() ? "" : c.scan.warnings.back());
  int again = 0;
  for (const std::string& w : c.scan.warnings) again += w.find("looked at again") != std::string::npos;
  EXPECT_EQ(again, 1);
  EXPECT_EQ(c.scan.views_used, r.scan.views_used);
  EXPECT_NEAR(c.mesh_O.V.col(2).maxCoeff() - c.mesh_O.V.col(2).minCoeff(), true_height, 0.01);
  EXPECT_LT(gift::symmetric_surface_distances(c.mesh_O, wine->mesh, 3000).mean(), 0.002);
}

// A block at the far edge of the D1 placement area, scanned with the views
// around the workspace centre: the first views see its front and top but
// neither its far side nor the table behind it. The far-side look (a view
// from beyond that side, the first reachable candidate) brings its depth
// back; without it the mesh closes tightly behind the seen points.
TEST(ScanSceneFarSide, ABlockAtTheEdgeOfTheViewsIsLookedAtFromBeyondIt) {
  const std::vector<gift::GeneratedObject> blocks = gift::generate_category(gift::ObjectCategory::kBlocks);
  const gift::GeneratedObject* block = nullptr;
  for (const auto& o : blocks)
    if (o.name == "blocks_04") block = &o;  // 70 x 45 x 45 mm
  ASSERT_NE(block, nullptr);
  const sim::ModelPtr model =
      sim::single_object_scene(*block, Eigen::Vector2d(0.595, 0.306), 0.205, "", "far_side_blocks_04");
  const auto scan_with = [&](int far_looks, sim::ScanEvaluation* ev) {
    sim::MujocoRobotOptions robot_options;
    robot_options.camera_options.width = 320;
    robot_options.camera_options.height = 240;
    sim::MujocoRobot robot(model, robot_options);
    EXPECT_TRUE(robot.start().ok());
    gift::ScanOptions options;
    options.kinematics = sim::bench_arm_kinematics(source("scenes/table.xml"));
    options.rescan_far_sides = far_looks;
    const gift::SceneScan scan = gift::scan_scene(robot, options);
    mj_forward(model.get(), robot.data());
    *ev = sim::evaluate_scan(scan, sim::oracle_scan(model.get(), robot.data()));
    return scan;
  };
  sim::ScanEvaluation once, looked;
  const gift::SceneScan first = scan_with(0, &once);
  const gift::SceneScan again = scan_with(2, &looked);
  ASSERT_EQ(once.objects_matched, 1);
  ASSERT_EQ(looked.objects_matched, 1);
  int far_look = 0;
  for (const std::string& w : again.warnings) far_look += w.find("looked at from beyond it") != std::string::npos;
  EXPECT_EQ(far_look, 1);
  EXPECT_EQ(again.views_used, first.views_used + 1);
  ASSERT_EQ(first.objects.size(), 1u);
  EXPECT_GT(first.objects[0].far_side_open_W.norm(), 0.5) << "the first views should not see behind the block";
  // Measured (320 x 240): without the look 75.5 x 34.5 x 42.7 mm, chamfer
  // mean / p95 6.4 / 26.2 mm; with it 75.4 x 52.2 x 41.5 mm, 1.9 / 5.0 mm
  // (the far face seen obliquely: its narrow side now too wide, not too thin).
  const double narrow_once = once.matches[0].size_detected_m.head<2>().minCoeff();
  const double narrow_looked = looked.matches[0].size_detected_m.head<2>().minCoeff();
  EXPECT_LT(narrow_once, 0.045 - 0.008) << "the tight far side this look is for";
  EXPECT_NEAR(narrow_looked, 0.045, 0.009);
  EXPECT_LT(looked.chamfer_mean_m, 0.003);
  EXPECT_LT(looked.chamfer_p95_m, 0.008);
  EXPECT_LT(looked.chamfer_p95_m, 0.5 * once.chamfer_p95_m);
  EXPECT_FALSE(again.objects.empty() || again.objects[0].far_side_open_W.norm() > 0.5) << "seen after the look";
}

// D4 button_boxes_01 seed 2004 (the paper sweep's test scene): the far-side
// look is for the distractor box beyond the target; the objects no
// second-look view was aimed at keep their first-look objects exactly
// (ScanOptions::remesh_looked_at_only), the looked-at one is meshed again.
// In the paper sweep of session 9 all objects meshed again gave the target
// 148 x 104 mm for its 90 x 90 mm and the press landed 9.6 mm off centre.
TEST(ScanSceneFarSide, ObjectsNoSecondLookWasAimedAtKeepTheirFirstLook) {
  const sim::ScenarioSpec spec = sim::load_scenario(source("scenarios/d4_button.yaml"));
  const sim::BuiltScene scene = sim::build_test_scene(spec, "button_boxes_01", 2004, sim::default_objects_dir());
  const auto scan_with = [&](int far_looks) {
    sim::MujocoRobotOptions robot_options;
    robot_options.depth_noise.seed = 2004;
    sim::MujocoRobot robot(scene.model, robot_options);
    EXPECT_TRUE(robot.start().ok());
    sim::hold_free_bodies(robot);
    gift::ScanOptions options;
    options.kinematics = sim::bench_arm_kinematics(source("scenes/table.xml"));
    options.rescan_far_sides = far_looks;
    return gift::scan_scene(robot, options);
  };
  const gift::SceneScan first = scan_with(0), again = scan_with(2);
  int far_looks = 0;
  for (const std::string& w : again.warnings) far_looks += w.find("looked at from beyond it") != std::string::npos;
  ASSERT_GE(far_looks, 1) << "the scene no longer triggers a far-side look";
  ASSERT_EQ(again.objects.size(), first.objects.size());
  int kept = 0, meshed_again = 0;
  for (const gift::PerceivedObject& o : again.objects) {
    const bool is_kept = std::any_of(o.notes.begin(), o.notes.end(), [](const std::string& n) {
      return n.find("kept from the first look") != std::string::npos;
    });
    // The first-look object at the same place.
    const gift::PerceivedObject* f = nullptr;
    for (const gift::PerceivedObject& c : first.objects)
      if (!f || (c.X_WO.translation() - o.X_WO.translation()).norm() <
                    (f->X_WO.translation() - o.X_WO.translation()).norm())
        f = &c;
    ASSERT_NE(f, nullptr);
    if (is_kept) {
      ++kept;
      EXPECT_TRUE(o.mesh_W.V == f->mesh_W.V) << o.label << ": kept, so the first look's mesh exactly";
      EXPECT_TRUE(o.points_W == f->points_W) << o.label;
    } else {
      ++meshed_again;
      EXPECT_GT(o.views_seeing, f->views_seeing) << o.label << ": meshed again, with the far-side view";
    }
  }
  EXPECT_EQ(meshed_again, far_looks);
  EXPECT_EQ(kept, int(again.objects.size()) - far_looks);
}

}  // namespace
