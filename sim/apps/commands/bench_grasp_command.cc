// gift bench grasp [--category NAME] [--points N] [--repeats R] [--json OUT]
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/grasp/grasp_planner.h"
#include "gift/grasp/oriented_cloud.h"
#include "gift/objects/object_catalog.h"
#include "gift/objects/object_category.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

struct BenchGraspArgs {
  std::string category = "bottles";
  int points = 5000;
  int repeats = 9;
  std::string json_path;
};

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux: kilobytes
}

void run_bench_grasp(const BenchGraspArgs& a) {
  if (a.repeats < 1) throw gift::InputError("--repeats", "must be at least 1");
  if (a.points < 10) throw gift::InputError("--points", "must be at least 10");
  const gift::CategoryInfo& info = gift::category_by_name(a.category, "--category");
  const gift::GeneratedObject object = gift::generate_category(info.id).front();  // the demo object first
  const gift::OrientedCloud cloud = gift::sample_oriented_cloud(object.mesh, a.points, 1);
  const double rss_before = peak_rss_mb();
  std::vector<double> times, cpu_times;
  size_t grasps = 0;
  gift::GraspPlanStats stats;
  for (int r = 0; r < a.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_s();
    const gift::GraspPlan plan = gift::plan_grasps_report(cloud.points, cloud.normals, {});
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu_times.push_back(cpu_s() - c0);
    grasps = plan.grasps.size();
    stats = plan.stats;
  }
  const double t_med = median(times), cpu_med = median(cpu_times), rss = peak_rss_mb();
  std::printf("grasp benchmark: %s (%s), %d surface points, median of %d runs\n", object.name.c_str(),
              object.shape.c_str(), a.points, a.repeats);
  std::printf("  plan_s            %10.4f  s wall per plan_grasps (target <= 0.2)\n", t_med);
  std::printf("  plan_cpu_s        %10.4f  s CPU (single thread; wall exceeds it on a loaded machine)\n",
              cpu_med);
  std::printf("  peak_rss_mb       %10.1f  MB, whole process (target <= 200; %.1f before planning)\n",
              rss, rss_before);
  std::printf("  grasps            %10zu  (samples %d, pairs %d, poses %d, pad-rejected %d, collisions %d)\n",
              grasps, stats.samples, stats.pairs, stats.poses, stats.pad_rejected, stats.collisions);
  if (!a.json_path.empty()) {
    const nlohmann::json j = {{"object", object.name},       {"points", a.points},
                              {"repeats", a.repeats},         {"plan_s", t_med}, {"plan_cpu_s", cpu_med},
                              {"peak_rss_mb", rss},           {"grasps", grasps},
                              {"pairs", stats.pairs},         {"poses", stats.poses}};
    std::ofstream out(a.json_path);
    if (!out) throw gift::InputError("--json '" + a.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
}

}  // namespace

void add_bench_grasp_command(CLI::App& bench) {
  auto args = std::make_shared<BenchGraspArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "grasp",
      "Time and memory of plan_grasps on a surface cloud of a category's demo object (median)");
  cmd->add_option("--category", args->category, "object category (blocks, markers, bottles, cups, ...)")
      ->capture_default_str();
  cmd->add_option("--points", args->points, "surface points sampled from the object")->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "timed repetitions")->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write the figures as JSON here");
  cmd->callback([args] { run_bench_grasp(*args); });
}

}  // namespace gift_cli
