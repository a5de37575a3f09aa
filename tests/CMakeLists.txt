find_package(GTest REQUIRED)
include(GoogleTest)

# gift_test(<source> [LABELS l...] [LIBS lib...]): one test program per source
# file, named after it (tests/gift/core/screw_test.cc -> gift_core_screw_test).
# Label `fast` marks tests cheap enough to run under the sanitizers in CI;
# GIFT_ONLY_FAST_TESTS=ON (the sanitizer build of scripts/test.sh) builds only those.
option(GIFT_ONLY_FAST_TESTS "Build only the tests labelled fast" OFF)
# GIFT_SKIP_FAST_TESTS=ON builds only the tests not labelled fast: scripts/test.sh's Release build,
# whose fast tests then run once, under the sanitizers (the sanitizer build of the same sources).
option(GIFT_SKIP_FAST_TESTS "Build only the tests not labelled fast" OFF)
# One CTest test per program (default) or per GoogleTest case. A process start
# costs 0.3 CPU-s for a program that links sim (Release) and 1.0 CPU-s under
# ASan, two thirds of it the dynamic loader and the kernel mapping ~190 shared
# libraries (perf, 2026-12-14); per case, ctest starts ~850 processes in CI and
# discovery starts one more per program at build time. Per program, a failure
# names the program; rerun one case with `<build>/tests/<program> --gtest_filter=...`.
option(GIFT_TEST_PER_CASE "One CTest test per GoogleTest case (gtest_discover_tests)" OFF)
function(gift_test source)
  cmake_parse_arguments(T "" "" "LABELS;LIBS" ${ARGN})
  if(GIFT_ONLY_FAST_TESTS AND NOT "fast" IN_LIST T_LABELS)
    return()
  endif()
  if(GIFT_SKIP_FAST_TESTS AND "fast" IN_LIST T_LABELS)
    return()
  endif()
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  string(REGEX REPLACE "\\.cc$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gift_test_support ${T_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Where the tests find the sources (models, scenes) and the `gift` program.
  target_compile_definitions(${name} PRIVATE
    GIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GIFT_BIN="$<TARGET_FILE:gift_cli>")
  add_dependencies(${name} gift_cli)  # CLI tests run the program
  if(GIFT_TEST_PER_CASE)
    gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

add_library(gift_test_support INTERFACE)
target_include_directories(gift_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(gift_test_support INTERFACE gift)

gift_test(gift/core/dual_quaternion_test.cc LABELS fast)
gift_test(gift/core/screw_test.cc LABELS fast)
gift_test(gift/core/convex_hull_2d_test.cc LABELS fast)
gift_test(gift/core/pose_text_test.cc LABELS fast)
gift_test(gift/motion/pose_trajectory_test.cc LABELS fast)
gift_test(gift/motion/path_rebuild_test.cc LABELS fast)
gift_test(gift/motion/time_scaling_test.cc LABELS fast)
gift_test(gift/motion/blend_test.cc LABELS fast)
gift_test(gift/robot/move_to_test.cc LABELS fast)
gift_test(gift/robot/contact_offset_test.cc LABELS fast)
gift_test(gift/mesh/mesh_generators_test.cc LABELS fast)
gift_test(gift/mesh/mesh_io_test.cc LABELS fast)
gift_test(gift/mesh/mesh_validation_test.cc LABELS fast)
gift_test(gift/mesh/mesh_normalization_test.cc LABELS fast)
gift_test(gift/mesh/mesh_repair_test.cc LABELS fast)
gift_test(gift/mesh/mesh_repair_remesh_test.cc)
gift_test(gift/mesh/mesh_remesh_regression_test.cc LABELS fast)
gift_test(sim/apps/commands/mesh_command_test.cc LABELS fast LIBS nlohmann_json::nlohmann_json)
gift_test(sim/world/mjcf_model_test.cc LABELS fast LIBS sim)
gift_test(sim/backend/mujoco_robot_test.cc LABELS fast LIBS sim)
gift_test(sim/backend/force_limited_tracking_test.cc LABELS fast LIBS sim)
gift_test(sim/demo/teach_replay_test.cc LABELS fast LIBS sim)
gift_test(sim/backend/diff_ik_test.cc LABELS fast LIBS sim)
gift_test(sim/backend/mujoco_robot_depth_test.cc LIBS sim)
gift_test(sim/world/mjcf_compose_test.cc LABELS fast LIBS sim)
gift_test(sim/demo/teach_cli_test.cc LIBS sim nlohmann_json::nlohmann_json)
gift_test(sim/backend/sim_bench_cli_test.cc LIBS nlohmann_json::nlohmann_json)
gift_test(sim/apps/cli_test.cc LABELS fast)
# Models, scenes and the camera (sim/camera renders with OSMesa: not `fast`,
# Mesa's JIT is slow and leak-noisy under the sanitizers).
gift_test(gift/robot/urdf_kinematics_test.cc LABELS fast)
gift_test(models/fk_agreement_test.cc LABELS fast LIBS sim)
gift_test(models/scenes_test.cc LABELS fast LIBS sim)
gift_test(sim/camera/depth_noise_test.cc LABELS fast LIBS sim)
gift_test(sim/camera/point_cloud_test.cc LABELS fast LIBS sim)
gift_test(sim/camera/depth_camera_test.cc LIBS sim)
gift_test(sim/apps/commands/sim_render_command_test.cc LIBS sim)
gift_test(models/pg70_test.cc LABELS fast LIBS sim)
gift_test(gift/spectral/laplacian_test.cc LABELS fast)
gift_test(gift/spectral/eigenbasis_test.cc LABELS fast)
gift_test(gift/objects/object_catalog_test.cc LABELS fast)
gift_test(gift/objects/ground_truth_test.cc LABELS fast)
gift_test(gift/objects/object_files_test.cc LABELS fast LIBS sim)
gift_test(gift/objects/objects_command_test.cc LABELS fast)
gift_test(gift/fmap/map_pipeline_test.cc LABELS fast)
gift_test(gift/fmap/functional_map_test.cc LABELS fast)
gift_test(gift/spectral/descriptors_test.cc LABELS fast)
gift_test(gift/spectral/basis_io_test.cc LABELS fast)
gift_test(gift/fmap/fmap_cli_test.cc LABELS fast LIBS nlohmann_json::nlohmann_json)
gift_test(sim/scenario/table1_test.cc LIBS sim nlohmann_json::nlohmann_json)
gift_test(sim/scenario/scanned_object_test.cc LABELS fast LIBS sim)
gift_test(sim/viz/mesh_raster_test.cc LABELS fast LIBS sim)
gift_test(sim/viz/function_figure_test.cc LABELS fast LIBS sim)
# Skills and the pipeline (skillpipe).
gift_test(gift/skill/skill_file_test.cc LABELS fast LIBS nlohmann_json::nlohmann_json)
gift_test(gift/pipeline/goal_pose_test.cc LABELS fast)
gift_test(gift/pipeline/contact_task_test.cc LABELS fast)
gift_test(gift/pipeline/axial_symmetry_test.cc LABELS fast)
gift_test(gift/pipeline/aligned_map_test.cc LABELS fast)
gift_test(gift/pipeline/object_selection_test.cc LABELS fast)
gift_test(gift/pipeline/path_feasibility_test.cc LABELS fast)
gift_test(gift/pipeline/planner_grasps_test.cc LABELS fast)
gift_test(gift/pipeline/grasp_depth_test.cc LABELS fast)
gift_test(sim/pipeline/d4_smoke_test.cc LIBS sim nlohmann_json::nlohmann_json)
# Scenario layer (sim/scenario): spec, scene builder, judges; the demo tests
# teach each shipped demonstration and judge it (seconds of physics: not fast).
gift_test(sim/scenario/scenario_spec_test.cc LABELS fast LIBS sim)
gift_test(sim/scenario/d3_reach_test.cc LABELS fast LIBS sim)
gift_test(sim/scenario/skill_demo_test.cc LIBS sim)
gift_test(sim/scenario/scene_builder_test.cc LABELS fast LIBS sim)
gift_test(sim/scenario/object_rest_test.cc LABELS fast LIBS sim)
if(TARGET sim_scenario_object_rest_test)
  add_dependencies(sim_scenario_object_rest_test gift_objects)
endif()
gift_test(sim/scenario/runner_test.cc LABELS fast LIBS sim)
gift_test(sim/scenario/run_cli_test.cc LIBS sim)
# Runner artifacts (sim/scenario/trial_artifacts.h, sim/viz/execution_video.h):
# the stand-in world and the video round trips need no GL (fast; both clean under ASan + UBSan +
# LSan, the video one with FFmpeg/libx264, checked 2026-12-14); the D4 trial renders (OSMesa).
gift_test(sim/scenario/trial_artifacts_test.cc LABELS fast LIBS sim)
gift_test(sim/viz/execution_video_test.cc LABELS fast LIBS sim)
gift_test(sim/scenario/trial_artifacts_d4_test.cc LIBS sim nlohmann_json::nlohmann_json)
if(TARGET sim_scenario_trial_artifacts_d4_test)
  add_dependencies(sim_scenario_trial_artifacts_d4_test gift_objects)
endif()
foreach(t sim_scenario_skill_demo_test sim_scenario_scene_builder_test sim_scenario_run_cli_test)
  if(TARGET ${t})
    add_dependencies(${t} gift_objects)
  endif()
endforeach()
# Grasp planning (gift/grasp) and `gift grasp`.
gift_test(gift/grasp/grasp_planner_test.cc LABELS fast)
gift_test(gift/grasp/grasp_filters_test.cc LABELS fast)
gift_test(gift/grasp/reachability_test.cc LABELS fast)
gift_test(gift/grasp/oriented_cloud_test.cc LABELS fast)
gift_test(sim/apps/grasp_command_test.cc LABELS fast LIBS nlohmann_json::nlohmann_json)
gift_test(gift/align/rigid_alignment_test.cc LABELS fast)
# Remote backend (gift/remote, sim/remote): protocol and keys are pure; the server
# tests run a RobotServer thread on 127.0.0.1 (MuJoCo, no OSMesa); the serve
# CLI tests spawn `gift sim serve` processes (not fast).
gift_test(gift/remote/protocol_test.cc LABELS fast)
gift_test(gift/remote/curve_keys_test.cc LABELS fast)
gift_test(sim/remote/robot_server_test.cc LABELS fast LIBS sim)
gift_test(sim/remote/serve_cli_test.cc LIBS sim nlohmann_json::nlohmann_json)
# Sim extension (sim.trial, hold, verdict, placed) and remote trials through --backend.
gift_test(sim/remote/sim_extension_test.cc LABELS fast LIBS sim)
gift_test(sim/remote/backend_trial_test.cc LIBS sim nlohmann_json::nlohmann_json)
gift_test(sim/remote/backend_perceive_test.cc LIBS sim nlohmann_json::nlohmann_json)
# Teach mode (teach, teach_samples, sim.teach): `gift demo record --backend`.
gift_test(sim/remote/teach_protocol_test.cc LABELS fast)
gift_test(sim/remote/backend_demo_test.cc LIBS sim nlohmann_json::nlohmann_json)
foreach(t sim_remote_sim_extension_test sim_remote_backend_trial_test sim_remote_backend_perceive_test
          sim_remote_backend_demo_test)
  if(TARGET ${t})
    add_dependencies(${t} gift_objects)
  endif()
endforeach()
# Perception (branch percep): synthetic ray-cast views are fast; MuJoCo/OSMesa scans are not.
gift_test(gift/perception/dbscan_test.cc LABELS fast)
gift_test(gift/perception/surface_sampling_test.cc LABELS fast)
gift_test(gift/perception/process_views_test.cc LABELS fast)
gift_test(gift/perception/cluster_mesher_test.cc LABELS fast)
gift_test(gift/perception/mirror_completion_test.cc LABELS fast)
gift_test(sim/perception/oracle_scan_test.cc LABELS fast LIBS sim)
gift_test(sim/perception/scan_scene_test.cc LIBS sim)
gift_test(sim/perception/perceive_command_test.cc LIBS sim nlohmann_json::nlohmann_json)
