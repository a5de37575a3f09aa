// The shipped demonstrations pass their own judges: each scenario's hand path,
// taught kinesthetically (sim/demo/kinesthetic_teacher.h) in the built demo
// scene, performs the skill as the physics judge measures it. The best test of
// both the hand paths and the judges.
#include <cstdio>
#include <filesystem>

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
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Shipped, SkillDemo,
                         ::testing::Values("d1_wipe.yaml", "d2_draw.yaml", "d3_stir.yaml", "d4_button.yaml"));

}  // namespace
}  // namespace sim
