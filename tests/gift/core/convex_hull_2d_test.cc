#include "gift/core/convex_hull_2d.h"

#include <random>

#include <gtest/gtest.h>

namespace gift {
namespace {

TEST(ConvexHull2d, SquareWithInteriorDuplicateAndCollinearPoints) {
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5},
                                          {1, 1}, {0.5, 0}, {0.2, 0.7}, {0, 0}};
  const std::vector<Eigen::Vector2d> h = convex_hull_2d(p);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], Eigen::Vector2d(0, 0));  // lowest-leftmost first, counter-clockwise
  EXPECT_EQ(h[1], Eigen::Vector2d(1, 0));
  EXPECT_EQ(h[2], Eigen::Vector2d(1, 1));
  EXPECT_EQ(h[3], Eigen::Vector2d(0, 1));
}

TEST(ConvexHull2d, EveryPointIsInsideAndEveryTurnIsCounterClockwise) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector2d> p(500);
  for (auto& q : p) q = Eigen::Vector2d(g(rng), 0.3 * g(rng));
  const std::vector<Eigen::Vector2d> h = convex_hull_2d(p);
  ASSERT_GE(h.size(), 3u);
  for (size_t i = 0; i < h.size(); ++i) {
    EXPECT_GT(cross_2d(h[i], h[(i + 1) % h.size()], h[(i + 2) % h.size()]), 0.0);
    for (const auto& q : p) EXPECT_GE(cross_2d(h[i], h[(i + 1) % h.size()], q), -1e-12);
  }
}

TEST(ConvexHull2d, FewerThanThreeDistinctPointsComeBackDistinct) {
  EXPECT_EQ(convex_hull_2d({{1, 2}, {1, 2}, {1, 2}}).size(), 1u);
  EXPECT_EQ(convex_hull_2d({{0, 0}, {1, 0}, {0, 0}}).size(), 2u);
  EXPECT_TRUE(convex_hull_2d({}).empty());
}

}  // namespace
}  // namespace gift
