cmake_minimum_required(VERSION 3.16)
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

if(GIFT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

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
