// Kabsch and ICP recover known rigid motions; residuals are reported.
#include "gift/align/rigid_alignment.h"

#include <random>

#include <gtest/gtest.h>

#include "gift/grasp/oriented_cloud.h"
#include "gift/mesh/mesh_generators.h"
#include "tests/support/errors.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

Eigen::Matrix3Xd moved(const Eigen::Matrix3Xd& p, const DualQuaternion& X) {
  Eigen::Matrix3Xd out(3, p.cols());
  for (int i = 0; i < p.cols(); ++i) out.col(i) = X.transform_point(p.col(i));
  return out;
}

TEST(Kabsch, RecoversRandomMotionsExactly) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd a(3, 30);
    for (int i = 0; i < 30; ++i) a.col(i) = 0.1 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    const DualQuaternion X = testing::random_pose(rng, 0.5);
    const RigidFit f = kabsch(a, moved(a, X));
    EXPECT_TRUE(testing::PoseNear(f.X_BA, X, 1e-9));
    EXPECT_LT(f.rms_m, 1e-12);
    EXPECT_LT(f.residuals_m.maxCoeff(), 1e-12);
  }
}

TEST(Kabsch, ZeroWeightsIgnoreOutliersAndResidualsShowThem) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd a(3, 40);
  for (int i = 0; i < 40; ++i) a.col(i) = 0.1 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  const DualQuaternion X = testing::random_pose(rng, 0.3);
  Eigen::Matrix3Xd b = moved(a, X);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(40);
  for (int i = 0; i < 5; ++i) {
    b.col(i) += Eigen::Vector3d(0.2, -0.1, 0.05);  // wrong correspondences
    w[i] = 0.0;
  }
  const RigidFit f = kabsch(a, b, w);
  EXPECT_TRUE(testing::PoseNear(f.X_BA, X, 1e-9));
  EXPECT_LT(f.rms_m, 1e-12);
  EXPECT_NEAR(f.residuals_m[0], Eigen::Vector3d(0.2, -0.1, 0.05).norm(), 1e-9);
  // Unweighted, the outliers pull the fit off.
  EXPECT_GT(kabsch(a, b).rms_m, 1e-3);
}

TEST(Kabsch, BadInputIsNamed) {
  using testing::input_error_message;
  const Eigen::Matrix3Xd a = Eigen::Matrix3Xd::Random(3, 5);
  EXPECT_NE(input_error_message([&] { kabsch(a, a.leftCols(4)); }).find("b: has 4 points"), std::string::npos);
  EXPECT_NE(input_error_message([&] { kabsch(a.leftCols(2), a.leftCols(2)); }).find("a: has 2 points"), std::string::npos);
  Eigen::Matrix3Xd line(3, 4);
  line << 0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0;
  EXPECT_NE(input_error_message([&] { kabsch(line, line); }).find("collinear"), std::string::npos);
  EXPECT_NE(input_error_message([&] { kabsch(a, a, -Eigen::VectorXd::Ones(5)); }).find("weights"), std::string::npos);
}

TEST(Icp, RefinesAPerturbedGuessToTheTruth) {
  // An asymmetric object: a box with unequal sides, sampled twice (different
  // points: no exact correspondences).
  const TriangleMesh box = make_box(0.08, 0.05, 0.03, 4);
  const OrientedCloud target = sample_oriented_cloud(box, 3000, 1);
  const OrientedCloud source_O = sample_oriented_cloud(box, 1000, 2);
  std::mt19937_64 rng(3);
  for (bool plane : {true, false}) {
    const DualQuaternion X_TS = testing::random_pose(rng, 0.2);
    // Source expressed in S: p_S = X_TS^-1 p_T.
    const Eigen::Matrix3Xd source_S = moved(source_O.points, X_TS.conjugate());
    const Eigen::Matrix3Xd target_T = target.points;
    // Initial guess off by 8 degrees and 8 mm.
    const DualQuaternion err = testing::random_pose_with_angle(rng, 8.0 * M_PI / 180.0, 0.0);
    const DualQuaternion X0 = DualQuaternion::from_translation({0.008, 0.0, 0.0}) * X_TS * err;
    IcpOptions o;
    o.point_to_plane = plane;
    o.max_correspondence_m = 0.03;
    o.max_iterations = plane ? 60 : 200;
    const IcpResult r = icp(source_S, target_T, plane ? target.normals : Eigen::Matrix3Xd(), X0, o);
    EXPECT_LT(translation_distance(r.X_TS, X_TS), 1.5e-3) << (plane ? "plane" : "point");
    EXPECT_LT(rotation_angle_between(r.X_TS, X_TS), 0.02) << (plane ? "plane" : "point");
    EXPECT_GT(r.inlier_fraction, 0.99);
    EXPECT_LT(r.rms_m, 0.002);  // sampling spacing, not misalignment
    ASSERT_EQ(r.residuals_m.size(), 1000);
  }
}

}  // namespace
}  // namespace gift
