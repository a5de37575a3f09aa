// The planner as the imitation's grasp proposer (gift/pipeline/planner_grasps.h):
// a standing bottle-like cylinder, side grasps along +x_W; the filter counts
// name the gripper part that met the scene for the grasps the scene dropped.
#include "gift/pipeline/planner_grasps.h"

#include <cmath>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "gift/grasp/oriented_cloud.h"
#include "gift/mesh/mesh_generators.h"

namespace gift {
namespace {

// Cylinder r 30 mm, 150 mm tall, standing on z = 0; RIF 1 on a band
// 35-65 mm up on the +-y sides (where the jaws along y_W close), else 0.
struct Bottle {
  OrientedCloud cloud;
  Eigen::VectorXd rif;
};

Bottle bottle() {
  Bottle b;
  b.cloud = sample_oriented_cloud(make_cylinder(0.03, 0.15, 48, 15, 3), 3000, 5);
  b.cloud.points.row(2).array() += 0.075;
  b.rif = Eigen::VectorXd::Zero(b.cloud.points.cols());
  for (int i = 0; i < b.cloud.points.cols(); ++i) {
    const Eigen::Vector3d p = b.cloud.points.col(i);
    const double side = std::abs(p.y()) / std::hypot(p.x(), p.y());
    if (p.z() > 0.035 && p.z() < 0.065 && side > 0.95) b.rif(i) = 1.0;
  }
  return b;
}

// A dense wall of points across the approach, `behind_m` behind the bottle's
// axis (x = -behind_m), y in [-0.1, 0.1], z in [z0, z1], 2 mm apart.
Eigen::Matrix3Xd wall(double behind_m, double z0, double z1) {
  const int ny = 101, nz = int(std::round((z1 - z0) / 0.002)) + 1;
  Eigen::Matrix3Xd P(3, ny * nz);
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k) P.col(j * nz + k) = Eigen::Vector3d(-behind_m, -0.1 + 0.002 * j, z0 + 0.002 * k);
  return P;
}

// The number after `name ` in the counts, -1 when absent.
int count_of(const std::string& counts, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(counts, m, std::regex(name + " ([0-9]+)"))) return -1;
  return std::stoi(m[1]);
}

GraspProposals propose(const Bottle& b, const Eigen::Matrix3Xd& scene) {
  PlannerProposerOptions o;
  const GraspProposer proposer = planner_grasp_proposer(o);
  const Eigen::Vector3d approach = Eigen::Vector3d(std::cos(0.35), 0, -std::sin(0.35));  // +x_W, 20 deg down
  return proposer(b.cloud.points, b.cloud.normals, b.rif, 0.5, scene, approach, 30.0 * M_PI / 180.0);
}

TEST(PlannerGrasps, AnEmptySceneDropsNothingAndNamesNoPart) {
  const GraspProposals p = propose(bottle(), Eigen::Matrix3Xd(3, 0));
  ASSERT_FALSE(p.grasps.empty()) << p.filter_counts;
  EXPECT_EQ(p.filter_counts.find("camera housing"), std::string::npos) << p.filter_counts;
  EXPECT_EQ(count_of(p.filter_counts, "approach"), count_of(p.filter_counts, "scene collision")) << p.filter_counts;
}

TEST(PlannerGrasps, AWallBehindTheBottleMeetsThePalmOfEveryGrasp) {
  const Bottle b = bottle();
  const GraspProposals free = propose(b, Eigen::Matrix3Xd(3, 0));
  ASSERT_FALSE(free.grasps.empty());
  // The palm spans 80-170 mm behind the TCP (100 mm jaws): a wall 120 mm
  // behind the axis, as tall as the hand can be, is in it at every tilt.
  const GraspProposals walled = propose(b, wall(0.12, 0.0, 0.25));
  EXPECT_TRUE(walled.grasps.empty()) << walled.filter_counts;
  const int before = count_of(walled.filter_counts, "approach");
  const int palm = count_of(walled.filter_counts, "palm");
  const int housing = count_of(walled.filter_counts, "camera housing");
  const int fingers = count_of(walled.filter_counts, "fingers");
  const int between = count_of(walled.filter_counts, "between the pads");
  ASSERT_GT(before, 0) << walled.filter_counts;
  ASSERT_GE(palm, 0) << walled.filter_counts;
  EXPECT_EQ(palm + housing + fingers + between, before) << walled.filter_counts;
  EXPECT_GT(palm, 0) << walled.filter_counts;
  EXPECT_EQ(fingers + between, 0) << walled.filter_counts;
  // A wall beyond the finger tips' reach back (50 mm: behind the bottle's
  // surface but ahead of the palm face at 80 mm) meets the fingers instead.
  const GraspProposals near = propose(b, wall(0.05, 0.0, 0.25));
  EXPECT_TRUE(near.grasps.empty()) << near.filter_counts;
  EXPECT_GT(count_of(near.filter_counts, "fingers"), 0) << near.filter_counts;
}

}  // namespace
}  // namespace gift
