# The bench: MuJoCo world, backends, and the `gift` command line.
add_library(sim STATIC
  world/mjcf_model.cc
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC gift mujoco::mujoco)

add_executable(gift_cli
  apps/main.cc
  apps/cli_util.cc
  apps/commands/sclerp_command.cc
  apps/commands/path_command.cc
  apps/commands/mesh_command.cc
  apps/commands/objects_command.cc
  apps/commands/bench_command.cc
)
set_target_properties(gift_cli PROPERTIES OUTPUT_NAME gift)
target_link_libraries(gift_cli PRIVATE sim gift CLI11::CLI11 nlohmann_json::nlohmann_json)
