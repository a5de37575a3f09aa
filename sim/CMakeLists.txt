# The bench: MuJoCo world, backends, and the `gift` command line.
add_library(sim STATIC
  world/mjcf_model.cc
  backend/diff_ik.cc
  backend/mujoco_robot.cc
  backend/contact_force.cc
  backend/backend_bench.cc
  world/mjcf_compose.cc
  demo/waypoints.cc
  demo/demonstration.cc
  demo/kinesthetic_teacher.cc
  demo/replay.cc
  camera/gl_context.cc
  camera/offscreen_view.cc
  camera/depth_camera.cc
  camera/depth_noise.cc
  camera/point_cloud.cc
  scenario/table1.cc
  scenario/scanned_object.cc
  viz/image.cc
  viz/mesh_raster.cc
  viz/function_figure.cc
  remote/robot_server.cc
  remote/robot_factory.cc
  remote/server_process.cc
  remote/remote_trial_world.cc
  remote/remote_demo.cc
  remote/remote_scene_truth.cc
  perception/oracle_scan.cc
  perception/hold_free_bodies.cc
  perception/scene_loader.cc
  perception/scan_evaluation.cc
  perception/object_reconstruction.cc
  scenario/scenario_spec.cc
  scenario/object_rest.cc
  scenario/block_foot.cc
  scenario/scene_builder.cc
  scenario/skill_judge.cc
  scenario/runner.cc
  pipeline/pipeline_scan.cc
  pipeline/trial_world.cc
  pipeline/demo_record.cc
  pipeline/imitation_run.cc
  camera/scene_camera.cc
  viz/execution_video.cc
  scenario/trial_artifacts.cc
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC gift mujoco::mujoco)
# Scenario files (sim/scenario/scenario_spec.cc); judges report figures as JSON.
find_package(yaml-cpp REQUIRED)
target_link_libraries(sim PRIVATE yaml-cpp)
target_link_libraries(sim PUBLIC nlohmann_json::nlohmann_json)
# Off-screen rendering (sim/camera): OSMesa for a headless GL context, OpenCV for PNGs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
target_link_libraries(sim PRIVATE PkgConfig::OSMESA ${OpenCV_LIBS})
target_include_directories(sim PRIVATE ${OpenCV_INCLUDE_DIRS})
# sim/viz (table1 --images): captions and the colour bar are drawn with imgproc.
find_package(OpenCV REQUIRED COMPONENTS imgproc)
target_link_libraries(sim PRIVATE ${OpenCV_LIBS})
# Execution videos of the runner's artifacts (sim/viz/execution_video.cc): videoio (FFmpeg backend).
find_package(OpenCV REQUIRED COMPONENTS videoio)
target_link_libraries(sim PRIVATE ${OpenCV_LIBS})

add_executable(gift_cli
  apps/main.cc
  apps/cli_util.cc
  apps/commands/sclerp_command.cc
  apps/commands/path_command.cc
  apps/commands/mesh_command.cc
  apps/commands/objects_command.cc
  apps/commands/table1_command.cc
  apps/commands/bench_command.cc
  apps/commands/sim_render_command.cc
  apps/commands/sim_bench_command.cc
  apps/commands/sim_teach_command.cc
  apps/commands/sim_replay_command.cc
  apps/commands/fmap_cli.cc
  apps/commands/fmap_command.cc
  apps/commands/transfer_command.cc
  apps/commands/bench_fmap_command.cc
  apps/commands/run_command.cc
  apps/commands/report_command.cc
  apps/commands/skill_command.cc
  apps/commands/demo_command.cc
  apps/commands/imitate_command.cc
  apps/commands/grasp_command.cc
  apps/commands/bench_grasp_command.cc
  apps/commands/sim_serve_command.cc
  apps/commands/bench_backend_command.cc
  apps/commands/perceive_command.cc
)
set_target_properties(gift_cli PROPERTIES OUTPUT_NAME gift)
# Every command file includes CLI11 2.1 (header-only), whose inline code costs
# 13 s of -O3 compile per file, most of a command file's 17 s (measured
# 2026-12-14): compiled in batches of 6 files, CLI11 is compiled 5 times, not 26.
option(GIFT_UNITY_CLI "Compile the command files of `gift` in batches (unity build)" ON)
set_target_properties(gift_cli PROPERTIES UNITY_BUILD ${GIFT_UNITY_CLI} UNITY_BUILD_BATCH_SIZE 6)
# GIFT_UNITY_CLI_BATCH: files per batch. scripts/test.sh builds with 13 (two batches): CLI11 compiled
# twice, not five times; two batches of 6 files took 53 CPU-s under ASan (-O0), their 12 files in one
# batch 30 (2026-12-14); two equal batches also end together before the tests link.
set(GIFT_UNITY_CLI_BATCH 6 CACHE STRING "Command files per unity batch of gift")
set_target_properties(gift_cli PROPERTIES UNITY_BUILD_BATCH_SIZE ${GIFT_UNITY_CLI_BATCH})
# Extra compile options of the command files (argument parsing and printing over the libraries),
# after the build type's: scripts/test.sh's sanitizer build compiles them at -O0 (a batch of 6 under
# ASan: 27 CPU-s against 39 at -O1, 2026-12-14). Not used for the test files: there -O0 saved 0-27 %
# of compile but their own code ran up to 2.4x longer (grasp_planner_test 24.5 against 10.1 CPU-s).
set(GIFT_CLI_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the gift command files (;-list), e.g. -O0")
if(GIFT_CLI_COMPILE_OPTIONS)
  target_compile_options(gift_cli PRIVATE ${GIFT_CLI_COMPILE_OPTIONS})
endif()
target_link_libraries(gift_cli PRIVATE sim gift CLI11::CLI11 nlohmann_json::nlohmann_json)
# `gift sim bench` finds its default scene in the source tree.
target_compile_definitions(gift_cli PRIVATE GIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Scenes with generated objects (sim/perception/scene_loader.h) default to this build's objects.
set_source_files_properties(perception/scene_loader.cc PROPERTIES
  COMPILE_DEFINITIONS GIFT_OBJECTS_DIR="${CMAKE_BINARY_DIR}/objects")
set_source_files_properties(perception/object_reconstruction.cc PROPERTIES
  COMPILE_DEFINITIONS GIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_source_files_properties(scenario/scanned_object.cc PROPERTIES
  COMPILE_DEFINITIONS GIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The generated category objects (gift objects generate): built with
# everything, into <build>/objects, regenerated when the program changes.
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/objects/objects.txt
  COMMAND gift_cli objects generate --out ${CMAKE_BINARY_DIR}/objects > ${CMAKE_BINARY_DIR}/objects_summary.txt
  DEPENDS gift_cli
  COMMENT "Generating category objects into ${CMAKE_BINARY_DIR}/objects")
add_custom_target(gift_objects ALL DEPENDS ${CMAKE_BINARY_DIR}/objects/objects.txt)
