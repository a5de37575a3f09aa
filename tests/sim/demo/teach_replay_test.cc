#include "sim/demo/kinesthetic_teacher.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "sim/demo/replay.h"
#include "sim/world/mjcf_model.h"

namespace sim {
namespace {

const std::string kScene = std::string(GIFT_SOURCE_DIR) + "/scenes/table.xml";
const std::string kWaypoints = std::string(GIFT_SOURCE_DIR) + "/scenarios/teach/table_pick_place.txt";

TEST(TeachReplay, PickAndPlaceRoundTrip) {
  const std::vector<Waypoint> wps = read_waypoints(kWaypoints);
  const TeachResult taught = teach(kScene, wps);
  ASSERT_TRUE(taught.status.ok()) << taught.status.message();
  const Demonstration& demo = taught.demo;
  EXPECT_NEAR(demo.poses.back().t_s, wps.back().t_s + 0.5, 0.011);
  ASSERT_EQ(demo.events.size(), 2u);
  std::printf("max hand offset %.1f mm\n", 1e3 * taught.max_hand_offset_m);
  // The arm followed the hand: the recording passes near every waypoint.
  for (const Waypoint& w : wps) {
    const size_t k = size_t(std::lround(w.t_s * demo.rate_hz));
    EXPECT_LT(gift::translation_distance(demo.poses[k].X_WG, w.X_WG), 0.01) << "t = " << w.t_s;
  }
  // The block was held while carried (t = 6..7.8 s) and released at the end.
  EXPECT_TRUE(demo.object_held[size_t(7.0 * demo.rate_hz)]);
  EXPECT_FALSE(demo.object_held.back());
  // The environment's force on the tool is recorded per pose: nothing touches
  // the carried block in the air (its weight is not a contact force).
  ASSERT_EQ(demo.contact_force_W.size(), demo.poses.size());
  EXPECT_LT(demo.contact_force_W[size_t(7.0 * demo.rate_hz)].norm(), 0.5);

  // File round trip.
  std::stringstream file;
  write_demonstration(file, demo);
  const Demonstration back = read_demonstration(file, "demo");
  EXPECT_EQ(back.scene, kScene);
  ASSERT_EQ(back.poses.size(), demo.poses.size());
  ASSERT_EQ(back.events.size(), demo.events.size());
  EXPECT_EQ(back.object_held, demo.object_held);
  ASSERT_EQ(back.contact_force_W.size(), demo.contact_force_W.size());
  for (size_t i = 0; i < demo.poses.size(); i += 37)
    EXPECT_LT((back.contact_force_W[i] - demo.contact_force_W[i]).cwiseAbs().maxCoeff(), 6e-4);  // %.3f N
  for (size_t i = 0; i < demo.poses.size(); i += 97) {
    EXPECT_LT(gift::translation_distance(back.poses[i].X_WG, demo.poses[i].X_WG), 1e-8);
  }

  // Replay through the tracking controller.
  MujocoRobot robot(load_mjcf_file(kScene));
  ASSERT_TRUE(robot.start().ok());
  const ReplayResult r = replay(robot, back);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  std::printf("replay: max %.2f mm %.3f deg, mean %.2f mm %.3f deg, %d segments\n",
              1e3 * r.tracking.max_position_error_m, r.tracking.max_rotation_error_rad * 180 / M_PI,
              1e3 * r.tracking.mean_position_error_m, r.tracking.mean_rotation_error_rad * 180 / M_PI,
              r.segments);
  EXPECT_EQ(r.segments, 3);
  EXPECT_TRUE(r.notes.empty());
  EXPECT_LT(r.tracking.max_position_error_m, 0.005);
  EXPECT_LT(r.tracking.mean_position_error_m, 0.002);
  EXPECT_LT(r.tracking.max_rotation_error_rad, 1.0 * M_PI / 180);
  // The block ends where the demonstration put it.
  const int block = mj_name2id(robot.model(), mjOBJ_BODY, "object");
  mj_kinematics(robot.model(), robot.data());
  const mjtNum* p = robot.data()->xpos + 3 * block;
  EXPECT_NEAR(p[0], 0.5, 0.01);
  EXPECT_NEAR(p[1], -0.15, 0.01);
}

TEST(TeachReplay, TeachingIsDeterministic) {
  std::istringstream in(
      "1.0 0.5 0.05 0.3 0 -0.70711 0.70711 0\n"
      "1.5 0.5 0.05 0.3 0 -0.70711 0.70711 0 gripper close\n"
      "2.0 0.45 0.0 0.35 0 1 0 0 gripper open\n");
  const std::vector<Waypoint> wps = read_waypoints(in, "wp");
  const TeachResult a = teach(kScene, wps);
  const TeachResult b = teach(kScene, wps);
  ASSERT_TRUE(a.status.ok() && b.status.ok()) << a.status.message() << b.status.message();
  ASSERT_EQ(a.demo.poses.size(), b.demo.poses.size());
  for (size_t i = 0; i < a.demo.poses.size(); ++i) {
    ASSERT_EQ(a.demo.poses[i].X_WG.coeffs(), b.demo.poses[i].X_WG.coeffs()) << i;
  }
  EXPECT_EQ(a.demo.gripper_width_m, b.demo.gripper_width_m);
  // The hand moved the arm: the last pose is where the last waypoint is.
  EXPECT_LT(gift::translation_distance(a.demo.poses.back().X_WG, wps.back().X_WG), 0.005);
  EXPECT_LT(gift::rotation_angle_between(a.demo.poses.back().X_WG, wps.back().X_WG), 0.02);
}

TEST(Waypoints, RejectsMalformedLines) {
  const char* bad[] = {
      "1 0 0 0 1 0 0\n",                        // 7 numbers
      "1 0 0 0 1 0 0 0 gripper wiggle\n",       // bad action
      "0 0 0 0 1 0 0 0\n",                      // t = 0
      "1 0 0 0 1 0 0 0\n0.5 0 0 0 1 0 0 0\n",   // time goes back
      "1 0 0 0 2 0 0 0\n",                      // not a unit quaternion
      "# nothing\n",
  };
  for (const char* text : bad) {
    std::istringstream in(text);
    EXPECT_THROW(read_waypoints(in, "wp"), gift::InputError) << text;
  }
  std::istringstream good("# c\n1 0.1 0 0.3 1 0 0 0 gripper close # pick\n2 0.1 0 0.3 1 0 0 0\n");
  const auto w = read_waypoints(good, "wp");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].gripper, GripperAction::kClose);
  EXPECT_EQ(w[1].gripper, GripperAction::kNone);
}

TEST(Demonstration, NeedsASceneLine) {
  std::istringstream in("0 0 0 0 1 0 0 0\n0.01 0 0 0 1 0 0 0\n");
  EXPECT_THROW(read_demonstration(in, "demo"), gift::InputError);
}

TEST(TeachingModel, BadSceneGivesMujocoTextAndFileName) {
  const std::string path = ::testing::TempDir() + "/broken_scene.xml";
  {
    std::ofstream f(path);
    f << "<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>\n";
  }
  try {
    load_teaching_model(path);
    FAIL() << "accepted a broken scene";
  } catch (const gift::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("MuJoCo"), std::string::npos) << what;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace sim
