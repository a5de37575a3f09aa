// gift report DIR... [--csv FILE] [--json FILE]
// Merges the trial records of one or more run directories (shards), prints
// Table II next to the paper's numbers (Markdown) and writes CSV.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/scenario/runner.h"

namespace gift_cli {
namespace {
namespace fs = std::filesystem;

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string csv, json;
  bool profile = false;
  int cores = 2;
};

void run_report(const ReportArgs& a) {
  std::vector<nlohmann::json> records;
  for (const std::string& d : a.dirs) {
    const std::string f = (fs::path(d) / "trials.jsonl").string();
    if (!fs::exists(f)) throw gift::InputError("run directory '" + d + "'", "has no trials.jsonl", "run `gift run ... --out DIR`");
    for (nlohmann::json& r : sim::read_records(f)) records.push_back(std::move(r));
  }
  const nlohmann::json s = sim::summarise(records);
  std::cout << "Table II: success rate and imitation time (ours: simulated seconds; paper: real robot, 4 trials)\n\n"
            << sim::table2_markdown(s);
  for (const auto& [skill, r] : s.items()) {
    if (skill == "trials" || !r.contains("failure_reasons")) continue;
    for (const auto& [reason, n] : r["failure_reasons"].items())
      std::cout << "\n" << skill << " failures: " << n.get<int>() << " x " << reason;
  }
  std::cout << "\n";
  if (a.profile)
    std::cout << "\nWhere the trials' time goes (medians; CPU: process CPU s, all threads; wall inflated by load)\n\n"
              << sim::trial_profile_markdown(records, a.cores);
  const std::string csv = a.csv.empty() ? (fs::path(a.dirs.front()) / "table2.csv").string() : a.csv;
  std::ofstream out(csv);
  if (!out) throw gift::InputError("--csv '" + csv + "'", "cannot be written");
  out << sim::table2_csv(s);
  note("CSV written to " + csv);
  if (!a.json.empty()) {
    std::ofstream j(a.json);
    if (!j) throw gift::InputError("--json '" + a.json + "'", "cannot be written");
    j << s.dump(2) << '\n';
  }
}

}  // namespace

void add_report_command(CLI::App& root) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* cmd = root.add_subcommand(
      "report", "Merge run directories (shards) and print Table II next to the paper's (Markdown), write CSV");
  cmd->add_option("dirs", a->dirs, "run directories (each with trials.jsonl)")->required();
  cmd->add_option("--csv", a->csv, "CSV file (default DIR/table2.csv of the first directory)");
  cmd->add_option("--json", a->json, "the merged summary and records as JSON");
  cmd->add_flag("--profile", a->profile,
                "also print where the trials' time goes: per skill median wall, CPU (trial, scan, map, rest) and "
                "stage seconds, the sum of CPU and the sweep's wall on --cores quiet cores");
  cmd->add_option("--cores", a->cores, "cores (= --jobs) of the --profile projection")->default_val(2)->check(CLI::PositiveNumber);
  cmd->callback([a] { run_report(*a); });
}

}  // namespace gift_cli
