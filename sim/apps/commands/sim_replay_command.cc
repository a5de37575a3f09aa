// gift sim replay DEMO [--scene SCENE] [--json OUT] [--backend sim|ENDPOINT] [--keys DIR]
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
#include "sim/remote/backend_cli.h"
#include "sim/world/mjcf_model.h"

namespace gift_cli {
namespace {

struct SimReplayArgs {
  std::string demo;
  std::string scene;
  std::string json_path;
  sim::BackendArgs backend;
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
  // In process, or the robot of a `gift sim serve` started on the same scene.
  const std::unique_ptr<gift::RobotInterface> robot_ptr = sim::make_robot(args.backend.backend, args.backend.options(scene));
  gift::RobotInterface& robot = *robot_ptr;
  if (sim::is_remote_backend(args.backend.backend)) {
    const std::string served = sim::remote_scene(robot);
    if (std::filesystem::path(served).filename() != std::filesystem::path(scene).filename()) {
      note("warning: the server runs scene '" + served + "', the demonstration was recorded in '" + scene + "'");
    }
  }
  const gift::Status started = robot.start();
  if (!started.ok()) throw std::runtime_error("robot start: " + started.message());
  note("sim replay: " + std::to_string(demo.poses.size()) + " poses, " +
       std::to_string(demo.events.size()) + " gripper events in " + scene);
  const sim::ReplayResult r = sim::replay(robot, demo);
  for (const std::string& n : r.notes) note("note: " + n);
  // The end state as the robot reports it (the same through every backend).
  gift::RobotState final_state;
  const gift::Status read = robot.read_state(final_state);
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
                        {"backend", args.backend.backend},
                        {"final_state_status", gift::to_string(read.code)},
                        {"final_t_s", final_state.t_s},
                        {"final_q", std::vector<double>(final_state.joints.q.data(),
                                                        final_state.joints.q.data() + final_state.joints.q.size())},
                        {"final_p_WG", {final_state.X_WG.translation().x(), final_state.X_WG.translation().y(),
                                        final_state.X_WG.translation().z()}},
                        {"final_gripper_width_m", final_state.gripper_width_m},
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
  sim::add_backend_options(cmd, args->backend);
  cmd->callback([args] { run_sim_replay(*args); });
}

}  // namespace gift_cli
