// gift run SCENARIO... [--trials N] [--jobs J] [--shard I/N] [--seed S] [--out DIR]
//          [--json RESULTS] [--resume DIR] [--objects DIR] [--perception camera|oracle]
//          [--artifacts DIR]
// The scenario runner (sim/scenario/runner.h): seeded imitation trials, one
// JSON line per trial in DIR/trials.jsonl, a per-skill summary on stdout.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/remote/backend_cli.h"
#include "sim/scenario/runner.h"

namespace gift_cli {
namespace {
namespace fs = std::filesystem;

struct RunArgs {
  std::vector<std::string> scenarios;
  int trials = 0, jobs = 1;
  std::string shard = "0/1";
  long seed = -1;
  std::string out = "gift_run", json, resume, objects, perception = "camera";
  std::string artifacts;  // "" = none (sim/scenario/trial_artifacts.h)
  bool no_progress = false;
  // One trial in this process (what --jobs > 1 starts): OBJECT:SEED.
  std::string single, skill, record;
  sim::BackendArgs backend;
};

// <build>/objects beside <build>/bin/gift, else ./objects.
std::string default_objects() {
  const std::string self = self_program();
  if (!self.empty()) {
    const fs::path p = fs::path(self).parent_path().parent_path() / "objects";
    if (fs::exists(p / "objects.txt")) return p.string();
  }
  return "objects";
}

void run_run(const RunArgs& a) {
  sim::RunOptions o;
  o.scenarios = a.scenarios;
  o.objects_dir = a.objects.empty() ? default_objects() : a.objects;
  o.perception = a.perception;
  if (a.perception != "camera" && a.perception != "oracle")
    throw gift::InputError("--perception '" + a.perception + "'", "must be camera or oracle");
  o.backend = a.backend.backend;
  o.keys_dir = a.backend.keys_dir;
  o.artifacts_dir = a.artifacts;
  if (o.backend != "sim" && !sim::is_remote_backend(o.backend))
    throw gift::InputError("--backend '" + o.backend + "'", "is neither sim nor a ZeroMQ endpoint",
                           "give sim or tcp://HOST:PORT of a `gift sim serve --scenarios DIR --objects DIR`");
  if (!a.single.empty()) {
    const auto colon = a.single.rfind(':');
    if (colon == std::string::npos || a.skill.empty() || a.record.empty() || a.scenarios.size() != 1)
      throw gift::InputError("--single '" + a.single + "'", "needs OBJECT:SEED, one scenario, --skill and --record");
    sim::TrialPlan t;
    t.scenario_path = a.scenarios[0];
    t.scenario = fs::path(t.scenario_path).filename().string();
    t.skill = sim::load_scenario(t.scenario_path).skill;
    t.object = a.single.substr(0, colon);
    t.seed = unsigned(std::stoul(a.single.substr(colon + 1)));
    const nlohmann::json r = sim::run_trial(t, a.skill, o.objects_dir, o.perception, o.backend, o.keys_dir,
                                               o.artifacts_dir);
    std::ofstream out(a.record);
    if (!out) throw gift::InputError("--record '" + a.record + "'", "cannot be written");
    out << r.dump() << '\n';
    return;
  }
  const auto slash = a.shard.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    o.shard_index = std::stoi(a.shard.substr(0, slash));
    o.shard_count = std::stoi(a.shard.substr(slash + 1));
  } catch (const std::exception&) {
    throw gift::InputError("--shard '" + a.shard + "'", "must be I/N", "e.g. --shard 1/4");
  }
  o.trials = a.trials;
  o.seed_given = a.seed >= 0;
  o.seed = unsigned(std::max(0L, a.seed));
  o.jobs = a.jobs;
  o.out_dir = a.out;
  o.json_path = a.json;
  o.resume_dir = a.resume;
  o.program = self_program();
  o.progress = !a.no_progress;
  const nlohmann::json s = sim::run_sweep(o);
  std::cout << sim::table2_markdown(s);
  note("trials recorded in " + (fs::path(a.out) / "trials.jsonl").string() +
       (a.json.empty() ? "" : ", results in " + a.json) +
       (a.artifacts.empty() ? "" : ", artifacts under " + a.artifacts + "/<scenario>/<object>_s<seed>/"));
}

}  // namespace

void add_run_command(CLI::App& root) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand(
      "run",
      "Scenario sweeps: seeded imitation trials over every test object of each scenario\n"
      "(seed = S + 1000 k + object index), one JSON line per trial in DIR/trials.jsonl as it ends,\n"
      "a skill recorded per scenario under DIR/skills (kinesthetic demonstration) if missing.\n"
      "Prints Table II (Markdown); --json writes the per-skill summary and all trial records.\n"
      "--backend tcp://HOST:PORT: every trial on one `gift sim serve --scenarios DIR --objects DIR`\n"
      "(sim.trial rebuilds its world per trial; --jobs must be 1; skills are still recorded in process).");
  cmd->add_option("scenarios", a->scenarios, "scenario files (scenarios/*.yaml)")->required();
  cmd->add_option("--trials", a->trials, "trials per test object (default: the scenario's `trials`)");
  cmd->add_option("--jobs", a->jobs, "trials in parallel processes")->capture_default_str();
  cmd->add_option("--shard", a->shard, "run the trials numbered I mod N of the sweep")->capture_default_str();
  cmd->add_option("--seed", a->seed, "base seed (default: the scenario's `seed`)");
  cmd->add_option("--out", a->out, "output directory (trials.jsonl, skills/)")->capture_default_str();
  cmd->add_option("--json", a->json, "RESULTS JSON: D1..D4 summaries and the trial records");
  cmd->add_option("--resume", a->resume, "continue the sweep recorded in DIR/trials.jsonl (may be --out)");
  cmd->add_option("--objects", a->objects, "generated objects directory (default <build>/objects)");
  cmd->add_option("--perception", a->perception, "camera | oracle (ablation)")->capture_default_str();
  cmd->add_option("--artifacts", a->artifacts,
                  "per trial DIR/<scenario>/<object>_s<seed>/: the camera scan's depth images (depth_NN.png 16-bit mm,\n"
                  "depth_NN_colour.png; none with --perception oracle), functions.png (demo and transferred RIF/EIF on the selected object),\n"
                  "execution.mp4 (the whole trial from a fixed scene camera, 320x240, 15 frames per simulated s;\n"
                  "MJPG execution.avi if MP4 cannot be written; none with --backend tcp://). Off by default;\n"
                  "records get \"artifacts\" and stage_s.artifacts (wall s spent on them)");
  cmd->add_flag("--no-progress", a->no_progress, "no progress bar (it is off anyway when stderr is not a terminal)");
  cmd->add_option("--single", a->single, "internal: run one trial OBJECT:SEED (used by --jobs)")->group("");
  cmd->add_option("--skill", a->skill, "internal: the skill file of --single")->group("");
  cmd->add_option("--record", a->record, "internal: where --single writes its record")->group("");
  sim::add_backend_options(cmd, a->backend);
  cmd->callback([a] { run_run(*a); });
}

}  // namespace gift_cli
