# The bench: MuJoCo world, backends, and the `gift` command line.
add_library(sim STATIC
  world/mjcf_model.cc
  scenario/table1.cc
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
  apps/commands/table1_command.cc
  apps/commands/bench_command.cc
)
set_target_properties(gift_cli PROPERTIES OUTPUT_NAME gift)
target_link_libraries(gift_cli PRIVATE sim gift CLI11::CLI11 nlohmann_json::nlohmann_json)

# The generated category objects (gift objects generate): built with
# everything, into <build>/objects, regenerated when the program changes.
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/objects/objects.txt
  COMMAND gift_cli objects generate --out ${CMAKE_BINARY_DIR}/objects > ${CMAKE_BINARY_DIR}/objects_summary.txt
  DEPENDS gift_cli
  COMMENT "Generating category objects into ${CMAKE_BINARY_DIR}/objects")
add_custom_target(gift_objects ALL DEPENDS ${CMAKE_BINARY_DIR}/objects/objects.txt)
