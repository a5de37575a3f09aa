// scenarios/d3_stir.yaml against the arm's kinematics (gift/pipeline/
// path_feasibility.h): the demonstrated hand path runs from home inside the
// joint limits with the arm clear of the table, and the test placement area
// is reachable with the demonstrated grasp; the first design's pre-grasp
// (hand horizontal, pointing away from the base at x = 0.43) was not; the
// 20 deg side grasp keeps the palm and camera housing out of the bottle with
// the 100 mm jaws (not with the 60 mm ones).
#include <cmath>

#include <gtest/gtest.h>

#include "gift/grasp/gripper_model.h"
#include "gift/pipeline/path_feasibility.h"
#include "sim/scenario/scenario_spec.h"
#include "tests/support/bench_arm.h"

namespace sim {
namespace {

gift::UrdfKinematics arm() { return gift::testing::bench_arm(); }
Eigen::VectorXd home() { return gift::testing::bench_home_q(); }

const ScenarioSpec& d3() {
  static const ScenarioSpec s = load_scenario(std::string(GIFT_SOURCE_DIR) + "/scenarios/d3_stir.yaml");
  return s;
}

TEST(D3Reach, TheDemonstratedHandPathIsFeasibleFromHome) {
  const gift::UrdfKinematics kin = arm();
  const gift::DualQuaternion X_home = gift::DualQuaternion::from_isometry(kin.forward(home()));
  // Parts split at the gripper events, as the skill's segments.
  std::vector<gift::ArmPathPart> parts(1);
  parts[0].name = "approach";
  parts[0].path.push_back({0.0, X_home});
  for (const Waypoint& w : d3().hand_path) {
    if (w.gripper != GripperAction::kNone) parts.push_back({"after event at t = " + std::to_string(w.t_s), {}});
    parts.back().path.push_back({w.t_s, w.X_WG});
  }
  ASSERT_GE(parts.size(), 3u);  // close, open
  gift::PathFeasibilityOptions o;
  o.q_posture = home();
  o.clearance_m = 0.02;  // the demo's grasp: the wrist 2 cm or more above the table
  const gift::PathFeasibility f = gift::check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), parts,
                                                       Eigen::Vector4d(0, 0, 1, 0), Eigen::Matrix3Xd(3, 0),
                                                       Eigen::Matrix3Xd(3, 0), o);
  EXPECT_TRUE(f.feasible) << f.reason;
  EXPECT_GT(f.min_limit_margin_rad, 0.3);
}

TEST(D3Reach, TheDemonstratedGraspIsReachableOverThePlacementArea) {
  const gift::UrdfKinematics kin = arm();
  // The demo's grasp orientation (the close event's waypoint).
  gift::DualQuaternion X_grasp;
  for (const Waypoint& w : d3().hand_path)
    if (w.gripper == GripperAction::kClose) X_grasp = w.X_WG;
  const PlacementRange& p = d3().placement;
  for (double u : {0.0, 0.5, 1.0})
    for (double v : {0.0, 0.5, 1.0}) {
      Eigen::Isometry3d T = X_grasp.isometry();
      T.translation() << p.xy_min_m.x() + u * (p.xy_max_m.x() - p.xy_min_m.x()),
          p.xy_min_m.y() + v * (p.xy_max_m.y() - p.xy_min_m.y()), 0.035;  // a small test bottle's RIF height
      const gift::IkResult r = gift::solve_ik(kin, T, home());
      ASSERT_TRUE(r.success) << "at " << T.translation().transpose();
      EXPECT_GT(gift::arm_clearance_m(kin, Eigen::Isometry3d::Identity(), r.q, Eigen::Vector4d(0, 0, 1, 0),
                                      Eigen::Matrix3Xd(3, 0)),
                0.005)
          << "at " << T.translation().transpose();
    }
}

// Points of the palm and camera-housing boxes (gripper_model.h) that lie in
// a vertical cylinder of radius r_m about the TCP's vertical line, from the
// table up to 0.185 m (the demo bottle's body), the hand at the demonstrated
// grasp (orientation R_WG, TCP height z_grasp_m): the side grasp's body parts
// must stay out of the bottle.
int hand_points_in_bottle(const gift::GripperModel& g, const Eigen::Matrix3d& R_WG, double z_grasp_m,
                          double r_m) {
  const std::vector<gift::GripperBox> boxes = gift::gripper_boxes(g, g.max_opening_m, 0.0);
  int inside = 0;
  for (int b = 0; b < 2; ++b)  // palm, camera housing
    for (double u = 0; u <= 1.0; u += 0.05)
      for (double v = 0; v <= 1.0; v += 0.05)
        for (double w = 0; w <= 1.0; w += 0.05) {
          const Eigen::Vector3d d = boxes[b].max_G - boxes[b].min_G;
          const Eigen::Vector3d p_G = boxes[b].min_G + Eigen::Vector3d(u * d.x(), v * d.y(), w * d.z());
          const Eigen::Vector3d p = R_WG * p_G;  // relative to the TCP, W axes
          const double z = z_grasp_m + p.z();
          if (std::hypot(p.x(), p.y()) < r_m && z > 0.0 && z < 0.185) ++inside;
        }
  return inside;
}

TEST(D3Reach, TheSideGraspsPalmAndCameraStayOutOfTheBottle) {
  Eigen::Matrix3d R_WG = Eigen::Matrix3d::Identity();
  double z_grasp_m = -1;
  for (const Waypoint& w : d3().hand_path)
    if (w.gripper == GripperAction::kClose) R_WG = w.X_WG.isometry().linear(), z_grasp_m = w.X_WG.translation().z();
  // The pads at the ground truth's body middle (demo_regions.h: the wine
  // bottle's body, z 4-185 mm, its middle at ~91 mm since the part
  // boundaries' fix).
  EXPECT_NEAR(z_grasp_m, 0.091, 0.003);
  // Tilted down about the jaw axis (x_W) by 20 deg, camera (x_G) up.
  EXPECT_NEAR(std::asin(-R_WG(2, 2)) * 180.0 / M_PI, 20.0, 0.5);
  EXPECT_GT(R_WG(2, 0), 0.9);
  const gift::GripperModel g;  // 100 mm jaws
  EXPECT_EQ(hand_points_in_bottle(g, R_WG, z_grasp_m, 0.0325 + 0.010), 0);  // the demo bottle, 10 mm to spare
  // The 60 mm fingers of sessions 1-7 put the housing into the bottle at this tilt.
  gift::GripperModel short_jaws;
  short_jaws.finger_length_m = 0.06;
  short_jaws.tcp_offset_m = 0.13;
  EXPECT_GT(hand_points_in_bottle(short_jaws, R_WG, z_grasp_m, 0.0325), 0);
}

TEST(D3Reach, TheFirstDesignsPreGraspHadNoIkSolution) {
  // Hand horizontal, approach +x_W (away from the base), camera up, TCP at
  // (0.43, 0.12, 0.2): the wrist is 0.26 m nearer the base than the TCP and
  // the elbow cannot fold that far.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(0, 0.7071068, 0, 0.7071068).toRotationMatrix();
  T.translation() << 0.43, 0.12, 0.2;
  gift::IkOptions o;
  o.random_seeds = 20;
  EXPECT_FALSE(gift::solve_ik(arm(), T, home(), o).success);
}

}  // namespace
}  // namespace sim
