// Inverse kinematics on the iiwa14_pg70 URDF and the reachability filter.
#include "gift/grasp/reachability.h"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/bench_arm.h"
#include "tests/support/errors.h"

namespace gift {
namespace {

UrdfKinematics arm() { return gift::testing::bench_arm(); }
Eigen::VectorXd home() { return gift::testing::bench_home_q(); }

TEST(Reachability, TcpIsTheFlangePlusTheGripperModelOffset) {
  const UrdfKinematics tcp = arm();
  const UrdfKinematics flange = UrdfKinematics::from_file(
      std::string(GIFT_SOURCE_DIR) + "/models/iiwa14_pg70.urdf", "iiwa_link0", "iiwa_flange");
  const Eigen::Isometry3d X_FG = flange.forward(home()).inverse() * tcp.forward(home());
  EXPECT_LT((X_FG.translation() - Eigen::Vector3d(0, 0, GripperModel{}.tcp_offset_m)).norm(), 1e-9);
  EXPECT_LT((X_FG.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

TEST(Reachability, IkRecoversPosesOfRandomConfigurations) {
  const UrdfKinematics kin = arm();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lo = kin.lower_limits(), hi = kin.upper_limits();
  int solved = 0;
  for (int t = 0; t < 10; ++t) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = lo[i] + (0.15 + 0.7 * unit(rng)) * (hi[i] - lo[i]);
    const Eigen::Isometry3d target = kin.forward(q);
    const IkResult r = solve_ik(kin, target, home());
    if (!r.success) continue;
    ++solved;
    const Eigen::Isometry3d X = kin.forward(r.q);
    EXPECT_LT((X.translation() - target.translation()).norm(), 1.01e-3);
    EXPECT_LT(Eigen::AngleAxisd(X.linear() * target.linear().transpose()).angle(), 1.01e-2);
    EXPECT_TRUE((r.q.array() >= lo.array()).all() && (r.q.array() <= hi.array()).all());
  }
  EXPECT_GE(solved, 9);
}

TEST(Reachability, FilterKeepsTableGraspsAndDropsFarOnes) {
  const UrdfKinematics kin = arm();
  const Eigen::Quaterniond down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  GraspCandidate near_grasp, far_grasp;
  near_grasp.X_WG = DualQuaternion::from_position_quaternion({0.55, 0.1, 0.1}, down);
  near_grasp.score = 0.9;
  far_grasp.X_WG = DualQuaternion::from_position_quaternion({1.8, 0.0, 0.1}, down);  // beyond 1.3 m reach
  far_grasp.score = 0.8;
  ReachabilityOptions o;
  o.q_seed = home();
  const std::vector<GraspCandidate> kept = filter_by_reachability({near_grasp, far_grasp}, kin, o);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].score, 0.9);
  // The robot base moved 1.5 m along x brings the far grasp into reach.
  o.X_WB = Eigen::Translation3d(1.3, 0.0, 0.0) * Eigen::Isometry3d::Identity();
  EXPECT_EQ(filter_by_reachability({far_grasp}, kin, o).size(), 1u);
  EXPECT_NE(testing::input_error_message([&] { solve_ik(kin, near_grasp.X_WG.isometry(), Eigen::VectorXd(3)); })
                .find("q_seed"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
