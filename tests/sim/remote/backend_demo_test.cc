// `gift demo record --backend tcp://127.0.0.1:PORT` (issue 9: every robot
// command, the same result either way): the robot of a `gift sim serve
// --scenarios --objects` records the D4 demonstration in its teach mode (the
// scenario's simulated hand guides it, sim.teach), the samples streamed to
// the client (teach_samples), the skill built client-side. The skill file,
// its mesh and basis, and the recording equal the in-process ones byte for
// byte (oracle perception: physics only, no OSMesa). Also through the API:
// samples arrive while the robot teaches, in robot time; a killed server
// leaves the samples received so far; teach without a person is refused.
// Not `fast` (processes, two demonstrations of ~10 s each).
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/remote/protocol.h"
#include "gift/remote/remote_robot.h"
#include "sim/pipeline/demo_record.h"
#include "sim/remote/remote_demo.h"
#include "sim/remote/server_process.h"
#include "sim/scenario/scenario_spec.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/sim/remote/remote_test_support.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using gift::remote::Message;
using gift::remote::MessageType;
using gift::testing::read_file;
using gift::testing::run_gift;
using nlohmann::json;
using testing::objects_dir;

const std::string kSource = GIFT_SOURCE_DIR;
const std::string kScenario = testing::scenario_path("d4_button.yaml");

std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "/gift_backend_demo_" + std::to_string(::getpid()) + "_" + name;
}

std::string keys_dir() { return sim::testing::test_keys_dir("backend_demo"); }

std::vector<std::string> server_args(std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {kSource + "/scenes/table.xml", "--scenarios", kSource + "/scenarios", "--objects",
                                objects_dir(), "--bind", "tcp://127.0.0.1:*", "--keys", keys_dir()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The recording without its "# scene:" line (the path of the scene file beside each skill).
std::string without_scene_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("# scene:", 0) != 0) out += line + "\n";
  return out;
}

std::string line_with(const std::string& text, const std::string& key) {
  const auto a = text.find(key);
  if (a == std::string::npos) return "";
  return text.substr(a, text.find('\n', a) - a);
}

TEST(BackendDemo, RemoteDemoRecordMatchesInProcess) {
  ASSERT_TRUE(fs::exists(objects_dir() + "/objects.txt")) << "build gift_objects first";
  const std::string local_dir = tmp("local"), remote_dir = tmp("remote");
  const std::string args = "demo record " + kScenario + " --objects " + objects_dir() + " --perception oracle --out ";
  const auto local = run_gift(args + local_dir + "/d4.json");
  ASSERT_EQ(local.exit_code, 0) << local.out << local.err;

  ServerProcess server(GIFT_BIN, server_args());
  const auto remote =
      run_gift(args + remote_dir + "/d4.json --backend " + server.endpoint() + " --keys " + keys_dir());
  ASSERT_EQ(remote.exit_code, 0) << remote.out << remote.err;
  EXPECT_TRUE(server.running());

  // The skill, its mesh and basis: the same bytes.
  const json a = json::parse(read_file(local_dir + "/d4.json"));
  const json b = json::parse(read_file(remote_dir + "/d4.json"));
  ASSERT_FALSE(a["segments"].empty());
  EXPECT_EQ(b, a);
  EXPECT_EQ(read_file(remote_dir + "/d4.json"), read_file(local_dir + "/d4.json"));
  for (const char* key : {"mesh_file", "basis_file"}) {
    ASSERT_TRUE(a.contains(key)) << key;
    const std::string f = a[key].get<std::string>();
    const std::string la = read_file(local_dir + "/" + f), rb = read_file(remote_dir + "/" + f);
    EXPECT_FALSE(la.empty()) << f;
    EXPECT_EQ(rb, la) << f;
  }
  // The recording: every sample, event and the source, to the printed digit.
  const std::string demo_a = read_file(local_dir + "/d4.demo.txt"), demo_b = read_file(remote_dir + "/d4.demo.txt");
  EXPECT_GT(demo_a.size(), 10000u);
  EXPECT_EQ(without_scene_line(demo_b), without_scene_line(demo_a));
  EXPECT_NE(demo_b.find("# scene: " + remote_dir + "/d4.scene.xml"), std::string::npos);
  EXPECT_EQ(read_file(remote_dir + "/d4.scene.xml"), read_file(local_dir + "/d4.scene.xml"));
  // The judge on the demonstration (server side remotely) and the printed figures.
  for (const char* key : {"demo verdict", "demonstration", "object ", "segments"}) {
    std::string la = line_with(local.out, key), rb = line_with(remote.out, key);
    if (std::string(key) == "demonstration") {  // "demonstration   PATH: N poses ..."
      la = la.substr(la.find(':')), rb = rb.substr(rb.find(':'));
    }
    EXPECT_FALSE(la.empty()) << key << "\n" << local.out;
    EXPECT_EQ(rb, la) << key;
  }
  EXPECT_NE(local.out.find("demo verdict    success"), std::string::npos) << local.out;
  EXPECT_NE(remote.out.find("backend         " + server.endpoint()), std::string::npos) << remote.out;
}

// Teach mode through the API: a paced server (robot time = wall time) so the
// recording lasts long enough to be streamed while it runs.
TEST(BackendDemo, SamplesStreamWhileTheRobotTeachesInRobotTime) {
  ServerProcess server(GIFT_BIN, server_args({"--real-time", "1"}));
  gift::remote::ClientOptions co;
  co.keys_dir = keys_dir();
  gift::remote::RemoteRobot robot(server.endpoint(), co);
  EXPECT_EQ(robot.welcome().value("teach", 0), 1);
  // No person yet: the plain scene refuses with a reason, and keeps serving.
  gift::remote::TeachRecording rec;
  gift::Status s = robot.teach({}, rec);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("sim.teach"), std::string::npos) << s.message();

  const ScenarioSpec spec = load_scenario(kScenario);
  TeachOptions person;
  std::unique_ptr<DemoSession> session = make_remote_demo_session(server.endpoint(), co, spec, person);
  ASSERT_TRUE(session->world().robot().start().ok());
  TeachOptions o;
  o.max_duration_s = 0.8;  // a part of the path: 80 samples at 100 Hz (t = 0 .. 0.79 s)
  int progress_calls = 0;
  o.progress = [&](double, double) { ++progress_calls; };
  // The session's teach is what `demo record` uses; the raw stream below.
  const TeachResult t = session->teach(o, "label");
  ASSERT_TRUE(t.status.ok()) << t.status.message();
  ASSERT_EQ(t.demo.poses.size(), 80u);
  for (size_t i = 0; i < t.demo.poses.size(); ++i) EXPECT_EQ(t.demo.poses[i].t_s, double(i) / 100.0) << i;
  EXPECT_EQ(t.demo.gripper_width_m.size(), 80u);
  EXPECT_EQ(t.demo.events.size(), 1u);  // "gripper close" at 0.5 s
  EXPECT_EQ(t.demo.source, "forward kinematics of site 'tcp'");

  // The same through a second client's RemoteRobot::teach: batches arrive during the teach.
  gift::remote::RemoteRobot raw(server.endpoint(), co);
  std::vector<size_t> batch_ends;
  s = raw.teach({100.0, 0.8, 0.05}, rec, [&](const gift::remote::TeachRecording& r) { batch_ends.push_back(r.samples.size()); });
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_GE(rec.stream_fetches, 3) << "0.8 s at real time, a fetch every 50 ms";
  EXPECT_GE(batch_ends.size(), 2u);
  EXPECT_EQ(rec.reply.value("end", std::string()), "max_duration");
  ASSERT_EQ(rec.samples.size(), 80u);
  // The same physics again (each teach starts the person from the demo scene's initial state).
  for (size_t i = 0; i < rec.samples.size(); ++i) {
    EXPECT_EQ(rec.samples[i].X_WG.coeffs(), t.demo.poses[i].X_WG.coeffs()) << i;
    EXPECT_EQ(rec.samples[i].gripper_width_m, t.demo.gripper_width_m[i]) << i;
  }
}

TEST(BackendDemo, KilledServerMidTeachKeepsTheSamplesReceived) {
  ServerProcess server(GIFT_BIN, server_args({"--real-time", "1"}));
  gift::remote::ClientOptions co;
  co.keys_dir = keys_dir();
  const ScenarioSpec spec = load_scenario(kScenario);
  std::unique_ptr<DemoSession> session = make_remote_demo_session(server.endpoint(), co, spec, TeachOptions{});
  ASSERT_TRUE(session->world().robot().start().ok());
  std::thread killer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    server.send_signal(SIGKILL);
  });
  const auto t0 = std::chrono::steady_clock::now();
  const TeachResult t = session->teach(TeachOptions{}, "label");  // 9 s of path at real time
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  killer.join();
  EXPECT_FALSE(t.status.ok());
  EXPECT_NE(t.status.message().find("lost"), std::string::npos) << t.status.message();
  EXPECT_LT(wall_s, 5.0);                    // stopped at the loss, not at the end of the path
  EXPECT_GT(t.demo.poses.size(), 20u);       // streamed before the kill
  EXPECT_LT(t.demo.poses.size(), 900u);
  for (size_t i = 0; i < t.demo.poses.size(); ++i) ASSERT_EQ(t.demo.poses[i].t_s, double(i) / 100.0);
}

TEST(BackendDemo, BadTeachRequestsAreRefusedAndTheServerServes) {
  ServerProcess server(GIFT_BIN, server_args());
  gift::remote::ClientOptions co;
  co.keys_dir = keys_dir();
  gift::remote::RemoteRobot robot(server.endpoint(), co);
  const auto ask = [&](MessageType type, json header) {
    Message q, r;
    q.type = uint16_t(type);
    q.header = std::move(header);
    gift::Status s = robot.call(q, r, 5.0);
    return s.ok() ? gift::remote::get_status(r.header) : s;
  };
  // Names only, never paths; a scenario the server does not have; a client file that differs.
  EXPECT_NE(ask(MessageType::kSimTeach, {{"scenario", "../d4_button"}}).message().find("bad_field"), std::string::npos);
  EXPECT_NE(ask(MessageType::kSimTeach, {{"scenario", "nope"}}).message().find("no scenario"), std::string::npos);
  EXPECT_NE(ask(MessageType::kSimTeach, {{"scenario", "d4_button"}, {"scenario_fnv1a64", "0000000000000000"}})
                .message()
                .find("differs"),
            std::string::npos);
  EXPECT_NE(ask(MessageType::kSimTeach, {{"scenario", "d4_button"}, {"grasp_force_n", -3}}).message().find("grasp_force_n"),
            std::string::npos);
  ASSERT_TRUE(ask(MessageType::kSimTeach, {{"scenario", "d4_button"}}).ok());
  EXPECT_NE(ask(MessageType::kTeach, json::object()).message().find("rate_hz"), std::string::npos);
  // 1 / 33 Hz is no whole number of physics steps: the teacher's reason comes back.
  const gift::Status odd = ask(MessageType::kTeach, {{"rate_hz", 33.0}});
  EXPECT_EQ(odd.code, gift::StatusCode::kInvalidArgument);
  EXPECT_NE(odd.message().find("physics steps"), std::string::npos) << odd.message();
  // teach_samples before any recording: none, not running.
  Message q, r;
  q.type = uint16_t(MessageType::kTeachSamples);
  q.header = {{"from", 5}};
  ASSERT_TRUE(robot.call(q, r, 5.0).ok());
  EXPECT_EQ(r.header["count"], 0);
  EXPECT_EQ(r.header["running"], false);
  EXPECT_TRUE(server.running());
  gift::RobotState state;
  ASSERT_TRUE(robot.start().ok());
  EXPECT_TRUE(robot.read_state(state).ok());
}

// The server's side of a lost client: a client that neither heartbeats nor
// fetches is silent; the server ends the teach within its client timeout
// (0.2 s), the arm holds, and what was recorded is still served afterwards.
TEST(BackendDemo, SilentClientEndsTheTeachAndTheRecordingIsKept) {
  ServerProcess server(GIFT_BIN, server_args({"--real-time", "1"}));
  gift::remote::ClientOptions co;
  co.keys_dir = keys_dir();
  co.heartbeat_interval_s = 20.0;  // silent while it waits...
  co.link_timeout_s = 30.0;        // ...and patient
  const ScenarioSpec spec = load_scenario(kScenario);
  {
    std::unique_ptr<DemoSession> session = make_remote_demo_session(server.endpoint(), co, spec, TeachOptions{});
  }
  gift::remote::RemoteRobot robot(server.endpoint(), co);
  gift::remote::TeachRecording rec;
  gift::remote::TeachRequest request;
  request.stream_interval_s = 20.0;  // no teach_samples while teaching either
  const auto t0 = std::chrono::steady_clock::now();
  const gift::Status s = robot.teach(request, rec);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("went silent"), std::string::npos) << s.message();
  EXPECT_LT(wall_s, 6.0);  // not the 9 s path at real time
  EXPECT_GT(rec.samples.size(), 5u);    // fetched after the abort: nothing recorded is lost
  EXPECT_LT(rec.samples.size(), 600u);
  EXPECT_EQ(rec.stream_fetches, 0);
  EXPECT_TRUE(server.running());
}

}  // namespace
}  // namespace sim
