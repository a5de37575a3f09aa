// Whole-path feasibility of the arm (gift/pipeline/path_feasibility.h) on the
// iiwa14_pg70 URDF: IK tracking, joint margins, capsules against the table
// and scanned points, and the choice among grasp candidates.
#include "gift/pipeline/path_feasibility.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "tests/support/bench_arm.h"

namespace gift {
namespace {

UrdfKinematics arm() { return gift::testing::bench_arm(); }
Eigen::VectorXd home() { return gift::testing::bench_home_q(); }

// A straight TCP line from `from` moved by d (m) over T s, orientation kept.
PoseTrajectory line(const DualQuaternion& from, const Eigen::Vector3d& d, double T = 2.0, int n = 11) {
  PoseTrajectory p;
  for (int i = 0; i < n; ++i) {
    const double u = double(i) / (n - 1);
    p.push_back({u * T, (DualQuaternion::from_translation(u * d) * from).normalized()});
  }
  return p;
}

const Eigen::Vector4d kTable(0, 0, 1, 0);

TEST(PathFeasibility, AShortLineNearHomeIsFeasibleAndEndsOnItsGoal) {
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  const PoseTrajectory p = line(X0, Eigen::Vector3d(0.05, 0.05, -0.05));
  const PathFeasibility f = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"line", p}}, kTable,
                                           Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  ASSERT_TRUE(f.feasible) << f.reason;
  EXPECT_GT(f.min_limit_margin_rad, 0.05);
  EXPECT_GT(f.min_clearance_m, 0.005);
  EXPECT_GT(f.tracked_poses, 5);
  const DualQuaternion X_end = DualQuaternion::from_isometry(kin.forward(f.q_end));
  EXPECT_LT(translation_distance(X_end, p.back().X_WG), 0.002);
  EXPECT_LT(rotation_angle_between(X_end, p.back().X_WG), 0.02);
}

TEST(PathFeasibility, APathOutOfReachIsLost) {
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  const PathFeasibility f = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(),
                                           {{"far", line(X0, Eigen::Vector3d(1.0, 0, 0.3))}}, kTable,
                                           Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("far"), std::string::npos) << f.reason;
  EXPECT_EQ(f.failed_part, "far");  // lost there, not a collision
  EXPECT_FALSE(f.collision);
}

TEST(PathFeasibility, TheFailedPartIsTheOneLostNotAFeasibleOneBeforeIt) {
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  const PoseTrajectory near = line(X0, Eigen::Vector3d(0.03, 0, 0));
  const PoseTrajectory far = line(near.back().X_WG, Eigen::Vector3d(1.0, 0, 0.3));
  const PathFeasibility f = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"near", near}, {"far", far}},
                                           kTable, Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  EXPECT_FALSE(f.feasible);
  EXPECT_EQ(f.failed_part, "far") << f.reason;
  const PathFeasibility ok = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"near", near}}, kTable,
                                            Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  ASSERT_TRUE(ok.feasible) << ok.reason;
  EXPECT_EQ(ok.failed_part, "");
  EXPECT_FALSE(ok.collision);
}

TEST(PathFeasibility, ThePlaneRaisedUnderTheArmIsHit) {
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  const PoseTrajectory p = line(X0, Eigen::Vector3d(0.0, 0.0, -0.02));
  // The plane z = z_tcp - 0.05: the wrist's capsules reach below it.
  const double z = X0.translation().z() - 0.05;
  const PathFeasibility f = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"down", p}},
                                           Eigen::Vector4d(0, 0, 1, -z), Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("the table"), std::string::npos) << f.reason;
  EXPECT_EQ(f.failed_part, "down");
  EXPECT_TRUE(f.collision);
}

TEST(PathFeasibility, APointOnTheForearmIsAnObstacleAndATargetOnlyWhileInPlace) {
  const UrdfKinematics kin = arm();
  const std::vector<Eigen::Isometry3d> F = kin.joint_frames(home());
  // The middle of link 4's capsule (joint 4 -> joint 5).
  Eigen::Matrix3Xd pts(3, 1);
  pts.col(0) = 0.5 * (F[3].translation() + F[4].translation());
  EXPECT_LT(arm_clearance_m(kin, Eigen::Isometry3d::Identity(), home(), kTable, pts), -0.05);
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  const PoseTrajectory p = line(X0, Eigen::Vector3d(0.0, 0.0, -0.01));
  const PathFeasibility hit = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"p", p}}, kTable, pts,
                                             Eigen::Matrix3Xd(3, 0));
  EXPECT_FALSE(hit.feasible);
  EXPECT_NE(hit.reason.find("scanned object"), std::string::npos) << hit.reason;
  // As the target: an obstacle only for a part with target_in_place.
  EXPECT_TRUE(check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"p", p, false, false}}, kTable,
                             Eigen::Matrix3Xd(3, 0), pts).feasible);
  EXPECT_FALSE(check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"p", p, false, true}}, kTable,
                              Eigen::Matrix3Xd(3, 0), pts).feasible);
}

TEST(PathFeasibility, ClearanceIsInvariantUnderMovingTheBaseTableAndPointsTogether) {
  const UrdfKinematics kin = arm();
  Eigen::Matrix3Xd pts(3, 3);
  pts << 0.6, 0.5, 0.3,  //
      0.1, -0.2, 0.3,    //
      0.1, 0.2, 0.9;
  const double c0 = arm_clearance_m(kin, Eigen::Isometry3d::Identity(), home(), kTable, pts);
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  M.translation() = Eigen::Vector3d(0.3, -0.4, 0.2);
  // The plane n·p + d = 0 moved by M: n' = R n, d' = d - n'·t.
  Eigen::Vector4d plane;
  plane.head<3>() = M.linear() * kTable.head<3>();
  plane[3] = kTable[3] - plane.head<3>().dot(M.translation());
  const Eigen::Matrix3Xd moved = (M * pts.colwise().homogeneous()).eval();
  EXPECT_NEAR(arm_clearance_m(kin, M, home(), plane, moved), c0, 1e-9);
}

TEST(PathFeasibility, AJointMoveReachesAFarStartThenTracks) {
  const UrdfKinematics kin = arm();
  // A side grasp approached along +y_W, tilted 15 deg down (scenarios/d3_stir.yaml), far from home's TCP.
  const DualQuaternion X = DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(0.55, 0.1, 0.15), Eigen::Quaterniond(-0.4304593, 0.5609855, 0.5609855, 0.4304593));
  const PoseTrajectory p = line(X, Eigen::Vector3d(0, 0, -0.1));
  const PathFeasibility with = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"approach", p, true}},
                                              kTable, Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  ASSERT_TRUE(with.feasible) << with.reason;
  const DualQuaternion X_end = DualQuaternion::from_isometry(kin.forward(with.q_end));
  EXPECT_LT(translation_distance(X_end, p.back().X_WG), 0.002);
  const JointMoveTarget t = joint_move_target(kin, Eigen::Isometry3d::Identity(), home(),
                                              DualQuaternion::from_isometry(kin.forward(home())), p, 0.02, 10, {});
  EXPECT_TRUE(t.needed);
  EXPECT_TRUE(t.start.success);
}

TEST(PathFeasibility, WithoutIkAtItsStartAPartIsBlendedInFromWhereTheArmIs) {
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  // Starts out of reach (no joint move target), then comes back to home's TCP:
  // the robot blends in from home instead, and so does the check; it tracks
  // the blend and the rest, and loses the path where it leaves the reach.
  PoseTrajectory p = line((DualQuaternion::from_translation(Eigen::Vector3d(1.2, 0, 0)) * X0).normalized(),
                          Eigen::Vector3d(-1.2, 0, 0), 6.0, 61);
  const JointMoveTarget t = joint_move_target(kin, Eigen::Isometry3d::Identity(), home(), X0, p, 0.02, 10, {});
  ASSERT_TRUE(t.needed);
  EXPECT_FALSE(t.start.success);
  const PathFeasibility f = check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"back", p, true}}, kTable,
                                           Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0));
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("IK lost the path"), std::string::npos) << f.reason;
  // The same path from its reachable second half on is feasible with a joint move.
  const PoseTrajectory half(p.begin() + 40, p.end());
  EXPECT_TRUE(check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {{"half", half, true}}, kTable,
                             Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0))
                  .feasible);
}

TEST(PathFeasibility, ChoiceTakesTheFirstFeasibleCandidateAndPlansItLast) {
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  std::vector<GraspCandidateOption> cands(3);
  cands[0].X_WG = (DualQuaternion::from_translation(Eigen::Vector3d(1.5, 0, 0)) * X0).normalized();  // out of reach
  cands[1].X_WG = (DualQuaternion::from_translation(Eigen::Vector3d(0.03, 0, 0)) * X0).normalized();
  cands[2].X_WG = (DualQuaternion::from_translation(Eigen::Vector3d(0.0, 0.03, 0)) * X0).normalized();
  DualQuaternion chosen;
  PoseTrajectory path;
  std::vector<int> planned;
  PathCheckSetup check;
  check.kinematics = &kin;
  check.q_start = home();
  check.preferred_margin_rad = 0.0;
  std::vector<std::string> notes;
  const std::string err = choose_feasible_grasp(
      cands, [] { return false; }, [&](const GraspCandidateOption& c) { chosen = c.X_WG; },
      [&] {
        path = line(X0, chosen.translation() - X0.translation());
        planned.push_back(int(planned.size()));
        return std::string();
      },
      [&] { return std::vector<ArmPathPart>{{"approach", path}}; }, &check, &notes);
  EXPECT_EQ(err, "");
  EXPECT_LT(translation_distance(chosen, cands[1].X_WG), 1e-12);
  EXPECT_EQ(planned.size(), 3u);  // 0, 1, then 1 again
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("candidate 0"), std::string::npos);
  EXPECT_NE(notes[1].find("candidate 1"), std::string::npos);
  // Without a check: the first that plans.
  notes.clear();
  EXPECT_EQ(choose_feasible_grasp(
                cands, [] { return false; }, [&](const GraspCandidateOption& c) { chosen = c.X_WG; },
                [] { return std::string(); }, [] { return std::vector<ArmPathPart>{}; }, nullptr, &notes),
            "");
  EXPECT_LT(translation_distance(chosen, cands[0].X_WG), 1e-12);
}

TEST(PathFeasibility, ChoiceFailsWhenNoCandidatesPathPasses) {
  // Every candidate plans, none is reachable: no grasp is taken (the old
  // fallback executed the first one), the reason names the check and the
  // first candidate's failure, and further turns are asked for first.
  const UrdfKinematics kin = arm();
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  std::vector<GraspCandidateOption> cands(2);
  for (size_t i = 0; i < cands.size(); ++i)
    cands[i].X_WG = (DualQuaternion::from_translation(Eigen::Vector3d(1.5 + 0.1 * double(i), 0, 0)) * X0).normalized();
  DualQuaternion chosen;
  PoseTrajectory path;
  PathCheckSetup check;
  check.kinematics = &kin;
  check.q_start = home();
  std::vector<std::string> notes;
  int more_calls = 0;
  const auto more = [&] {
    ++more_calls;
    if (more_calls > 1) return false;
    GraspCandidateOption c;
    c.X_WG = (DualQuaternion::from_translation(Eigen::Vector3d(0, 1.6, 0)) * X0).normalized();
    cands.push_back(c);
    return true;
  };
  const std::string err = choose_feasible_grasp(
      cands, more, [&](const GraspCandidateOption& c) { chosen = c.X_WG; },
      [&] {
        path = line(X0, chosen.translation() - X0.translation());
        return std::string();
      },
      [&] { return std::vector<ArmPathPart>{{"approach", path}}; }, &check, &notes);
  EXPECT_NE(err.find("no grasp candidate's whole path passed the arm check (3 of 3 checked"), std::string::npos) << err;
  EXPECT_NE(err.find("approach"), std::string::npos) << err;
  EXPECT_EQ(more_calls, 2);  // the added turn was checked, then none was left
  ASSERT_EQ(notes.size(), 3u);
  for (const std::string& n : notes) EXPECT_NE(n.find("path infeasible"), std::string::npos) << n;
  // The same candidates with a reachable one last: that one is taken.
  cands.push_back(GraspCandidateOption{});
  cands.back().X_WG = (DualQuaternion::from_translation(Eigen::Vector3d(0.02, 0, 0)) * X0).normalized();
  notes.clear();
  EXPECT_EQ(choose_feasible_grasp(
                cands, [] { return false; }, [&](const GraspCandidateOption& c) { chosen = c.X_WG; },
                [&] {
                  path = line(X0, chosen.translation() - X0.translation());
                  return std::string();
                },
                [&] { return std::vector<ArmPathPart>{{"approach", path}}; }, &check, &notes),
            "");
  EXPECT_LT(translation_distance(chosen, cands.back().X_WG), 1e-12);
}

// The departure cut (imitation.cc): the longest prefix tracked with the
// margin. Properties: it passes with the margin and one pose more does not
// (maximal), a larger margin never gives a longer prefix, a reachable part
// is kept whole, and the start alone is the floor.
TEST(PathFeasibility, FeasiblePrefixIsTheLongestPassingOneAndShrinksWithTheMargin) {
  const UrdfKinematics kin = arm();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Eigen::Matrix3Xd none(3, 0);
  const DualQuaternion X0 = DualQuaternion::from_isometry(kin.forward(home()));
  const ArmPathPart far{"far", line(X0, Eigen::Vector3d(1.0, 0, 0.3), 4.0, 41)};
  PathFeasibilityOptions with_margin;
  with_margin.limit_margin_rad = 0.1;
  const auto passes = [&](size_t n, const PathFeasibilityOptions& o) {
    ArmPathPart p = far;
    p.path.assign(far.path.begin(), far.path.begin() + long(n));
    return check_arm_path(kin, I, home(), {p}, kTable, none, none, o).feasible;
  };
  const size_t n = feasible_prefix(kin, I, home(), far, kTable, none, none, {}, 0.1);
  ASSERT_GT(n, 1u);
  ASSERT_LT(n, far.path.size());
  EXPECT_TRUE(passes(n, with_margin));
  EXPECT_FALSE(passes(n + 1, with_margin));
  size_t previous = far.path.size();
  for (const double m : {0.0, 0.05, 0.1, 0.3}) {
    const size_t k = feasible_prefix(kin, I, home(), far, kTable, none, none, {}, m);
    EXPECT_LE(k, previous) << "margin " << m;
    EXPECT_GE(k, 1u);
    previous = k;
  }
  // options.limit_margin_rad counts when it is the larger one.
  EXPECT_EQ(feasible_prefix(kin, I, home(), far, kTable, none, none, with_margin, 0.0), n);
  const ArmPathPart near{"near", line(X0, Eigen::Vector3d(0.05, 0.05, -0.05))};
  EXPECT_EQ(feasible_prefix(kin, I, home(), near, kTable, none, none, {}, 0.05), near.path.size());
  EXPECT_THROW(feasible_prefix(kin, I, home(), near, kTable, none, none, {}, -0.1), InputError);
}

TEST(PathFeasibility, BadInputsThrow) {
  const UrdfKinematics kin = arm();
  EXPECT_THROW(check_arm_path(kin, Eigen::Isometry3d::Identity(), Eigen::VectorXd(3), {}, kTable,
                              Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0)),
               InputError);
  PathFeasibilityOptions o;
  o.capsules.radius_m = {0.1};
  EXPECT_THROW(check_arm_path(kin, Eigen::Isometry3d::Identity(), home(), {}, kTable, Eigen::Matrix3Xd(3, 0),
                              Eigen::Matrix3Xd(3, 0), o),
               InputError);
}

}  // namespace
}  // namespace gift
