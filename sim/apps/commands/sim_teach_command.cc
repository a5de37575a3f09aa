// gift sim teach SCENE --waypoints FILE --out DEMO [--rate-hz R] [--grasp-force N]
#include <cmath>
#include <cstdio>
#include <memory>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/demo/kinesthetic_teacher.h"
#include "sim/remote/robot_factory.h"

namespace gift_cli {
namespace {

struct SimTeachArgs {
  std::string scene;
  std::string waypoints;
  std::string out;
  sim::TeachOptions options;
  std::string backend = "sim";
};

void run_sim_teach(const SimTeachArgs& args) {
  // The teaching hand is a MuJoCo mocap body: not possible through a remote robot.
  sim::require_sim_backend(args.backend, "gift sim teach (kinesthetic teaching with a simulated hand)");
  const std::vector<sim::Waypoint> waypoints = sim::read_waypoints(args.waypoints);
  sim::TeachOptions options = args.options;
  options.progress = [](double t, double total) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "sim teach: %.0f / %.1f s", t, total);
    note(buf);
  };
  const sim::TeachResult r = sim::teach(args.scene, waypoints, options);
  if (!r.status.ok()) {
    throw std::runtime_error("teaching stopped: " + r.status.message());
  }
  sim::write_demonstration(args.out, r.demo);
  int held = 0;
  for (char h : r.demo.object_held) held += h;
  std::printf("demonstration: %s\n", args.out.c_str());
  std::printf("  poses             %zu at %.0f Hz (%.2f s)\n", r.demo.poses.size(), r.demo.rate_hz,
              r.demo.poses.back().t_s);
  std::printf("  gripper events    %zu\n", r.demo.events.size());
  std::printf("  object held       %.2f s\n", held / r.demo.rate_hz);
  std::printf("  max hand offset   %.1f mm (soft weld stretch)\n", 1e3 * r.max_hand_offset_m);
}

}  // namespace

void add_sim_teach_command(CLI::App& sim) {
  auto args = std::make_shared<SimTeachArgs>();
  CLI::App* cmd = sim.add_subcommand(
      "teach",
      "Kinesthetic demonstration: a simulated hand drags the compliant arm along waypoints\n"
      "(\"t x y z qw qx qy qz [gripper open|close]\" a line, see sim/demo/waypoints.h); the TCP\n"
      "is recorded at 100 Hz from forward kinematics into DEMO (see sim/demo/demonstration.h).");
  cmd->add_option("SCENE", args->scene, "MJCF scene (e.g. scenes/table.xml)")->required();
  cmd->add_option("--waypoints", args->waypoints, "waypoints file of the hand")->required();
  cmd->add_option("--out", args->out, "demonstration file to write")->required();
  cmd->add_option("--rate-hz", args->options.rate_hz, "recording rate")->capture_default_str();
  cmd->add_option("--grasp-force", args->options.grasp_force_n, "closing force per finger (N)")
      ->capture_default_str();
  cmd->add_option("--backend", args->backend,
                  "only sim: the teaching hand is a MuJoCo mocap body (record on a real robot with its own "
                  "hand-guiding mode)")
      ->capture_default_str();
  cmd->callback([args] { run_sim_teach(*args); });
}

}  // namespace gift_cli
