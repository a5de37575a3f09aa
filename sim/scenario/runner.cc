#include "sim/scenario/runner.h"

#include <spawn.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "gift/core/error.h"
#include "sim/pipeline/demo_record.h"
#include "sim/pipeline/imitation_run.h"
#include "sim/scenario/trial_artifacts.h"

extern char** environ;

namespace sim {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

double process_cpu_s() { return double(std::clock()) / CLOCKS_PER_SEC; }  // all threads

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string key_of(const std::string& scenario, const std::string& object, unsigned seed) {
  return scenario + "|" + object + "|" + std::to_string(seed);
}
std::string key_of(const json& r) {
  return key_of(r.value("scenario", ""), r.value("object", ""), r.value("seed", 0u));
}

void append_line(const std::string& path, const json& record) {
  std::ofstream out(path, std::ios::app);
  if (!out) throw gift::InputError("file '" + path + "'", "cannot be written", "check --out");
  out << record.dump() << '\n';
  out.flush();
}

std::string duration_text(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
  else std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
  return buf;
}

// One line, redrawn in place; only on a terminal.
class Progress {
 public:
  Progress(int total, bool enabled) : total_(total), enabled_(enabled && isatty(2)), t0_(now_s()) {}
  void update(int done, int ok) const {
    if (!enabled_ || total_ == 0) return;
    const int width = 30;
    const int filled = int(std::lround(double(width) * done / total_));
    const double elapsed = now_s() - t0_;
    const std::string eta = done > 0 ? duration_text(elapsed / done * (total_ - done)) : "?";
    std::fprintf(stderr, "\r[%s%s] %d/%d trials, %d succeeded, %s left   ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total_, ok, eta.c_str());
    if (done == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  int total_;
  bool enabled_;
  double t0_;
};

}  // namespace

std::vector<SweepEntry> expand_suites(const std::vector<std::string>& files) {
  std::vector<SweepEntry> out;
  for (const std::string& f : files) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(f);
    } catch (const YAML::BadFile&) {
      throw gift::InputError("scenario '" + f + "'", "cannot be opened", "check the path");
    } catch (const YAML::ParserException& e) {
      throw gift::InputError(f + ":" + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
    }
    if (!root.IsMap() || !root["suite"]) {
      out.push_back({f, {}, 0, -1});
      continue;
    }
    auto where = [&](const YAML::Node& n) { return f + ":" + std::to_string(n.Mark().line + 1); };
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      if (k != "suite" && k != "description")
        throw gift::InputError(where(kv.first) + " '" + k + "'", "unknown key", "a suite has: suite, description");
    }
    if (!root["suite"].IsSequence()) throw gift::InputError(where(root["suite"]) + " 'suite'", "must be a list");
    for (const YAML::Node& e : root["suite"]) {
      if (!e.IsMap() || !e["scenario"])
        throw gift::InputError(where(e) + " 'suite'", "each entry needs 'scenario'");
      SweepEntry s;
      for (const auto& kv : e) {
        const std::string k = kv.first.as<std::string>();
        try {
          if (k == "scenario") {
            fs::path p(kv.second.as<std::string>());
            if (p.is_relative()) p = fs::path(f).parent_path() / p;
            s.scenario_path = p.string();
          } else if (k == "trials") {
            s.trials = kv.second.as<int>();
            if (s.trials < 1) throw gift::InputError(where(kv.second) + " 'trials'", "must be >= 1");
          } else if (k == "seed") {
            s.seed = kv.second.as<long>();
          } else if (k == "test_objects") {
            s.test_objects = kv.second.as<std::vector<std::string>>();
          } else {
            throw gift::InputError(where(kv.first) + " '" + k + "'", "unknown key",
                                   "suite entries have: scenario, trials, seed, test_objects");
          }
        } catch (const YAML::BadConversion&) {
          throw gift::InputError(where(kv.second) + " '" + k + "'", "wrong type");
        }
      }
      if (!fs::exists(s.scenario_path))
        throw gift::InputError(where(e["scenario"]) + " 'scenario'", "file '" + s.scenario_path + "' does not exist");
      out.push_back(s);
    }
  }
  return out;
}

std::vector<TrialPlan> plan_trials(const RunOptions& o) {
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw gift::InputError("--shard " + std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count),
                           "needs 0 <= I < N", "e.g. --shard 0/2 and --shard 1/2 on two machines");
  if (o.trials < 0) throw gift::InputError("--trials", "must be >= 1");
  std::vector<TrialPlan> plan;
  int index = 0;
  for (const SweepEntry& e : expand_suites(o.scenarios)) {
    const std::string& path = e.scenario_path;
    const ScenarioSpec spec = load_scenario(path);
    const std::vector<std::string> objects = e.test_objects.empty() ? spec.test_objects : e.test_objects;
    if (objects.empty())
      throw gift::InputError("scenario '" + path + "'", "has no test_objects", "list them under test_objects");
    const int trials = o.trials > 0 ? o.trials : (e.trials > 0 ? e.trials : spec.trials);
    const unsigned base = o.seed_given ? o.seed : (e.seed >= 0 ? unsigned(e.seed) : spec.seed);
    for (int k = 0; k < trials; ++k)
      for (std::size_t i = 0; i < objects.size(); ++i) {
        TrialPlan t;
        t.index = index++;
        t.scenario_path = path;
        t.scenario = fs::path(path).filename().string();
        t.skill = spec.skill;
        t.object = objects[i];
        t.seed = base + 1000u * unsigned(k) + unsigned(i);
        if (t.index % o.shard_count == o.shard_index) plan.push_back(t);
      }
  }
  return plan;
}

json run_trial(const TrialPlan& t, const std::string& skill_path, const std::string& objects_dir,
               const std::string& perception, const std::string& backend, const std::string& keys_dir,
               const std::string& artifacts_dir) {
  json r = {{"scenario", t.scenario}, {"skill", t.skill}, {"object", t.object}, {"seed", t.seed}};
  const double t0 = now_s();
  const double c0 = process_cpu_s();
  try {
    ImitationRequest req;
    req.skill_path = skill_path;
    req.scenario = load_scenario(t.scenario_path);
    req.object_name = t.object;
    req.seed = t.seed;
    req.objects_dir = objects_dir;
    req.perception = perception;
    req.backend = backend;
    req.keys_dir = keys_dir;
    std::unique_ptr<TrialArtifacts> artifacts;
    if (!artifacts_dir.empty()) {
      artifacts = std::make_unique<TrialArtifacts>(
          trial_artifacts_dir(artifacts_dir, t.scenario_path, t.object, t.seed));
      req.observer = artifacts.get();
    }
    ImitationResult res = run_imitation(req);
    if (artifacts) {
      r["artifacts"] = artifacts->finish();
      res.stage_s["artifacts"] = artifacts->render_s();  // already inside scan / execute: their cost
    }
    r["success"] = res.verdict.success;
    r["failure_reason"] = res.verdict.success ? json(nullptr) : json(res.verdict.failure_reason);
    r["selected_object"] = res.selected_object;
    r["selection_correct"] = res.selected_object == t.object;
    r["stage_s"] = res.stage_s;
    r["imitation_time_sim_s"] = res.imitation_time_sim_s;
    r["figures"] = res.verdict.figures;
    // The selection's figures per scanned object (no timings: the record stays
    // deterministic), so a sweep can be studied for selection without re-running.
    json matches = json::array();
    for (const json& m : res.details.value("matches", json::array())) {
      json s = {{"placed", m.value("placed", "")}};
      for (const char* k : {"score", "aligned_score", "chamfer_m", "size_m", "error"})
        if (m.contains(k)) s[k] = m[k];
      matches.push_back(s);
    }
    r["matches"] = matches;
    // Where the trial's time went, apart from the deterministic keys:
    // process CPU s (all threads; with --jobs > 1 each trial is its own
    // process) of the scan, the maps (every scanned object), the rest of the
    // imitation (grasp, plan, execute) and the whole trial; the scan's own
    // times. Load-independent where wall times are not.
    {
      const json p = res.details.value("profile", json::object());
      double map_cpu = 0.0;
      json map_parts = json::object();
      for (const json& m : p.value("map_cpu_s", json::array()))
        for (const auto& [k, v] : m.items()) {
          if (k == "total") map_cpu += v.get<double>();
          else map_parts[k] = map_parts.value(k, 0.0) + v.get<double>();
        }
      const double imitate_cpu = p.value("imitate_cpu_s", 0.0);
      r["profile"] = {{"cpu_s", {{"scan", p.value("scan_cpu_s", 0.0)}, {"map", map_cpu},
                                 {"after_map", std::max(0.0, imitate_cpu - map_cpu)}, {"map_parts", map_parts},
                                 {"trial", process_cpu_s() - c0}}},
                      {"scan_s", p.value("scan_s", json::object())}};
    }
    const double wall = now_s() - t0;
    if (wall > req.scenario.budgets.total_s && res.verdict.success) {
      r["success"] = false;
      r["failure_reason"] = "timeout: " + std::to_string(int(wall)) + " s > budget " +
                            std::to_string(int(req.scenario.budgets.total_s)) + " s";
    }
  } catch (const std::exception& e) {
    // The sweep goes on: a trial that could not run is a failed trial.
    r["success"] = false;
    r["failure_reason"] = std::string("error: ") + e.what();
    r["selected_object"] = "";
    r["selection_correct"] = false;
    r["stage_s"] = json::object();
    r["imitation_time_sim_s"] = 0.0;
    r["figures"] = json::object();
  }
  r["wall_s"] = now_s() - t0;
  return r;
}

std::string ensure_skill(const std::string& scenario_path, const std::string& out_dir,
                         const std::string& objects_dir, const std::string& perception) {
  const fs::path dir = fs::path(out_dir) / "skills";
  fs::create_directories(dir);
  const std::string path = (dir / (fs::path(scenario_path).stem().string() + ".skill.json")).string();
  if (fs::exists(path)) {
    // --resume (and a re-run into the same --out) must use the skill the
    // recorded trials used; say so, a changed scenario's demo is not re-recorded.
    std::fprintf(stderr, "note: using the skill recorded earlier, %s (delete it to record the demonstration again)\n",
                 path.c_str());
    return path;
  }
  DemoRecordRequest req;
  req.scenario = scenario_path;
  req.objects_dir = objects_dir;
  req.out = path;
  req.perception = perception;  // the demo scene is scanned as the trials' scenes are
  const DemoRecordResult res = record_demo(req);
  if (!res.demo_verdict.success)
    std::fprintf(stderr, "note: the demonstration of %s fails its own judge: %s\n", scenario_path.c_str(),
                 res.demo_verdict.failure_reason.c_str());
  return path;
}

std::vector<json> read_records(const std::string& path) {
  std::vector<json> out;
  std::ifstream in(path);
  if (!in) return out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(json::parse(line));
    } catch (const json::exception& e) {
      // An interrupted write leaves a partial last line: skip it with a note.
      if (in.peek() == EOF) {
        std::fprintf(stderr, "note: %s:%d: incomplete last record skipped\n", path.c_str(), n);
        break;
      }
      throw gift::InputError(path + ":" + std::to_string(n), std::string("not a JSON record: ") + e.what());
    }
  }
  return out;
}

json summarise(const std::vector<json>& records) {
  std::map<std::string, json> unique;  // by key, last wins, sorted
  for (const json& r : records) unique[key_of(r)] = r;
  std::vector<json> trials;
  for (auto& kv : unique) trials.push_back(kv.second);
  std::sort(trials.begin(), trials.end(), [](const json& a, const json& b) {
    return std::make_tuple(a.value("skill", ""), a.value("scenario", ""), a.value("object", ""), a.value("seed", 0u)) <
           std::make_tuple(b.value("skill", ""), b.value("scenario", ""), b.value("object", ""), b.value("seed", 0u));
  });
  json out = json::object();
  std::map<std::string, std::vector<const json*>> by_skill;
  for (const json& r : trials) by_skill[r.value("skill", "?")].push_back(&r);
  for (const auto& [skill, rs] : by_skill) {
    int ok = 0, sel = 0;
    std::set<std::string> objects;
    std::vector<double> times;
    for (const json* r : rs) {
      ok += r->value("success", false) ? 1 : 0;
      sel += r->value("selection_correct", false) ? 1 : 0;
      objects.insert(r->value("object", ""));
      times.push_back(r->value("imitation_time_sim_s", 0.0));
    }
    const double n = double(rs.size());
    double mean = 0, var = 0;
    for (double t : times) mean += t / n;
    for (double t : times) var += (t - mean) * (t - mean) / std::max(1.0, n - 1);
    std::map<std::string, int> reasons;
    for (const json* r : rs)
      if (!r->value("success", false) && r->contains("failure_reason") && (*r)["failure_reason"].is_string())
        ++reasons[(*r)["failure_reason"].get<std::string>().substr(0, 60)];
    out[skill] = {{"success_rate", ok / n}, {"trials", rs.size()}, {"successes", ok},
                  {"objects", objects.size()}, {"imitation_time_mean_s", mean},
                  {"imitation_time_std_s", std::sqrt(var)}, {"selection_accuracy", sel / n},
                  {"failure_reasons", reasons}};
  }
  out["trials"] = trials;
  return out;
}

json run_sweep(const RunOptions& o) {
  if (o.jobs < 1) throw gift::InputError("--jobs", "must be >= 1");
  if (o.backend != "sim" && o.jobs > 1)
    throw gift::InputError("--jobs " + std::to_string(o.jobs), "needs --backend sim",
                           "one robot server runs one trial at a time: --jobs 1 with --backend ENDPOINT");
  std::vector<TrialPlan> plan = plan_trials(o);
  fs::create_directories(o.out_dir);
  if (!o.artifacts_dir.empty()) {
    std::error_code ec;
    fs::create_directories(o.artifacts_dir, ec);
    if (!fs::is_directory(o.artifacts_dir))
      throw gift::InputError("--artifacts '" + o.artifacts_dir + "'", "cannot be created: " + ec.message(),
                             "give a writable directory");
  }
  const std::string trials_file = (fs::path(o.out_dir) / "trials.jsonl").string();
  std::vector<json> records;
  std::set<std::string> done;
  auto absorb = [&](const std::string& file) {
    for (const json& r : read_records(file)) {
      if (done.insert(key_of(r)).second) records.push_back(r);
    }
  };
  if (!o.resume_dir.empty()) {
    const std::string prev = (fs::path(o.resume_dir) / "trials.jsonl").string();
    if (!fs::exists(prev)) throw gift::InputError("--resume '" + o.resume_dir + "'", "has no trials.jsonl");
    absorb(prev);
    // Carry the old records into OUT when resuming into another directory.
    if (fs::weakly_canonical(prev) != fs::weakly_canonical(trials_file))
      for (const json& r : records) append_line(trials_file, r);
  } else if (fs::exists(trials_file)) {
    fs::remove(trials_file);  // a fresh sweep
  }
  std::vector<TrialPlan> todo;
  for (const TrialPlan& t : plan)
    if (!done.count(key_of(t.scenario, t.object, t.seed))) todo.push_back(t);

  std::map<std::string, std::string> skills;  // scenario path -> skill file
  for (const TrialPlan& t : todo)
    if (!skills.count(t.scenario_path))
      skills[t.scenario_path] = ensure_skill(t.scenario_path, o.out_dir, o.objects_dir, o.perception);

  int finished = 0, ok = 0;
  const Progress bar(int(todo.size()), o.progress);
  bar.update(0, 0);
  auto finish = [&](const json& r) {
    append_line(trials_file, r);
    records.push_back(r);
    ++finished;
    ok += r.value("success", false) ? 1 : 0;
    bar.update(finished, ok);
  };
  if (o.jobs == 1 || o.program.empty()) {
    for (const TrialPlan& t : todo)
      finish(run_trial(t, skills[t.scenario_path], o.objects_dir, o.perception, o.backend, o.keys_dir,
                       o.artifacts_dir));
  } else {
    // Parallel processes: `gift run SCENARIO --single OBJECT:SEED --skill S --record FILE` per trial.
    const fs::path tmp = fs::path(o.out_dir) / "running";
    fs::create_directories(tmp);
    struct Child { pid_t pid; TrialPlan t; std::string file; double start_s, budget_s; };
    std::vector<Child> running;
    std::size_t next = 0;
    while (next < todo.size() || !running.empty()) {
      while (running.size() < std::size_t(o.jobs) && next < todo.size()) {
        const TrialPlan& t = todo[next++];
        const std::string file = (tmp / ("trial_" + std::to_string(t.index) + ".json")).string();
        std::vector<std::string> args = {o.program, "run", t.scenario_path, "--single",
                                         t.object + ":" + std::to_string(t.seed), "--skill",
                                         skills[t.scenario_path], "--record", file, "--objects", o.objects_dir,
                                         "--perception", o.perception};
        if (!o.artifacts_dir.empty()) args.insert(args.end(), {"--artifacts", o.artifacts_dir});
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        pid_t pid = 0;
        if (posix_spawn(&pid, o.program.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
          throw std::runtime_error("cannot start '" + o.program + "' for a trial");
        running.push_back({pid, t, file, now_s(), load_scenario(t.scenario_path).budgets.total_s});
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid < 0) break;
      if (pid == 0) {
        // A trial past its total budget is stopped and recorded as a timeout.
        for (Child& c : running)
          if (c.budget_s > 0 && now_s() - c.start_s > c.budget_s && !c.file.empty()) {
            kill(c.pid, SIGKILL);
            std::ofstream(c.file) << json({{"scenario", c.t.scenario}, {"skill", c.t.skill}, {"object", c.t.object},
                                           {"seed", c.t.seed}, {"success", false}, {"selected_object", ""},
                                           {"selection_correct", false}, {"stage_s", json::object()},
                                           {"imitation_time_sim_s", 0.0}, {"figures", json::object()},
                                           {"wall_s", now_s() - c.start_s},
                                           {"failure_reason", "timeout: stopped after the total budget of " +
                                                                  std::to_string(int(c.budget_s)) + " s"}})
                                          .dump()
                                   << '\n';
            c.budget_s = 0;  // recorded; reaped below when it exits
          }
        usleep(50000);
        continue;
      }
      for (std::size_t i = 0; i < running.size(); ++i) {
        if (running[i].pid != pid) continue;
        const Child c = running[i];
        running.erase(running.begin() + long(i));
        std::vector<json> r = read_records(c.file);
        if (r.size() == 1) {
          finish(r[0]);
        } else {
          json f = {{"scenario", c.t.scenario}, {"skill", c.t.skill}, {"object", c.t.object}, {"seed", c.t.seed},
                    {"success", false}, {"selected_object", ""}, {"selection_correct", false},
                    {"stage_s", json::object()}, {"imitation_time_sim_s", 0.0}, {"figures", json::object()},
                    {"failure_reason", "crash: trial process exited with status " + std::to_string(status)}};
          finish(f);
        }
        fs::remove(c.file);
        break;
      }
    }
    std::error_code ec;
    fs::remove(tmp, ec);
  }
  json summary = summarise(records);
  if (!o.json_path.empty()) {
    std::ofstream out(o.json_path);
    if (!out) throw gift::InputError("--json '" + o.json_path + "'", "cannot be written");
    out << summary.dump(2) << '\n';
  }
  return summary;
}

namespace {
double median_of(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

std::string trial_profile_markdown(const std::vector<json>& records, int cores) {
  if (cores < 1) throw gift::InputError("cores", "must be >= 1");
  std::map<std::string, json> unique;
  for (const json& r : records) unique[key_of(r)] = r;
  std::map<std::string, std::vector<const json*>> by_skill;
  for (const auto& kv : unique) by_skill[kv.second.value("skill", "?")].push_back(&kv.second);
  std::ostringstream m;
  m << "| skill | trials | wall s | CPU s: trial | scan | map | after map | with cpu_s | CPU s sum | "
       "stage wall s: scan | map | plan | execute |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char buf[400];
  double total_cpu = 0.0;
  int total = 0, with_cpu = 0;
  for (const auto& [skill, rs] : by_skill) {
    std::vector<double> wall, trial, scan, map, after, st_scan, st_map, st_plan, st_exec;
    double sum = 0.0;
    for (const json* r : rs) {
      wall.push_back(r->value("wall_s", 0.0));
      const json st = r->value("stage_s", json::object());
      const auto stage = [&](const char* k, std::vector<double>& v) {
        if (st.contains(k) && st[k].is_number()) v.push_back(st[k].get<double>());
      };
      stage("scan", st_scan), stage("map", st_map), stage("plan", st_plan), stage("execute", st_exec);
      // profile.cpu_s (older records of this session: cpu_s at the top)
      const json c = r->contains("profile") ? (*r)["profile"].value("cpu_s", json::object())
                                             : r->value("cpu_s", json::object());
      if (!c.contains("trial")) continue;
      trial.push_back(c.value("trial", 0.0));
      scan.push_back(c.value("scan", 0.0));
      map.push_back(c.value("map", 0.0));
      after.push_back(c.value("after_map", 0.0));
      sum += c.value("trial", 0.0);
    }
    total += int(rs.size());
    with_cpu += int(trial.size());
    total_cpu += sum;
    std::snprintf(buf, sizeof buf, "| %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %zu | %.0f | %.1f | %.1f | %.1f | %.1f |\n",
                  skill.c_str(), rs.size(), median_of(wall), median_of(trial), median_of(scan), median_of(map),
                  median_of(after), trial.size(), sum, median_of(st_scan), median_of(st_map), median_of(st_plan),
                  median_of(st_exec));
    m << buf;
  }
  std::snprintf(buf, sizeof buf,
                "\n%d trials, %d with cpu_s: %.0f CPU s in all, %.1f min of wall on %d quiet cores with --jobs %d "
                "(the skill recordings before the trials not included)\n",
                total, with_cpu, total_cpu, total_cpu / cores / 60.0, cores, cores);
  m << buf;
  return m.str();
}

namespace {
// Paper Table II (real robot, 4 trials each; NOTES.md).
struct PaperRow { const char* skill; const char* what; double success; double mean_s, std_s; };
const PaperRow kPaper[] = {{"D1", "wiping", 0.75, 166.8, 4.7}, {"D2", "drawing a box", 1.0, 115.0, 4.2},
                           {"D3", "bottle stirring", 1.0, 79.0, 9.9}, {"D4", "button press", 1.0, 35.2, 3.9}};
}  // namespace

std::string table2_markdown(const json& s) {
  std::ostringstream m;
  m << "| skill | | success (ours) | trials | objects | selection | imitation time (ours, sim s) | "
       "success (paper) | imitation time (paper, s) |\n|---|---|---|---|---|---|---|---|---|\n";
  char buf[400];
  for (const PaperRow& p : kPaper) {
    if (s.contains(p.skill)) {
      const json& r = s[p.skill];
      std::snprintf(buf, sizeof buf, "| %s | %s | %.0f %% | %d | %d | %.0f %% | %.1f ± %.1f | %.0f %% | %.1f ± %.1f |\n",
                    p.skill, p.what, 100 * r["success_rate"].get<double>(), r["trials"].get<int>(),
                    r["objects"].get<int>(), 100 * r["selection_accuracy"].get<double>(),
                    r["imitation_time_mean_s"].get<double>(), r["imitation_time_std_s"].get<double>(),
                    100 * p.success, p.mean_s, p.std_s);
    } else {
      std::snprintf(buf, sizeof buf, "| %s | %s | – | 0 | 0 | – | – | %.0f %% | %.1f ± %.1f |\n", p.skill, p.what,
                    100 * p.success, p.mean_s, p.std_s);
    }
    m << buf;
  }
  return m.str();
}

std::string table2_csv(const json& s) {
  std::ostringstream c;
  c << "skill,success_rate,trials,objects,selection_accuracy,imitation_time_mean_s,imitation_time_std_s,"
       "paper_success_rate,paper_time_mean_s,paper_time_std_s\n";
  for (const PaperRow& p : kPaper) {
    c << p.skill << ',';
    if (s.contains(p.skill)) {
      const json& r = s[p.skill];
      c << r["success_rate"].get<double>() << ',' << r["trials"].get<int>() << ',' << r["objects"].get<int>() << ','
        << r["selection_accuracy"].get<double>() << ',' << r["imitation_time_mean_s"].get<double>() << ','
        << r["imitation_time_std_s"].get<double>() << ',';
    } else {
      c << ",0,0,,,,";
    }
    c << p.success << ',' << p.mean_s << ',' << p.std_s << '\n';
  }
  return c.str();
}

}  // namespace sim
