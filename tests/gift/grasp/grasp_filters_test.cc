// Filters over grasps: approach cone, scene collision, table plane, order kept.
#include "gift/grasp/grasp_filters.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gift/grasp/gripper_model.h"
#include "tests/support/errors.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

GraspCandidate grasp_at(const DualQuaternion& X, double score) {
  GraspCandidate g;
  g.X_WG = X;
  g.score = score;
  g.opening_m = 0.03;
  g.contact_a_W = X.transform_point(Eigen::Vector3d(0, 0.015, 0));
  g.contact_b_W = X.transform_point(Eigen::Vector3d(0, -0.015, 0));
  return g;
}

TEST(GraspFilters, ApproachKeepsExactlyTheConeInOrder) {
  std::mt19937_64 rng(3);
  std::vector<GraspCandidate> grasps;
  for (int i = 0; i < 300; ++i) grasps.push_back(grasp_at(testing::random_pose(rng, 0.1), 1.0 - i * 1e-3));
  const Eigen::Vector3d ref(0.2, -0.1, -1.0);
  const double theta = 0.6;
  const std::vector<GraspCandidate> kept = filter_by_approach(grasps, 3.0 * ref, theta);
  size_t expected = 0;
  for (const GraspCandidate& g : grasps) {
    const double angle = std::acos(std::clamp(
        g.X_WG.transform_vector(Eigen::Vector3d::UnitZ()).dot(ref.normalized()), -1.0, 1.0));
    expected += angle <= theta;
  }
  EXPECT_EQ(kept.size(), expected);
  EXPECT_GT(kept.size(), 0u);
  for (size_t k = 1; k < kept.size(); ++k) EXPECT_LT(kept[k].score, kept[k - 1].score);
  for (const GraspCandidate& g : kept)
    EXPECT_LE(std::acos(g.X_WG.transform_vector(Eigen::Vector3d::UnitZ()).dot(ref.normalized())), theta + 1e-9);
  EXPECT_NE(testing::input_error_message([&] { filter_by_approach(grasps, Eigen::Vector3d::Zero(), 0.1); })
                .find("approach_W"),
            std::string::npos);
}

TEST(GraspFilters, SceneCollisionDropsGraspsWithPointsInTheGripper) {
  std::mt19937_64 rng(5);
  const SceneCollisionOptions o;
  for (int trial = 0; trial < 20; ++trial) {
    const DualQuaternion X = testing::random_pose(rng, 0.3);
    const std::vector<GraspCandidate> one{grasp_at(X, 1.0)};
    // In the palm, in a finger (fully open: pad faces at +-0.035), between the pads.
    for (const Eigen::Vector3d& p_G : {Eigen::Vector3d(0, 0, -0.12), Eigen::Vector3d(0, 0.04, 0.0),
                                       Eigen::Vector3d(0, -0.045, -0.03), Eigen::Vector3d(0.005, 0.0, 0.01)}) {
      Eigen::Matrix3Xd scene(3, 1);
      scene.col(0) = X.transform_point(p_G);
      EXPECT_TRUE(filter_by_scene_collision(one, scene, o).empty()) << p_G.transpose();
      EXPECT_TRUE(gripper_contains(X, scene.col(0), o));
    }
    // Beyond the finger tips, outside the fingers, beside the palm.
    for (const Eigen::Vector3d& p_G : {Eigen::Vector3d(0, 0, 0.03), Eigen::Vector3d(0, 0.06, 0.0),
                                       Eigen::Vector3d(0.1, 0, -0.12), Eigen::Vector3d(0.02, 0.0, 0.0)}) {
      Eigen::Matrix3Xd scene(3, 1);
      scene.col(0) = X.transform_point(p_G);
      EXPECT_EQ(filter_by_scene_collision(one, scene, o).size(), 1u) << p_G.transpose();
    }
  }
  // Between the pads is free when the closing volume does not count (the grasped object).
  SceneCollisionOptions own = o;
  own.closing_volume_collides = false;
  Eigen::Matrix3Xd scene(3, 1);
  scene.col(0) = Eigen::Vector3d(0.005, 0.0, 0.01);
  EXPECT_EQ(filter_by_scene_collision({grasp_at(DualQuaternion(), 1.0)}, scene, own).size(), 1u);
}

TEST(GraspFilters, PlaneDropsGraspsReachingBelowTheTable) {
  // Top-down grasp 0.03 m above the table: fingertips at z = 0.01: kept.
  const Eigen::Quaterniond down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));  // z_G = -z_W
  const GraspCandidate high = grasp_at(DualQuaternion::from_position_quaternion({0.5, 0, 0.03}, down), 0.9);
  // The same at 0.01 m: tips 1 cm below the table.
  const GraspCandidate low = grasp_at(DualQuaternion::from_position_quaternion({0.5, 0, 0.01}, down), 0.8);
  // Side grasp at 0.025 m with the palm beside the object: palm bottom at 0.025 - 0.05 < 0.
  const Eigen::Quaterniond side(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));  // z_G = +x_W
  const GraspCandidate side_low = grasp_at(DualQuaternion::from_position_quaternion({0.5, 0, 0.025}, side), 0.7);
  const std::vector<GraspCandidate> kept =
      filter_by_plane({high, low, side_low}, Eigen::Vector4d(0, 0, 1, 0), SceneCollisionOptions{});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].score, 0.9);
}

TEST(GripperModel, BoxesMatchThePg70Facts) {
  const GripperModel g;
  const std::vector<GripperBox> boxes = gripper_boxes(g, 0.07, 0.0);
  ASSERT_EQ(boxes.size(), 4u);
  // Palm: flange (z_G = -0.17) to the palm face (-0.08).
  EXPECT_NEAR(boxes[0].min_G.z(), -0.17, 1e-12);
  EXPECT_NEAR(boxes[0].max_G.z(), -0.08, 1e-12);
  // Fingers reach 0.10 m beyond the palm face, pads' inner faces at +-0.035.
  EXPECT_NEAR(boxes[2].min_G.z(), -0.08, 1e-12);
  EXPECT_NEAR(boxes[2].max_G.z(), 0.02, 1e-12);
  EXPECT_NEAR(boxes[2].min_G.y(), 0.035, 1e-12);
  EXPECT_NEAR(boxes[3].max_G.y(), -0.035, 1e-12);
  EXPECT_NEAR(boxes[2].max_G.x() - boxes[2].min_G.x(), 0.03, 1e-12);
  const GripperBox cv = closing_volume(g, 0.05);
  EXPECT_TRUE(cv.contains(Eigen::Vector3d(0.0, 0.024, 0.019)));
  EXPECT_FALSE(cv.contains(Eigen::Vector3d(0.0, 0.026, 0.0)));
  EXPECT_GT(gripper_bounding_radius(g, 0.07, 0.02), 0.15);
}

}  // namespace
}  // namespace gift
