// The aligned initial map between two blocks resting on a table: with the
// upright frames (default) the demo's bottom goes to the test block's
// bottom, also when the test block is as high as it is wide (its 3-D
// principal axes are then degenerate in the vertical plane); and a rigid
// motion about the vertical carries the map along (same correspondence).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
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
    EXPECT_EQ(r.chamfer_m.size(), 2u) << "upright: two candidates";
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

TEST(AlignedMap, NonFiniteUpIsAnInputError) {
  const gift::TriangleMesh demo = block(0.10, 0.06, 0.035, 0.0, 0.45, 0.15);
  const gift::LaplaceBasis bd = gift::compute_laplace_basis(demo, 30);
  gift::AlignedMapOptions o = small();
  o.up_W = Eigen::Vector3d(NAN, 0, 1);
  EXPECT_THROW(gift::aligned_point_map(demo, bd, demo, bd, o), gift::InputError);
}

}  // namespace
