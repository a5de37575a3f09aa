// A small region pulled back by a point map that misses it: the demo region
// is dilated by the smallest listed radius whose pull-back has enough
// vertices; dilation is monotone in the radius, the identity at 0, and
// invariant under a rigid motion of the demo vertices.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/pipeline/grown_transfer.h"
#include "tests/support/poses.h"

namespace {

// n demo vertices on the x axis, 1 mm apart.
Eigen::Matrix3Xd line(int n) {
  Eigen::Matrix3Xd P = Eigen::Matrix3Xd::Zero(3, n);
  for (int i = 0; i < n; ++i) P(0, i) = 0.001 * i;
  return P;
}

// The region: the last k vertices (the "nib" at one end), value 1.
Eigen::VectorXd end_region(int n, int k) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f.tail(k).setOnes();
  return f;
}

// A point map onto every step-th demo vertex below `below` (never into the end).
std::vector<int> sparse_map(int step, int below) {
  std::vector<int> m;
  for (int j = 0; j < below; j += step) m.push_back(j);
  return m;
}

TEST(DilatedRegion, RadiusZeroIsTheIdentityAndGrowthIsMonotone) {
  const Eigen::Matrix3Xd P = line(100);
  Eigen::VectorXd f = end_region(100, 3);
  f[10] = 0.3;  // below delta: does not spread
  EXPECT_TRUE(gift::dilated_region(P, f, 0.5, 0.0).isApprox(f));
  Eigen::VectorXd prev = f;
  for (const double r : {0.0015, 0.0045, 0.0105, 0.0305}) {
    const Eigen::VectorXd g = gift::dilated_region(P, f, 0.5, r);
    for (int k = 0; k < 100; ++k) {
      EXPECT_GE(g[k], prev[k]) << "r " << r << " vertex " << k;
      // Within r of the region (vertex 97 at 97 mm): its value; else unchanged.
      const bool near = 0.001 * (97 - k) <= r + 1e-12;
      EXPECT_DOUBLE_EQ(g[k], near ? 1.0 : f[k]) << "r " << r << " vertex " << k;
    }
    prev = g;
  }
  const Eigen::VectorXd wide = gift::dilated_region(P, f, 0.5, 0.0305);
  EXPECT_DOUBLE_EQ(wide[10], 0.3);
  EXPECT_DOUBLE_EQ(wide[11], 0.0);  // 0.3 < delta did not spread onto 11
}

TEST(GrownTransfer, TakesTheSmallestRadiusWhosePullBackHasEnoughVertices) {
  const Eigen::Matrix3Xd P = line(100);
  const Eigen::VectorXd f = end_region(100, 3);    // demo vertices 97..99
  const std::vector<int> map = sparse_map(2, 90);  // new vertices hit 0, 2, ..., 88
  const std::vector<double> radii = {0.0025, 0.0045, 0.0085, 0.0165};
  const gift::GrownTransfer g = gift::grown_point_map_transfer(P, f, map, 0.5, 3, radii);
  // 8.5 mm reaches down to vertex 89 (none hit); 16.5 mm to 81: 82, 84, 86, 88 hit.
  EXPECT_DOUBLE_EQ(g.radius_m, 0.0165);
  EXPECT_EQ(g.vertices, 4);
  EXPECT_EQ(g.demo_vertices, 3 + 16);
  ASSERT_EQ(g.values.size(), Eigen::Index(map.size()));
  for (size_t i = 0; i < map.size(); ++i) EXPECT_DOUBLE_EQ(g.values[Eigen::Index(i)], g.demo_values[map[i]]);
  // The radius before it did not reach min_vertices (it is the smallest).
  const gift::GrownTransfer g8 = gift::grown_point_map_transfer(P, f, map, 0.5, 3, {0.0025, 0.0045, 0.0085});
  EXPECT_EQ(g8.vertices, 0);
  EXPECT_DOUBLE_EQ(g8.radius_m, 0.0085);  // none reached: the largest radius's, with its count
}

TEST(GrownTransfer, NotGrownWhenThePullBackAlreadySuffices) {
  const Eigen::Matrix3Xd P = line(100);
  const Eigen::VectorXd f = end_region(100, 10);
  const std::vector<int> map = sparse_map(1, 100);  // the identity: hits all 10
  const gift::GrownTransfer g = gift::grown_point_map_transfer(P, f, map, 0.5, 3, {0.002, 0.004});
  EXPECT_DOUBLE_EQ(g.radius_m, 0.0);
  EXPECT_EQ(g.vertices, 10);
  EXPECT_TRUE(g.values.isApprox(f));
}

TEST(GrownTransfer, InvariantUnderARigidMotionOfTheDemo) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Eigen::Matrix3Xd P(3, 400);
  for (int k = 0; k < 400; ++k) P.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(400);
  for (int k = 0; k < 5; ++k) f[k] = 1.0;
  std::vector<int> map;
  for (int j = 5; j < 400; j += 3) map.push_back(j);
  const gift::DualQuaternion X = gift::testing::random_pose(rng);
  Eigen::Matrix3Xd Q(3, P.cols());
  for (Eigen::Index k = 0; k < P.cols(); ++k) Q.col(k) = X.transform_point(P.col(k));
  const std::vector<double> radii = {0.005, 0.01, 0.02, 0.04};
  const gift::GrownTransfer a = gift::grown_point_map_transfer(P, f, map, 0.5, 3, radii);
  const gift::GrownTransfer b = gift::grown_point_map_transfer(Q, f, map, 0.5, 3, radii);
  EXPECT_GE(a.vertices, 3);
  EXPECT_DOUBLE_EQ(a.radius_m, b.radius_m);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_TRUE(a.values.isApprox(b.values));
}

TEST(GrownTransfer, BadInputIsNamed) {
  const Eigen::Matrix3Xd P = line(10);
  const Eigen::VectorXd f = end_region(10, 2);
  EXPECT_THROW(gift::grown_point_map_transfer(P, end_region(9, 2), {0, 1}, 0.5, 3, {0.002}), gift::InputError);
  EXPECT_THROW(gift::grown_point_map_transfer(P, f, {0, 10}, 0.5, 3, {0.002}), gift::InputError);
  EXPECT_THROW(gift::grown_point_map_transfer(P, f, {0, -1}, 0.5, 3, {0.002}), gift::InputError);
  EXPECT_THROW(gift::grown_point_map_transfer(P, f, {0, 1}, 0.5, 3, {0.004, 0.002}), gift::InputError);
  EXPECT_THROW(gift::grown_point_map_transfer(P, f, {0, 1}, 0.5, 3, {0.0}), gift::InputError);
  EXPECT_THROW(gift::grown_point_map_transfer(P, f, {0, 1}, 0.5, 3, {std::nan("")}), gift::InputError);
  EXPECT_THROW(gift::dilated_region(P, f, 0.5, -0.001), gift::InputError);
}

}  // namespace
