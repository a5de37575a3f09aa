// Goal poses of an imitation: the corrected end-effector formula and its
// invariances, Kabsch + ICP alignment, the touch goal, the two-finger grasp.
#include "gift/pipeline/goal_pose.h"

#include <random>

#include <gtest/gtest.h>

#include "gift/mesh/mesh_generators.h"
#include "tests/support/errors.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

// Translation components N(0, spread^2) (m).
DualQuaternion random_pose(std::mt19937_64& rng, double spread = 0.5) { return testing::random_pose(rng, spread); }

Eigen::Matrix3Xd moved(const DualQuaternion& X, const Eigen::Matrix3Xd& P) {
  return (X.rotation().toRotationMatrix() * P).colwise() + X.translation();
}

TEST(EndEffectorGoal, IsTheObjectEndPoseTimesTheGraspInTheObjectFrame) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const DualQuaternion E = random_pose(rng), I = random_pose(rng), G = random_pose(rng), h = random_pose(rng);
    const DualQuaternion goal = end_effector_goal(E, I, G);
    // The grasp in the object frame is kept: E* goal = I* G.
    EXPECT_TRUE(same_pose(E.conjugate() * goal, I.conjugate() * G, 1e-12));
    // A rigid motion of the whole scene (start, grasp and end) moves the goal by the same motion.
    EXPECT_TRUE(same_pose(end_effector_goal(h * E, h * I, h * G), h * goal, 1e-12));
    // Moving only the object (and its grasp) before the task leaves the goal where the task is.
    EXPECT_TRUE(same_pose(end_effector_goal(E, h * I, h * G), goal, 1e-12));
    // At the start pose (E = I) the goal is the grasp itself.
    EXPECT_TRUE(same_pose(end_effector_goal(I, I, G), G, 1e-12));
  }
}

TEST(Kabsch, RecoversARigidMotionAndRejectsBadInput) {
  std::mt19937_64 rng(3);
  const Eigen::Matrix3Xd P = Eigen::Matrix3Xd::Random(3, 40) * 0.1;
  for (int trial = 0; trial < 20; ++trial) {
    const DualQuaternion T = random_pose(rng);
    EXPECT_TRUE(same_pose(kabsch(P, moved(T, P)), T, 1e-9));
  }
  EXPECT_NE(testing::input_error_message([&] { kabsch(P.leftCols(2), P.leftCols(2)); }).find("at least 3"),
            std::string::npos);
  EXPECT_NE(testing::input_error_message([&] { kabsch(P.leftCols(5), P.leftCols(4)); }).find("differ"),
            std::string::npos);
}

TEST(AlignRegions, IcpRefinesAPerturbedCorrespondenceAndIsEquivariant) {
  // A box's bottom face and one side: enough structure for a unique fit.
  TriangleMesh box = make_box(0.08, 0.05, 0.03, 8);
  Eigen::Matrix3Xd P = box.V.transpose();
  std::mt19937_64 rng(11);
  const DualQuaternion T = random_pose(rng, 0.2);
  const Eigen::Matrix3Xd Q = moved(T, P);
  // Correspondences with a wrong tenth (a point map is never perfect).
  Eigen::Matrix3Xd Qp = Q;
  for (int i = 0; i < Qp.cols(); i += 10) Qp.col(i) = Q.col((i + 7) % Q.cols());
  const IcpResult r = align_regions(P, Qp, P, Q);
  EXPECT_LT(translation_distance(r.T, T), 1e-6);
  EXPECT_LT(rotation_angle_between(r.T, T), 1e-6);
  // Moving the source by h: the alignment absorbs it, T' = T h*.
  const DualQuaternion h = random_pose(rng, 0.05);
  const Eigen::Matrix3Xd Ph = moved(h, P);
  const IcpResult rh = align_regions(Ph, Qp, Ph, Q);
  EXPECT_TRUE(same_pose(rh.T, T * h.conjugate(), 1e-6));
  // Moving the target by g: T' = g T.
  const DualQuaternion g = random_pose(rng, 0.3);
  const IcpResult rg = align_regions(P, moved(g, Qp), P, moved(g, Q));
  EXPECT_TRUE(same_pose(rg.T, g * T, 1e-6));
}

TEST(TouchGoal, KeepsTheDemoOffsetFromTheRegion) {
  WeightedRegion demo, now;
  demo.centroid_W = Eigen::Vector3d(0.5, 0.0, 0.1);
  demo.normal_W = Eigen::Vector3d::UnitZ();
  const DualQuaternion X_demo =
      DualQuaternion::from_position_quaternion(Eigen::Vector3d(0.5, 0.0, 0.115), Eigen::Quaterniond(0, 1, 0, 0));
  // Same normal, moved centroid: the goal moves by the same translation, same rotation.
  now.centroid_W = Eigen::Vector3d(0.6, -0.1, 0.12);
  now.normal_W = Eigen::Vector3d::UnitZ();
  const DualQuaternion goal = touch_goal(demo, now, X_demo);
  EXPECT_TRUE((goal.translation() - Eigen::Vector3d(0.6, -0.1, 0.135)).norm() < 1e-12);
  EXPECT_LT(rotation_angle_between(goal, X_demo), 1e-12);
  // A tilted surface: the approach turns with the normal; the press depth along it is kept.
  now.normal_W = Eigen::Vector3d(0.3, 0, 1).normalized();
  const DualQuaternion tilted = touch_goal(demo, now, X_demo);
  const Eigen::Vector3d z_G = tilted.transform_vector(Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(z_G.dot(now.normal_W), -1.0, 1e-12);
  EXPECT_NEAR((tilted.translation() - now.centroid_W).dot(now.normal_W), 0.015, 1e-12);
}

TEST(WeightedRegion, CentroidAndNormalOfTheTopFace) {
  const TriangleMesh box = make_box(0.1, 0.1, 0.1, 4);
  Eigen::VectorXd f = (box.V.col(2).array() > 0.049).cast<double>();
  const WeightedRegion r = weighted_region(box, f, 0.5);
  EXPECT_EQ(r.vertices, 25);
  EXPECT_NEAR(r.centroid_W.z(), 0.05, 1e-12);
  EXPECT_NEAR(r.normal_W.z(), 1.0, 1e-3);  // edge vertices average with the sides
  EXPECT_EQ(weighted_region(box, f * 0.0, 0.5).vertices, 0);
  EXPECT_FALSE(testing::input_error_message([&] { weighted_region(box, f.head(3), 0.5); }).empty());
}

TEST(GraspFromFingerRegions, IsEquivariantAndPrefersTheDemoJawOrder) {
  std::mt19937_64 rng(5);
  const Eigen::Vector3d dl(0.5, -0.03, 0.05), dr(0.5, 0.03, 0.05), approach(0, 0, -1);
  const DualQuaternion X_demo =
      DualQuaternion::from_position_quaternion(Eigen::Vector3d(0.5, 0, 0.06), Eigen::Quaterniond(0, 1, 0, 0));
  const DualQuaternion G = grasp_from_finger_regions(dl, dr, X_demo, dl, dr, approach);
  EXPECT_TRUE(same_pose(G, X_demo, 1e-12));  // the demo itself is reproduced
  // Swapped regions give the same grasp (the jaw order nearer the demo wins).
  EXPECT_TRUE(same_pose(grasp_from_finger_regions(dr, dl, X_demo, dl, dr, approach), G, 1e-12));
  for (int trial = 0; trial < 20; ++trial) {
    const DualQuaternion h = random_pose(rng);
    const auto p = [&](const Eigen::Vector3d& x) { return h.transform_point(x); };
    const DualQuaternion Gh = grasp_from_finger_regions(p(dl), p(dr), h * X_demo, p(dl), p(dr), h.transform_vector(approach));
    EXPECT_TRUE(same_pose(Gh, h * G, 1e-9));
  }
  EXPECT_NE(testing::input_error_message([&] { grasp_from_finger_regions(dl, dl, X_demo, dl, dr, approach); })
                .find("coincide"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
