// Every subcommand of `gift` is added by one function, defined in its own
// file under sim/apps/commands/.
#pragma once

#include <CLI/CLI.hpp>

namespace gift_cli {

void add_sclerp_command(CLI::App& root);        // gift sclerp
void add_path_command(CLI::App& root);          // gift path rebuild
void add_objects_command(CLI::App& root);       // gift objects generate
void add_mesh_command(CLI::App& root);          // gift mesh check|repair
void add_table1_command(CLI::App& root);        // gift table1
void add_bench_motion_command(CLI::App& bench);  // gift bench motion
void add_sim_render_command(CLI::App& sim);       // gift sim render
void add_sim_bench_command(CLI::App& sim);        // gift sim bench
void add_sim_teach_command(CLI::App& sim);        // gift sim teach
void add_sim_replay_command(CLI::App& sim);       // gift sim replay
void add_sim_serve_command(CLI::App& sim);        // gift sim serve
void add_sim_keys_command(CLI::App& sim);         // gift sim keys
void add_bench_backend_command(CLI::App& bench);  // gift bench backend
void add_fmap_command(CLI::App& root);          // gift fmap
void add_transfer_command(CLI::App& root);      // gift transfer
void add_bench_fmap_command(CLI::App& bench);   // gift bench fmap
void add_bench_mesh_command(CLI::App& bench);    // gift bench mesh
void add_skill_command(CLI::App& root);         // gift skill show
void add_demo_command(CLI::App& root);          // gift demo record
void add_imitate_command(CLI::App& root);       // gift imitate
void add_run_command(CLI::App& root);           // gift run
void add_report_command(CLI::App& root);        // gift report
void add_grasp_command(CLI::App& root);         // gift grasp
void add_bench_grasp_command(CLI::App& bench);   // gift bench grasp
void add_perceive_command(CLI::App& root);      // gift perceive

}  // namespace gift_cli
