// oracle_scan: the true geometry of the free objects on the table, and the
// scene loader that puts generated objects into scenes.
#include <cmath>
#include <filesystem>
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_validation.h"
#include "gift/perception/surface_sampling.h"
#include "sim/perception/oracle_scan.h"
#include "sim/perception/scan_evaluation.h"
#include "sim/perception/scene_loader.h"
#include "sim/world/mjcf_model.h"
#include "tests/support/errors.h"

namespace {

using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;
std::string source(const std::string& rel) { return std::string(GIFT_SOURCE_DIR) + "/" + rel; }

const char* kWorld = R"(<mujoco>
  <worldbody>
    <geom name="table_top" type="box" pos="0.375 0 -0.02" size="0.625 0.6 0.02"/>
    <body name="block" pos="0.5 0.1 0.05"><freejoint/><geom type="box" size="0.02 0.03 0.05"/></body>
    <body name="ball" pos="0.6 -0.1 0.03"><freejoint/><geom type="sphere" size="0.03"/></body>
    <body name="can" pos="0.4 -0.1 0.04"><freejoint/><geom type="cylinder" size="0.03 0.04"/></body>
    <body name="off_table" pos="2.0 0 0.03"><freejoint/><geom type="sphere" size="0.03"/></body>
    <body name="fixed" pos="0.5 0 0.03"><geom type="sphere" size="0.03"/></body>
  </worldbody>
</mujoco>)";

struct World {
  sim::ModelPtr model;
  DataPtr data{nullptr, mj_deleteData};
};

World make_world(const char* xml = kWorld) {
  World w;
  w.model = sim::load_mjcf_string(xml, "oracle_world.xml");
  w.data = DataPtr(mj_makeData(w.model.get()), mj_deleteData);
  mj_forward(w.model.get(), w.data.get());
  return w;
}

TEST(OracleScan, FreeObjectsOnTheTableWithTheirTrueSizeFrameAndSurface) {
  World w = make_world();
  const std::vector<int> bodies = sim::objects_on_table(w.model.get(), w.data.get());
  EXPECT_EQ(bodies.size(), 3u);
  const gift::SceneScan s = sim::oracle_scan(w.model.get(), w.data.get());
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_NEAR(s.table_plane_W[2], 1.0, 1e-12);
  EXPECT_NEAR(s.table_plane_W[3], 0.0, 1e-12);
  const gift::PerceivedObject& block = s.objects[0];
  EXPECT_EQ(block.label, "block");
  // z up; x the longer horizontal side (y_W, 6 cm).
  EXPECT_NEAR(block.size_m.x(), 0.06, 1e-9);
  EXPECT_NEAR(block.size_m.y(), 0.04, 1e-9);
  EXPECT_NEAR(block.size_m.z(), 0.10, 1e-9);
  EXPECT_LT((block.X_WO.translation() - Eigen::Vector3d(0.5, 0.1, 0.05)).norm(), 1e-9);
  EXPECT_EQ(s.objects[1].label, "ball");
  EXPECT_NEAR(s.objects[1].size_m.z(), 0.06, 1e-3);
  EXPECT_EQ(s.objects[2].label, "can");
  EXPECT_NEAR(s.objects[2].size_m.z(), 0.08, 1e-9);
  for (const gift::PerceivedObject& o : s.objects) {
    const gift::MeshReport r = gift::validate_mesh(o.mesh_W);
    EXPECT_TRUE(r.is_valid_for_spectral() && r.is_closed()) << o.label << "\n" << gift::format_report(r);
    // Samples on the true surface, about one per 2 x 2 mm.
    EXPECT_LT(gift::SurfaceDistance(o.mesh_W).distances(o.points_W).maxCoeff(), 1e-9);
    EXPECT_NEAR(double(o.points_W.cols()), gift::samples_for_spacing(o.mesh_W, 0.002), 1.0);
    EXPECT_EQ(o.normals_W.cols(), o.points_W.cols());
  }
}

TEST(OracleScan, MovingAnObjectMovesItsFrameByTheSameMotion) {
  World w = make_world();
  const gift::SceneScan before = sim::oracle_scan(w.model.get(), w.data.get());
  // Turn the block 0.6 rad about z and shift it (its free joint is qpos 0..6).
  const Eigen::Isometry3d M = Eigen::Translation3d(0.05, -0.02, 0) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d p = M * Eigen::Vector3d(0.5, 0.1, 0.05);
  const Eigen::Quaterniond q(M.linear());
  double* qpos = w.data->qpos;
  qpos[0] = p.x(), qpos[1] = p.y(), qpos[2] = p.z();
  qpos[3] = q.w(), qpos[4] = q.x(), qpos[5] = q.y(), qpos[6] = q.z();
  mj_forward(w.model.get(), w.data.get());
  const gift::SceneScan after = sim::oracle_scan(w.model.get(), w.data.get());
  const Eigen::Isometry3d Xa = before.objects[0].X_WO.isometry(), Xb = after.objects[0].X_WO.isometry();
  EXPECT_LT(((M * Xa).translation() - Xb.translation()).norm(), 1e-9);
  EXPECT_GT(std::abs((M.linear() * Xa.linear().col(0)).dot(Xb.linear().col(0))), 1 - 1e-9);
  EXPECT_LT((before.objects[0].size_m - after.objects[0].size_m).norm(), 1e-9);
  // A perfect detection (the oracle itself) scores zero.
  const sim::ScanEvaluation ev = sim::evaluate_scan(after, after);
  EXPECT_EQ(ev.objects_matched, 3);
  EXPECT_EQ(ev.spurious, 0);
  EXPECT_LT(ev.chamfer_p95_m, 1e-9);
  // ... and the old scan against the moved truth (the block went ~30 cm,
  // beyond the 4 cm match radius) has one spurious and one missed object.
  const sim::ScanEvaluation moved = sim::evaluate_scan(before, after);
  EXPECT_EQ(moved.objects_matched, 2);
  EXPECT_EQ(moved.spurious, 1);
  EXPECT_EQ(moved.missed, 1);
  ASSERT_EQ(moved.missed_labels.size(), 1u);
  EXPECT_EQ(moved.missed_labels[0], "block");
  // A 5 mm shift stays matched and shows in the distances.
  qpos[0] = 0.5, qpos[1] = 0.105, qpos[2] = 0.05, qpos[3] = 1, qpos[4] = qpos[5] = qpos[6] = 0;
  mj_forward(w.model.get(), w.data.get());
  const sim::ScanEvaluation shifted = sim::evaluate_scan(before, sim::oracle_scan(w.model.get(), w.data.get()));
  EXPECT_EQ(shifted.objects_matched, 3);
  EXPECT_NEAR(shifted.matches[0].centroid_error_m, 0.005, 1e-9);
  EXPECT_GT(shifted.matches[0].chamfer_p95_m, 0.003);
}

TEST(OracleScan, NeedsTheTableGeom) {
  World w = make_world(R"(<mujoco><worldbody><body><freejoint/><geom type="sphere" size="0.1"/></body></worldbody></mujoco>)");
  const std::string msg = gift::testing::input_error_message([&] { sim::oracle_scan(w.model.get(), w.data.get()); });
  EXPECT_NE(msg.find("table geom 'table_top'"), std::string::npos) << msg;
}

TEST(SceneLoader, SubstitutesTheObjectsDirectory) {
  const std::string xml = R"(<mujoco><compiler angle="radian" meshdir="../build/objects"/></mujoco>)";
  EXPECT_EQ(sim::substitute_objects_dir(xml, "/tmp/o", "x.xml"),
            R"(<mujoco><compiler angle="radian" meshdir="/tmp/o"/></mujoco>)");
  EXPECT_EQ(sim::substitute_objects_dir(xml, "", "x.xml"), xml);
  EXPECT_THROW(sim::substitute_objects_dir("<mujoco/>", "/tmp/o", "x.xml"), gift::InputError);
  const std::string msg = gift::testing::input_error_message(
      [&] { sim::load_scene(source("scenes/clutter.xml"), "/nonexistent/objects"); });
  EXPECT_NE(msg.find("gift objects generate"), std::string::npos) << msg;
}

TEST(SceneLoader, ClutterHoldsFourOrMoreCategoryObjectsOnTheTable) {
  const std::string objects = sim::default_objects_dir();
  ASSERT_TRUE(std::filesystem::exists(objects + "/objects.txt"))
      << "the build generates the objects into " << objects << " (target gift_objects)";
  const sim::ModelPtr model = sim::load_scene(source("scenes/clutter.xml"), objects);
  DataPtr d(mj_makeData(model.get()), mj_deleteData);
  mj_resetDataKeyframe(model.get(), d.get(), mj_name2id(model.get(), mjOBJ_KEY, "home"));
  mj_forward(model.get(), d.get());
  const gift::SceneScan s = sim::oracle_scan(model.get(), d.get());
  EXPECT_GE(s.objects.size(), 4u);
  for (const gift::PerceivedObject& o : s.objects) {
    EXPECT_EQ(model->geom_type[mj_name2id(model.get(), mjOBJ_GEOM, (o.label + "_geom").c_str())], mjGEOM_MESH)
        << o.label;
    const gift::MeshReport r = gift::validate_mesh(o.mesh_W);
    EXPECT_TRUE(r.is_valid_for_spectral() && r.is_closed()) << o.label;
    EXPECT_NEAR(o.X_WO.translation().z(), 0.5 * o.size_m.z(), 0.03) << o.label << " stands on the table";
  }
  // Some objects close together: a pair of surfaces about 1 cm apart.
  int close_pairs = 0;
  for (size_t i = 0; i < s.objects.size(); ++i)
    for (size_t j = i + 1; j < s.objects.size(); ++j) {
      const double gap = gift::SurfaceDistance(s.objects[j].mesh_W).distances(s.objects[i].points_W).minCoeff();
      close_pairs += gap < 0.015;
    }
  EXPECT_GE(close_pairs, 2);
}

}  // namespace
