// gift sim serve SCENE [--bind ENDPOINT] [--keys DIR] ...   (the robot side of docs/remote-protocol.md)
// gift sim serve --scenario FILE --object NAME [--seed S] [--objects DIR] [--scenarios DIR] ...
//                                                            (a scored scenario trial; sim.trial rebuilds it)
// gift sim keys --out DIR [--client NAME] [--force]          (CURVE key pairs for both sides)
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "gift/core/error.h"
#include "gift/remote/curve_keys.h"
#include "gift/remote/protocol.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/perception/scene_loader.h"
#include "sim/remote/robot_server.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/world/mjcf_model.h"

namespace gift_cli {
namespace {

struct SimServeArgs {
  std::string scene;
  sim::RobotServerOptions options;
  double max_message_mb = 16.0;
  std::string scenario, object;  // a trial at start-up (sim extension)
  unsigned seed = 0;
  std::string noise = "on";       // plain scene: depth noise, as `gift perceive --noise`
  std::uint64_t noise_seed = 1;   // plain scene: as `gift perceive --seed`
};

sim::RobotServer* g_server = nullptr;

extern "C" void on_stop_signal(int) {
  if (g_server) g_server->request_stop();
}

void run_sim_serve(const SimServeArgs& args) {
  sim::RobotServerOptions options = args.options;
  if (!(args.max_message_mb > 0.0 && args.max_message_mb <= 1024.0)) {
    throw gift::InputError("--max-message-mb", "must be in (0, 1024]");
  }
  if (!(options.client_timeout_s > 0.0)) throw gift::InputError("--client-timeout", "must be > 0 s");
  if (!(options.real_time_factor >= 0.0)) throw gift::InputError("--real-time", "must be >= 0 (0: unpaced)");
  options.max_message_bytes = size_t(args.max_message_mb * (1 << 20));
  options.hard_limit_bytes = 4 * options.max_message_bytes;
  if (args.scene.empty() == args.scenario.empty())
    throw gift::InputError("SCENE / --scenario", "give exactly one", "a scene file, or --scenario FILE --object NAME");
  if (!args.scenario.empty() && args.object.empty())
    throw gift::InputError("--object", "is required with --scenario", "e.g. --object button_boxes_01");
  if (!args.scenario.empty() && options.scenarios_dir.empty())
    options.scenarios_dir = std::filesystem::path(args.scenario).parent_path().string();
  if (!options.scenarios_dir.empty() && !std::filesystem::is_directory(options.scenarios_dir))
    throw gift::InputError("--scenarios '" + options.scenarios_dir + "'", "is not a directory");
  if (!options.scenarios_dir.empty() && options.objects_dir.empty())
    throw gift::InputError("--objects", "is required for scenario trials", "the generated objects, <build>/objects");
  std::unique_ptr<sim::RobotServer> served;
  if (!args.scenario.empty()) {
    options.scene = std::filesystem::path(args.scenario).stem().string() + "/" + args.object + "/seed " +
                    std::to_string(args.seed);
    auto trial = std::make_unique<sim::MujocoTrial>(sim::load_scenario(args.scenario), args.object, args.seed,
                                                    options.objects_dir);
    served = std::make_unique<sim::RobotServer>(std::move(trial), options);
  } else {
    if (args.noise != "on" && args.noise != "off") throw gift::InputError("--noise '" + args.noise + "'", "must be on or off");
    options.scene = args.scene;
    // With --objects the scene's generated meshes come from there (as `gift perceive --objects`).
    sim::MujocoRobotOptions ro;
    ro.depth_noise.enabled = args.noise == "on";
    ro.depth_noise.seed = args.noise_seed;
    const sim::ModelPtr model =
        options.objects_dir.empty() ? sim::load_mjcf_file(args.scene) : sim::load_scene(args.scene, options.objects_dir);
    // sim.depth_noise (a client's `gift perceive --noise --seed`): the same robot with that noise.
    options.remake_robot = [model, ro](const sim::DepthNoiseOptions& noise) {
      sim::MujocoRobotOptions o = ro;
      o.depth_noise.enabled = noise.enabled;
      o.depth_noise.seed = noise.seed;
      return std::make_unique<sim::MujocoRobot>(model, o);
    };
    options.plain_noise = ro.depth_noise;
    served = std::make_unique<sim::RobotServer>(std::make_unique<sim::MujocoRobot>(model, ro), options);
  }
  sim::RobotServer& server = *served;
  g_server = &server;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::printf("serving %s on %s (protocol %d%s)\n", options.scene.c_str(), server.endpoint().c_str(),
              int(gift::remote::kProtocolVersion),
              options.scenarios_dir.empty() ? "" : ", sim extension with trials");
  std::fflush(stdout);
  server.run();
  g_server = nullptr;
  const sim::RobotServerStats s = server.stats();
  std::printf("stopped: %llu commands, %llu heartbeats, %llu refused, %llu unauthenticated, %llu aborted\n",
              (unsigned long long)s.commands, (unsigned long long)s.heartbeats, (unsigned long long)s.refused,
              (unsigned long long)s.auth_refused, (unsigned long long)s.aborted);
}

struct SimKeysArgs {
  std::string out;
  std::string client = "client";
  bool force = false;
};

void run_sim_keys(const SimKeysArgs& args) {
  if (args.client.empty() || args.client.find('/') != std::string::npos || args.client == "server") {
    throw gift::InputError("--client '" + args.client + "'", "must be a plain file name other than 'server'");
  }
  const std::vector<std::string> written = gift::remote::make_key_directory(args.out, args.client, args.force);
  for (const std::string& f : written) std::printf("wrote %s\n", f.c_str());
  if (written.empty()) std::printf("%s already holds the keys (--force makes new ones)\n", args.out.c_str());
  std::printf("server side needs: server.key, authorized_clients/*.pub; client side: %s.key, server.pub\n",
              args.client.c_str());
}

}  // namespace

void add_sim_serve_command(CLI::App& sim) {
  auto args = std::make_shared<SimServeArgs>();
  CLI::App* cmd = sim.add_subcommand(
      "serve",
      "Serves the MuJoCo robot of SCENE over the GIFT remote protocol (docs/remote-protocol.md):\n"
      "ZeroMQ ROUTER with CURVE; only keys in KEYS/authorized_clients/ are accepted. Prints\n"
      "\"serving SCENE on ENDPOINT\" and runs until SIGINT/SIGTERM. Clients: --backend ENDPOINT.");
  cmd->add_option("SCENE", args->scene, "MJCF scene (e.g. scenes/table.xml); or --scenario");
  cmd->add_option("--scenario", args->scenario,
                  "serve a scored trial of this scenario YAML (test scene + judge, as `gift imitate` builds it)");
  cmd->add_option("--object", args->object, "--scenario: the test object")->capture_default_str();
  cmd->add_option("--seed", args->seed, "--scenario: placement seed")->capture_default_str();
  cmd->add_option("--scenarios", args->options.scenarios_dir,
                  "directory where sim.trial and sim.teach (gift imitate / demo record --backend) resolve scenario "
                  "names (NAME.yaml); default: --scenario's directory; unset: neither");
  cmd->add_option("--objects", args->options.objects_dir,
                  "generated objects directory (<build>/objects): for trials, and the plain SCENE's meshes");
  cmd->add_option("--noise", args->noise, "plain SCENE: depth noise on|off (as gift perceive) until a client sets its own")->capture_default_str();
  cmd->add_option("--noise-seed", args->noise_seed, "plain SCENE: depth noise seed (as gift perceive --seed)")
      ->capture_default_str();
  cmd->add_option("--bind", args->options.bind, "ZeroMQ endpoint; tcp://127.0.0.1:* picks a free port")
      ->capture_default_str();
  cmd->add_option("--keys", args->options.keys_dir,
                  "key directory with server.key and authorized_clients/ (default $GIFT_KEYS_DIR or "
                  "~/.config/gift/keys)");
  cmd->add_flag("--allow-remote", args->options.allow_non_loopback,
                "allow binding to a non-loopback address (CURVE still required)");
  cmd->add_option("--real-time", args->options.real_time_factor,
                  "pace robot time to wall time times this factor (0: as fast as possible)")
      ->capture_default_str();
  cmd->add_option("--client-timeout", args->options.client_timeout_s,
                  "client silence (s) that aborts a running motion; the robot then holds still")
      ->capture_default_str();
  cmd->add_option("--max-message-mb", args->max_message_mb,
                  "requests larger than this get an 'oversized' error; 4x this drops the connection")
      ->capture_default_str();
  cmd->callback([args] { run_sim_serve(*args); });
}

void add_sim_keys_command(CLI::App& sim) {
  auto args = std::make_shared<SimKeysArgs>();
  CLI::App* cmd = sim.add_subcommand(
      "keys",
      "Makes CURVE key pairs for `gift sim serve` and its clients in DIR: server.key/.pub,\n"
      "CLIENT.key/.pub and authorized_clients/CLIENT.pub (secret files mode 0600). Existing keys\n"
      "are kept unless --force. Copy server.pub and CLIENT.key to the client machine.");
  cmd->add_option("--out", args->out, "key directory (e.g. ~/.config/gift/keys)")->required();
  cmd->add_option("--client", args->client, "name of the client key pair")->capture_default_str();
  cmd->add_flag("--force", args->force, "replace existing keys");
  cmd->callback([args] { run_sim_keys(*args); });
}

}  // namespace gift_cli
