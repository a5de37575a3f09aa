// Turn symmetry of a cloud about an axis, and functions turned about it:
// a cylinder is symmetric under every turn, a 2:1 box only under a half
// turn; a function turned by +90 deg about z takes at p the value it had at
// R(-90 deg) p (so x becomes y); the axis may sit anywhere.
#include <cmath>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/pipeline/axial_symmetry.h"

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
