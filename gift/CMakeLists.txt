# The method: no MuJoCo, no renderer. One library target, `gift`.
add_library(gift STATIC
  core/error.cc
  core/dual_quaternion.cc
  core/screw.cc
  core/pose_text.cc
  core/text_lines.cc
  core/convex_hull_2d.cc
  motion/pose_trajectory.cc
  motion/path_rebuild.cc
  motion/time_scaling.cc
  motion/blend.cc
  objects/object_category.cc
  objects/generated_object.cc
  objects/revolution_mesher.cc
  objects/box_mesher.cc
  objects/object_catalog.cc
  objects/ground_truth.cc
  objects/demo_regions.cc
  objects/object_files.cc
  spectral/laplacian.cc
  spectral/eigenbasis.cc
  spectral/descriptors.cc
  spectral/basis_io.cc
  fmap/point_map.cc
  fmap/functional_map.cc
  fmap/zoomout.cc
  fmap/transfer.cc
  fmap/selection_score.cc
  fmap/map_pipeline.cc
  fmap/map_evaluation.cc
  mesh/mesh_generators.cc
  mesh/mesh_topology.cc
  mesh/mesh_geometry.cc
  mesh/colormap.cc
  mesh/mesh_io.cc
  mesh/mesh_io_assimp.cc
  mesh/mesh_validation.cc
  mesh/mesh_normalization.cc
  mesh/mesh_repair.cc
  robot/status.cc
  robot/move_to.cc
  robot/urdf_kinematics.cc
  robot/contact_offset.cc
  skill/skill.cc
  skill/skill_file.cc
  skill/skill_builder.cc
  pipeline/goal_pose.cc
  pipeline/contact_task.cc
  pipeline/aligned_map.cc
  pipeline/profile_warp.cc
  pipeline/axial_symmetry.cc
  pipeline/grown_transfer.cc
  pipeline/imitation.cc
  pipeline/planner_grasps.cc
  pipeline/path_feasibility.cc
  pipeline/grasp_depth.cc
  pipeline/jaw_alignment.cc
  grasp/point_index.cc
  grasp/gripper_model.cc
  grasp/oriented_cloud.cc
  grasp/grasp_planner.cc
  grasp/grasp_filters.cc
  grasp/reachability.cc
  align/rigid_alignment.cc
  remote/protocol.cc
  remote/curve_keys.cc
  remote/remote_robot.cc
  perception/point_tree.cc
  perception/surface_sampling.cc
  perception/object_frame.cc
  perception/view_fusion.cc
  perception/dbscan.cc
  perception/cloud_steps.cc
  perception/poisson_mesher.cc
  perception/cluster_mesher.cc
  perception/far_side_check.cc
  perception/mirror_completion.cc
  perception/revolution_completion.cc
  perception/scene_scan.cc
)
target_include_directories(gift PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gift PUBLIC Eigen3::Eigen)
target_link_libraries(gift PRIVATE nlohmann_json::nlohmann_json)  # skill files (gift/skill)
target_link_libraries(gift PRIVATE assimp::assimp CGAL::CGAL)  # mesh I/O, repair
# The sanitizer build's longest TU is mesh/mesh_repair.cc: CGAL's templates (repair, remeshing,
# self-intersections). GIFT_SANITIZE_CGAL=OFF (scripts/test.sh) compiles that one file without
# instrumentation and without debug info: 72 CPU-s against 265 (-O1, same load, 2026-12-14). The
# ASan runtime still checks every allocation it makes and frees, and every access the other TUs make to
# meshes it returns; what is lost is the checking of accesses inside CGAL's code and our conversions in
# that file (inline functions it shares with other TUs may also be linked from its uninstrumented copy).
# __SANITIZE_ADDRESS__ stays defined there so that the headers make the same choices as in the other
# TUs: Eigen allocates with its own aligned malloc under ASan and with plain malloc without, and a
# matrix allocated in one TU and freed in another was a heap-buffer-overflow in mesh_repair_test.
option(GIFT_SANITIZE_CGAL "Under GIFT_SANITIZE, instrument mesh/mesh_repair.cc (CGAL) too" ON)
if(GIFT_SANITIZE AND NOT GIFT_SANITIZE_CGAL)
  set_property(SOURCE mesh/mesh_repair.cc APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=all -g0)
  set_property(SOURCE mesh/mesh_repair.cc APPEND PROPERTY COMPILE_DEFINITIONS __SANITIZE_ADDRESS__=1)
endif()

# Spectral / functional maps: Spectra (header-only), SuiteSparse CHOLMOD (no
# CMake config in Debian 12: found by hand), nanoflann (header-only).
find_path(GIFT_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(GIFT_CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(GIFT_SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_path(GIFT_SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h REQUIRED)
find_path(GIFT_NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_include_directories(gift PRIVATE ${GIFT_CHOLMOD_INCLUDE_DIR} ${GIFT_SPECTRA_INCLUDE_DIR}
                                        ${GIFT_NANOFLANN_INCLUDE_DIR})
target_link_libraries(gift PRIVATE ${GIFT_CHOLMOD_LIBRARY} ${GIFT_SUITESPARSECONFIG_LIBRARY})
find_package(Threads REQUIRED)
target_link_libraries(gift PUBLIC Threads::Threads)
# urdfdom (Debian's CMake config): URDF parsing for gift/robot/urdf_kinematics.
find_package(urdfdom REQUIRED)
target_include_directories(gift PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(gift PRIVATE ${urdfdom_LIBRARIES})

# Remote robot backend (gift/remote): ZeroMQ (libzmq with CURVE) from pkg-config;
# nlohmann-json for the message headers (protocol.h, public).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GIFT_ZMQ REQUIRED IMPORTED_TARGET libzmq>=4.3)
target_link_libraries(gift PUBLIC PkgConfig::GIFT_ZMQ nlohmann_json::nlohmann_json)


# PCL (perception/cloud_steps.cc, perception/poisson_mesher.cc only): filters,
# RANSAC plane, normals, screened Poisson.
# Only those two files see PCL's include directories, and only the PCL libraries
# themselves are linked: PCL_LIBRARIES would bring VTK and its OpenGL/Qt, which
# must not meet the OSMesa renderer in one process.
find_package(PCL 1.10 REQUIRED COMPONENTS common search kdtree filters features sample_consensus
                                          segmentation surface)
# (Boost, FLANN, Eigen headers are in the default paths; an explicit /usr/include breaks #include_next.)
set(GIFT_PCL_INCLUDE_DIRS ${PCL_INCLUDE_DIRS})
list(FILTER GIFT_PCL_INCLUDE_DIRS INCLUDE REGEX "pcl")
set_source_files_properties(perception/cloud_steps.cc perception/poisson_mesher.cc PROPERTIES
                            INCLUDE_DIRECTORIES "${GIFT_PCL_INCLUDE_DIRS}")
find_library(GIFT_FLANN_LIBRARY flann_cpp)
foreach(lib common search kdtree octree filters features sample_consensus segmentation surface)
  find_library(GIFT_PCL_${lib}_LIBRARY pcl_${lib} REQUIRED)
  target_link_libraries(gift PRIVATE ${GIFT_PCL_${lib}_LIBRARY})
endforeach()
if(GIFT_FLANN_LIBRARY)
  target_link_libraries(gift PRIVATE ${GIFT_FLANN_LIBRARY})
endif()
