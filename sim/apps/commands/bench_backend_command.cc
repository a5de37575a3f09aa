// gift bench backend [--scene SCENE] [--requests N] [--repeats R] [--faults K] [--json OUT]
//
// The cost of the remote backend against the in-process one, both on the
// same MuJoCo scene, the server a `gift sim serve` child process on
// 127.0.0.1 (TCP loopback, CURVE):
//  - state_rtt: round trip of read_state (median, p99) and of a heartbeat;
//  - trajectory: a fixed pose workload (a 2 s screw motion away from home
//    and a 2 s one back: 400 poses at 100 Hz each, the server unpaced)
//    timed in process and remotely; overhead = remote - in process; the
//    final joint states are compared (max |dq|);
//  - fault detection: the server paced to real time runs a 3 s motion and
//    is killed (SIGKILL: the connection closes) or frozen (SIGSTOP: silence,
//    only the heartbeat can tell) after 0.5 s; the time from the signal to
//    the client's failed Status;
//  - imitation: one D4 imitation (skill recorded once, oracle perception,
//    button_boxes_01, seed 1) in process and through `gift sim serve
//    --scenarios` (the sim extension: the trial built server-side), wall
//    seconds of each and the overhead; the two verdicts and figures must
//    agree (exit 1 if not).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/remote/curve_keys.h"
#include "gift/remote/remote_robot.h"
#include "gift/robot/move_to.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/backend/mujoco_robot.h"
#include "sim/perception/scene_loader.h"
#include "sim/pipeline/demo_record.h"
#include "sim/pipeline/imitation_run.h"
#include "sim/scenario/scenario_spec.h"
#include "sim/remote/server_process.h"
#include "sim/world/mjcf_model.h"

namespace gift_cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchBackendArgs {
  std::string scene = std::string(GIFT_SOURCE_DIR) + "/scenes/table.xml";
  int requests = 2000;
  int repeats = 5;
  int faults = 3;
  int imitations = 2;  // D4 imitations per backend (0: skip), the order alternating
  std::string objects_dir = sim::default_objects_dir();
  std::string json_path;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, size_t(std::ceil(q * double(v.size())) - 1));
  return v[std::max<size_t>(k, 0)];
}

// Out from home and back: two screw motions of `seconds` each.
std::vector<gift::PoseTrajectory> workload(const gift::DualQuaternion& X_home, double seconds) {
  const gift::DualQuaternion X_far =
      gift::DualQuaternion::from_position_quaternion(Eigen::Vector3d(0.08, -0.10, -0.12),
                                                     Eigen::Quaterniond(Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()))) *
      X_home;
  return {gift::screw_motion(X_home, X_far, seconds), gift::screw_motion(X_far, X_home, seconds)};
}

// Runs the workload once from start(); returns wall seconds and the final q.
gift::Status run_workload(gift::RobotInterface& robot, double seconds, double& wall_s, Eigen::VectorXd& q_end) {
  gift::Status s = robot.start();
  if (!s.ok()) return s;
  gift::RobotState st;
  s = robot.read_state(st);
  if (!s.ok()) return s;
  const Clock::time_point t0 = Clock::now();
  for (const gift::PoseTrajectory& t : workload(st.X_WG, seconds)) {
    s = robot.follow_pose_trajectory(t);
    if (!s.ok()) return s;
  }
  wall_s = seconds_since(t0);
  s = robot.read_state(st);
  q_end = st.joints.q;
  return s;
}

void run_bench_backend(const BenchBackendArgs& args) {
  if (args.requests < 10) throw gift::InputError("--requests", "must be >= 10");
  if (args.repeats < 1) throw gift::InputError("--repeats", "must be >= 1");
  if (args.faults < 0) throw gift::InputError("--faults", "must be >= 0");
  if (args.imitations < 0) throw gift::InputError("--imitations", "must be >= 0");
  char tmpl[] = "/tmp/gift_bench_backend_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  const std::string keys = tmpl;
  gift::remote::make_key_directory(keys);
  const std::string program = self_program();
  if (program.empty()) throw std::runtime_error("cannot find this program (/proc/self/exe)");
  gift::remote::ClientOptions copt;
  copt.keys_dir = keys;
  nlohmann::json j = {{"scene", args.scene}, {"workload", "2 x 2 s screw motions (home -> offset -> home), 100 Hz"}};

  {
    sim::ServerProcess server(program, {args.scene, "--bind", "tcp://127.0.0.1:*", "--keys", keys});
    note("bench backend: server " + server.endpoint());
    gift::remote::RemoteRobot remote(server.endpoint(), copt);
    if (gift::Status s = remote.start(); !s.ok()) throw std::runtime_error("remote start: " + s.message());
    std::vector<double> rtt, hb;
    gift::RobotState st;
    for (int i = 0; i < args.requests; ++i) {
      const Clock::time_point t0 = Clock::now();
      const gift::Status s = remote.read_state(st);
      rtt.push_back(seconds_since(t0));
      if (!s.ok()) throw std::runtime_error("read_state: " + s.message());
    }
    for (int i = 0; i < args.requests; ++i) {
      gift::remote::Message q, r;
      q.type = uint16_t(gift::remote::MessageType::kHeartbeat);
      const Clock::time_point t0 = Clock::now();
      const gift::Status s = remote.call(q, r, 1.0);
      hb.push_back(seconds_since(t0));
      if (!s.ok()) throw std::runtime_error("heartbeat: " + s.message());
    }
    std::printf("state_rtt_ms          median %.3f  p99 %.3f  (%d read_state round trips)\n", 1e3 * median(rtt),
                1e3 * quantile(rtt, 0.99), args.requests);
    std::printf("heartbeat_rtt_ms      median %.3f  p99 %.3f\n", 1e3 * median(hb), 1e3 * quantile(hb, 0.99));
    j["state_rtt_ms"] = {{"median", 1e3 * median(rtt)}, {"p99", 1e3 * quantile(rtt, 0.99)}, {"n", args.requests}};
    j["heartbeat_rtt_ms"] = {{"median", 1e3 * median(hb)}, {"p99", 1e3 * quantile(hb, 0.99)}};

    sim::MujocoRobot local(sim::load_mjcf_file(args.scene));
    std::vector<double> t_local, t_remote;
    double max_dq = 0.0;
    for (int k = 0; k < args.repeats; ++k) {
      double wl = 0, wr = 0;
      Eigen::VectorXd ql, qr;
      if (gift::Status s = run_workload(local, 2.0, wl, ql); !s.ok()) throw std::runtime_error("in process: " + s.message());
      if (gift::Status s = run_workload(remote, 2.0, wr, qr); !s.ok()) throw std::runtime_error("remote: " + s.message());
      t_local.push_back(wl);
      t_remote.push_back(wr);
      max_dq = std::max(max_dq, (ql - qr).cwiseAbs().maxCoeff());
    }
    const double ml = median(t_local), mr = median(t_remote);
    std::printf("trajectory_ms         in process %.1f  remote %.1f  overhead %.1f ms (%.1f %%), median of %d\n",
                1e3 * ml, 1e3 * mr, 1e3 * (mr - ml), 100.0 * (mr - ml) / ml, args.repeats);
    std::printf("final_state_max_dq    %.3g rad (remote vs in process, same start)\n", max_dq);
    j["trajectory_ms"] = {{"in_process", 1e3 * ml}, {"remote", 1e3 * mr}, {"overhead", 1e3 * (mr - ml)},
                          {"overhead_percent", 100.0 * (mr - ml) / ml}, {"repeats", args.repeats}};
    j["final_state_max_dq_rad"] = max_dq;
  }

  // Fault detection: kill or freeze the server mid-motion.
  for (const char* mode : {"kill", "freeze"}) {
    std::vector<double> detect;
    std::string reason;
    for (int k = 0; k < args.faults; ++k) {
      sim::ServerProcess server(program, {args.scene, "--bind", "tcp://127.0.0.1:*", "--keys", keys, "--real-time", "1"});
      gift::remote::RemoteRobot remote(server.endpoint(), copt);
      gift::RobotState st;
      if (!remote.start().ok() || !remote.read_state(st).ok()) throw std::runtime_error("fault run: start failed");
      const gift::PoseTrajectory t = workload(st.X_WG, 3.0)[0];
      Clock::time_point t_signal;
      std::thread killer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        t_signal = Clock::now();
        server.send_signal(std::string(mode) == "kill" ? SIGKILL : SIGSTOP);
      });
      const gift::Status s = remote.follow_pose_trajectory(t);
      const Clock::time_point t_fail = Clock::now();
      killer.join();
      if (s.ok()) throw std::runtime_error(std::string("fault run (") + mode + "): the motion succeeded");
      detect.push_back(std::chrono::duration<double>(t_fail - t_signal).count());
      reason = s.message();
      server.send_signal(SIGKILL);
    }
    if (!detect.empty()) {
      const std::string name = std::string("detect_") + mode + "_ms";
      std::printf("%-21s median %.1f  max %.1f  (%d runs; %s)\n", name.c_str(), 1e3 * median(detect),
                  1e3 * *std::max_element(detect.begin(), detect.end()), args.faults, reason.c_str());
      j[std::string("detect_") + mode + "_ms"] = {{"median", 1e3 * median(detect)},
                                                  {"max", 1e3 * *std::max_element(detect.begin(), detect.end())},
                                                  {"runs", args.faults},
                                                  {"status", reason}};
    }
  }
  bool same = true;
  if (args.imitations > 0) {
    // One D4 imitation per run, in process and remote (the sim extension).
    const std::string scenarios = std::string(GIFT_SOURCE_DIR) + "/scenarios";
    sim::DemoRecordRequest demo;
    demo.scenario = scenarios + "/d4_button.yaml";
    demo.objects_dir = args.objects_dir;
    demo.out = keys + "/d4.skill.json";
    demo.perception = "oracle";
    note("bench backend: recording the D4 skill (oracle scan)");
    (void)sim::record_demo(demo);
    sim::ImitationRequest req;
    req.skill_path = demo.out;
    req.scenario = sim::load_scenario(demo.scenario);
    req.object_name = "button_boxes_01";
    req.seed = 1;
    req.objects_dir = args.objects_dir;
    req.perception = "oracle";
    sim::ServerProcess server(program, {std::string(GIFT_SOURCE_DIR) + "/scenes/table.xml", "--scenarios", scenarios,
                                        "--objects", args.objects_dir, "--bind", "tcp://127.0.0.1:*", "--keys", keys});
    std::vector<double> t_local, t_remote;
    const auto timed = [&](const std::string& backend, std::vector<double>& t) {
      req.backend = backend;
      req.keys_dir = backend == "sim" ? "" : keys;
      const Clock::time_point t0 = Clock::now();
      sim::ImitationResult r = sim::run_imitation(req);
      t.push_back(seconds_since(t0));
      return r;
    };
    for (int k = 0; k < args.imitations; ++k) {
      // Alternate which goes first (caches and the first run's warm-up).
      sim::ImitationResult a, b;
      if (k % 2 == 0) {
        a = timed("sim", t_local);
        b = timed(server.endpoint(), t_remote);
      } else {
        b = timed(server.endpoint(), t_remote);
        a = timed("sim", t_local);
      }
      same = same && a.verdict.success == b.verdict.success && a.verdict.figures == b.verdict.figures &&
             a.imitation_time_sim_s == b.imitation_time_sim_s;
      if (k == 0) j["imitation_success"] = a.verdict.success;
    }
    const double ml = median(t_local), mr = median(t_remote);
    std::printf("imitation_s           in process %.2f  remote %.2f  overhead %.2f s (%.1f %%), median of %d "
                "(D4, button_boxes_01, oracle); same verdict and figures: %s\n",
                ml, mr, mr - ml, 100.0 * (mr - ml) / ml, args.imitations, same ? "yes" : "NO");
    j["imitation_s"] = {{"in_process", ml}, {"remote", mr}, {"overhead", mr - ml},
                        {"overhead_percent", 100.0 * (mr - ml) / ml}, {"runs", args.imitations}, {"same_result", same}};
  }
  std::filesystem::remove_all(keys);
  note("bench backend: wall-clock figures; a loaded machine inflates them");
  if (!args.json_path.empty()) {
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
  if (!same) throw std::runtime_error("the remote imitation's verdict or figures differ from the in-process one");
}

}  // namespace

void add_bench_backend_command(CLI::App& bench) {
  auto args = std::make_shared<BenchBackendArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "backend",
      "Remote backend vs in process (a `gift sim serve` child on 127.0.0.1): read_state round trip\n"
      "(median, p99), the overhead of a fixed pose-trajectory workload (2 x 2 s screw motions), the\n"
      "time to detect a killed or frozen server, and the overhead of a D4 imitation (oracle perception)\n"
      "through the server against in process (exit 1 if their verdicts or figures differ).");
  cmd->add_option("--scene", args->scene, "MJCF scene")->capture_default_str();
  cmd->add_option("--requests", args->requests, "state round trips to time")->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "trajectory workload runs per backend")->capture_default_str();
  cmd->add_option("--faults", args->faults, "kill and freeze runs each (0: skip)")->capture_default_str();
  cmd->add_option("--imitations", args->imitations, "D4 imitations per backend (0: skip)")->capture_default_str();
  cmd->add_option("--objects", args->objects_dir, "generated objects directory (for the imitation)")->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write the figures as JSON here");
  cmd->callback([args] { run_bench_backend(*args); });
}

}  // namespace gift_cli
