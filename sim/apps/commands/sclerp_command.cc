// gift sclerp --from POSE --to POSE --steps N
#include <iostream>
#include <memory>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"
#include "gift/core/screw.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

struct SclerpArgs {
  std::string from;
  std::string to;
  int steps = 10;
};

void run_sclerp(const SclerpArgs& args) {
  const gift::DualQuaternion a = gift::parse_pose(args.from, "pose '--from'");
  const gift::DualQuaternion b = gift::parse_pose(args.to, "pose '--to'");
  if (args.steps < 1) throw gift::InputError("--steps", "must be at least 1");
  for (int i = 0; i <= args.steps; ++i) {
    const double tau = double(i) / args.steps;
    std::cout << gift::format_pose(gift::sclerp(a, b, tau).normalized()) << '\n';
  }
}

}  // namespace

void add_sclerp_command(CLI::App& root) {
  auto args = std::make_shared<SclerpArgs>();
  CLI::App* cmd = root.add_subcommand(
      "sclerp",
      "Screw interpolation (ScLERP) between two poses: prints N+1 lines\n"
      "\"x y z qw qx qy qz\" for tau = 0, 1/N, ..., 1, along the shortest screw.");
  cmd->add_option("--from", args->from, "start pose \"x y z qw qx qy qz\"")->required();
  cmd->add_option("--to", args->to, "end pose \"x y z qw qx qy qz\"")->required();
  cmd->add_option("--steps", args->steps, "number of intervals N (N+1 poses)")
      ->capture_default_str();
  cmd->callback([args] { run_sclerp(*args); });
}

}  // namespace gift_cli
