# The method: no MuJoCo, no renderer. One library target, `gift`.
add_library(gift STATIC
  core/error.cc
  core/dual_quaternion.cc
  core/screw.cc
  core/pose_text.cc
  motion/pose_trajectory.cc
  motion/path_rebuild.cc
  motion/time_scaling.cc
  motion/blend.cc
  mesh/mesh_generators.cc
  mesh/mesh_topology.cc
  mesh/mesh_geometry.cc
  mesh/colormap.cc
  mesh/mesh_io.cc
  mesh/mesh_io_assimp.cc
  mesh/mesh_validation.cc
)
target_include_directories(gift PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gift PUBLIC Eigen3::Eigen)
target_link_libraries(gift PRIVATE assimp::assimp CGAL::CGAL)  # mesh I/O, repair
