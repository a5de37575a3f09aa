// gift sim replay DEMO [--scene SCENE] [--json OUT]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/demo/replay.h"
#include "sim/world/mjcf_model.h"

namespace gift_cli {
namespace {

struct SimReplayArgs {
  std::string demo;
  std::string scene;
  std::string json_path;
};

// The recorded scene path as given at teaching time: tried as is, then
// next to the demonstration file.
std::string resolve_scene(const std::string& recorded, const std::string& demo_path) {
  namespace fs = std::filesystem;
  if (fs::exists(recorded)) return recorded;
  const fs::path beside = fs::path(demo_path).parent_path() / recorded;
  if (fs::exists(beside)) return beside.string();
  throw gift::InputError("demonstration '" + demo_path + "'", "its scene '" + recorded + "' is not found",
                         "give --scene PATH");
}

void run_sim_replay(const SimReplayArgs& args) {
  const sim::Demonstration demo = sim::read_demonstration(args.demo);
  const std::string scene = args.scene.empty() ? resolve_scene(demo.scene, args.demo) : args.scene;
  sim::MujocoRobot robot(sim::load_mjcf_file(scene));
  const gift::Status started = robot.start();
  if (!started.ok()) throw std::runtime_error("robot start: " + started.message());
  note("sim replay: " + std::to_string(demo.poses.size()) + " poses, " +
       std::to_string(demo.events.size()) + " gripper events in " + scene);
  const sim::ReplayResult r = sim::replay(robot, demo);
  for (const std::string& n : r.notes) note("note: " + n);
  const double deg = 180.0 / M_PI;
  std::printf("replay of %s in %s: %s\n", args.demo.c_str(), scene.c_str(), r.status.message().c_str());
  std::printf("  position error    max %.3f mm  mean %.3f mm\n", 1e3 * r.tracking.max_position_error_m,
              1e3 * r.tracking.mean_position_error_m);
  std::printf("  rotation error    max %.4f deg mean %.4f deg\n", r.tracking.max_rotation_error_rad * deg,
              r.tracking.mean_rotation_error_rad * deg);
  std::printf("  segments          %d (motions between gripper events), %.2f s simulated\n", r.segments,
              r.tracking.duration_s);
  if (!args.json_path.empty()) {
    nlohmann::json j = {{"demo", args.demo},
                        {"scene", scene},
                        {"status", gift::to_string(r.status.code)},
                        {"reason", r.status.reason},
                        {"max_mm", 1e3 * r.tracking.max_position_error_m},
                        {"mean_mm", 1e3 * r.tracking.mean_position_error_m},
                        {"max_deg", r.tracking.max_rotation_error_rad * deg},
                        {"mean_deg", r.tracking.mean_rotation_error_rad * deg},
                        {"segments", r.segments},
                        {"notes", r.notes}};
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
  if (!r.status.ok()) set_exit_code(kExitFailure);
}

}  // namespace

void add_sim_replay_command(CLI::App& sim) {
  auto args = std::make_shared<SimReplayArgs>();
  CLI::App* cmd = sim.add_subcommand(
      "replay",
      "Replays a demonstration (from `gift sim teach`) through the backend's task-space tracking\n"
      "and reports the TCP tracking error (max/mean mm and deg). Exit 1 if the replay fails.");
  cmd->add_option("DEMO", args->demo, "demonstration file")->required();
  cmd->add_option("--scene", args->scene, "scene to replay in (default: the recorded one)");
  cmd->add_option("--json", args->json_path, "also write the figures as JSON here");
  cmd->callback([args] { run_sim_replay(*args); });
}

}  // namespace gift_cli
