// scenario_spec: strict YAML loading (unknown key, wrong type, missing file
// -> "file:line"), every key read, the shipped scenarios load.
#include "sim/scenario/scenario_spec.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/errors.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using gift::testing::input_error_message;

const std::string kScenarioDir = std::string(GIFT_SOURCE_DIR) + "/scenarios";
// A spec file in the scenarios directory (so ../scenes resolves).
const std::string kFile = kScenarioDir + "/inline_test.yaml";

const char* kMinimal = R"(skill: D1
demo:
  scene: ../scenes/skill_table.xml
  object: blocks_demo
hand_path:
  - {t: 1.0, pose: "0.5 0 0.3 0 1 0 0"}
)";

TEST(ScenarioSpec, MinimalFileHasDefaults) {
  const ScenarioSpec s = parse_scenario(kMinimal, kFile);
  EXPECT_EQ(s.skill, "D1");
  EXPECT_EQ(s.category, "blocks");
  EXPECT_EQ(s.demo_object, "blocks_demo");
  EXPECT_TRUE(fs::exists(s.demo_scene));
  EXPECT_TRUE(fs::path(s.demo_scene).is_absolute());
  ASSERT_EQ(s.hand_path.size(), 1u);
  EXPECT_DOUBLE_EQ(s.hand_path[0].t_s, 1.0);
  EXPECT_EQ(s.hand_path[0].gripper, GripperAction::kNone);
  EXPECT_TRUE(s.sensor_noise);
  EXPECT_EQ(s.trials, 1);
  EXPECT_EQ(s.rest, RestPose::kUpright);
  EXPECT_TRUE(s.judge.region_up_to_symmetry);
}

TEST(ScenarioSpec, ReadsEveryKey) {
  const std::string text = std::string(kMinimal) + R"(  - {t: 2.5, pose: "0.5 0.1 0.2 0 1 0 0", gripper: close}
  - {t: 3.0, pose: "0.5 0.1 0.2 0 1 0 0", gripper: open}
rest: lying
test_objects: [blocks_01, blocks_02, blocks_03]
distractors: [cups_01]
placement: {x: [0.4, 0.6], y: [-0.1, 0.2], yaw_deg: [-90, 90]}
keep_out:
  - [0.45, -0.2, 0.65, 0.0]
sensor_noise: false
trials: 7
seed: 42
budgets_s: {scan: 10, map: 20, grasp: 30, plan: 40, execute: 50, total: 60}
judge: {area_centre: [0.5, -0.1], area_size: [0.1, 0.05], area_cell: 0.01, coverage_min: 0.8,
        square_side: 0.05, turns: 2, switch_travel: 0.005, drift_max: 0.02, upright_tilt_max_deg: 20,
        require_region: false, region_symmetric: false}
)";
  const ScenarioSpec s = parse_scenario(text, kFile);
  EXPECT_EQ(s.rest, RestPose::kLying);
  ASSERT_EQ(s.hand_path.size(), 3u);
  EXPECT_EQ(s.hand_path[1].gripper, GripperAction::kClose);
  EXPECT_EQ(s.hand_path[2].gripper, GripperAction::kOpen);
  EXPECT_EQ(s.test_objects.size(), 3u);
  EXPECT_EQ(s.distractors, std::vector<std::string>{"cups_01"});
  EXPECT_DOUBLE_EQ(s.placement.xy_min_m.x(), 0.4);
  EXPECT_DOUBLE_EQ(s.placement.xy_max_m.y(), 0.2);
  EXPECT_NEAR(s.placement.yaw_max_rad, 3.14159265358979 / 2, 1e-12);
  ASSERT_EQ(s.keep_out.size(), 1u);
  EXPECT_DOUBLE_EQ(s.keep_out[0].max_m.x(), 0.65);
  EXPECT_FALSE(s.sensor_noise);
  EXPECT_EQ(s.trials, 7);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.budgets.plan_s, 40);
  EXPECT_DOUBLE_EQ(s.judge.coverage_min, 0.8);
  EXPECT_DOUBLE_EQ(s.judge.turns, 2);
  EXPECT_DOUBLE_EQ(s.judge.switch_travel_m, 0.005);
  EXPECT_NEAR(s.judge.upright_tilt_max_rad, 20 * 3.14159265358979 / 180, 1e-12);
  EXPECT_FALSE(s.judge.require_region);
  EXPECT_FALSE(s.judge.region_up_to_symmetry);
}

TEST(ScenarioSpec, ErrorsNameFileAndLine) {
  struct Case {
    std::string extra, expect_line, expect_text;
  };
  // kMinimal has 6 lines: the extra text starts at line 7.
  const std::vector<Case> cases = {
      {"colour: red\n", ":7", "unknown key"},
      {"trials: many\n", ":7", "integer"},
      {"sensor_noise: 3\n", ":7", "true or false"},
      {"placement: {x: [0.6, 0.4]}\n", ":7", "lo <= hi"},
      {"placement: {z: [0, 1]}\n", ":7", "unknown key"},
      {"judge:\n  turns: -1\n", ":8", "> 0"},
      {"judge:\n  wibble: 1\n", ":8", "unknown key"},
      {"test_objects: blocks_01\n", ":7", "list"},
      {"rest: sideways\n", ":7", "upright or lying"},
      {"  - {t: 0.5, pose: \"0.5 0 0.3 0 1 0 0\"}\n", ":7", "increase"},
      {"  - {t: 2, pose: \"0.5 0 0.3 0 2 0 0\"}\n", ":7", "norm"},
      {"  - {t: 2, pose: \"0.5 0 0.3 0 1 0 0\", gripper: squeeze}\n", ":7", "open or close"},
      {"  - {t: 2, pos: \"0.5 0 0.3 0 1 0 0\"}\n", ":7", "unknown key"},
  };
  for (const Case& c : cases) {
    const std::string msg = input_error_message([&] { parse_scenario(std::string(kMinimal) + c.extra, kFile); });
    EXPECT_NE(msg.find(kFile + c.expect_line), std::string::npos) << c.extra << " -> " << msg;
    EXPECT_NE(msg.find(c.expect_text), std::string::npos) << c.extra << " -> " << msg;
  }
}

TEST(ScenarioSpec, MissingSceneFileAndRequiredKeys) {
  std::string text = kMinimal;
  text.replace(text.find("skill_table.xml"), 15, "no_such_scene.xml");
  std::string msg = input_error_message([&] { parse_scenario(text, kFile); });
  EXPECT_NE(msg.find(kFile + ":3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  msg = input_error_message([&] { parse_scenario("skill: D1\n", kFile); });
  EXPECT_NE(msg.find("missing required key"), std::string::npos) << msg;
  msg = input_error_message([&] { parse_scenario("skill: D9\ndemo: {}\nhand_path: []\n", kFile); });
  EXPECT_NE(msg.find(kFile + ":1"), std::string::npos) << msg;
  msg = input_error_message([&] { parse_scenario("skill: [D1\n", kFile); });
  EXPECT_NE(msg.find("YAML syntax"), std::string::npos) << msg;
  msg = input_error_message([&] { load_scenario("/no/such/scenario.yaml"); });
  EXPECT_NE(msg.find("/no/such/scenario.yaml"), std::string::npos) << msg;
}

TEST(ScenarioSpec, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kScenarioDir)) {
    if (e.path().extension() != ".yaml" || e.path().filename().string()[0] != 'd') continue;
    SCOPED_TRACE(e.path().string());
    const ScenarioSpec s = load_scenario(e.path().string());
    EXPECT_FALSE(s.hand_path.empty());
    ++n;
  }
  EXPECT_GE(n, 4);
}

}  // namespace
}  // namespace sim
