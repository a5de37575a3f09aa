// The command-line face of sim/remote/robot_factory.h: every command that
// takes a robot adds the same two options.
//
//   sim::BackendArgs backend;                       // in the command's args
//   sim::add_backend_options(cmd, backend);         // --backend, --keys
//   auto robot = sim::make_robot(backend.backend, backend.options(scene));
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "sim/remote/robot_factory.h"

namespace sim {

struct BackendArgs {
  std::string backend = "sim";  // "sim" or tcp://HOST:PORT
  std::string keys_dir;         // "": $GIFT_KEYS_DIR or ~/.config/gift/keys

  BackendOptions options(const std::string& scene) const {
    BackendOptions o;
    o.scene = scene;
    o.remote.keys_dir = keys_dir;
    return o;
  }
};

inline void add_backend_options(CLI::App* cmd, BackendArgs& args) {
  cmd->add_option("--backend", args.backend,
                  "robot: sim (MuJoCo in this process) or the endpoint of a `gift sim serve` / robot bridge, "
                  "e.g. tcp://127.0.0.1:5555")
      ->capture_default_str();
  cmd->add_option("--keys", args.keys_dir,
                  "remote only: key directory with client.key and server.pub (default $GIFT_KEYS_DIR or "
                  "~/.config/gift/keys; make them with `gift sim keys`)");
}

}  // namespace sim
