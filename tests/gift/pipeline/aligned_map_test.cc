// The aligned initial map between two blocks resting on a table: with the
// upright frames (default) the demo's bottom goes to the test block's
// bottom, also when the test block is as high as it is wide (its 3-D
// principal axes are then degenerate in the vertical plane); and a rigid
// motion about the vertical carries the map along (same correspondence).
// Bodies of revolution with differently long parts: the profile-warped
// candidate carries the demo's body middle to the test body's middle (the
// affine map takes the test's body middle from ~25 mm higher on the demo);
// moving both meshes keeps the map; a scaled copy keeps the affine map.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/objects/object_category.h"
#include "gift/objects/revolution_mesher.h"
#include "gift/pipeline/aligned_map.h"
#include "gift/spectral/eigenbasis.h"

namespace {

// A box of the given size standing on z = 0, turned by yaw about z and moved to (x, y).
gift::TriangleMesh block(double sx, double sy, double sz, double yaw, double x, double y) {
  gift::TriangleMesh m = gift::make_box(sx, sy, sz, 8);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    m.V.row(i) = (R * (m.V.row(i).transpose() + Eigen::Vector3d(0, 0, sz / 2)) + Eigen::Vector3d(x, y, 0)).transpose();
  m.name = "block";
  return m;
}

gift::AlignedMapOptions small() {
  gift::AlignedMapOptions o;
  o.k_init = 10;
  o.zoomout.k_final = 30;
  return o;
}

// Share of DST's bottom vertices (z < 1 mm) matched to SRC's bottom.
double bottom_to_bottom(const gift::TriangleMesh& src, const gift::TriangleMesh& dst, const std::vector<int>& dst_to_src) {
  int n = 0, ok = 0;
  for (Eigen::Index i = 0; i < dst.V.rows(); ++i)
    if (dst.V(i, 2) < 1e-3) {
      ++n;
      ok += src.V(dst_to_src[size_t(i)], 2) < 1e-3;
    }
  return n ? double(ok) / n : 0.0;
}

TEST(AlignedMap, BottomGoesToBottomForFlatAndSquareSectionBlocks) {
  const gift::TriangleMesh demo = block(0.10, 0.06, 0.035, 0.0, 0.45, 0.15);
  const gift::LaplaceBasis bd = gift::compute_laplace_basis(demo, 30);
  for (const auto& size : {Eigen::Vector3d(0.119, 0.054, 0.045), Eigen::Vector3d(0.07, 0.045, 0.045)}) {
    const gift::TriangleMesh test = block(size.x(), size.y(), size.z(), 0.35, 0.55, -0.05);
    const gift::LaplaceBasis bt = gift::compute_laplace_basis(test, 30);
    const gift::AlignedMapResult r = gift::aligned_point_map(demo, bd, test, bt, small());
    ASSERT_EQ(r.dst_to_src.size(), size_t(test.num_vertices()));
    EXPECT_EQ(r.chamfer_m.size(), 2u) << "upright, no profile (default): two candidates";
    EXPECT_GT(bottom_to_bottom(demo, test, r.dst_to_src), 0.9) << size.transpose();
  }
}

TEST(AlignedMap, TurningTheTestBlockAboutTheVerticalKeepsTheCorrespondence) {
  const gift::TriangleMesh demo = block(0.10, 0.06, 0.035, 0.0, 0.45, 0.15);
  const gift::LaplaceBasis bd = gift::compute_laplace_basis(demo, 30);
  const gift::TriangleMesh a = block(0.08, 0.05, 0.04, 0.2, 0.55, -0.05);
  const gift::TriangleMesh b = block(0.08, 0.05, 0.04, 0.9, 0.50, 0.10);  // same vertices, moved
  const gift::LaplaceBasis ba = gift::compute_laplace_basis(a, 30), bb = gift::compute_laplace_basis(b, 30);
  const gift::AlignedMapResult ra = gift::aligned_point_map(demo, bd, a, ba, small());
  const gift::AlignedMapResult rb = gift::aligned_point_map(demo, bd, b, bb, small());
  int same = 0;
  for (size_t i = 0; i < ra.dst_to_src.size(); ++i) same += ra.dst_to_src[i] == rb.dst_to_src[i];
  EXPECT_GT(double(same) / double(ra.dst_to_src.size()), 0.95);
}

// A bottle standing on z = 0 (parts bottom, body, shoulder, neck, top):
// body radius r_body (mm) up to z_body, a conical shoulder up to z_neck, the
// neck (radius 14 mm) up to `height`; x stretched by `ellipse` (so the
// horizontal principal axes are defined), then turned by yaw and moved.
gift::TriangleMesh bottle(double r_body, double z_body, double z_neck, double height, double ellipse, double yaw,
                          const Eigen::Vector3d& t, std::uint64_t seed) {
  const double mm = 1e-3;
  gift::RevolutionProfile p;
  p.knots = {{0, 0, true},
             {r_body * mm, 0, true},
             {r_body * mm, z_body * mm, false},
             {14 * mm, z_neck * mm, false},
             {14 * mm, (height - 2) * mm, false},
             {0, height * mm, true}};
  p.edge_part = {0, 1, 2, 3, 4};
  gift::RevolutionMeshOptions mo;
  mo.target_vertices = 1500;
  mo.seed = seed;
  gift::TriangleMesh m = gift::mesh_revolution(p, gift::category_info(gift::ObjectCategory::kBottles).parts, {}, mo).mesh;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    Eigen::Vector3d v = m.V.row(i).transpose();
    v.x() *= ellipse;
    m.V.row(i) = (R * v + t).transpose();
  }
  m.name = "bottle";
  return m;
}

// Mean matched SRC height (mm) of the DST vertices within 3 mm of dst_z_mm.
double source_height_mm(const gift::TriangleMesh& src, const gift::TriangleMesh& dst, const std::vector<int>& dst_to_src,
                        double dst_z_mm) {
  double s = 0;
  int n = 0;
  for (Eigen::Index i = 0; i < dst.V.rows(); ++i)
    if (std::abs(dst.V(i, 2) * 1e3 - dst_z_mm) < 3) s += src.V(dst_to_src[size_t(i)], 2) * 1e3, ++n;
  return n ? s / n : -1.0;
}

gift::AlignedMapOptions bottle_options(bool profile) {
  gift::AlignedMapOptions o;
  o.k_init = 20;
  o.zoomout.k_final = 40;
  o.profile = profile;
  return o;
}

TEST(AlignedMap, TheProfileWarpCarriesTheBodyMiddleToTheBodyMiddle) {
  // Demo: body to 150 mm of 280 (neck 95 mm); test: body to 200 of 270 (neck 45).
  // Body middles 75 and 100 mm (the same fraction of the height: 72 mm).
  const gift::TriangleMesh demo = bottle(30, 150, 185, 280, 1.0, 0.0, Eigen::Vector3d(0.4, 0.1, 0), 3);
  const gift::TriangleMesh test = bottle(33, 200, 225, 270, 1.0, 0.7, Eigen::Vector3d(0.6, -0.1, 0), 4);
  const gift::LaplaceBasis bd = gift::compute_laplace_basis(demo, 40), bt = gift::compute_laplace_basis(test, 40);
  const gift::AlignedMapResult warped = gift::aligned_point_map(demo, bd, test, bt, bottle_options(true));
  const gift::AlignedMapResult affine = gift::aligned_point_map(demo, bd, test, bt, bottle_options(false));
  ASSERT_EQ(warped.chamfer_m.size(), 4u) << "upright: two affine and two warped candidates";
  ASSERT_EQ(affine.chamfer_m.size(), 2u);
  EXPECT_TRUE(warped.warped[size_t(warped.chosen)]) << "the warped fit has the lower chamfer";
  // Where the test body's middle (100 mm) and its quarters come from:
  // the demo's body at the same fraction (75, 37.5, 112.5 mm), through
  // the warp and ZoomOut (which pulls the upper body back by ~10 mm).
  const double h_warped = source_height_mm(demo, test, warped.dst_to_src, 100.0);
  const double h_affine = source_height_mm(demo, test, affine.dst_to_src, 100.0);
  EXPECT_NEAR(h_warped, 75.0, 8.0);
  EXPECT_GT(h_affine, 90.0) << "the affine map is near the same height (the case the warp fixes)";
  EXPECT_NEAR(source_height_mm(demo, test, warped.dst_to_src, 50.0), 37.5, 8.0);
  EXPECT_NEAR(source_height_mm(demo, test, warped.dst_to_src, 150.0), 112.5, 15.0);
  EXPECT_NEAR(source_height_mm(demo, test, warped.init_dst_to_src, 150.0), 112.5, 10.0) << "before ZoomOut (slices ~6 mm)";
}

TEST(AlignedMap, MovingBothBottlesKeepsTheWarpedMap) {
  const gift::TriangleMesh demo_a = bottle(30, 150, 185, 280, 1.15, 0.0, Eigen::Vector3d(0.4, 0.1, 0), 3);
  const gift::TriangleMesh test_a = bottle(33, 200, 225, 270, 1.15, 0.7, Eigen::Vector3d(0.6, -0.1, 0), 4);
  gift::TriangleMesh demo_b = demo_a, test_b = test_a;  // same vertices, both turned about z and moved
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t(-0.2, 0.3, 0.05);
  for (gift::TriangleMesh* m : {&demo_b, &test_b})
    for (Eigen::Index i = 0; i < m->V.rows(); ++i) m->V.row(i) = (R * m->V.row(i).transpose() + t).transpose();
  const gift::LaplaceBasis bda = gift::compute_laplace_basis(demo_a, 40), bta = gift::compute_laplace_basis(test_a, 40);
  const gift::LaplaceBasis bdb = gift::compute_laplace_basis(demo_b, 40), btb = gift::compute_laplace_basis(test_b, 40);
  const gift::AlignedMapResult ra = gift::aligned_point_map(demo_a, bda, test_a, bta, bottle_options(true));
  const gift::AlignedMapResult rb = gift::aligned_point_map(demo_b, bdb, test_b, btb, bottle_options(true));
  EXPECT_EQ(ra.chosen, rb.chosen);
  // The same correspondence up to vertex neighbours: matched SRC vertices within 3 mm.
  int close = 0;
  for (size_t i = 0; i < ra.dst_to_src.size(); ++i)
    close += (demo_a.V.row(ra.dst_to_src[i]) - demo_a.V.row(rb.dst_to_src[i])).norm() < 3e-3;
  EXPECT_GT(double(close) / double(ra.dst_to_src.size()), 0.95);
}

TEST(AlignedMap, AScaledCopyKeepsTheAffineMap) {
  const gift::TriangleMesh demo = bottle(30, 150, 185, 280, 1.15, 0.0, Eigen::Vector3d(0.4, 0.1, 0), 3);
  gift::TriangleMesh copy = demo;  // scaled about the table point below the centroid: 1.2 across, 0.8 up
  const Eigen::Vector3d c = demo.V.colwise().mean().transpose();
  for (Eigen::Index i = 0; i < copy.V.rows(); ++i) {
    const Eigen::Vector3d d = demo.V.row(i).transpose() - Eigen::Vector3d(c.x(), c.y(), 0);
    copy.V.row(i) = (Eigen::Vector3d(c.x(), c.y(), 0) + Eigen::Vector3d(1.2 * d.x(), 1.2 * d.y(), 0.8 * d.z())).transpose();
  }
  const gift::LaplaceBasis bd = gift::compute_laplace_basis(demo, 40), bc = gift::compute_laplace_basis(copy, 40);
  const gift::AlignedMapResult ra = gift::aligned_point_map(demo, bd, copy, bc, bottle_options(false));
  const gift::AlignedMapResult rw = gift::aligned_point_map(demo, bd, copy, bc, bottle_options(true));
  EXPECT_NEAR(rw.rotation_rad, ra.rotation_rad, 1e-9);
  // Both maps near the identity (vertex i is the copy of vertex i) and near each other (10 mm ~ 1.5 edges).
  int near_own = 0, agree = 0;
  for (size_t i = 0; i < rw.dst_to_src.size(); ++i) {
    near_own += (demo.V.row(rw.dst_to_src[i]) - demo.V.row(Eigen::Index(i))).norm() < 10e-3;
    agree += (demo.V.row(rw.dst_to_src[i]) - demo.V.row(ra.dst_to_src[i])).norm() < 10e-3;
  }
  EXPECT_GT(double(near_own) / double(rw.dst_to_src.size()), 0.9);
  EXPECT_GT(double(agree) / double(rw.dst_to_src.size()), 0.9);
}

TEST(AlignedMap, NonFiniteUpIsAnInputError) {
  const gift::TriangleMesh demo = block(0.10, 0.06, 0.035, 0.0, 0.45, 0.15);
  const gift::LaplaceBasis bd = gift::compute_laplace_basis(demo, 30);
  gift::AlignedMapOptions o = small();
  o.up_W = Eigen::Vector3d(NAN, 0, 1);
  EXPECT_THROW(gift::aligned_point_map(demo, bd, demo, bd, o), gift::InputError);
}

}  // namespace
