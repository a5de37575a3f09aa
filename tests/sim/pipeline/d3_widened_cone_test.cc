// End to end, the imitation's widened approach cone (gift/pipeline/
// imitation.h approach_cone_fallback_rad): on the D3 paper seed where a cup
// stands 14 cm behind bottles_01 along the demonstrated approach (seed 3,
// camera), every grasp within the skill's 30 deg cone puts the palm into the
// cup, for the RIF and every turn of it; the fallback's 60 deg cone finds a
// grasp that clears it and the stirring succeeds, judged by the physics.
// Not `fast` (the camera scans: tens of seconds).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "sim/pipeline/demo_record.h"
#include "sim/pipeline/imitation_run.h"
#include "sim/scenario/scenario_spec.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

TEST(D3WidenedCone, ADistractorBehindTheBottleIsPassedByTheWiderCone) {
  const std::string objects = (fs::path(GIFT_BIN).parent_path().parent_path() / "objects").string();
  ASSERT_TRUE(fs::exists(objects)) << "build target gift_objects first";
  const fs::path dir = fs::temp_directory_path() / ("gift_d3_cone_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  DemoRecordRequest rec;
  rec.scenario = std::string(GIFT_SOURCE_DIR) + "/scenarios/d3_stir.yaml";
  rec.objects_dir = objects;
  rec.out = (dir / "d3.json").string();
  const DemoRecordResult demo = record_demo(rec);
  ASSERT_TRUE(demo.demo_verdict.success) << demo.demo_verdict.failure_reason;

  ImitationRequest req;
  req.skill_path = rec.out;
  req.scenario = load_scenario(rec.scenario);
  req.object_name = "bottles_01";
  req.seed = 3;
  req.objects_dir = objects;
  const ImitationResult r = run_imitation(req);
  EXPECT_TRUE(r.verdict.success) << r.verdict.failure_reason << "\n" << r.details.dump(1);
  // Within 30 deg nothing passed: the first filter counts end with no
  // reachable grasp and the palm met the scene; the grasp came from the
  // widened cone.
  int narrow_notes = 0, wide_notes = 0;
  for (const auto& n : r.details.at("notes")) {
    const std::string s = n.get<std::string>();
    if (s.rfind("grasp filters: ", 0) == 0) {
      ++narrow_notes;
      EXPECT_NE(s.find("scene collision 0 (palm "), std::string::npos) << s;
      EXPECT_NE(s.find("reachable 0"), std::string::npos) << s;
    }
    if (s.rfind("approach cone widened from 30 to 60 deg", 0) == 0) ++wide_notes;
  }
  EXPECT_EQ(narrow_notes, 1);
  EXPECT_GE(wide_notes, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sim
