// `gift sim serve` as a separate process: a replay through --backend
// tcp://127.0.0.1:PORT gives the in-process result; a killed or frozen
// server mid-trajectory fails the client's call with a reason (the timing
// itself is measured by `gift bench backend`); bad options exit 2.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/remote/curve_keys.h"
#include "gift/remote/remote_robot.h"
#include "gift/robot/move_to.h"
#include "sim/remote/server_process.h"
#include "tests/sim/remote/remote_test_support.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

using gift::testing::read_file;
using gift::testing::run_gift;

const std::string kSource = GIFT_SOURCE_DIR;
const std::string kScene = kSource + "/scenes/table.xml";

std::string keys_dir() { return sim::testing::test_keys_dir("serve_cli"); }

// One taught demonstration for the replay tests (teaching takes seconds).
std::string demo_file() {
  static const std::string path = [] {
    const std::string p = ::testing::TempDir() + "/serve_cli_demo_" + std::to_string(::getpid()) + ".txt";
    const auto r = run_gift("sim teach " + kScene + " --waypoints " + kSource +
                            "/scenarios/teach/table_pick_place.txt --out " + p);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? p : std::string();
  }();
  return path;
}

TEST(SimServeCli, KeysCommandWritesBothSidesWithSecretModes) {
  const std::string d = keys_dir();
  for (const char* f : {"server.key", "server.pub", "client.key", "client.pub", "authorized_clients/client.pub"}) {
    EXPECT_TRUE(std::filesystem::exists(d + "/" + f)) << f;
  }
  struct stat st {};
  ASSERT_EQ(::stat((d + "/server.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  const auto again = run_gift("sim keys --out " + d);
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("already holds"), std::string::npos) << again.out;
}

TEST(SimServeCli, ReplayThroughTheServerMatchesInProcess) {
  const std::string demo = demo_file();
  const std::string local_json = ::testing::TempDir() + "/serve_cli_local.json";
  const std::string remote_json = ::testing::TempDir() + "/serve_cli_remote.json";
  ASSERT_FALSE(demo.empty());
  gift::testing::CommandResult r;
  r = run_gift("sim replay " + demo + " --json " + local_json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ServerProcess server(GIFT_BIN, {kScene, "--bind", "tcp://127.0.0.1:*", "--keys", keys_dir()});
  EXPECT_EQ(server.endpoint().rfind("tcp://127.0.0.1:", 0), 0u) << server.endpoint();
  r = run_gift("sim replay " + demo + " --backend " + server.endpoint() + " --keys " + keys_dir() + " --json " +
               remote_json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = nlohmann::json::parse(read_file(local_json));
  const auto b = nlohmann::json::parse(read_file(remote_json));
  EXPECT_EQ(a["status"], "ok");
  EXPECT_EQ(b["status"], "ok");
  EXPECT_EQ(a["segments"], b["segments"]);
  EXPECT_EQ(a["notes"], b["notes"]);
  EXPECT_EQ(a["final_t_s"].get<double>(), b["final_t_s"].get<double>()) << "same number of physics steps";
  for (const char* k : {"max_mm", "mean_mm", "max_deg", "mean_deg", "final_gripper_width_m"}) {
    EXPECT_NEAR(a[k].get<double>(), b[k].get<double>(), 1e-9) << k;
  }
  ASSERT_EQ(a["final_q"].size(), 7u);
  double dq = 0.0;
  for (size_t i = 0; i < 7; ++i) dq = std::max(dq, std::abs(a["final_q"][i].get<double>() - b["final_q"][i].get<double>()));
  std::printf("replay remote vs in process: max |dq| = %.3g rad\n", dq);
  EXPECT_LT(dq, 1e-9);
  // The block ends where it did in process (the physics, not the planner).
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(a["final_p_WG"][i].get<double>(), b["final_p_WG"][i].get<double>(), 1e-9);
  }
  server.send_signal(SIGTERM);
  EXPECT_EQ(server.wait_exit(), 0) << "SIGTERM stops the server cleanly";
  std::remove(local_json.c_str());
  std::remove(remote_json.c_str());
}

// Kill (connection closes) or freeze (silence: only the heartbeat tells)
// the server 0.4 s into a 3 s real-time motion.
void fault_mid_trajectory(int sig, const char* expect) {
  ServerProcess server(GIFT_BIN, {kScene, "--bind", "tcp://127.0.0.1:*", "--keys", keys_dir(), "--real-time", "1"});
  gift::remote::ClientOptions c;
  c.keys_dir = keys_dir();
  gift::remote::RemoteRobot robot(server.endpoint(), c);
  ASSERT_TRUE(robot.start().ok());
  gift::RobotState s;
  ASSERT_TRUE(robot.read_state(s).ok());
  const auto t = gift::screw_motion(s.X_WG, gift::DualQuaternion::from_translation(Eigen::Vector3d(0, 0, -0.1)) * s.X_WG, 3.0);
  std::chrono::steady_clock::time_point t_signal;
  std::thread killer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    t_signal = std::chrono::steady_clock::now();
    server.send_signal(sig);
  });
  const gift::Status st = robot.follow_pose_trajectory(t);
  const auto t_fail = std::chrono::steady_clock::now();
  killer.join();
  const double after = std::chrono::duration<double>(t_fail - t_signal).count();
  std::printf("failed %.1f ms after signal %d: %s\n", 1e3 * after, sig, st.message().c_str());
  EXPECT_EQ(st.code, gift::StatusCode::kFailed);
  EXPECT_NE(st.reason.find(expect), std::string::npos) << st.reason;
  EXPECT_TRUE(robot.link_lost());
  // Generous: the motion had 2.6 s left; `gift bench backend` measures the
  // detection time itself (< 100 ms).
  EXPECT_LT(after, 1.5);
  // No more commanding until start() reconnects.
  EXPECT_EQ(robot.move_gripper(0.05).code, gift::StatusCode::kFailed);
  server.send_signal(SIGKILL);
}

// A killed server closes the connection, but under load the heartbeat may
// notice first: either reason names the lost link.
TEST(SimServeCli, KilledServerFailsTheRunningCall) { fault_mid_trajectory(SIGKILL, " lost: "); }
TEST(SimServeCli, FrozenServerFailsByHeartbeat) { fault_mid_trajectory(SIGSTOP, "no message from the server"); }

// A replay whose server dies mid-way: the command records the failure
// (JSON status and reason, exit 1) instead of hanging or crashing.
TEST(SimServeCli, ReplayRecordsALostServer) {
  const std::string demo = demo_file();
  const std::string json = ::testing::TempDir() + "/serve_cli_lost.json";
  ASSERT_FALSE(demo.empty());
  gift::testing::CommandResult r;
  const std::string log = ::testing::TempDir() + "/serve_cli_lost.log";
  ServerProcess server(GIFT_BIN, {kScene, "--bind", "tcp://127.0.0.1:*", "--keys", keys_dir(), "--real-time", "1"},
                       20.0, log);
  std::thread killer([&] {
    // Once the client said hello (the server logs it), let the replay run a while.
    for (int k = 0; k < 2000 && read_file(log).find("hello from") == std::string::npos; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    server.send_signal(SIGKILL);
  });
  const auto t0 = std::chrono::steady_clock::now();
  r = run_gift("sim replay " + demo + " --backend " + server.endpoint() + " --keys " + keys_dir() + " --json " + json);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  killer.join();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_LT(took, 8.0) << "it stopped long before the replay's 16 s";
  const auto j = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["reason"].get<std::string>().find("lost"), std::string::npos) << j["reason"];
  EXPECT_NE(r.out.find("failed: link to"), std::string::npos) << r.out;
  std::remove(json.c_str());
  std::remove(log.c_str());
}

TEST(SimServeCli, BadOptionsExitTwoNamingThem) {
  auto r = run_gift("sim serve " + kScene + " --bind tcp://0.0.0.0:5598 --keys " + keys_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bind"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("loopback"), std::string::npos) << r.err;
  r = run_gift("sim serve " + kScene + " --keys /nonexistent/keys");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/keys/server.key"), std::string::npos) << r.err;
  r = run_gift("sim teach " + kScene + " --waypoints " + kSource +
               "/scenarios/teach/table_pick_place.txt --out /tmp/x.txt --backend tcp://127.0.0.1:5555");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--backend"), std::string::npos) << r.err;
  r = run_gift("sim replay /nonexistent/demo.txt --backend carrier-pigeon");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace sim
