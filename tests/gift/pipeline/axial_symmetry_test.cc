// Turn symmetry of a cloud about an axis, and functions turned about it:
// a cylinder is symmetric under every turn, a 2:1 box only under a half
// turn; a function turned by +90 deg about z takes at p the value it had at
// R(-90 deg) p (so x becomes y); the axis may sit anywhere.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/pipeline/axial_symmetry.h"
#include "tests/support/poses.h"

namespace {

// Points on a cylinder of radius r and height h about (c, z), ~2 mm apart.
Eigen::Matrix3Xd cylinder(double r, double h, const Eigen::Vector3d& c) {
  const int na = int(2 * M_PI * r / 0.002), nz = int(h / 0.002);
  Eigen::Matrix3Xd P(3, na * nz);
  for (int i = 0; i < na; ++i)
    for (int k = 0; k < nz; ++k)
      P.col(i * nz + k) = c + Eigen::Vector3d(r * std::cos(2 * M_PI * i / na), r * std::sin(2 * M_PI * i / na), 0.002 * k);
  return P;
}

// The four side faces of a box 2a x 2b x h about (c, z), ~2 mm apart.
Eigen::Matrix3Xd box_sides(double a, double b, double h, const Eigen::Vector3d& c) {
  std::vector<Eigen::Vector3d> pts;
  for (double z = 0; z <= h; z += 0.002) {
    for (double x = -a; x <= a + 1e-12; x += 0.002) pts.push_back(c + Eigen::Vector3d(x, -b, z)), pts.push_back(c + Eigen::Vector3d(x, b, z));
    for (double y = -b; y <= b + 1e-12; y += 0.002) pts.push_back(c + Eigen::Vector3d(-a, y, z)), pts.push_back(c + Eigen::Vector3d(a, y, z));
  }
  Eigen::Matrix3Xd P(3, pts.size());
  for (size_t i = 0; i < pts.size(); ++i) P.col(Eigen::Index(i)) = pts[i];
  return P;
}

TEST(AxialSymmetry, CylinderUnderEveryTurnBoxOnlyUnderAHalfTurn) {
  const Eigen::Vector3d c(0.6, -0.1, 0.0), z = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3Xd cyl = cylinder(0.03, 0.1, c);
  for (double deg : {30.0, 60.0, 90.0, 137.0, 180.0})
    EXPECT_LT(gift::axial_asymmetry_m(cyl, c, z, deg * M_PI / 180), 0.0015) << deg;
  const Eigen::Matrix3Xd box = box_sides(0.04, 0.02, 0.05, c);
  EXPECT_LT(gift::axial_asymmetry_m(box, c, z, M_PI), 0.0005);
  EXPECT_GT(gift::axial_asymmetry_m(box, c, z, M_PI / 2), 0.005);
  EXPECT_GT(gift::axial_asymmetry_m(box, c, z, M_PI / 6), 0.003);
  // Off the axis, the cylinder is not symmetric.
  EXPECT_GT(gift::axial_asymmetry_m(cyl, c + Eigen::Vector3d(0.02, 0, 0), z, M_PI / 2), 0.01);
}

TEST(AxialSymmetry, TurnedFunctionTakesTheValueOfTheBackTurnedPoint) {
  const Eigen::Vector3d c(0.6, -0.1, 0.0), z = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3Xd cyl = cylinder(0.03, 0.02, c);
  const Eigen::VectorXd f = (cyl.row(0).array() - c.x()).matrix().transpose();  // x about the axis
  const Eigen::VectorXd g = gift::turned_about_axis(cyl, f, c, z, M_PI / 2);
  const Eigen::VectorXd y = (cyl.row(1).array() - c.y()).matrix().transpose();
  EXPECT_LT((g - y).cwiseAbs().maxCoeff(), 0.0015);
  // A full turn and the zero turn give the function back; a turn and its
  // inverse compose to (nearly) the identity.
  EXPECT_EQ(gift::turned_about_axis(cyl, f, c, z, 0.0), f);
  const Eigen::VectorXd back = gift::turned_about_axis(cyl, g, c, z, -M_PI / 2);
  EXPECT_LT((back - f).cwiseAbs().maxCoeff(), 0.003);  // two nearest-point roundings of <= 1 spacing
}

Eigen::Matrix3Xd moved_points(const Eigen::Matrix3Xd& P, const gift::DualQuaternion& X) {
  Eigen::Matrix3Xd out(3, P.cols());
  for (Eigen::Index i = 0; i < P.cols(); ++i) out.col(i) = X.transform_point(P.col(i));
  return out;
}

TEST(AxialSymmetry, AxisOfATurnedCylinderNotOfABox) {
  std::mt19937_64 rng(5);
  const gift::DualQuaternion X = gift::testing::random_pose(rng, 0.3);
  const Eigen::Matrix3Xd cyl = moved_points(cylinder(0.03, 0.1, Eigen::Vector3d::Zero()), X);
  const gift::SymmetryAxis a = gift::find_symmetry_axis(cyl);
  EXPECT_GT(std::abs(a.axis_W.dot(X.transform_vector(Eigen::Vector3d::UnitZ()))), 0.999);
  const Eigen::Vector3d off = a.point_W - X.translation();
  EXPECT_LT((off - off.dot(a.axis_W) * a.axis_W).norm(), 1e-3);  // the centroid is on the axis
  EXPECT_LT(a.asymmetry_m, 0.0015);
  EXPECT_GT(gift::find_symmetry_axis(box_sides(0.04, 0.02, 0.05, Eigen::Vector3d::Zero())).asymmetry_m, 0.003);
}

// The demo cylinder (EIF at its +z_O end) is moved by M_e; a new cylinder at
// another pose, grasped as the demo was but turned by beta about its axis:
// the axial end pose puts the new grasp exactly on the demo's task pose
// x_e = M_e X_WG_demo (the azimuth undoes beta), whatever beta and the poses.
TEST(AxialSymmetry, AxialEndPoseCarriesTheGraspOntoTheDemoTaskPose) {
  const double h = 0.1;
  const Eigen::Matrix3Xd cyl_O = cylinder(0.03, h, Eigen::Vector3d::Zero());
  const Eigen::Vector3d eif_O(0, 0, h);
  const gift::DualQuaternion X_OG = gift::DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(0.0, 0.0, 0.03), Eigen::Quaterniond(0, 0.7071068, 0, 0.7071068).normalized());
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const gift::DualQuaternion X_WD = gift::testing::random_pose(rng, 0.3), X_WN = gift::testing::random_pose(rng, 0.3);
    const gift::DualQuaternion M_e = gift::testing::random_pose(rng, 0.3);
    const double beta = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const gift::DualQuaternion turn =
        gift::DualQuaternion::from_rotation(Eigen::Quaterniond(Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitZ())));
    const gift::DualQuaternion x_e = M_e * X_WD * X_OG;
    const gift::DualQuaternion X_WG_new = X_WN * turn * X_OG;
    const gift::AxialEndPose e =
        gift::axial_end_pose(gift::find_symmetry_axis(moved_points(cyl_O, X_WD)), X_WD.transform_point(eif_O), M_e,
                             gift::find_symmetry_axis(moved_points(cyl_O, X_WN)), X_WN.transform_point(eif_O), X_WG_new, x_e);
    ASSERT_TRUE(e.used) << e.note;
    EXPECT_LT(e.residual_rad, 2e-3) << trial;
    EXPECT_LT(gift::translation_distance(e.T * X_WG_new, x_e), 2e-3) << trial;  // PCA axes of a sampled cylinder: ~1e-3
    // The EIF end goes where the demo's went.
    EXPECT_LT((e.T.transform_point(X_WN.transform_point(eif_O)) - M_e.transform_point(X_WD.transform_point(eif_O))).norm(), 2e-3);
  }
  // An EIF on the side of the body is not at an end of the axis.
  const gift::DualQuaternion I;
  const gift::AxialEndPose side = gift::axial_end_pose(gift::find_symmetry_axis(cyl_O), Eigen::Vector3d(0.03, 0, 0.05), I,
                                                       gift::find_symmetry_axis(cyl_O), Eigen::Vector3d(0.03, 0, 0.05), X_OG, X_OG);
  EXPECT_FALSE(side.used);
  EXPECT_NE(side.note.find("not at an end"), std::string::npos);
}

TEST(AxialSymmetry, BadInputIsAnInputError) {
  const Eigen::Matrix3Xd cyl = cylinder(0.03, 0.02, Eigen::Vector3d::Zero());
  EXPECT_THROW(gift::axial_asymmetry_m(Eigen::Matrix3Xd(3, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0),
               gift::InputError);
  EXPECT_THROW(gift::axial_asymmetry_m(cyl, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0), gift::InputError);
  EXPECT_THROW(gift::turned_about_axis(cyl, Eigen::VectorXd::Zero(3), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0),
               gift::InputError);
  EXPECT_THROW(gift::axial_asymmetry_m(cyl, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::UnitZ(), 1.0), gift::InputError);
}

}  // namespace
