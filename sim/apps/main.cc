// `gift`: the GIFT bench command line.
#include <CLI/CLI.hpp>

#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "gift: Geometry-Induced Functional Transfer bench.\n"
      "Poses are \"x y z qw qx qy qz\" (metres, unit quaternion, Hamilton, world frame).\n"
      "Exit codes: 0 ok, 1 failure, 2 bad input."};
  app.set_version_flag("--version", "gift 0.1.0");
  app.require_subcommand(1);

  gift_cli::add_sclerp_command(app);
  gift_cli::add_path_command(app);
  gift_cli::add_mesh_command(app);
  gift_cli::add_objects_command(app);
  gift_cli::add_table1_command(app);

  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print timing figures");
  bench->require_subcommand(1);
  gift_cli::add_bench_motion_command(*bench);

  return gift_cli::run(app, argc, argv);
}
