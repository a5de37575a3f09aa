#include "gift/core/pose_text.h"

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

TEST(PoseText, ParsesSevenNumbers) {
  const DualQuaternion x = parse_pose("0.1 -0.2 0.3 0.7071067811865476 0 0.7071067811865476 0", "p");
  EXPECT_TRUE(x.translation().isApprox(Eigen::Vector3d(0.1, -0.2, 0.3)));
  EXPECT_NEAR(x.rotation().w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(x.rotation().y(), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(x.is_unit(1e-15));
}

TEST(PoseText, FormatRoundTrips) {
  std::mt19937_64 rng(31);
  for (int i = 0; i < 500; ++i) {
    const DualQuaternion x = testing::random_pose(rng);
    EXPECT_POSE_NEAR(parse_pose(format_pose(x), "round trip"), x, 1e-8);
  }
}

TEST(PoseText, FormatHasNoNegativeZero) {
  EXPECT_EQ(format_pose(DualQuaternion::identity()), "0 0 0 1 0 0 0");
  const DualQuaternion x(Eigen::Quaterniond(-1, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0));
  EXPECT_EQ(format_pose(x), "0 0 0 -1 0 0 0");
}

void expect_rejected(const std::string& text, const std::string& fragment) {
  try {
    parse_pose(text, "pose '--goal'");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pose '--goal'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(PoseText, RejectsBadPoses) {
  expect_rejected("0 0 0 1 0 0", "expected 7 numbers");
  expect_rejected("0 0 0 1 0 0 0 0", "expected 7 numbers");
  expect_rejected("", "got 0");
  expect_rejected("0 0 x 1 0 0 0", "'x' is not a number");
  expect_rejected("0 0 0.5m 1 0 0 0", "'0.5m' is not a number");
  expect_rejected("0 0 nan 1 0 0 0", "not finite");
  expect_rejected("0 0 0 inf 0 0 0", "not finite");
  expect_rejected("0 0 0 0 0 0 0", "is zero");
  expect_rejected("0 0 0 1 1 0 0", "norm 1.41421356");
  expect_rejected("0 0 0 0.999 0 0 0", "not 1 within");
  expect_rejected("0 0 1e999 1 0 0 0", "out of range");
}

TEST(PoseText, AcceptsTinyNormErrorAndRenormalises) {
  // 0.7071 has |q| = 0.99999 (within 1e-4): the same rotation, made unit.
  const DualQuaternion x = parse_pose("0 0 0 0.7071 0.7071 0 0", "p");
  EXPECT_TRUE(x.is_unit(1e-15));
  EXPECT_NEAR(x.rotation().w(), std::sqrt(0.5), 1e-15);
}

}  // namespace
}  // namespace gift
