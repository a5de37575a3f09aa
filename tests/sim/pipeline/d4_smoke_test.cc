// End to end, skill shape (i): record the D4 button demonstration (oracle
// scan: no rendering), imitate on the scenario's first test object, judged by
// the physics (the button joint past its switching point); the same seed
// gives the same verdict and the same figures. Not `fast` (tens of seconds).
#include <filesystem>

#include <gtest/gtest.h>

#include "gift/skill/skill_file.h"
#include "sim/pipeline/demo_record.h"
#include "sim/pipeline/imitation_run.h"
#include "sim/scenario/scenario_spec.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

TEST(D4Smoke, DemonstrateOnceImitateOnATestObject) {
  const std::string objects = (fs::path(GIFT_BIN).parent_path().parent_path() / "objects").string();
  ASSERT_TRUE(fs::exists(objects)) << "build target gift_objects first";
  const fs::path dir = fs::temp_directory_path() / ("gift_d4_smoke_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  DemoRecordRequest rec;
  rec.scenario = std::string(GIFT_SOURCE_DIR) + "/scenarios/d4_button.yaml";
  rec.objects_dir = objects;
  rec.out = (dir / "d4.json").string();
  rec.perception = "oracle";
  const DemoRecordResult demo = record_demo(rec);
  EXPECT_EQ(demo.skill.shape, gift::SkillShape::kTouch);
  EXPECT_TRUE(demo.demo_verdict.success) << demo.demo_verdict.failure_reason;
  const gift::Skill loaded = gift::load_skill(rec.out);
  EXPECT_EQ(loaded.functions.size(), demo.skill.functions.size());

  ImitationRequest req;
  req.skill_path = rec.out;
  req.scenario = load_scenario(rec.scenario);
  ASSERT_FALSE(req.scenario.test_objects.empty());
  req.object_name = req.scenario.test_objects.front();
  req.seed = 1;
  req.objects_dir = objects;
  req.perception = "oracle";
  const ImitationResult a = run_imitation(req);
  EXPECT_TRUE(a.verdict.success) << a.verdict.failure_reason << "\n" << a.details.dump(1);
  EXPECT_EQ(a.selected_object, req.object_name);
  const ImitationResult b = run_imitation(req);
  EXPECT_EQ(b.verdict.success, a.verdict.success);
  EXPECT_EQ(b.verdict.figures, a.verdict.figures);  // deterministic physics: bit-identical figures
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sim
