cmake_minimum_required(VERSION 3.18)  # CheckLinkerFlag
project(gift_bench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GIFT_BUILD_TESTS "Build the GoogleTest suite (run with ctest)" ON)
option(GIFT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Executables land in <build>/bin (the `gift` command is <build>/bin/gift).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# UndefinedBehaviorSanitizer checks left out of a GIFT_SANITIZE build (a
# comma-separated -fno-sanitize= list; empty = all of -fsanitize=undefined).
# scripts/test.sh leaves out the six whose instrumentation costs most to compile
# (see there).
set(GIFT_UBSAN_EXCLUDE "" CACHE STRING "UBSan checks not instrumented (e.g. vptr,alignment)")
if(GIFT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  if(GIFT_UBSAN_EXCLUDE)
    add_compile_options(-fno-sanitize=${GIFT_UBSAN_EXCLUDE})
  endif()
  # Eigen's allocator as in the (uninstrumented) PCL libraries: under
  # __SANITIZE_ADDRESS__ Eigen switches to its own offset-aligned malloc, and
  # an out-of-line copy of Eigen::internal::aligned_malloc in a test program
  # interposed PCL's: libpcl_features allocated a VectorXf with it and
  # libpcl_sample_consensus freed it with std::free (ASan bad-free in
  # fit_plane_ransac, process_views_test, 2026-12-15). glibc's and ASan's
  # malloc align to 16 bytes, all that Eigen's SSE code needs here (PCL's own
  # Eigen code relies on it under ASan in every test).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# The linker. Links dominate a 2-core build of the ~130 test programs: GNU ld
# takes 8.9 s for sim_scenario_runner_test, gold 1.7 s, lld 1.0 s (measured
# 2026-12-14). auto = lld (scripts/packages.txt installs it), else gold, else
# the compiler's default.
set(GIFT_LINKER "auto" CACHE STRING "Linker: auto, lld, gold or default")
set_property(CACHE GIFT_LINKER PROPERTY STRINGS auto lld gold default)
include(CheckLinkerFlag)
set(gift_linker_candidates)
if(GIFT_LINKER STREQUAL "auto")
  set(gift_linker_candidates lld gold)
elseif(NOT GIFT_LINKER STREQUAL "default")
  set(gift_linker_candidates ${GIFT_LINKER})
endif()
foreach(linker IN LISTS gift_linker_candidates)
  check_linker_flag(CXX "-fuse-ld=${linker}" GIFT_HAS_LD_${linker})
  if(GIFT_HAS_LD_${linker})
    add_link_options("-fuse-ld=${linker}")
    message(STATUS "Linker: ${linker}")
    break()
  elseif(NOT GIFT_LINKER STREQUAL "auto")
    message(FATAL_ERROR "GIFT_LINKER=${GIFT_LINKER}: the compiler cannot link with -fuse-ld=${linker}")
  endif()
endforeach()

# Project-wide paths the programs may need at run time (models, scenes).
set(GIFT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(mujoco REQUIRED)
find_package(assimp REQUIRED)  # mesh import (gift/mesh/mesh_io_assimp.cc only)
find_package(CGAL REQUIRED)    # mesh repair/remeshing (gift/mesh/mesh_repair.cc only)

add_subdirectory(gift)
add_subdirectory(sim)

if(GIFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
