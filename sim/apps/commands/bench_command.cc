// gift bench motion [--repeats N] [--json OUT]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/core/screw.h"
#include "gift/motion/blend.h"
#include "gift/motion/path_rebuild.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchMotionArgs {
  int repeats = 15;
  std::string json_path;
};

gift::DualQuaternion random_pose(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return gift::DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(normal(rng), normal(rng), normal(rng)), q);
}

// A 10 000-pose path: a helix with a turning tool, 100 Hz.
gift::PoseTrajectory helix_path(int n) {
  gift::PoseTrajectory path(n);
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / (n - 1);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(4.0 * s, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()));
    path[i].t_s = 0.01 * i;
    path[i].X_WG = gift::DualQuaternion::from_position_quaternion(
        Eigen::Vector3d(0.5 + 0.1 * std::cos(12.0 * s), 0.1 * std::sin(12.0 * s), 0.3 + 0.2 * s), q);
  }
  return path;
}

void run_bench_motion(const BenchMotionArgs& args) {
  if (args.repeats < 1) throw gift::InputError("--repeats", "must be at least 1");
  std::mt19937_64 rng(7);
  constexpr int kPairs = 1000;
  constexpr int kEvalsPerRepeat = 200000;
  std::vector<gift::DualQuaternion> a(kPairs), b(kPairs);
  for (int i = 0; i < kPairs; ++i) {
    a[i] = random_pose(rng);
    b[i] = random_pose(rng);
  }
  std::vector<double> sclerp_ns;
  double sink = 0.0;
  for (int r = 0; r < args.repeats; ++r) {
    const auto t0 = Clock::now();
    for (int k = 0; k < kEvalsPerRepeat; ++k) {
      const int i = k % kPairs;
      sink += gift::sclerp(a[i], b[i], (k % 97) / 96.0).real().w();
    }
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    sclerp_ns.push_back(1e9 * s / kEvalsPerRepeat);
  }

  const gift::PoseTrajectory demo = helix_path(10000);
  const gift::DualQuaternion goal = random_pose(rng);
  const gift::DualQuaternion start = random_pose(rng);
  std::vector<double> rebuild_ms, blend_ms;
  for (int r = 0; r < args.repeats; ++r) {
    auto t0 = Clock::now();
    const gift::PoseTrajectory rebuilt = gift::rebuild_path(demo, goal);
    rebuild_ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
    t0 = Clock::now();
    const gift::PoseTrajectory blended = gift::blend_from_start(rebuilt, start, {2.0});
    blend_ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
    sink += blended.back().X_WG.real().w();
  }

  const double sclerp_med = median(sclerp_ns);
  const double rebuild_med = median(rebuild_ms);
  const double blend_med = median(blend_ms);
  std::printf("motion benchmark (median of %d repeats)\n", args.repeats);
  std::printf("  sclerp_ns          %10.1f  ns per ScLERP evaluation (random poses)\n", sclerp_med);
  std::printf("  rebuild_10k_ms     %10.3f  ms to rebuild a 10000-pose path\n", rebuild_med);
  std::printf("  blend_10k_ms       %10.3f  ms to blend a start pose into it (2 s at 100 Hz)\n",
              blend_med);
  if (sink == 12345.678) std::printf("%g\n", sink);  // keep the work observable

  if (!args.json_path.empty()) {
    nlohmann::json j = {{"repeats", args.repeats},
                        {"sclerp_ns", sclerp_med},
                        {"rebuild_10k_ms", rebuild_med},
                        {"blend_10k_ms", blend_med}};
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
}

}  // namespace

void add_bench_motion_command(CLI::App& bench) {
  auto args = std::make_shared<BenchMotionArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "motion", "Cost of one ScLERP evaluation and of rebuilding a 10 000-pose path (medians)");
  cmd->add_option("--repeats", args->repeats, "timed repetitions")->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write the figures as JSON here");
  cmd->callback([args] { run_bench_motion(*args); });
}

}  // namespace gift_cli
