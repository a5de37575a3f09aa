// object_rest: the capsule proxies of a lying body of revolution lie inside
// the mesh's convex hull, reach both end faces, and a lying marker built with
// them comes to rest on the table (with the mesh's single MPR contact it
// rocked between its two rings at 4-17 mm/s and never stopped).
#include "sim/scenario/object_rest.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gift/objects/object_files.h"
#include "gift/perception/poisson_mesher.h"
#include "sim/scenario/scene_builder.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/support/errors.h"

namespace sim {
namespace {

using testing::objects_dir;
using testing::scenario_path;

class EveryMarker : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryMarker, CapsulesInsideTheHullAndReachTheEnds) {
  const gift::GeneratedObject o = gift::read_generated_object(objects_dir(), "markers", GetParam());
  const std::vector<CapsuleProxy> caps = revolution_capsules(o);
  ASSERT_GT(caps.size(), 10u);
  // Outward half-spaces of the hull (independent of the profile the proxies use).
  const Eigen::Matrix3Xd V = o.mesh.V.transpose();
  const gift::TriangleMesh hull = gift::convex_hull_surface(V);
  const Eigen::Vector3d c = hull.V.colwise().mean().transpose();
  std::vector<std::pair<Eigen::Vector3d, double>> planes;  // n, n.p <= d inside
  for (int f = 0; f < hull.num_faces(); ++f) {
    const Eigen::Vector3d a = hull.V.row(hull.F(f, 0)).transpose(), b = hull.V.row(hull.F(f, 1)).transpose(),
                          d = hull.V.row(hull.F(f, 2)).transpose();
    Eigen::Vector3d n = (b - a).cross(d - a);
    if (n.norm() < 1e-15) continue;
    n.normalize();
    if (n.dot(a - c) < 0) n = -n;
    planes.emplace_back(n, n.dot(a));
  }
  double lo = 1e300, hi = -1e300;
  for (const CapsuleProxy& p : caps) {
    EXPECT_GT(p.radius_m, 0.0);
    // The capsule's farthest extent along each hull normal stays inside, or
    // by at most r (1 - cos(pi / 8)): the proxies are round at the vertices'
    // radius, the hull's flat facets between the vertices lie inside it (an
    // 8-flute screwdriver handle's hull is an octagon: 0.41 mm on
    // markers_05; the smooth markers' excess is below 0.1 mm).
    const double tol = 1e-5 + p.radius_m * (1.0 - std::cos(3.14159265358979323846 / 8.0));
    for (const auto& [n, d] : planes)
      for (const Eigen::Vector3d& e : {p.from_O, p.to_O})
        ASSERT_LE(n.dot(e) + p.radius_m, d + tol) << GetParam() << " proxy at z " << e.z() << " r " << p.radius_m;
    lo = std::min(lo, std::min(p.from_O.z(), p.to_O.z()) - p.radius_m);
    hi = std::max(hi, std::max(p.from_O.z(), p.to_O.z()) + p.radius_m);
  }
  EXPECT_NEAR(lo, o.mesh.V.col(2).minCoeff(), 1e-3) << GetParam() << ": the proxies stop short of the bottom";
  // The nib end: within 3 mm (a pointed nib's last millimetres are thinner
  // than min_radius_m; the judge counts the tip within 2 mm of the board).
  EXPECT_NEAR(hi, o.mesh.V.col(2).maxCoeff(), 3e-3) << GetParam() << ": the proxies stop short of the tip";
}

INSTANTIATE_TEST_SUITE_P(Markers, EveryMarker,
                         ::testing::Values("markers_demo", "markers_01", "markers_03", "markers_04", "markers_05"));

TEST(RevolutionCapsules, RejectsABox) {
  const gift::GeneratedObject o = gift::read_generated_object(objects_dir(), "blocks", "blocks_01");
  EXPECT_NE(gift::testing::input_error_message([&] { revolution_capsules(o); }).find("body of revolution"), std::string::npos);
}

// A lying marker in a D2 test scene (passive robot) stops moving.
TEST(LyingMarker, ComesToRest) {
  const ScenarioSpec spec = load_scenario(scenario_path("d2_draw.yaml"));
  const BuiltScene s = build_test_scene(spec, "markers_01", 2, objects_dir());
  const mjModel* m = s.model.get();
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
  mj_forward(m, d);
  const int b = s.target().body_id;
  const int dof = m->body_dofadr[b];
  double late_speed = 0.0;
  Eigen::Vector3d p_half = Eigen::Vector3d::Zero();
  const int steps = int(2.0 / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < 9; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];
    mj_step(m, d);
    if (i == steps / 2) p_half = Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    if (i > steps / 2)
      late_speed = std::max(late_speed, Eigen::Vector3d(d->qvel[dof], d->qvel[dof + 1], d->qvel[dof + 2]).norm());
  }
  const Eigen::Vector3d p_end(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  mj_deleteData(d);
  EXPECT_LT(late_speed, 0.002) << "m/s over the second second";
  EXPECT_LT((p_end - p_half).norm(), 0.0002) << "m crept over the second second";
}

}  // namespace
}  // namespace sim
