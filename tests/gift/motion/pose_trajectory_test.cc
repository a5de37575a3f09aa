#include "gift/motion/pose_trajectory.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "tests/support/poses.h"

namespace gift {
namespace {

PoseTrajectory parse(const std::string& text) {
  std::istringstream in(text);
  return read_pose_trajectory(in, "file 'demo.txt'");
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse(text);
    FAIL() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(PoseTrajectory, ReadsCommentsAndBlankLines) {
  const PoseTrajectory p = parse(
      "# a demo\n"
      "0 0 0 0 1 0 0 0\n"
      "\n"
      "0.5 1 2 3 1 0 0 0  # halfway\n"
      "   1.0 1 2 4 0 1 0 0\n");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[1].t_s, 0.5);
  EXPECT_TRUE(p[2].X_WG.translation().isApprox(Eigen::Vector3d(1, 2, 4)));
}

TEST(PoseTrajectory, ErrorsNameTheLine) {
  expect_error("0 0 0 0 1 0 0 0\n0.1 0 0 0 1 0 0\n", "file 'demo.txt' line 2: expected 8 numbers");
  expect_error("0 0 0 0 1 0 0 0\n0 0 0 0 1 0 0 0\n", "line 2: time 0");
  expect_error("1 0 0 0 1 0 0 0\n0.5 0 0 0 1 0 0 0\n", "does not increase");
  expect_error("0 0 0 0 2 0 0 0\n", "line 1: the quaternion");
  expect_error("0 0 0 0 1 0 0 0\n1 a 0 0 1 0 0 0\n", "line 2: 'a' is not a number");
  expect_error("nan 0 0 0 1 0 0 0\n", "line 1: 'nan' is not finite");
  expect_error("# nothing\n\n", "contains no pose");
}

TEST(PoseTrajectory, MissingFileIsAnInputError) {
  EXPECT_THROW(read_pose_trajectory("/nonexistent/demo.txt"), InputError);
}

TEST(PoseTrajectory, WriteReadRoundTrip) {
  std::mt19937_64 rng(41);
  PoseTrajectory p(50);
  for (size_t i = 0; i < p.size(); ++i) p[i] = {0.01 * i, testing::random_pose(rng)};
  const std::string path = ::testing::TempDir() + "/trajectory_round_trip.txt";
  write_pose_trajectory(path, p);
  const PoseTrajectory q = read_pose_trajectory(path);
  ASSERT_EQ(q.size(), p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(q[i].t_s, p[i].t_s, 1e-12);
    EXPECT_POSE_NEAR(q[i].X_WG, p[i].X_WG, 1e-8);
  }
  std::remove(path.c_str());
}

TEST(PoseTrajectory, CheckRejectsMalformed) {
  PoseTrajectory p = {{0.0, DualQuaternion::identity()}, {0.0, DualQuaternion::identity()}};
  EXPECT_THROW(check_pose_trajectory(p, "t"), InputError);
  EXPECT_THROW(check_pose_trajectory({}, "t"), InputError);
  p[1].t_s = 1.0;
  EXPECT_NO_THROW(check_pose_trajectory(p, "t"));
  p[1].X_WG = DualQuaternion(Eigen::Quaterniond(2, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0));
  EXPECT_THROW(check_pose_trajectory(p, "t"), InputError);
}

}  // namespace
}  // namespace gift
