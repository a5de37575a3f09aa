// runner: the trial plan (seeds, shards partition it, suites), records and
// their summary (rates, STD, duplicates, malformed lines), Table II text,
// and the `gift report` / `gift run` command lines on recorded trials.
#include "sim/scenario/runner.h"

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/support/errors.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

RunOptions options_for(std::vector<std::string> files) {
  RunOptions o;
  for (std::string& f : files) f = testing::scenario_path(f);
  o.scenarios = files;
  return o;
}

TEST(Runner, PlanSeedsAndShards) {
  RunOptions o = options_for({"d1_wipe.yaml", "d4_button.yaml"});
  o.trials = 2;
  o.seed_given = true;
  o.seed = 10;
  const std::vector<TrialPlan> all = plan_trials(o);
  const ScenarioSpec d1 = load_scenario(testing::scenario_path("d1_wipe.yaml"));
  const ScenarioSpec d4 = load_scenario(testing::scenario_path("d4_button.yaml"));
  ASSERT_EQ(all.size(), 2 * (d1.test_objects.size() + d4.test_objects.size()));
  std::set<std::string> keys;
  for (const TrialPlan& t : all) keys.insert(t.scenario + t.object + std::to_string(t.seed));
  EXPECT_EQ(keys.size(), all.size());  // every trial distinct
  EXPECT_EQ(all[0].seed, 10u);
  EXPECT_EQ(all[1].seed, 11u);
  EXPECT_EQ(all[d1.test_objects.size()].seed, 1010u);
  EXPECT_EQ(all.back().skill, "D4");
  // Shards partition the plan.
  std::multiset<int> seen;
  for (int i = 0; i < 3; ++i) {
    RunOptions s = o;
    s.shard_index = i;
    s.shard_count = 3;
    for (const TrialPlan& t : plan_trials(s)) seen.insert(t.index);
  }
  EXPECT_EQ(seen.size(), all.size());
  for (const TrialPlan& t : all) EXPECT_EQ(seen.count(t.index), 1u);
  o.shard_index = 3;
  o.shard_count = 3;
  EXPECT_FALSE(gift::testing::input_error_message([&] { plan_trials(o); }).empty());
}

TEST(Runner, SuitesExpand) {
  RunOptions o = options_for({"ci.yaml"});
  const std::vector<TrialPlan> ci = plan_trials(o);
  std::set<std::string> skills;
  for (const TrialPlan& t : ci) skills.insert(t.skill);
  EXPECT_EQ(skills, (std::set<std::string>{"D1", "D2", "D3", "D4"}));
  EXPECT_EQ(ci.size(), 8u);
  const std::vector<TrialPlan> paper = plan_trials(options_for({"paper.yaml"}));
  EXPECT_GE(paper.size(), 4u * 3u * 5u);
  // A bad suite entry names file:line.
  const std::string bad = ::testing::TempDir() + "/bad_suite.yaml";
  std::ofstream(bad) << "suite:\n  - {scenario: d1_wipe.yaml, trails: 2}\n";
  EXPECT_NE(gift::testing::input_error_message([&] { expand_suites({bad}); }).find("bad_suite.yaml:2"),
            std::string::npos);
}

json record(const std::string& skill, const std::string& object, unsigned seed, bool ok, double t, bool sel = true) {
  return {{"scenario", skill + ".yaml"}, {"skill", skill}, {"object", object}, {"seed", seed}, {"success", ok},
          {"failure_reason", ok ? json(nullptr) : json("slip: test")}, {"selection_correct", sel},
          {"imitation_time_sim_s", t}};
}

TEST(Runner, SummaryCountsOncePerKey) {
  std::vector<json> r = {record("D1", "a", 1, true, 10), record("D1", "b", 2, false, 20, false),
                         record("D1", "a", 1, true, 10),  // duplicate (resumed twice): counted once
                         record("D4", "x", 5, true, 3)};
  const json s = summarise(r);
  EXPECT_EQ(s["D1"]["trials"], 2);
  EXPECT_DOUBLE_EQ(s["D1"]["success_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(s["D1"]["selection_accuracy"].get<double>(), 0.5);
  EXPECT_EQ(s["D1"]["objects"], 2);
  EXPECT_DOUBLE_EQ(s["D1"]["imitation_time_mean_s"].get<double>(), 15.0);
  EXPECT_NEAR(s["D1"]["imitation_time_std_s"].get<double>(), std::sqrt(50.0), 1e-12);
  EXPECT_EQ(s["D4"]["trials"], 1);
  EXPECT_EQ(s["trials"].size(), 3u);
  // Order-independent (a shard merge in any order gives the same summary).
  std::vector<json> rev(r.rbegin(), r.rend());
  EXPECT_EQ(summarise(rev).dump(), s.dump());
  const std::string md = table2_markdown(s);
  EXPECT_NE(md.find("166.8 ± 4.7"), std::string::npos);  // the paper's D1 time
  EXPECT_NE(md.find("| D1 | wiping | 50 %"), std::string::npos) << md;
  EXPECT_NE(table2_csv(s).find("D4,1,1,1,1,3,0,1,35.2,3.9"), std::string::npos) << table2_csv(s);
}

// The time profile: medians per skill, duplicates once, the sum of trial CPU
// and its wall on N cores; records without cpu_s count in the wall only.
TEST(Runner, TrialProfileSumsCpuOncePerKey) {
  auto timed = [](const std::string& skill, const std::string& object, unsigned seed, double wall, double cpu) {
    json r = record(skill, object, seed, true, 10);
    r["wall_s"] = wall;
    r["stage_s"] = {{"scan", wall / 2}, {"map", wall / 4}};
    if (cpu > 0) r["profile"]["cpu_s"] = {{"trial", cpu}, {"scan", cpu / 2}, {"map", cpu / 4}, {"after_map", cpu / 4}};
    return r;
  };
  const std::vector<json> r = {timed("D1", "a", 1, 20, 12), timed("D1", "b", 2, 40, 18),
                               timed("D1", "a", 1, 20, 12),  // resumed twice: once
                               timed("D4", "x", 5, 30, 0)};  // an older record without cpu_s
  const std::string md = trial_profile_markdown(r, 2);
  EXPECT_NE(md.find("| D1 | 2 | 30.0 | 15.0 | 7.5 | 3.8 | 3.8 | 2 | 30 | 15.0 | 7.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| D4 | 1 | 30.0 | nan"), std::string::npos) << md;
  EXPECT_NE(md.find("3 trials, 2 with cpu_s: 30 CPU s in all, 0.2 min of wall on 2 quiet cores"), std::string::npos) << md;
  EXPECT_NE(trial_profile_markdown(r, 1).find("0.5 min of wall on 1 quiet cores"), std::string::npos);
  EXPECT_THROW(trial_profile_markdown(r, 0), gift::InputError);
}

TEST(Runner, RecordsFile) {
  const std::string f = ::testing::TempDir() + "/records.jsonl";
  std::ofstream(f) << record("D1", "a", 1, true, 1).dump() << "\n\n" << record("D1", "b", 2, true, 1).dump()
                   << "\n{\"scenario\": \"trunc";  // an interrupted last write
  EXPECT_EQ(read_records(f).size(), 2u);
  std::ofstream(f) << "not json\n" << record("D1", "a", 1, true, 1).dump() << "\n";
  EXPECT_NE(gift::testing::input_error_message([&] { read_records(f); }).find("records.jsonl:1"), std::string::npos);
}

TEST(Runner, ReportMergesShards) {
  const fs::path a = fs::path(::testing::TempDir()) / "gift_report_a", b = fs::path(::testing::TempDir()) / "gift_report_b";
  fs::create_directories(a);
  fs::create_directories(b);
  std::ofstream(a / "trials.jsonl") << record("D2", "m1", 1, true, 30).dump() << "\n";
  std::ofstream(b / "trials.jsonl") << record("D2", "m2", 2, false, 50).dump() << "\n";
  const std::string json_out = (a / "merged.json").string();
  const auto r = gift::testing::run_gift("report " + a.string() + " " + b.string() + " --json " + json_out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| D2 | drawing a box | 50 % | 2 |"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(a / "table2.csv"));
  std::ifstream in(json_out);
  const json s = json::parse(in);
  EXPECT_EQ(s["D2"]["trials"], 2);
  const auto missing = gift::testing::run_gift("report /no/such/dir");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("trials.jsonl"), std::string::npos);
  const auto bad_shard = gift::testing::run_gift("run " + testing::scenario_path("d1_wipe.yaml") + " --shard 2");
  EXPECT_EQ(bad_shard.exit_code, 2);
  EXPECT_NE(bad_shard.err.find("I/N"), std::string::npos) << bad_shard.err;
}

}  // namespace
}  // namespace sim
