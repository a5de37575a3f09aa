// The sim extension of the remote protocol (docs/remote-protocol.md "Sim
// extension") against a RobotServer thread on 127.0.0.1: a remote trial
// world sees exactly the in-process world (bit-identical true poses, the
// same verdict), names that are not plain names and foreign scenarios are
// refused with the server still serving, a plain scene answers
// "unsupported", the hold keeps the free bodies still, and exact
// dual-quaternion pose rows round-trip bit for bit. MuJoCo only, no OSMesa.
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/remote/curve_keys.h"
#include "gift/remote/protocol.h"
#include "gift/remote/remote_robot.h"
#include "sim/pipeline/trial_world.h"
#include "sim/remote/remote_trial_world.h"
#include "sim/remote/robot_server.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/world/mjcf_model.h"
#include "tests/sim/scenario/scenario_test_support.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using gift::remote::Message;
using gift::remote::MessageType;
using nlohmann::json;

const std::string kSource = GIFT_SOURCE_DIR;
const std::string kScenario = testing::scenario_path("d4_button.yaml");

using testing::objects_dir;  // tests/sim/scenario/scenario_test_support.h

std::string keys_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "/gift_sim_extension_keys_" + std::to_string(::getpid());
    fs::remove_all(d);
    gift::remote::make_key_directory(d);
    return d;
  }();
  return dir;
}

struct ServerThread {
  explicit ServerThread(bool trials) {
    RobotServerOptions o;
    o.bind = "tcp://127.0.0.1:*";
    o.keys_dir = keys_dir();
    o.log = [](const std::string&) {};
    if (trials) {
      o.scenarios_dir = kSource + "/scenarios";
      o.objects_dir = objects_dir();
    }
    server = std::make_unique<RobotServer>(std::make_unique<MujocoRobot>(load_mjcf_file(kSource + "/scenes/table.xml")), o);
    thread = std::thread([this] { server->run(); });
  }
  ~ServerThread() {
    server->request_stop();
    thread.join();
  }
  std::unique_ptr<RobotServer> server;
  std::thread thread;
};

gift::remote::ClientOptions client_options() {
  gift::remote::ClientOptions c;
  c.keys_dir = keys_dir();
  c.link_timeout_s = 0.5;  // a loaded machine
  return c;
}

// One sim-extension round trip: the Status (an error reply names its error).
gift::Status ask(gift::remote::RemoteRobot& robot, MessageType type, json header, json* reply_header = nullptr) {
  Message req, reply;
  req.type = uint16_t(type);
  req.header = std::move(header);
  gift::Status s = robot.call(req, reply, 0.5);
  if (s.ok()) s = gift::remote::get_status(reply.header);
  if (reply_header) *reply_header = reply.header;
  return s;
}

TEST(SimExtension, RemoteTrialWorldIsTheInProcessWorld) {
  ASSERT_TRUE(fs::exists(objects_dir() + "/objects.txt")) << "build gift_objects first";
  const ScenarioSpec spec = load_scenario(kScenario);
  ServerThread server(true);
  gift::remote::RemoteRobot robot(server.server->endpoint(), client_options());
  EXPECT_EQ(robot.welcome().value("sim_extension", 0), gift::remote::kSimExtensionVersion);
  for (unsigned seed : {2u, 5u}) {  // one server, several trials (what `gift run --backend` does)
    const std::string object = spec.test_objects[seed % spec.test_objects.size()];
    RemoteTrialWorld remote(robot, spec, object, seed);
    MujocoTrial local(spec, object, seed, objects_dir());
    ASSERT_TRUE(robot.start().ok());
    ASSERT_TRUE(local.robot->start().ok());
    const std::vector<PlacedPose> a = local.world.placed(), b = remote.placed();
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GE(a.size(), 2u);  // the test object and distractors
    EXPECT_EQ(b.front().name, object);
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].name, b[i].name);
      EXPECT_EQ(a[i].category, b[i].category);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(a[i].p_WO[k], b[i].p_WO[k]) << a[i].name;  // bit-identical
      EXPECT_EQ(a[i].q_WO.coeffs(), b[i].q_WO.coeffs()) << a[i].name;
    }
    EXPECT_EQ(remote.resting_poses().size(), a.size());
    // The same motion on both: the same clock and the same verdict (the button is not pressed).
    ASSERT_TRUE(robot.wait(0.3).ok());
    ASSERT_TRUE(local.robot->wait(0.3).ok());
    EXPECT_EQ(remote.time_s(), local.world.time_s());
    const Verdict vl = local.world.verdict(), vr = remote.verdict();
    EXPECT_FALSE(vl.success);
    EXPECT_EQ(vr.success, vl.success);
    EXPECT_EQ(vr.failure_reason, vl.failure_reason);
    EXPECT_EQ(vr.figures, vl.figures);
  }
}

TEST(SimExtension, HoldKeepsTheFreeBodiesStill) {
  const ScenarioSpec spec = load_scenario(kScenario);
  ServerThread server(true);
  gift::remote::RemoteRobot robot(server.server->endpoint(), client_options());
  RemoteTrialWorld world(robot, spec, spec.test_objects.front(), 1);
  ASSERT_TRUE(robot.start().ok());
  ASSERT_TRUE(world.hold_objects(true).ok());
  const std::vector<PlacedPose> before = world.placed();
  ASSERT_TRUE(robot.wait(0.5).ok());
  const std::vector<PlacedPose> held = world.placed();
  // Pinned: the same qpos (the body poses are recomputed from it: 1e-16 rounding).
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_LT((before[i].p_WO - held[i].p_WO).norm(), 1e-12) << before[i].name;
    EXPECT_LT((before[i].q_WO.coeffs() - held[i].q_WO.coeffs()).norm(), 1e-12) << before[i].name;
  }
  // Released: physics runs on, and the flat-bottomed objects settle (what the hold prevents).
  EXPECT_TRUE(world.hold_objects(false).ok());
  EXPECT_TRUE(robot.wait(0.5).ok());
  const std::vector<PlacedPose> free = world.placed();
  double moved_m = 0.0;
  for (size_t i = 0; i < before.size(); ++i) moved_m = std::max(moved_m, (free[i].p_WO - held[i].p_WO).norm());
  EXPECT_GT(moved_m, 1e-9);
}

TEST(SimExtension, OnlyPlainNamesOfTheServersScenarios) {
  const ScenarioSpec spec = load_scenario(kScenario);
  ServerThread server(true);
  gift::remote::RemoteRobot robot(server.server->endpoint(), client_options());
  const json good = {{"scenario", "d4_button"}, {"object", spec.test_objects.front()}, {"seed", 1}};
  for (const json& bad : {json{{"scenario", "../scenarios/d4_button"}, {"object", "button_boxes_01"}, {"seed", 1}},
                          json{{"scenario", "/etc/passwd"}, {"object", "button_boxes_01"}, {"seed", 1}},
                          json{{"scenario", "d4_button.yaml"}, {"object", "button_boxes_01"}, {"seed", 1}},
                          json{{"scenario", "d4_button"}, {"object", "a;rm -rf x"}, {"seed", 1}},
                          json{{"scenario", "d4_button"}, {"object", "button_boxes_01"}, {"seed", -1}},
                          json{{"scenario", "d4_button"}, {"object", "button_boxes_01"}},
                          json{{"scenario", "no_such_scenario"}, {"object", "button_boxes_01"}, {"seed", 1}},
                          json{{"scenario", "d4_button"}, {"scenario_fnv1a64", "0000000000000000"},
                               {"object", "button_boxes_01"}, {"seed", 1}}}) {
    const gift::Status s = ask(robot, MessageType::kSimTrial, bad);
    EXPECT_FALSE(s.ok()) << bad.dump();
    EXPECT_NE(s.message().find("bad_field"), std::string::npos) << s.message();
  }
  // An unknown object is a trial the server cannot build: refused, not a crash.
  const gift::Status unknown =
      ask(robot, MessageType::kSimTrial, {{"scenario", "d4_button"}, {"object", "nobody_99"}, {"seed", 1}});
  EXPECT_EQ(unknown.code, gift::StatusCode::kInvalidArgument) << unknown.message();
  // Still serving: the good trial builds, and its digest is the client's file's.
  json reply;
  ASSERT_TRUE(ask(robot, MessageType::kSimTrial, good, &reply).ok());
  EXPECT_EQ(reply.value("scenario_fnv1a64", std::string()), file_digest(kScenario));
}

TEST(SimExtension, PlainSceneAnswersUnsupported) {
  ServerThread server(false);
  gift::remote::RemoteRobot robot(server.server->endpoint(), client_options());
  EXPECT_FALSE(robot.welcome().value("trials", true));
  const gift::Status verdict = ask(robot, MessageType::kSimVerdict, json::object());
  EXPECT_NE(verdict.message().find("unsupported"), std::string::npos) << verdict.message();
  const gift::Status trial =
      ask(robot, MessageType::kSimTrial, {{"scenario", "d4_button"}, {"object", "button_boxes_01"}, {"seed", 1}});
  EXPECT_NE(trial.message().find("unsupported"), std::string::npos) << trial.message();
  EXPECT_THROW(RemoteTrialWorld(robot, load_scenario(kScenario), "button_boxes_01", 1), gift::InputError);
  // The hold works on any MuJoCo scene; the robot still answers.
  EXPECT_TRUE(ask(robot, MessageType::kSimHoldObjects, {{"on", true}}).ok());
  EXPECT_FALSE(ask(robot, MessageType::kSimHoldObjects, {{"on", "yes"}}).ok());
  EXPECT_TRUE(robot.start().ok());
  gift::RobotState st;
  EXPECT_TRUE(robot.read_state(st).ok());
  // sim.placed on a plain scene: every free body with its raw free-joint qpos.
  json placed;
  ASSERT_TRUE(ask(robot, MessageType::kSimPlaced, json::object(), &placed).ok());
  const ModelPtr model = load_mjcf_file(kSource + "/scenes/table.xml");
  int free_joints = 0;
  for (int j = 0; j < model->njnt; ++j) free_joints += model->jnt_type[j] == mjJNT_FREE;
  ASSERT_EQ(int(placed["objects"].size()), free_joints);
  for (const json& o : placed["objects"]) EXPECT_EQ(o["qpos"].size(), 7u) << o.dump();
}

TEST(SimExtension, ExactPoseRowsRoundTripBitForBit) {
  gift::PoseTrajectory t;
  for (int i = 0; i < 50; ++i) {
    const double a = 0.37 * i;
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d(1, 2, 3).normalized()));
    t.push_back({0.01 * i, gift::DualQuaternion::from_position_quaternion(Eigen::Vector3d(0.4 + 0.001 * i, -0.1, 0.3), q) *
                               gift::DualQuaternion::from_translation(Eigen::Vector3d(1e-3 * a, 0, 0))});
  }
  Message exact, plain;
  gift::remote::put_pose_trajectory(exact, t, true);
  gift::remote::put_pose_trajectory(plain, t, false);
  const gift::PoseTrajectory e = gift::remote::get_pose_trajectory(exact);
  const gift::PoseTrajectory p = gift::remote::get_pose_trajectory(plain);
  ASSERT_EQ(e.size(), t.size());
  int plain_differs = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(e[i].X_WG.coeffs(), t[i].X_WG.coeffs()) << i;
    EXPECT_TRUE(gift::same_pose(p[i].X_WG, t[i].X_WG, 1e-12)) << i;
    plain_differs += p[i].X_WG.coeffs() != t[i].X_WG.coeffs();
  }
  // Why the extension exists: (x, y, z, q) alone loses the last bits somewhere.
  EXPECT_GT(plain_differs, 0);
  // A dual quaternion that is not the row's pose is refused.
  Message tampered = exact;
  double dw;
  std::memcpy(&dw, &tampered.payload[12 * sizeof(double)], sizeof dw);
  dw += 1e-3;
  std::memcpy(&tampered.payload[12 * sizeof(double)], &dw, sizeof dw);
  EXPECT_THROW(gift::remote::get_pose_trajectory(tampered), gift::remote::ProtocolError);
  // The state's X_WG_dq likewise.
  gift::RobotState st;
  st.joints.q = st.joints.qd = Eigen::VectorXd::Zero(7);
  st.X_WG = t[7].X_WG;
  EXPECT_EQ(gift::remote::robot_state_from_json(gift::remote::robot_state_to_json(st)).X_WG.coeffs(), st.X_WG.coeffs());
}

}  // namespace
}  // namespace sim
