// A gift::RobotInterface in another process: the client end of the GIFT
// remote robot protocol (protocol.h, docs/remote-protocol.md) over ZeroMQ.
//
// Transport: one DEALER socket to the server's ROUTER, CURVE-encrypted and
// authenticated (curve_keys.h: the client's key pair and the server's public
// key). Every call sends one request and blocks until its reply; while it
// waits it sends a heartbeat every heartbeat_interval_s and counts any
// message from the server (heartbeat replies, the reply) as a sign of life.
// Silence for link_timeout_s, a closed connection, or a refused CURVE
// handshake ends the call with kFailed and a reason. After such a loss the
// socket is dropped (nothing queued is delivered later) and motion calls
// refuse (kFailed) until start() succeeds again: the client stops
// commanding a robot whose state it no longer knows. The server holds the
// robot still once it stops hearing from the client (robot_server.h).
//
// One thread at a time per RemoteRobot (like a MujocoRobot); the calls run
// in the caller's thread, no background thread.
//
// Replies are matched by sequence number; a reply to an earlier request
// (late, after a lost link) is discarded and counted in late_replies().
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/remote/protocol.h"
#include "gift/robot/robot_interface.h"

namespace gift::remote {

struct ClientOptions {
  std::string keys_dir;                      // "": default_keys_dir(); needs <client_key>.key and server.pub
  std::string client_key = "client";         // key pair file keys_dir/<client_key>.key
  double heartbeat_interval_s = 0.02;        // heartbeat period while a call waits (s)
  double link_timeout_s = 0.08;              // server silence that counts as a lost link (s)
  double connect_timeout_s = 3.0;            // first answer (TCP + CURVE handshake + hello) (s)
  size_t max_message_bytes = size_t(64) << 20;  // larger replies drop the connection (ZMQ_MAXMSGSIZE)
};

// Teach mode (docs/remote-protocol.md "Teach mode"): the robot is hand
// guided and samples its own state at rate_hz on its clock.
struct TeachRequest {
  double rate_hz = 100.0;           // sampling rate on the robot's clock (Hz)
  double max_duration_s = 0.0;      // > 0: the robot ends teaching after this long (s); 0: when the guide ends
  double stream_interval_s = 0.05;  // how often the client fetches new samples while teaching (s)
};

struct TeachRecording {
  std::vector<TeachSample> samples;  // in time order, t_s from 0
  std::vector<TeachEvent> events;    // gripper events (t_s on the robot clock)
  nlohmann::json reply;              // the teach reply header: "end", "duration_s", "source", ...
  int stream_fetches = 0;            // teach_samples replies received while the robot was teaching
};

class RemoteRobot : public RobotInterface {
 public:
  // Connects and exchanges hello (version, joint count, limits). Throws
  // gift::InputError naming the endpoint when the keys are missing, the
  // server refuses our key, speaks another protocol version, or does not
  // answer within connect_timeout_s.
  explicit RemoteRobot(const std::string& endpoint, ClientOptions options = {});
  ~RemoteRobot() override;
  RemoteRobot(const RemoteRobot&) = delete;
  RemoteRobot& operator=(const RemoteRobot&) = delete;

  // gift::RobotInterface
  Status start() override;
  Status stop() override;
  int num_joints() const override { return int(lower_.size()); }
  Eigen::VectorXd lower_limits() const override { return lower_; }
  Eigen::VectorXd upper_limits() const override { return upper_; }
  Status read_state(RobotState& state) override;
  Status follow_pose_trajectory(const PoseTrajectory& trajectory, TrackingReport* report = nullptr) override;
  // Force-limited tracking on the server's robot (message
  // follow_pose_trajectory_in_contact). kNotReady, without sending, when the
  // server's hello does not offer "contact_force" (a bridge whose arm
  // measures no contact force): the caller then tracks the plain path, as
  // with any robot without the measurement. kInvalidArgument for a bad spec
  // (check_contact_force_spec), as in process.
  Status follow_pose_trajectory_in_contact(const PoseTrajectory& trajectory, const ContactForceSpec& spec,
                                           TrackingReport* report = nullptr,
                                           ContactForceReport* contact = nullptr) override;
  Status follow_joint_trajectory(const JointTrajectory& trajectory) override;
  Status wait(double duration_s) override;
  Status move_gripper(double width_m) override;
  Status grasp(double force_n) override;
  Status capture_depth(DepthImage& image) override;

  // Teach mode: sends `teach`, fetches the samples as they are recorded
  // (teach_samples every stream_interval_s while it runs, the rest after
  // its reply) and calls progress(recording so far) on each new batch. On a
  // failure (the link lost, the robot aborted) `out` keeps every sample
  // received so far. Needs a server whose hello says "teach" >= 1; a sim
  // server also needs sim.teach first (its simulated person).
  Status teach(const TeachRequest& request, TeachRecording& out,
               const std::function<void(const TeachRecording&)>& progress = {});

  const std::string& endpoint() const { return endpoint_; }
  const ClientOptions& options() const { return options_; }
  // The server's hello reply: "server", "robot", "scene", "num_joints", limits.
  const nlohmann::json& welcome() const { return welcome_; }
  uint64_t late_replies() const { return late_replies_; }
  uint64_t heartbeats_sent() const { return heartbeats_sent_; }
  bool link_lost() const { return link_lost_; }

  // One request/reply round trip with the heartbeat and timeout rules above
  // (the typed calls use it; also for benchmarks). request.seq is assigned
  // here. An error reply of the server becomes a failed Status naming the
  // refusal ("server refused follow_pose_trajectory: busy: ...").
  Status call(Message& request, Message& reply, double silence_timeout_s);

 private:
  // A second request sent every interval_s while call() waits (at most one
  // outstanding); its replies go to on_reply instead of ending the call.
  struct SideRequest {
    double interval_s = 0.05;
    std::function<Message()> make;
    std::function<void(const Message&)> on_reply;
  };
  Status call(Message& request, Message& reply, double silence_timeout_s, SideRequest* side);
  void open_socket();
  void close_socket();
  Status lost(const std::string& why);  // marks the link lost, drops the socket
  Status motion_allowed() const;
  Status simple(MessageType type, nlohmann::json header, Message* reply_out = nullptr);
  // Sends a pose trajectory request of `type` (header fields of `extra`
  // added) and reads its status and tracking report.
  Status send_pose_trajectory(MessageType type, const PoseTrajectory& trajectory, const nlohmann::json& extra,
                              TrackingReport* report, Message& reply);

  std::string endpoint_;
  ClientOptions options_;
  std::string client_public_, client_secret_, server_public_;
  void* context_ = nullptr;
  void* socket_ = nullptr;
  void* monitor_ = nullptr;
  int socket_generation_ = 0;
  uint64_t seq_ = 0;
  uint64_t late_replies_ = 0;
  uint64_t heartbeats_sent_ = 0;
  bool link_lost_ = false;
  std::string lost_reason_;
  nlohmann::json welcome_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace gift::remote
