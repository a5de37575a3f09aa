// The scenario runner (issue 8): seeded imitation trials over a scenario's
// test objects, one JSON line per trial, resumable, shardable, summarised
// per skill.
//
// Trial plan: per scenario (in the order given), per test object (in the
// file's order), per repetition k < trials: seed = base + 1000 k + i (i the
// object's index; base = --seed if given, else the scenario's seed). The
// plan is numbered in that order; shard I/N keeps the trials whose number
// is I mod N. A trial's key is (scenario file name, object, seed).
//
// Records (OUT/trials.jsonl, appended and flushed as each trial ends):
//   {"scenario": "d1_wipe.yaml", "skill": "D1", "object": "blocks_01",
//    "seed": 1, "success": true, "failure_reason": null,
//    "selected_object": "blocks_01", "selection_correct": true,
//    "stage_s": {...}, "imitation_time_sim_s": 41.2, "wall_s": 63.0,
//    "figures": {...}, "matches": [{"placed", "score", "aligned_score", "chamfer_m", "size_m"}, ...],
//    "profile": {"cpu_s": {"scan", "map", "after_map", "trial",
//                          "map_parts": {"basis", "fit", "fit_point_map", "aligned"}},
//                "scan_s": {"render", "process", "process_cpu", "fuse", ..., "mesh.remesh"}}}
// (matches: the selection's figures per scanned object, size_m the scanned
// mesh's extents along its pose frame; profile: timings only, like stage_s
// and wall_s: cpu_s process CPU seconds, all threads, where the trial's time
// went even on a loaded machine; scan_s gift::SceneObjects::timing_s, camera only).
// --resume DIR reads DIR/trials.jsonl and skips trials whose key is there.
// Budgets: with --jobs > 1 a trial process running past the scenario's
// budgets_s.total is killed and recorded as a timeout; in one process a
// trial that ends past it is recorded as a timeout (it cannot be stopped).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario/scenario_spec.h"

namespace sim {

struct TrialPlan {
  int index = 0;                 // in the whole plan (before sharding)
  std::string scenario_path;     // as given
  std::string scenario;          // file name, the record's key
  std::string skill;
  std::string object;
  unsigned seed = 0;
};

struct RunOptions {
  std::vector<std::string> scenarios;
  int trials = 0;                // per object; 0 = the scenario's `trials`
  bool seed_given = false;
  unsigned seed = 0;
  int shard_index = 0, shard_count = 1;
  int jobs = 1;
  std::string out_dir = "gift_run";
  std::string json_path;         // RESULTS JSON ("" = none)
  std::string resume_dir;        // "" = none (resuming OUT itself: pass the same DIR)
  std::string objects_dir;
  std::string perception = "camera";
  std::string program;           // the gift binary, for --jobs > 1 (re-invoked per trial)
  bool progress = true;          // a progress bar on stderr when it is a terminal
  std::string backend = "sim";   // or tcp://HOST:PORT of a `gift sim serve --scenarios DIR --objects DIR` (jobs must be 1)
  std::string keys_dir;          // remote only ("": $GIFT_KEYS_DIR, ~/.config/gift/keys)
  // "" = off. Else per trial DIR/<scenario stem>/<object>_s<seed>/: depth
  // PNGs, functions.png, execution.mp4 (sim/scenario/trial_artifacts.h); the
  // record gets "artifacts" (the files) and stage_s.artifacts (their wall s).
  std::string artifacts_dir;
};

// A suite file (scenarios/ci.yaml, paper.yaml) lists scenarios with
// overrides:
//   suite:
//     - {scenario: d1_wipe.yaml, trials: 1, test_objects: [blocks_01], seed: 5}
// Any other file is one scenario. Paths relative to the suite file.
struct SweepEntry {
  std::string scenario_path;
  std::vector<std::string> test_objects;  // empty = the scenario's
  int trials = 0;                         // 0 = the scenario's
  long seed = -1;                         // -1 = the scenario's
};
std::vector<SweepEntry> expand_suites(const std::vector<std::string>& files);

// The trial plan of the scenarios (before resume); throws gift::InputError
// for a bad scenario or shard. --trials / --seed override suites and files.
std::vector<TrialPlan> plan_trials(const RunOptions& options);

// One trial record from run_imitation (the skill file is recorded on
// demand by run_sweep). Never throws for trial failures. artifacts_dir: as
// RunOptions::artifacts_dir (a folder that cannot be made fails the trial).
nlohmann::json run_trial(const TrialPlan& trial, const std::string& skill_path,
                         const std::string& objects_dir, const std::string& perception,
                         const std::string& backend = "sim", const std::string& keys_dir = "",
                         const std::string& artifacts_dir = "");

// The skill of a scenario under OUT/skills/<stem>.skill.json, recorded
// through the kinesthetic demonstrator if missing, its scene scanned with
// `perception` (camera or oracle) as the trials are.
std::string ensure_skill(const std::string& scenario_path, const std::string& out_dir,
                         const std::string& objects_dir, const std::string& perception);

// Reads JSON lines (skips blank lines); throws gift::InputError naming
// file:line on a malformed line.
std::vector<nlohmann::json> read_records(const std::string& path);

// Per skill: success_rate, trials, objects, imitation_time_mean_s,
// imitation_time_std_s (of all trials' simulated imitation times),
// selection_accuracy; plus "trials": the records. Duplicate keys count once
// (the last record wins).
nlohmann::json summarise(const std::vector<nlohmann::json>& records);

// Runs the sweep: returns the summary (written to json_path if set).
nlohmann::json run_sweep(const RunOptions& options);

// Where the trials' time goes (the records' stage_s and profile.cpu_s, the last
// record of each key counting once): per skill the trial count, median wall
// s, median CPU s of the trial, scan, map and the rest, median stage wall s,
// and the sum of trial CPU s; then the sweep's total and the wall it needs
// on `cores` quiet cores with as many jobs (sum CPU / cores: trials are
// single-process CPU work, so a loaded machine inflates wall, not this).
// Records without it (older runs) count in the wall medians only.
std::string trial_profile_markdown(const std::vector<nlohmann::json>& records, int cores = 2);

// Markdown Table II (ours next to the paper's) and CSV rows of a summary.
std::string table2_markdown(const nlohmann::json& summary);
std::string table2_csv(const nlohmann::json& summary);

}  // namespace sim
