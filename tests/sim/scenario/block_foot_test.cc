// block_foot: the box under a block's flat bottom lies inside that face and
// keeps a block at rest on the table from turning (MuJoCo 2.2.2's single
// mesh-box contact rocked and turned every D1 block before the grasp).
#include "sim/scenario/block_foot.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gift/objects/box_mesher.h"
#include "sim/scenario/scene_builder.h"
#include "tests/sim/scenario/scenario_test_support.h"

namespace sim {
namespace {

using testing::objects_dir;
using testing::scenario_path;

// pos and size of the foot geom line ("" -> false).
bool parse_foot(const std::string& xml, Eigen::Vector3d* pos, Eigen::Vector3d* size) {
  const auto at = [&](const char* key, Eigen::Vector3d* v) {
    const auto k = xml.find(key);
    return k != std::string::npos &&
           std::sscanf(xml.c_str() + k + std::string(key).size(), "%lf %lf %lf", &v->x(), &v->y(), &v->z()) == 3;
  };
  return at("pos=\"", pos) && at("size=\"", size);
}

gift::GeneratedObject block(const gift::RoundedBoxSpec& spec, std::uint64_t seed) {
  gift::GeneratedObject o;
  o.category = gift::ObjectCategory::kBlocks;
  o.name = "b";
  gift::BoxMeshOptions mo;
  mo.seed = seed;
  o.mesh = mesh_rounded_box(spec, mo).mesh;
  return o;
}

TEST(BlockFoot, LiesInsideTheFlatBottomFaceOnItsPlane) {
  // Rounded, tapered and pillowed blocks, lifted and shifted in O.
  std::vector<gift::RoundedBoxSpec> specs(3);
  specs[0].size = {0.14, 0.062, 0.03}, specs[0].rounding = {0.003, 0.003, 0.0025};
  specs[1].size = {0.12, 0.055, 0.045}, specs[1].rounding = {0.004, 0.004, 0.003}, specs[1].top_scale = 0.85;
  specs[2].size = {0.07, 0.045, 0.04}, specs[2].rounding = {0.008, 0.008, 0.006}, specs[2].top_bulge = 0.005;
  std::uint64_t seed = 1;
  for (const gift::RoundedBoxSpec& spec : specs) {
    gift::GeneratedObject o = block(spec, seed++);
    const Eigen::RowVector3d shift(0.01, -0.02, 0.005);
    o.mesh.V.rowwise() += shift;
    const BlockFootOptions opt;
    Eigen::Vector3d pos, size;
    const std::string xml = block_foot_geom(o, " priority=\"1\"", opt);
    ASSERT_TRUE(parse_foot(xml, &pos, &size)) << xml;
    EXPECT_NE(xml.find("type=\"box\""), std::string::npos);
    EXPECT_NE(xml.find(" priority=\"1\""), std::string::npos);   // the mesh's contact attributes
    EXPECT_NE(xml.find("density=\"0\""), std::string::npos);     // no mass of its own
    // Underside on the lowest vertex's plane, thickness_m thick.
    EXPECT_NEAR(pos.z() - size.z(), shift.z(), 1e-9);
    EXPECT_NEAR(2 * size.z(), opt.thickness_m, 1e-9);
    // Inside the flat face: every corner of the foot's footprint lies inside
    // the convex hull of the bottom's flat vertices (here: their xy box, the
    // face of a rounded box being a rectangle), and that face is most of the
    // block's bottom (the rounding takes the rest).
    const Eigen::Vector2d c = pos.head<2>(), h = size.head<2>();
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (Eigen::Index i = 0; i < o.mesh.V.rows(); ++i)
      if (o.mesh.V(i, 2) <= shift.z() + opt.flat_tol_m) {
        lo = lo.cwiseMin(o.mesh.V.row(i).head<2>().transpose());
        hi = hi.cwiseMax(o.mesh.V.row(i).head<2>().transpose());
      }
    EXPECT_TRUE(((c - h).array() >= lo.array() - 1e-9).all() && ((c + h).array() <= hi.array() + 1e-9).all());
    for (int k = 0; k < 2; ++k) EXPECT_GT(2 * h[k], spec.size[k] - 2.5 * spec.rounding[k]);
    EXPECT_NEAR(c.x(), shift.x(), 1e-3);
    EXPECT_NEAR(c.y(), shift.y(), 1e-3);
  }
}

TEST(BlockFoot, OnlyForBlocks) {
  gift::RoundedBoxSpec spec;
  gift::GeneratedObject o = block(spec, 3);
  EXPECT_FALSE(block_foot_geom(o, "").empty());
  for (const auto c : {gift::ObjectCategory::kButtonBoxes, gift::ObjectCategory::kBottles, gift::ObjectCategory::kMarkers}) {
    o.category = c;
    EXPECT_EQ(block_foot_geom(o, ""), "");
  }
  o.category = gift::ObjectCategory::kBlocks;
  o.mesh = gift::TriangleMesh{};
  EXPECT_EQ(block_foot_geom(o, ""), "");
}

// The yaw of body b (deg) about z_W.
double yaw_deg(const mjData* d, int b) {
  const mjtNum* q = d->xquat + 4 * b;
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3])) * 180.0 / M_PI;
}

// D1's test scenes, stepped passively for 4 s (the time from the scan to the
// grasp) from the home keyframe: the block stays where the scan saw it.
// Without the foot every block turned 9-22 deg in that time.
TEST(BlockFoot, BlocksAtRestDoNotTurnOrWalk) {
  const ScenarioSpec spec = load_scenario(scenario_path("d1_wipe.yaml"));
  for (unsigned seed : {2u, 3002u}) {
    for (const std::string& name : {std::string("blocks_03"), std::string("blocks_01")}) {
      const BuiltScene s = build_test_scene(spec, name, seed, objects_dir());
      const mjModel* m = s.model.get();
      mjData* d = mj_makeData(m);
      mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
      mj_forward(m, d);
      const int b = s.target().body_id;
      const double yaw0 = yaw_deg(d, b);
      const Eigen::Vector2d p0(d->xpos[3 * b], d->xpos[3 * b + 1]);
      double worst_deg = 0.0;
      for (int i = 0; i < int(4.0 / m->opt.timestep); ++i) {
        for (int j = 0; j < 9; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];  // the arm held still
        mj_step(m, d);
        worst_deg = std::max(worst_deg, std::abs(std::remainder(yaw_deg(d, b) - yaw0, 360.0)));
      }
      const double moved = (Eigen::Vector2d(d->xpos[3 * b], d->xpos[3 * b + 1]) - p0).norm();
      std::printf("%s seed %u: turned %.3f deg, moved %.3f mm in 4 s\n", name.c_str(), seed, worst_deg, 1e3 * moved);
      EXPECT_LT(worst_deg, 0.5) << name << " seed " << seed;
      EXPECT_LT(moved, 0.5e-3) << name << " seed " << seed;
      mj_deleteData(d);
    }
  }
}

}  // namespace
}  // namespace sim
