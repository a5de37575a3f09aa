#include "gift/robot/urdf_kinematics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace gift {
namespace {

// Planar R-R-P chain: joint a about z at the base, a 0.5 m link along x,
// joint b about z, a fixed 0.3 m offset along x, then a prismatic joint along x.
constexpr const char* kPlanar = R"(<?xml version="1.0"?>
<robot name="planar">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l2b"/><link name="tip"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" velocity="3" effort="40"/></joint>
  <joint name="b" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="fix" type="fixed"><parent link="l2"/><child link="l2b"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/></joint>
  <joint name="c" type="prismatic"><parent link="l2b"/><child link="tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" velocity="0.5" effort="100"/></joint>
</robot>)";

std::string model_path(const std::string& rel) { return std::string(GIFT_SOURCE_DIR) + "/" + rel; }

TEST(UrdfKinematics, PlanarChainMatchesClosedForm) {
  const UrdfKinematics k = UrdfKinematics::from_string(kPlanar, "base", "tip");
  ASSERT_EQ(k.dof(), 3);
  EXPECT_EQ(k.joints()[0].name, "a");
  EXPECT_EQ(k.joints()[1].type, UrdfJointInfo::Type::kContinuous);
  EXPECT_DOUBLE_EQ(k.joints()[0].effort, 40.0);
  EXPECT_TRUE(std::isinf(k.upper_limits()[1]));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d q(U(rng), U(rng), 0.1 + 0.03 * U(rng));
    const Eigen::Isometry3d X = k.forward(q);
    const double a = q[0], ab = q[0] + q[1];
    const Eigen::Vector3d p(0.5 * std::cos(a) + (0.3 + q[2]) * std::cos(ab),
                            0.5 * std::sin(a) + (0.3 + q[2]) * std::sin(ab), 0.1);
    EXPECT_NEAR((X.translation() - p).norm(), 0.0, 1e-12);
    EXPECT_NEAR(std::atan2(X.linear()(1, 0), X.linear()(0, 0)), std::remainder(ab, 2 * M_PI), 1e-12);
  }
}

TEST(UrdfKinematics, JacobianMatchesFiniteDifferences) {
  const UrdfKinematics k =
      UrdfKinematics::from_file(model_path("models/iiwa14_pg70.urdf"), "iiwa_link0", "pg70_tcp");
  ASSERT_EQ(k.dof(), 7);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = U(rng);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = k.jacobian(q);
    const Eigen::Isometry3d X0 = k.forward(q);
    constexpr double h = 1e-6;
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd qh = q;
      qh[i] += h;
      const Eigen::Isometry3d X1 = k.forward(qh);
      const Eigen::Vector3d v = (X1.translation() - X0.translation()) / h;
      const Eigen::AngleAxisd dR(X1.linear() * X0.linear().transpose());
      const Eigen::Vector3d w = dR.axis() * dR.angle() / h;
      EXPECT_NEAR((J.col(i).head<3>() - v).norm(), 0.0, 1e-5) << "joint " << i;
      EXPECT_NEAR((J.col(i).tail<3>() - w).norm(), 0.0, 1e-5) << "joint " << i;
    }
  }
}

TEST(UrdfKinematics, Iiwa14LimitsAreThePublishedOnes) {
  const UrdfKinematics k =
      UrdfKinematics::from_file(model_path("models/iiwa14/iiwa14.urdf"), "iiwa_link0", "iiwa_flange");
  ASSERT_EQ(k.dof(), 7);
  const double limit_deg[7] = {170, 120, 170, 120, 170, 120, 175};
  const double torque[7] = {320, 320, 176, 176, 110, 40, 40};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(k.joints()[i].name, "iiwa_joint" + std::to_string(i + 1));
    EXPECT_NEAR(k.upper_limits()[i], limit_deg[i] * M_PI / 180, 1e-9);
    EXPECT_NEAR(k.lower_limits()[i], -limit_deg[i] * M_PI / 180, 1e-9);
    EXPECT_DOUBLE_EQ(k.joints()[i].effort, torque[i]);
  }
  // Straight up at q = 0: the flange is at the sum of the offsets, 1.306 m.
  const Eigen::Isometry3d X = k.forward(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR((X.translation() - Eigen::Vector3d(0, 0, 1.306)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(X.linear().isIdentity(1e-12));
}

TEST(UrdfKinematics, SubchainComposes) {
  // X_0T = X_0,4 * X_4,T with the joint values split accordingly.
  const std::string path = model_path("models/iiwa14/iiwa14.urdf");
  const UrdfKinematics full = UrdfKinematics::from_file(path, "iiwa_link0", "iiwa_flange");
  const UrdfKinematics lower = UrdfKinematics::from_file(path, "iiwa_link0", "iiwa_link4");
  const UrdfKinematics upper = UrdfKinematics::from_file(path, "iiwa_link4", "iiwa_flange");
  ASSERT_EQ(lower.dof(), 4);
  ASSERT_EQ(upper.dof(), 3);
  Eigen::VectorXd q(7);
  q << 0.3, -0.7, 1.1, -1.4, 0.5, 0.9, -2.0;
  const Eigen::Isometry3d X = lower.forward(q.head(4)) * upper.forward(q.tail(3));
  EXPECT_TRUE(X.isApprox(full.forward(q), 1e-12));
}

TEST(UrdfKinematics, BadInputNamesIt) {
  EXPECT_THROW(UrdfKinematics::from_file("/nonexistent/robot.urdf", "a", "b"), InputError);
  try {
    UrdfKinematics::from_string(kPlanar, "base", "hand", "planar.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hand"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("planar.urdf"), std::string::npos) << e.what();
  }
  try {  // tip above base
    UrdfKinematics::from_string(kPlanar, "tip", "base", "planar.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not below"), std::string::npos) << e.what();
  }
  try {
    UrdfKinematics::from_string("<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
                                "<parent link='a'/><child link='missing'/></joint></robot>",
                                "a", "missing", "broken.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf"), std::string::npos) << e.what();
  }
  const UrdfKinematics k = UrdfKinematics::from_string(kPlanar, "base", "tip");
  EXPECT_THROW(k.forward(Eigen::VectorXd::Zero(2)), InputError);
}

}  // namespace
}  // namespace gift
