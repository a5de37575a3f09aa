// Depth capture through the MuJoCo robot (OSMesa rendering: not a `fast`
// test, Mesa is slow and leak-noisy under the sanitizers).
#include <gtest/gtest.h>

#include "sim/backend/mujoco_robot.h"
#include "sim/world/mjcf_model.h"
#include "tests/sim/backend/test_arm.h"

namespace sim {
namespace {

using gift::StatusCode;

ModelPtr arm_model(bool with_block = false) {
  static ModelPtr without = load_mjcf_string(testing::test_arm_mjcf(false), "test_arm_noblock.xml");
  return without;
}

TEST(MujocoRobot, DepthCaptureFromTheWristCamera) {
  MujocoRobot robot(arm_model(false));
  gift::DepthImage image;
  EXPECT_EQ(robot.capture_depth(image).code, StatusCode::kNotReady);  // not started
  ASSERT_TRUE(robot.start().ok());
  const gift::Status s = robot.capture_depth(image);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(image.width(), 640);
  ASSERT_EQ(image.height(), 480);
  ASSERT_EQ(image.depth_m.size(), 640u * 480u);
  // The camera on the palm looks down at the table (0.1 m top) from about
  // 0.45 m: most pixels valid, at 0.2 .. 0.6 m.
  int valid = 0;
  for (float z : image.depth_m) {
    if (z > 0.0f) {
      ++valid;
      EXPECT_GT(z, 0.15f);
      EXPECT_LT(z, 0.8f);
    }
  }
  EXPECT_GT(valid, int(0.5 * image.depth_m.size()));
  EXPECT_EQ(image.t_s, robot.time_s());
  // X_WC is the camera's optical frame near the palm: within 0.3 m of the TCP.
  EXPECT_LT(gift::translation_distance(image.X_WC, robot.tcp_pose()), 0.3);
}

TEST(MujocoRobot, ARestartedTrialCapturesTheSameNoisyImages) {
  MujocoRobot robot(arm_model(false));
  std::vector<std::vector<float>> first;
  for (int trial = 0; trial < 2; ++trial) {
    ASSERT_TRUE(robot.start().ok());
    for (int k = 0; k < 2; ++k) {
      gift::DepthImage image;
      ASSERT_TRUE(robot.capture_depth(image).ok());
      if (trial == 0) {
        first.push_back(image.depth_m);
      } else {
        EXPECT_EQ(image.depth_m, first[size_t(k)]) << "frame " << k;
      }
    }
  }
  EXPECT_NE(first[0], first[1]);  // noise differs from frame to frame
}

}  // namespace
}  // namespace sim
