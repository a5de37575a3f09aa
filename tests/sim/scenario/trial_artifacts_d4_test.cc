// One cheap D4 trial (oracle perception: no scan) run by the runner without
// artifacts in process and with artifacts through `gift run --jobs 2
// --artifacts DIR` (a trial process, as sweeps run): the same record apart
// from the artifacts and the wall times (watching changes nothing), and the
// execution video opens with
// VideoCapture with one frame per 1/fps s of the simulated trial, at the
// scene camera's size; functions.png shows the transferred functions.
// Seconds of physics and OSMesa rendering: not `fast`.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/scenario/runner.h"
#include "sim/scenario/trial_artifacts.h"
#include "sim/viz/execution_video.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The record without what artifacts add or what the wall clock decides.
json comparable(json r) {
  r.erase("artifacts");
  r.erase("wall_s");
  r.erase("stage_s");
  r.erase("profile");  // CPU and scan timings
  return r;
}

TEST(TrialArtifactsD4, SameRecordWithArtifactsAndAVideoOfTheTrial) {
  const fs::path base = fs::path(::testing::TempDir()) / "gift_trial_artifacts_d4";
  fs::remove_all(base);
  const std::string scenario = testing::scenario_path("d4_button.yaml");
  const std::string objects = testing::objects_dir();
  const std::string skill = ensure_skill(scenario, (base / "run").string(), objects, "oracle");
  TrialPlan t;
  t.scenario_path = scenario;
  t.scenario = "d4_button.yaml";
  t.skill = "D4";
  t.object = "button_boxes_01";
  t.seed = 4;

  const json plain = run_trial(t, skill, objects, "oracle");
  // The sweep finds the skill ensure_skill recorded under OUT/skills.
  const std::string suite = (base / "suite.yaml").string();
  std::ofstream(suite) << "suite:\n  - {scenario: " << scenario << ", trials: 1, test_objects: [" << t.object
                       << "], seed: " << t.seed << "}\n";
  const auto run = gift::testing::run_gift("run " + suite + " --perception oracle --objects " + objects + " --out " +
                                           (base / "run").string() + " --jobs 2 --artifacts " + (base / "art").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("artifacts under"), std::string::npos) << run.err;
  const std::vector<json> records = read_records((base / "run" / "trials.jsonl").string());
  ASSERT_EQ(records.size(), 1u);
  const json& with = records[0];
  ASSERT_TRUE(plain["failure_reason"].is_null()) << plain.dump(1);  // the trial itself works
  EXPECT_FALSE(plain.contains("artifacts"));
  EXPECT_EQ(comparable(with).dump(), comparable(plain).dump());
  EXPECT_GT(with["stage_s"]["artifacts"].get<double>(), 0.0);
  EXPECT_FALSE(plain["stage_s"].contains("artifacts"));

  ASSERT_TRUE(with.contains("artifacts"));
  const json& a = with["artifacts"];
  const fs::path dir = a["dir"].get<std::string>();
  EXPECT_EQ(dir, fs::path(trial_artifacts_dir((base / "art").string(), scenario, t.object, t.seed)));
  EXPECT_TRUE(a["depth"].empty()) << "oracle perception captures no depth image";
  EXPECT_TRUE(a["notes"].empty()) << a["notes"].dump();

  // The video: decoded frame by frame, one per 1/fps s of simulated time
  // from the first step to the last, of the scene camera's size.
  ASSERT_EQ(a["video"], "execution.mp4");
  const VideoProbe p = probe_video((dir / "execution.mp4").string());
  const double fps = a["video_fps"].get<double>();
  const double t0 = a["video_sim_s"][0].get<double>(), t1 = a["video_sim_s"][1].get<double>();
  EXPECT_EQ(p.frames, a["video_frames"].get<int>());
  EXPECT_EQ(p.frames, int(std::floor((t1 - t0) * fps + 1e-6)) + 1);
  // The whole trial is in it, up to the state before the last physics step (2 ms).
  EXPECT_GE(t1 - t0, with["imitation_time_sim_s"].get<double>() - 0.0021);
  EXPECT_EQ(p.width_px, 320);
  EXPECT_EQ(p.height_px, 240);
  EXPECT_NEAR(p.fps, 15.0, 0.01);
  // The robot moves: the first and the middle frames differ somewhere.
  ASSERT_GT(p.frames, 10);
  double change = 0;
  for (int k = 1; k < p.frames; ++k) change = std::max(change, (p.mean_rgb[size_t(k)] - p.mean_rgb[0]).norm());
  EXPECT_GT(change, 0.5);

  ASSERT_EQ(a["functions"], "functions.png");
  EXPECT_GT(fs::file_size(dir / "functions.png"), 1000u);
}

// A folder that cannot be made stops the sweep before anything runs: bad
// input (exit 2) naming --artifacts.
TEST(TrialArtifactsCli, UnwritableArtifactsFolderIsBadInput) {
  const fs::path base = fs::path(::testing::TempDir()) / "gift_trial_artifacts_cli_bad";
  fs::remove_all(base);
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  const auto run = gift::testing::run_gift("run " + testing::scenario_path("d4_button.yaml") +
                                           " --perception oracle --objects " + testing::objects_dir() + " --out " +
                                           (base / "run").string() + " --artifacts " + (base / "file" / "art").string());
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("--artifacts"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(base / "run" / "skills")) << "nothing was recorded";
}

}  // namespace
}  // namespace sim
