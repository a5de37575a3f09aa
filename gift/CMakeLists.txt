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
  robot/status.cc
  robot/move_to.cc
  robot/urdf_kinematics.cc
)
target_include_directories(gift PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gift PUBLIC Eigen3::Eigen)
# urdfdom (Debian's CMake config): URDF parsing for gift/robot/urdf_kinematics.
find_package(urdfdom REQUIRED)
target_include_directories(gift PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(gift PRIVATE ${urdfdom_LIBRARIES})
