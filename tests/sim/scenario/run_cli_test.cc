// `gift run` end to end on one D4 trial (oracle perception: no OSMesa; still
// seconds of physics, so not `fast`): the record is written with its keys and
// --resume runs nothing new; the same seed gives the same figures across
// sweeps, in process and with --jobs 2.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/scenario/runner.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool same_bytes(const fs::path& a, const fs::path& b) {
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  return !sa.empty() && sa == sb;
}

std::vector<json> records_in(const fs::path& dir) { return read_records((dir / "trials.jsonl").string()); }

// A fresh directory `base` with a one-trial D4 suite (button_boxes_01) in it;
// returns the `gift run` arguments for that suite with oracle perception.
std::string d4_suite_arguments(const fs::path& base) {
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string suite = (base / "suite.yaml").string();
  std::ofstream(suite) << "suite:\n  - {scenario: " << testing::scenario_path("d4_button.yaml")
                       << ", trials: 1, test_objects: [button_boxes_01]}\n";
  return suite + " --perception oracle --objects " + testing::objects_dir();
}

TEST(RunCli, RecordsAndResumes) {
  const fs::path base = fs::path(::testing::TempDir()) / "gift_run_cli";
  const std::string common = d4_suite_arguments(base);
  const auto a = gift::testing::run_gift("run " + common + " --out " + (base / "a").string() + " --json " +
                                         (base / "a.json").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const std::vector<json> ra = records_in(base / "a");
  ASSERT_EQ(ra.size(), 1u);
  for (const char* k : {"scenario", "skill", "object", "seed", "success", "failure_reason", "stage_s",
                        "imitation_time_sim_s", "selected_object", "matches"})
    EXPECT_TRUE(ra[0].contains(k)) << k;
  EXPECT_EQ(ra[0]["skill"], "D4");
  // One selection entry per scanned object, the selected one among them.
  ASSERT_FALSE(ra[0]["matches"].empty());
  bool selected_listed = false;
  for (const json& m : ra[0]["matches"]) {
    EXPECT_TRUE(m.contains("aligned_score") && m.contains("chamfer_m")) << m.dump();
    selected_listed = selected_listed || m["placed"] == ra[0]["selected_object"];
  }
  EXPECT_TRUE(selected_listed) << ra[0].dump();
  std::ifstream in(base / "a.json");
  const json results = json::parse(in);
  EXPECT_EQ(results["D4"]["trials"], 1);
  EXPECT_EQ(results["trials"].size(), 1u);

  // Resume: nothing left to run, the file keeps its one record.
  const auto again = gift::testing::run_gift("run " + common + " --out " + (base / "a").string() + " --resume " +
                                             (base / "a").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(records_in(base / "a").size(), 1u);
}

// Each sweep records its own demonstration (camera scan) and runs the trial
// in process (a) or in a child process (b): same skill, same figures. Found
// 2026-12-14: PCL's OpenMP Poisson made the demo object's mesh differ
// run to run (now single-threaded, gift/perception/poisson_mesher.h).
TEST(RunCli, SameSeedSameFiguresAcrossSweeps) {
  const fs::path base = fs::path(::testing::TempDir()) / "gift_run_cli_jobs";
  const std::string common = d4_suite_arguments(base);
  const auto a = gift::testing::run_gift("run " + common + " --out " + (base / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = gift::testing::run_gift("run " + common + " --jobs 2 --out " + (base / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::vector<json> ra = records_in(base / "a"), rb = records_in(base / "b");
  ASSERT_EQ(ra.size(), 1u);
  ASSERT_EQ(rb.size(), 1u);
  EXPECT_EQ(rb[0]["success"], ra[0]["success"]);
  EXPECT_EQ(rb[0]["figures"].dump(), ra[0]["figures"].dump());
  EXPECT_EQ(rb[0]["imitation_time_sim_s"], ra[0]["imitation_time_sim_s"]);
  EXPECT_EQ(rb[0]["matches"].dump(), ra[0]["matches"].dump());
  for (const char* f : {"d4_button.skill.json", "d4_button.skill.mesh.obj", "d4_button.skill.basis"})
    EXPECT_TRUE(same_bytes(base / "a" / "skills" / f, base / "b" / "skills" / f)) << f;
}

}  // namespace
}  // namespace sim
