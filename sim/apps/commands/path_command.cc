// gift path rebuild --demo FILE --goal POSE [--start POSE] [--blend-s S]
//                   [--max-linear-speed "vx vy vz"] [--max-angular-speed "wx wy wz"]
#include <iostream>
#include <memory>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"
#include "gift/motion/blend.h"
#include "gift/motion/path_rebuild.h"
#include "gift/motion/time_scaling.h"
#include "sim/apps/commands/commands.h"

namespace gift_cli {
namespace {

struct RebuildArgs {
  std::string demo_path;
  std::string goal;
  std::string start;
  double blend_s = 1.0;
  std::string max_linear;
  std::string max_angular;
};

Eigen::Vector3d three_numbers(const std::string& text, const std::string& name) {
  const std::vector<double> n = gift::parse_numbers(text, name);
  if (n.size() == 1) return Eigen::Vector3d::Constant(n[0]);
  if (n.size() != 3) throw gift::InputError(name, "expected 1 or 3 numbers");
  return Eigen::Vector3d(n[0], n[1], n[2]);
}

void run_rebuild(const RebuildArgs& args) {
  const gift::PoseTrajectory demo = gift::read_pose_trajectory(args.demo_path);
  const gift::DualQuaternion goal = gift::parse_pose(args.goal, "pose '--goal'");
  gift::PoseTrajectory path = gift::rebuild_path(demo, goal);
  if (!args.start.empty()) {
    const gift::DualQuaternion start = gift::parse_pose(args.start, "pose '--start'");
    path = gift::blend_from_start(path, start, {args.blend_s});
  }
  if (!args.max_linear.empty() || !args.max_angular.empty()) {
    gift::SpeedLimits limits;
    const double inf = std::numeric_limits<double>::max();
    limits.linear_mps = args.max_linear.empty()
                            ? Eigen::Vector3d::Constant(inf)
                            : three_numbers(args.max_linear, "--max-linear-speed");
    limits.angular_radps = args.max_angular.empty()
                               ? Eigen::Vector3d::Constant(inf)
                               : three_numbers(args.max_angular, "--max-angular-speed");
    path = gift::respect_speed_limits(path, limits);
  }
  gift::write_pose_trajectory(std::cout, path);
}

}  // namespace

void add_path_command(CLI::App& root) {
  CLI::App* path = root.add_subcommand("path", "Demonstrated paths");
  path->require_subcommand(1);

  auto args = std::make_shared<RebuildArgs>();
  CLI::App* cmd = path->add_subcommand(
      "rebuild",
      "Rebuild a demonstrated path at a new goal: x'_i = g x_i, g = goal x_n*, which keeps\n"
      "every relative transform of the demonstration (NOTES.md correction of the paper).\n"
      "Reads and prints one pose a line, \"t x y z qw qx qy qz\" ('#' comments allowed);\n"
      "same times, last pose equal to the goal. With --start the path is blended in from\n"
      "that pose by ScLERP; with speed limits the times are stretched where needed.");
  cmd->add_option("--demo", args->demo_path, "demonstrated path file")->required();
  cmd->add_option("--goal", args->goal, "new goal pose \"x y z qw qx qy qz\"")->required();
  cmd->add_option("--start", args->start,
                  "actual start pose; the path is blended in from it (times unchanged)");
  cmd->add_option("--blend-s", args->blend_s, "blend duration with --start, seconds")
      ->capture_default_str();
  cmd->add_option("--max-linear-speed", args->max_linear,
                  "per-axis linear speed limit \"vx vy vz\" (or one number), m/s");
  cmd->add_option("--max-angular-speed", args->max_angular,
                  "per-axis angular speed limit \"wx wy wz\" (or one number), rad/s");
  cmd->callback([args] { run_rebuild(*args); });
}

}  // namespace gift_cli
