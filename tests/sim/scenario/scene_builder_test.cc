// scene_builder: demo and test scenes load, objects rest on the table
// (they barely move when simulated), test placements are seeded
// (same seed -> same scene), inside the range, off the keep-out areas and
// non-overlapping; the button box's button is a working spring joint.
#include "sim/scenario/scene_builder.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gift/objects/object_files.h"
#include "sim/scenario/object_rest.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/support/errors.h"

namespace sim {
namespace {

using testing::objects_dir;
using testing::scenario_path;

// Steps the passive scene (robot held by its joint limits/armature, no
// control) from its home keyframe; returns the largest object displacement (m).
double settle_motion(const BuiltScene& s, double seconds) {
  const mjModel* m = s.model.get();
  mjData* d = mj_makeData(m);
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  EXPECT_GE(key, 0);
  mj_resetDataKeyframe(m, d, key);
  mj_forward(m, d);
  std::vector<Eigen::Vector3d> p0;
  for (const PlacedObject& o : s.objects)
    p0.emplace_back(d->xpos[3 * o.body_id], d->xpos[3 * o.body_id + 1], d->xpos[3 * o.body_id + 2]);
  // Keep the arm still: gravity compensation through qfrc_applied.
  const int steps = int(seconds / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < 9; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];
    mj_step(m, d);
  }
  double worst = 0;
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const int b = s.objects[k].body_id;
    worst = std::max(worst, (Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]) - p0[k]).norm());
  }
  mj_deleteData(d);
  return worst;
}

class EveryScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryScenario, DemoSceneRests) {
  const ScenarioSpec spec = load_scenario(scenario_path(GetParam()));
  const BuiltScene s = build_demo_scene(spec, objects_dir());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.target().name, spec.demo_object);
  EXPECT_TRUE(s.target().is_target);
  EXPECT_GE(s.target().body_id, 0);
  // Lying objects are settled onto their collision proxies (scene_builder.cc: compose).
  const double tol = spec.rest == RestPose::kLying ? 1e-3 : 1e-12;
  EXPECT_NEAR(s.target().X_WO.translation().x(), spec.demo_xy_m.x(), tol);
  EXPECT_NEAR(s.target().X_WO.translation().y(), spec.demo_xy_m.y(), tol);
  EXPECT_LT(settle_motion(s, 0.5), 0.002) << spec.demo_object << " is not at rest";
}

TEST_P(EveryScenario, TestScenesAreSeededSeparatedAndAtRest) {
  const ScenarioSpec spec = load_scenario(scenario_path(GetParam()));
  ASSERT_GE(spec.test_objects.size(), 3u);
  ASSERT_GE(spec.distractors.size(), 1u);
  for (unsigned seed : {1u, 2u}) {
    const BuiltScene a = build_test_scene(spec, spec.test_objects[seed], seed, objects_dir());
    const BuiltScene b = build_test_scene(spec, spec.test_objects[seed], seed, objects_dir());
    ASSERT_EQ(a.objects.size(), 1 + spec.distractors.size());
    EXPECT_EQ(a.xml, b.xml);  // deterministic
    EXPECT_EQ(a.target().name, spec.test_objects[seed]);
    for (const PlacedObject& o : a.objects) {
      const Eigen::Vector3d p = o.X_WO.translation();
      EXPECT_GE(p.x(), spec.placement.xy_min_m.x());
      EXPECT_LE(p.x(), spec.placement.xy_max_m.x());
      EXPECT_GE(p.y(), spec.placement.xy_min_m.y());
      EXPECT_LE(p.y(), spec.placement.xy_max_m.y());
      for (const TableRect& k : spec.keep_out)
        EXPECT_FALSE(p.x() > k.min_m.x() && p.x() < k.max_m.x() && p.y() > k.min_m.y() && p.y() < k.max_m.y());
    }
    // No two placed objects touch at the start (a contact between them would
    // show in the contact list after mj_forward).
    const mjModel* m = a.model.get();
    mjData* d = mj_makeData(m);
    mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
    mj_forward(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = m->body_rootid[m->geom_bodyid[d->contact[c].geom1]];
      const int b2 = m->body_rootid[m->geom_bodyid[d->contact[c].geom2]];
      for (const PlacedObject& o1 : a.objects)
        for (const PlacedObject& o2 : a.objects)
          EXPECT_FALSE(&o1 != &o2 && b1 == o1.body_id && b2 == o2.body_id) << o1.name << " touches " << o2.name;
    }
    mj_deleteData(d);
    EXPECT_LT(settle_motion(a, 0.5), 0.003);
  }
  // Another seed, another scene.
  EXPECT_NE(build_test_scene(spec, spec.test_objects[0], 1, objects_dir()).xml,
            build_test_scene(spec, spec.test_objects[0], 7, objects_dir()).xml);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScenario,
                         ::testing::Values("d1_wipe.yaml", "d2_draw.yaml", "d3_stir.yaml", "d4_button.yaml"));

TEST(SceneBuilder, ButtonIsASpringJoint) {
  const ScenarioSpec spec = load_scenario(scenario_path("d4_button.yaml"));
  const BuiltScene s = build_demo_scene(spec, objects_dir());
  const PlacedObject& box = s.target();
  ASSERT_GE(box.button_joint_id, 0);
  const gift::GeneratedObject o = gift::read_generated_object(objects_dir(), "button_boxes", box.name);
  const ButtonGeometry g = button_geometry(o);
  EXPECT_NEAR(box.button_top_z_O, g.top_z_O, 1e-12);
  EXPECT_GT(g.top_z_O, g.top_face_z_O + 0.004);  // a raised button
  EXPECT_NEAR(g.radius_m, 0.018, 0.002);          // the catalogue's 18 mm
  const mjModel* m = s.model.get();
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
  const int button_body = mj_name2id(m, mjOBJ_BODY, (box.name + "_button").c_str());
  ASSERT_GE(button_body, 0);
  const int qadr = m->jnt_qposadr[box.button_joint_id];
  auto run = [&](double force_n, double seconds) {
    for (int i = 0; i < int(seconds / m->opt.timestep); ++i) {
      for (int j = 0; j < 9; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];
      d->xfrc_applied[6 * button_body + 2] = -force_n;
      mj_step(m, d);
    }
    return d->qpos[qadr];
  };
  EXPECT_NEAR(run(0.0, 0.3), 0.0, 1e-3);   // preloaded against the top stop
  EXPECT_LT(run(1.5, 0.5), -0.001);        // 1.5 N: part way, not switched
  EXPECT_GT(d->qpos[qadr], -spec.judge.switch_travel_m);
  EXPECT_LT(run(4.0, 0.5), -spec.judge.switch_travel_m);  // 4 N: past the switching point
  EXPECT_NEAR(run(0.0, 0.5), 0.0, 1e-3);   // springs back
  mj_deleteData(d);
}

TEST(SceneBuilder, RestPoses) {
  // Upright objects stand on their bottom face; lying markers rest with their
  // lowest vertex on z = 0 and their axis near horizontal.
  const gift::GeneratedObject marker = gift::read_generated_object(objects_dir(), "markers", "markers_demo");
  const ObjectRest up = rest_pose_of(marker, RestPose::kUpright);
  EXPECT_NEAR(up.z_rest_m, 0.0, 1e-9);
  const ObjectRest lying = rest_pose_of(marker, RestPose::kLying);
  const Eigen::Vector3d axis = lying.q_rest * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::abs(axis.z()), std::sin(3.0 * 3.14159265 / 180));
  EXPECT_GT(lying.z_rest_m, 0.005);
  const gift::GeneratedObject block = gift::read_generated_object(objects_dir(), "blocks", "blocks_demo");
  EXPECT_FALSE(gift::testing::input_error_message([&] { rest_pose_of(block, RestPose::kLying); }).empty());
  EXPECT_FALSE(gift::testing::input_error_message([&] { button_geometry(block); }).empty());
}

TEST(SceneBuilder, Errors) {
  ScenarioSpec spec = load_scenario(scenario_path("d1_wipe.yaml"));
  EXPECT_NE(gift::testing::input_error_message([&] { build_test_scene(spec, "blocks_99", 1, objects_dir()); })
                .find("blocks_99"),
            std::string::npos);
  EXPECT_NE(gift::testing::input_error_message([&] { category_of_object("spoons_01"); }).find("spoons_01"),
            std::string::npos);
  // A placement range too small for the objects.
  spec.placement.xy_min_m = {0.5, 0.1};
  spec.placement.xy_max_m = {0.51, 0.11};
  EXPECT_NE(gift::testing::input_error_message([&] { build_test_scene(spec, "blocks_01", 1, objects_dir()); })
                .find("no free, reachable place"),
            std::string::npos);
}

}  // namespace
}  // namespace sim
