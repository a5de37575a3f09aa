// The robot side of the GIFT remote robot protocol (gift/remote/protocol.h,
// docs/remote-protocol.md): serves one sim::MujocoRobot to authenticated
// clients. It is the reference bridge for a real controller and the test
// double of a real robot (`gift sim serve`).
//
// Threads:
//  - the network thread (run()) owns the ROUTER socket (CURVE server) and
//    the ZAP handler (only the public keys in keys_dir/authorized_clients
//    pass), answers hello and heartbeats itself at once, refuses malformed,
//    oversized, wrong-version, stale-sequence and unknown messages with an
//    error reply, and hands the schema's commands to
//  - the robot thread, which runs them on the MujocoRobot one at a time.
// So heartbeats are answered while a long motion or a depth render runs.
// While a command runs, only heartbeat, hello, stop and teach_samples are served; others
// get a "busy" error. A stop aborts the running motion.
//
// Holding still: during a command the network thread watches the client
// that sent it; silence longer than client_timeout_s (no heartbeat) aborts
// the motion between two physics steps (a pre-step hook), the robot holds
// its current pose (MujocoRobot::hold_current) and no further step runs.
// The aborted command's reply says so (kFailed), if anyone still listens.
//
// Sim extension (robot thread): sim.trial replaces the served world by a
// MujocoTrial built from names (never paths) under the server's
// directories; sim.hold_objects composes the free-body hold with the
// server's own pre-step hook (abort, pacing: neither changes the state, so
// the physics is the in-process physics); sim.verdict / sim.placed answer
// from the trial's judge and scene. A plain scene (no trial) serves
// sim.hold_objects only; the others get an "unsupported" error reply.
// sim.teach serves a scenario's demo scene (sim/pipeline/demo_record.h,
// MujocoDemo) whose simulated hand is the person of the teach mode: `teach`
// runs the kinesthetic teacher on the robot thread and streams its samples
// (recorded at rate_hz in simulated time) to teach_samples requests, which
// the network thread answers at once, also while the teach runs.
// sim.depth_noise rebuilds a plain scene's robot with another noise model.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "sim/backend/mujoco_robot.h"
#include "sim/pipeline/trial_world.h"

namespace sim {

struct RobotServerOptions {
  std::string bind = "tcp://127.0.0.1:5555";  // "tcp://127.0.0.1:*" picks a free port (see endpoint())
  std::string keys_dir;                        // "": gift::remote::default_keys_dir()
  bool allow_non_loopback = false;             // refuse to bind beyond 127.0.0.1/::1/localhost unless true
  double client_timeout_s = 0.2;               // client silence that aborts a running command (s)
  double real_time_factor = 0.0;               // 0: as fast as the CPU allows; 1: robot time = wall time
  size_t max_message_bytes = size_t(16) << 20;  // larger requests get an "oversized" error reply
  size_t hard_limit_bytes = size_t(64) << 20;   // ZMQ_MAXMSGSIZE: larger frames drop the connection unread
  std::string robot_name = "sim::MujocoRobot";  // in the hello reply
  std::string scene;                            // in the hello reply
  std::function<void(const std::string&)> log;  // one line per event; default: stderr
  // Offer force-limited tracking (hello "contact_force": 1, message
  // follow_pose_trajectory_in_contact). false: serve as an arm without a
  // contact force measurement (its clients track the plain path).
  bool offer_contact_force = true;
  // Sim extension (docs/remote-protocol.md "Sim extension"): sim.trial
  // builds the trial a client names, resolved here only: the scenario
  // scenarios_dir/<name>.yaml, the objects under objects_dir.
  std::string scenarios_dir;                    // "": sim.trial is refused as unsupported
  std::string objects_dir;                      // generated objects (<build>/objects)
  // Plain scene: the served robot again with another depth noise model
  // (sim.depth_noise); unset: sim.depth_noise is refused as unsupported.
  std::function<std::unique_ptr<MujocoRobot>(const DepthNoiseOptions&)> remake_robot;
  // The served plain robot's noise (enabled, seed): a sim.depth_noise asking
  // for these keeps the robot (and its warm camera: the first capture of a
  // new one sets up its GL context).
  DepthNoiseOptions plain_noise;
};

struct RobotServerStats {
  uint64_t commands = 0;       // run by the robot thread
  uint64_t heartbeats = 0;     // answered
  uint64_t refused = 0;        // error replies (malformed, oversized, version, stale, busy, ...)
  uint64_t auth_refused = 0;   // CURVE handshakes the ZAP handler denied
  uint64_t aborted = 0;        // commands aborted (client silent, stop)
};

class RobotServer {
 public:
  // Binds (throws gift::InputError naming the endpoint or the keys when it
  // cannot: a non-loopback address without allow_non_loopback, a port in
  // use, missing keys).
  RobotServer(std::unique_ptr<MujocoRobot> robot, RobotServerOptions options);
  // Serves a scenario trial (judge attached): sim.verdict and sim.placed
  // answer from it until a sim.trial replaces it.
  RobotServer(std::unique_ptr<MujocoTrial> trial, RobotServerOptions options);
  ~RobotServer();
  RobotServer(const RobotServer&) = delete;
  RobotServer& operator=(const RobotServer&) = delete;

  // The bound endpoint with its port ("tcp://127.0.0.1:40123").
  const std::string& endpoint() const { return endpoint_; }
  // Serves until request_stop() (thread- and signal-safe).
  void run();
  void request_stop() { stop_requested_ = true; }
  RobotServerStats stats() const;

 private:
  struct Impl;
  void init();
  std::unique_ptr<Impl> impl_;
  std::string endpoint_;
  std::atomic<bool> stop_requested_{false};
};

// True for ipc://, inproc:// and tcp:// on 127.0.0.0/8, ::1 or localhost.
bool is_loopback_endpoint(const std::string& endpoint);

}  // namespace sim
