#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/perception/dbscan.h"

namespace {

// n points on a 1 mm grid patch of a plane at `origin`.
Eigen::Matrix3Xd patch(const Eigen::Vector3d& origin, int side) {
  Eigen::Matrix3Xd p(3, side * side);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) p.col(i * side + j) = origin + Eigen::Vector3d(0.001 * i, 0.001 * j, 0);
  return p;
}

TEST(Dbscan, SeparatesPatchesFartherApartThanEpsAndMarksIsolatedPointsNoise) {
  const Eigen::Matrix3Xd a = patch({0, 0, 0}, 20), b = patch({0.03, 0, 0}, 20);  // 1.1 cm gap
  Eigen::Matrix3Xd all(3, a.cols() + b.cols() + 1);
  all << a, b, Eigen::Vector3d(0.5, 0.5, 0.5);
  int n = 0;
  const std::vector<int> label = gift::dbscan(all, {0.003, 5}, &n);
  EXPECT_EQ(n, 2);
  for (int i = 0; i < a.cols(); ++i) EXPECT_EQ(label[size_t(i)], 0);
  for (int i = 0; i < b.cols(); ++i) EXPECT_EQ(label[size_t(a.cols() + i)], 1);
  EXPECT_EQ(label.back(), -1);
  // An eps larger than the gap joins them.
  gift::dbscan(all, {0.012, 5}, &n);
  EXPECT_EQ(n, 1);
}

TEST(Dbscan, PartitionDoesNotDependOnPointOrder) {
  Eigen::Matrix3Xd all(3, 800);
  all << patch({0, 0, 0}, 20), patch({0.0, 0.05, 0.01}, 20);
  std::vector<int> perm(800);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  Eigen::Matrix3Xd shuffled(3, 800);
  for (int i = 0; i < 800; ++i) shuffled.col(i) = all.col(perm[size_t(i)]);
  const std::vector<int> l1 = gift::dbscan(all, {0.0015, 4});
  const std::vector<int> l2 = gift::dbscan(shuffled, {0.0015, 4});
  // Same partition: two points share a label in one iff they do in the other.
  for (int i = 0; i < 800; i += 7)
    for (int j = 0; j < 800; j += 11)
      EXPECT_EQ(l1[size_t(perm[size_t(i)])] == l1[size_t(perm[size_t(j)])], l2[size_t(i)] == l2[size_t(j)]);
}

TEST(Dbscan, BadOptionsAreInputErrors) {
  const Eigen::Matrix3Xd p = patch({0, 0, 0}, 3);
  EXPECT_THROW(gift::dbscan(p, {0.0, 3}), gift::InputError);
  EXPECT_THROW(gift::dbscan(p, {0.01, 0}), gift::InputError);
  int n = -1;
  EXPECT_TRUE(gift::dbscan(Eigen::Matrix3Xd(3, 0), {0.01, 3}, &n).empty());
  EXPECT_EQ(n, 0);
}

}  // namespace
