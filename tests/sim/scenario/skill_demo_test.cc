// The shipped demonstrations pass their own judges: each scenario's hand path,
// taught kinesthetically (sim/demo/kinesthetic_teacher.h) in the built demo
// scene, performs the skill as the physics judge measures it. The best test of
// both the hand paths and the judges.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/demo/kinesthetic_teacher.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/scenario/scene_builder.h"
#include "sim/scenario/skill_judge.h"
#include "tests/sim/scenario/scenario_test_support.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

class SkillDemo : public ::testing::TestWithParam<const char*> {};

// D1: the coverage map (one row per cell row, '#' swept) has the grid's shape
// and its share of '#' is the reported coverage.
void expect_coverage_map_matches(const Verdict& v, const ScenarioSpec& spec) {
  const nlohmann::json& rows = v.figures.at("coverage_map");
  const long nx = std::lround(spec.judge.area_size_m.x() / spec.judge.area_cell_m);
  const long ny = std::lround(spec.judge.area_size_m.y() / spec.judge.area_cell_m);
  ASSERT_EQ(long(rows.size()), ny);
  long swept = 0;
  for (const auto& r : rows) {
    const std::string row = r.get<std::string>();
    ASSERT_EQ(long(row.size()), nx);
    EXPECT_EQ(row.find_first_not_of("#."), std::string::npos) << row;
    swept += std::count(row.begin(), row.end(), '#');
  }
  EXPECT_DOUBLE_EQ(double(swept) / double(nx * ny), v.figures.at("coverage").get<double>());
}

// Teaches `path` in the scenario's built demo scene (written to a temporary
// file `stem`.xml) with the scenario's judge observing; the judge's verdict.
Verdict judged_demo(const ScenarioSpec& spec, const std::vector<Waypoint>& path, const std::string& stem) {
  const BuiltScene scene = build_demo_scene(spec, testing::objects_dir());
  const std::string file = (fs::temp_directory_path() / (stem + ".xml")).string();
  write_built_scene(scene, file);
  std::unique_ptr<SkillJudge> judge = make_judge(spec, scene, spec.demo_object, testing::objects_dir());
  TeachOptions options;
  options.observer = [&](const mjModel* m, mjData* d) { judge->observe(m, d); };
  const TeachResult taught = teach(file, path, options);
  fs::remove(file);
  EXPECT_TRUE(taught.status.ok()) << taught.status.message();
  return judge->verdict();
}

TEST_P(SkillDemo, DemonstrationPassesItsJudge) {
  const ScenarioSpec spec = load_scenario(testing::scenario_path(GetParam()));
  const BuiltScene scene = build_demo_scene(spec, testing::objects_dir());
  const std::string path = (fs::temp_directory_path() / ("gift_demo_" + spec.skill + ".xml")).string();
  write_built_scene(scene, path);
  std::unique_ptr<SkillJudge> judge = make_judge(spec, scene, spec.demo_object, testing::objects_dir());
  TeachOptions options;
  options.observer = [&](const mjModel* m, mjData* d) { judge->observe(m, d); };
  const TeachResult taught = teach(path, spec.hand_path, options);
  ASSERT_TRUE(taught.status.ok()) << taught.status.message();
  const Verdict v = judge->verdict();
  std::printf("%s demo: %s (hand offset max %.1f mm) %s\n", spec.skill.c_str(), v.success ? "success" : "FAILURE",
              1e3 * taught.max_hand_offset_m, v.figures.dump().c_str());
  EXPECT_TRUE(v.success) << v.failure_reason << "\n" << v.figures.dump(2);
  if (spec.skill == "D1") expect_coverage_map_matches(v, spec);
  fs::remove(path);
}

// D1: the gripper opens in the middle of the wipe (the sponge is left on the
// table, or pushed about by the open jaws): the judge must call it a slip,
// whatever was swept before.
TEST(SkillDemoD1, GripperOpenedDuringTheWipeIsASlip) {
  const ScenarioSpec spec = load_scenario(testing::scenario_path("d1_wipe.yaml"));
  std::vector<Waypoint> path;
  bool opened = false;
  for (Waypoint w : spec.hand_path) {
    if (!opened && w.t_s > 15.0) {
      w.gripper = GripperAction::kOpen;
      opened = true;
    }
    path.push_back(w);
  }
  ASSERT_TRUE(opened);
  const Verdict v = judged_demo(spec, path, "gift_d1_opened");
  std::printf("D1 opened mid-wipe: %s\n", v.failure_reason.c_str());
  EXPECT_FALSE(v.success) << v.figures.dump(2);
  EXPECT_NE(v.failure_reason.find("slip"), std::string::npos) << v.failure_reason;
  EXPECT_GT(v.figures.at("lost_grasp_at_s").get<double>(), 15.0);
}

// D1: the hold counts from the first carry (both fingers on the sponge while
// it is lifted): squeezed on the table and never lifted, it was never
// grasped, whatever the pads touched (open pads grazing a block on the table
// were once taken for a hold that then "slipped").
TEST(SkillDemoD1, SqueezedButNeverLiftedIsNoGrasp) {
  const ScenarioSpec spec = load_scenario(testing::scenario_path("d1_wipe.yaml"));
  std::vector<Waypoint> path;
  for (const Waypoint& w : spec.hand_path)
    if (w.t_s <= 5.3) path.push_back(w);  // descend, close, hold: no lift, no wipe
  ASSERT_GE(path.size(), 3u);
  const Verdict v = judged_demo(spec, path, "gift_d1_unlifted");
  std::printf("D1 never lifted: %s\n", v.failure_reason.c_str());
  EXPECT_FALSE(v.success);
  EXPECT_NE(v.failure_reason.find("never carried"), std::string::npos) << v.failure_reason;
  EXPECT_LT(v.figures.at("held_from_s").get<double>(), 0.0);
}

// The same demonstrations, spoilt so that the skill is NOT performed: the
// judge must say failure, for the right reason.
TEST_P(SkillDemo, SpoiltDemonstrationFails) {
  ScenarioSpec spec = load_scenario(testing::scenario_path(GetParam()));
  std::string expect;
  std::vector<Waypoint> path;
  for (Waypoint w : spec.hand_path) {
    const Eigen::Vector3d p = w.X_WG.translation();
    if (spec.skill == "D1") {  // one stroke only, then lift: too little of the area
      if (w.t_s > 11.3) continue;
      expect = "wiped";
    } else if (spec.skill == "D2") {  // the square drawn 2.5 cm off in x
      if (w.t_s >= 9.0) w.X_WG = DualQuaternion::from_translation(Eigen::Vector3d(0.025, 0, 0)) * w.X_WG;
      expect = "traced";
    } else if (spec.skill == "D3") {  // no swirl: the hand keeps the grasp orientation
      w.X_WG = DualQuaternion::from_position_quaternion(p, spec.hand_path[3].X_WG.rotation());
      expect = "turns";
    } else if (spec.skill == "D4") {  // stops 12 mm higher: the button barely moves
      if (p.z() < 0.08) w.X_WG = DualQuaternion::from_translation(Eigen::Vector3d(0, 0, 0.012)) * w.X_WG;
      expect = "button travelled";
    }
    path.push_back(w);
  }
  const Verdict v = judged_demo(spec, path, "gift_spoilt_" + spec.skill);
  std::printf("%s spoilt: %s: %s\n", spec.skill.c_str(), v.success ? "success" : "failure", v.failure_reason.c_str());
  EXPECT_FALSE(v.success) << v.figures.dump(2);
  EXPECT_NE(v.failure_reason.find(expect), std::string::npos) << v.failure_reason;
  if (spec.skill == "D1") expect_coverage_map_matches(v, spec);
}

INSTANTIATE_TEST_SUITE_P(Shipped, SkillDemo,
                         ::testing::Values("d1_wipe.yaml", "d2_draw.yaml", "d3_stir.yaml", "d4_button.yaml"));

}  // namespace
}  // namespace sim
