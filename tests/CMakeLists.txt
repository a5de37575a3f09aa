find_package(GTest REQUIRED)
include(GoogleTest)

# gift_test(<source> [LABELS l...] [LIBS lib...]): one test program per source
# file, named after it (tests/gift/core/screw_test.cc -> gift_core_screw_test).
# Label `fast` marks tests cheap enough to run under the sanitizers in CI.
function(gift_test source)
  cmake_parse_arguments(T "" "" "LABELS;LIBS" ${ARGN})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  string(REGEX REPLACE "\\.cc$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gift_test_support ${T_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Where the tests find the sources (models, scenes) and the `gift` program.
  target_compile_definitions(${name} PRIVATE
    GIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GIFT_BIN="$<TARGET_FILE:gift_cli>")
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
gift_test(gift/mesh/mesh_generators_test.cc LABELS fast)
gift_test(gift/mesh/mesh_io_test.cc LABELS fast)
gift_test(gift/mesh/mesh_validation_test.cc LABELS fast)
gift_test(gift/mesh/mesh_normalization_test.cc LABELS fast)
gift_test(gift/mesh/mesh_repair_test.cc LABELS fast)
gift_test(gift/mesh/mesh_repair_remesh_test.cc)
gift_test(sim/apps/commands/mesh_command_test.cc LABELS fast LIBS nlohmann_json::nlohmann_json)
add_dependencies(sim_apps_commands_mesh_command_test gift_cli)
gift_test(sim/world/mjcf_model_test.cc LABELS fast LIBS sim)
gift_test(sim/apps/cli_test.cc LABELS fast)
add_dependencies(sim_apps_cli_test gift_cli)
gift_test(gift/spectral/laplacian_test.cc LABELS fast)
gift_test(gift/spectral/eigenbasis_test.cc LABELS fast)
