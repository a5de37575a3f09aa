find_package(GTest REQUIRED)
include(GoogleTest)

# gift_test(<source> [LABELS l...] [LIBS lib...]): one test program per source
# file, named after it (tests/gift/core/screw_test.cc -> gift_core_screw_test).
# Label `fast` marks tests cheap enough to run under the sanitizers in CI;
# GIFT_ONLY_FAST_TESTS=ON (the sanitizer build of scripts/test.sh) builds only those.
option(GIFT_ONLY_FAST_TESTS "Build only the tests labelled fast" OFF)
function(gift_test source)
  cmake_parse_arguments(T "" "" "LABELS;LIBS" ${ARGN})
  if(GIFT_ONLY_FAST_TESTS AND NOT "fast" IN_LIST T_LABELS)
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
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_library(gift_test_support INTERFACE)
target_include_directories(gift_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(gift_test_support INTERFACE gift)

gift_test(gift/core/dual_quaternion_test.cc LABELS fast)
gift_test(gift/core/screw_test.cc LABELS fast)
gift_test(gift/core/pose_text_test.cc LABELS fast)
gift_test(gift/motion/pose_trajectory_test.cc LABELS fast)
gift_test(gift/motion/path_rebuild_test.cc LABELS fast)
gift_test(gift/motion/time_scaling_test.cc LABELS fast)
gift_test(gift/motion/blend_test.cc LABELS fast)
gift_test(gift/robot/move_to_test.cc LABELS fast)
gift_test(sim/world/mjcf_model_test.cc LABELS fast LIBS sim)
gift_test(sim/backend/mujoco_robot_test.cc LABELS fast LIBS sim)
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
