// `gift`: the GIFT bench command line.
#include <CLI/CLI.hpp>

#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "gift: Geometry-Induced Functional Transfer bench.\n"
      "Poses are \"x y z qw qx qy qz\" (metres, unit quaternion, Hamilton, world frame);\n"
      "a quaternion whose norm is off 1 by more than 1e-4 is rejected, never normalised.\n"
      "Exit codes: 0 ok, 1 failure, 2 bad input."};
  app.set_version_flag("--version", "gift 0.1.0");
  app.require_subcommand(1);

  gift_cli::add_sclerp_command(app);
  gift_cli::add_path_command(app);
  gift_cli::add_fmap_command(app);
  gift_cli::add_transfer_command(app);
  gift_cli::add_mesh_command(app);
  gift_cli::add_objects_command(app);
  gift_cli::add_table1_command(app);
  gift_cli::add_skill_command(app);
  gift_cli::add_demo_command(app);
  gift_cli::add_imitate_command(app);
  gift_cli::add_run_command(app);
  gift_cli::add_report_command(app);
  gift_cli::add_grasp_command(app);
  gift_cli::add_perceive_command(app);

  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print timing figures");
  bench->require_subcommand(1);
  gift_cli::add_bench_motion_command(*bench);
  gift_cli::add_bench_fmap_command(*bench);
  gift_cli::add_bench_mesh_command(*bench);
  gift_cli::add_bench_grasp_command(*bench);
  gift_cli::add_bench_backend_command(*bench);

  CLI::App* sim_cmd = app.add_subcommand("sim", "The MuJoCo bench: render, bench, teach, replay");
  sim_cmd->require_subcommand(1);
  gift_cli::add_sim_render_command(*sim_cmd);
  gift_cli::add_sim_bench_command(*sim_cmd);
  gift_cli::add_sim_teach_command(*sim_cmd);
  gift_cli::add_sim_replay_command(*sim_cmd);
  gift_cli::add_sim_serve_command(*sim_cmd);
  gift_cli::add_sim_keys_command(*sim_cmd);

  return gift_cli::run(app, argc, argv);
}
