// RobotServer + RemoteRobot on 127.0.0.1 in one process (a server thread):
// same results as in process, heartbeats during long motions, refusal of
// malformed / unauthenticated / out-of-order messages, busy and stop, the
// server holding still when its client goes silent.
#include "sim/remote/robot_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <thread>

#include <gtest/gtest.h>
#include <zmq.h>

#include "gift/core/error.h"
#include "gift/remote/curve_keys.h"
#include "gift/remote/remote_robot.h"
#include "gift/robot/move_to.h"
#include "sim/world/mjcf_model.h"

namespace sim {
namespace {

using gift::Status;
using gift::StatusCode;
using gift::remote::Message;
using gift::remote::MessageType;

const std::string kScene = std::string(GIFT_SOURCE_DIR) + "/scenes/table.xml";

std::string keys_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "/gift_remote_server_test_keys_" + std::to_string(::getpid());
    std::filesystem::remove_all(d);
    gift::remote::make_key_directory(d);
    gift::remote::write_key_pair(d + "/intruder", "client", gift::remote::generate_key_pair());
    std::filesystem::copy_file(d + "/server.pub", d + "/intruder/server.pub");
    return d;
  }();
  return dir;
}

struct ServerThread {
  explicit ServerThread(RobotServerOptions o = {}, std::function<void(MujocoRobot&)> setup = {}) {
    o.bind = "tcp://127.0.0.1:*";
    o.keys_dir = keys_dir();
    o.log = [](const std::string&) {};
    auto robot = std::make_unique<MujocoRobot>(load_mjcf_file(kScene));
    if (setup) setup(*robot);
    server = std::make_unique<RobotServer>(std::move(robot), o);
    thread = std::thread([this] { server->run(); });
  }
  ~ServerThread() {
    server->request_stop();
    thread.join();
  }
  std::string endpoint() const { return server->endpoint(); }
  std::unique_ptr<RobotServer> server;
  std::thread thread;
};

gift::remote::ClientOptions client_options(double link_timeout_s = 0.5) {
  gift::remote::ClientOptions c;
  c.keys_dir = keys_dir();
  c.link_timeout_s = link_timeout_s;
  return c;
}

// A DEALER that sends raw bytes: with the authorized client key, or with no
// CURVE at all.
struct RawClient {
  RawClient(const std::string& endpoint, bool curve) {
    ctx = zmq_ctx_new();
    s = zmq_socket(ctx, ZMQ_DEALER);
    const int zero = 0;
    zmq_setsockopt(s, ZMQ_LINGER, &zero, sizeof zero);
    if (curve) {
      const auto me = gift::remote::read_key_file(keys_dir() + "/client.key", true);
      const auto server = gift::remote::read_key_file(keys_dir() + "/server.pub", false);
      zmq_setsockopt(s, ZMQ_CURVE_SERVERKEY, server.public_z85.c_str(), 40);
      zmq_setsockopt(s, ZMQ_CURVE_PUBLICKEY, me.public_z85.c_str(), 40);
      zmq_setsockopt(s, ZMQ_CURVE_SECRETKEY, me.secret_z85.c_str(), 40);
    }
    zmq_connect(s, endpoint.c_str());
  }
  ~RawClient() {
    zmq_close(s);
    zmq_ctx_term(ctx);
  }
  void send(const std::string& bytes, int flags = 0) { zmq_send(s, bytes.data(), bytes.size(), flags); }
  bool recv(Message& m, int timeout_ms) {
    zmq_pollitem_t item{s, 0, ZMQ_POLLIN, 0};
    if (zmq_poll(&item, 1, timeout_ms) <= 0) return false;
    zmq_msg_t msg;
    zmq_msg_init(&msg);
    zmq_msg_recv(&msg, s, 0);
    const auto d = gift::remote::decode(zmq_msg_data(&msg), zmq_msg_size(&msg), 1 << 26, m);
    zmq_msg_close(&msg);
    EXPECT_TRUE(d.ok()) << d.reason;
    return d.ok();
  }
  // Sends and expects an error reply naming `error`.
  void expect_refused(const std::string& bytes, const std::string& error) {
    send(bytes);
    Message r;
    ASSERT_TRUE(recv(r, 5000)) << "no reply, expected error " << error;
    EXPECT_EQ(r.type, 0xFFFF);
    EXPECT_EQ(r.header.value("error", ""), error) << r.header.dump();
    EXPECT_FALSE(r.header.value("reason", "").empty());
  }
  void* ctx;
  void* s;
};

std::string frame(MessageType type, uint64_t seq, nlohmann::json header = nlohmann::json::object()) {
  Message m;
  m.type = uint16_t(type);
  m.seq = seq;
  m.header = std::move(header);
  return gift::remote::encode(m);
}

// The same call sequence on any robot; statuses, reports and the end state.
struct RunResult {
  std::vector<Status> statuses;
  std::vector<gift::TrackingReport> reports;
  gift::RobotState end;
};

RunResult workload(gift::RobotInterface& robot) {
  RunResult r;
  r.statuses.push_back(robot.start());
  gift::RobotState s;
  r.statuses.push_back(robot.read_state(s));
  const gift::DualQuaternion X_far =
      gift::DualQuaternion::from_translation(Eigen::Vector3d(0.05, -0.08, -0.1)) * s.X_WG;
  for (const auto& t : {gift::screw_motion(s.X_WG, X_far, 0.8), gift::screw_motion(X_far, s.X_WG, 0.8)}) {
    gift::TrackingReport rep;
    r.statuses.push_back(robot.follow_pose_trajectory(t, &rep));
    r.reports.push_back(rep);
  }
  r.statuses.push_back(robot.move_gripper(0.05));
  r.statuses.push_back(robot.grasp(20.0));  // nothing between the fingers: grasp_failed
  r.statuses.push_back(robot.move_gripper(0.07));
  r.statuses.push_back(robot.wait(0.1));
  robot.read_state(s);
  gift::JointTrajectory jt = {{0.0, s.joints.q}, {0.6, s.joints.q}};
  jt[1].q[0] += 0.1;
  r.statuses.push_back(robot.follow_joint_trajectory(jt));
  // Refusals travel too.
  r.statuses.push_back(robot.move_gripper(0.5));
  r.statuses.push_back(robot.follow_pose_trajectory({{0.0, X_far}}));  // far from the current pose
  r.statuses.push_back(robot.read_state(r.end));
  return r;
}

TEST(RobotServer, RemoteRunMatchesInProcess) {
  MujocoRobot local(load_mjcf_file(kScene));
  const RunResult a = workload(local);
  ServerThread server;
  gift::remote::RemoteRobot remote(server.endpoint(), client_options());
  EXPECT_EQ(remote.num_joints(), local.num_joints());
  EXPECT_EQ(remote.lower_limits(), local.lower_limits());
  EXPECT_EQ(remote.upper_limits(), local.upper_limits());
  const RunResult b = workload(remote);
  ASSERT_EQ(a.statuses.size(), b.statuses.size());
  for (size_t i = 0; i < a.statuses.size(); ++i) {
    EXPECT_EQ(a.statuses[i].code, b.statuses[i].code) << i << ": " << b.statuses[i].message();
  }
  EXPECT_EQ(b.statuses[5].code, StatusCode::kGraspFailed);
  EXPECT_EQ(b.statuses[9].code, StatusCode::kInvalidArgument);
  EXPECT_EQ(b.statuses[10].code, StatusCode::kInvalidArgument);
  EXPECT_EQ(a.statuses[9].reason, b.statuses[9].reason);
  for (size_t k = 0; k < a.reports.size(); ++k) {
    EXPECT_EQ(a.reports[k].samples, b.reports[k].samples);
    EXPECT_NEAR(a.reports[k].max_position_error_m, b.reports[k].max_position_error_m, 1e-12);
    EXPECT_NEAR(a.reports[k].duration_s, b.reports[k].duration_s, 1e-12);
  }
  EXPECT_EQ(a.end.t_s, b.end.t_s) << "same number of physics steps";
  // Poses cross the wire as position + quaternion: the reference differs
  // from the in-process one by rounding (1e-16), the state by no more.
  const double dq = (a.end.joints.q - b.end.joints.q).cwiseAbs().maxCoeff();
  std::printf("remote vs in process: max |dq| = %.3g rad, |dp| = %.3g m\n", dq,
              gift::translation_distance(a.end.X_WG, b.end.X_WG));
  EXPECT_LT(dq, 1e-9);
  EXPECT_LT(gift::translation_distance(a.end.X_WG, b.end.X_WG), 1e-9);
  EXPECT_EQ(a.end.gripper_width_m == b.end.gripper_width_m || std::abs(a.end.gripper_width_m - b.end.gripper_width_m) < 1e-9, true);
  EXPECT_EQ(remote.late_replies(), 0u);
  // A heartbeat request is answered by its own reply (the server is idle).
  Message hb, reply;
  hb.type = uint16_t(MessageType::kHeartbeat);
  ASSERT_TRUE(remote.call(hb, reply, 1.0).ok());
  EXPECT_EQ(reply.seq, hb.seq);
  EXPECT_EQ(reply.header.value("busy", true), false);
}

// A closed gripper pressed on the table top (z = 0) with a 3 N force
// target (the default admittance: the closed pads are rigid, a stiffer law
// bounces on the table): the path stops 3 mm short (the fingertips are 20 mm
// beyond the TCP), the search finds the table. Statuses and reports.
struct PressResult {
  std::vector<Status> statuses;
  gift::TrackingReport tracking;
  gift::ContactForceReport contact;
  gift::RobotState end;
};

PressResult press_on_table(gift::RobotInterface& robot) {
  PressResult r;
  const Eigen::Quaterniond q_down(0, 0, 1, 0);  // z_G = -z_W
  auto tcp_at = [&](double x, double z) {
    return gift::DualQuaternion::from_position_quaternion(Eigen::Vector3d(x, -0.15, z), q_down);
  };
  r.statuses.push_back(robot.start());
  r.statuses.push_back(robot.move_gripper(0.0));
  r.statuses.push_back(gift::move_to_pose(robot, tcp_at(0.55, 0.06), 3.0));
  gift::ContactForceSpec spec;
  spec.force_n = 3.0;
  spec.max_advance_m = 0.02;
  gift::RobotState s;
  robot.read_state(s);
  const gift::PoseTrajectory path = {{0.0, s.X_WG}, {1.0, tcp_at(0.55, 0.023)}, {3.0, tcp_at(0.58, 0.023)}};
  r.statuses.push_back(robot.follow_pose_trajectory_in_contact(path, spec, &r.tracking, &r.contact));
  spec.force_n = -1.0;  // refused as in process
  r.statuses.push_back(robot.follow_pose_trajectory_in_contact(path, spec));
  robot.read_state(r.end);
  return r;
}

TEST(RobotServer, ForceLimitedTrackingRunsRemotelyAsInProcess) {
  MujocoRobot local(load_mjcf_file(kScene));
  const PressResult a = press_on_table(local);
  ServerThread server;
  gift::remote::RemoteRobot remote(server.endpoint(), client_options());
  EXPECT_EQ(remote.welcome().value("contact_force", 0), gift::remote::kContactForceVersion);
  const PressResult b = press_on_table(remote);
  ASSERT_EQ(a.statuses.size(), b.statuses.size());
  for (size_t i = 0; i < a.statuses.size(); ++i) {
    EXPECT_EQ(a.statuses[i].code, b.statuses[i].code) << i << ": " << b.statuses[i].message();
  }
  ASSERT_TRUE(b.statuses[3].ok()) << b.statuses[3].message();
  EXPECT_EQ(b.statuses[4].code, StatusCode::kInvalidArgument);
  std::printf("press: max %.2f N, mean %.2f N, contact %.0f %%, offset %.1f..%.1f mm (local %.1f)\n",
              b.contact.max_force_n, b.contact.mean_force_n, 100 * b.contact.contact_fraction,
              1e3 * b.contact.min_offset_m, 1e3 * b.contact.max_offset_m, 1e3 * a.contact.max_offset_m);
  // Found the table. (Rigid pads on a rigid table under a stiff position
  // servo: the contact comes and goes, ~40 N while it lasts; held objects
  // give D1/D2 the compliance this law needs.)
  EXPECT_GT(b.contact.max_force_n, 1.0) << "the search found the table";
  EXPECT_GT(b.contact.contact_fraction, 0.0);
  EXPECT_NEAR(b.contact.final_offset_m, 0.003, 0.002) << "the table is 3 mm beyond the path";
  EXPECT_NEAR(a.contact.max_force_n, b.contact.max_force_n, 1e-9);
  EXPECT_NEAR(a.contact.mean_force_n, b.contact.mean_force_n, 1e-9);
  EXPECT_NEAR(a.contact.final_offset_m, b.contact.final_offset_m, 1e-12);
  EXPECT_EQ(a.tracking.samples, b.tracking.samples);
  EXPECT_EQ(a.end.t_s, b.end.t_s) << "same number of physics steps";
  EXPECT_LT((a.end.joints.q - b.end.joints.q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RemoteRobot, ForceLimitedTrackingNeedsTheServersOffer) {
  // A bridge without contact_force in its hello: kNotReady without sending,
  // the caller tracks the plain path (as for an in-process robot without
  // the measurement).
  RobotServerOptions o;
  o.offer_contact_force = false;
  ServerThread server(o);
  gift::remote::RemoteRobot remote(server.endpoint(), client_options());
  EXPECT_FALSE(remote.welcome().contains("contact_force"));
  ASSERT_TRUE(remote.start().ok());
  gift::RobotState s;
  ASSERT_TRUE(remote.read_state(s).ok());
  const Status st = remote.follow_pose_trajectory_in_contact({{0.0, s.X_WG}, {0.5, s.X_WG}}, {});
  EXPECT_EQ(st.code, StatusCode::kNotReady) << st.message();
  EXPECT_NE(st.reason.find("contact_force"), std::string::npos) << st.reason;
}

TEST(RobotServer, DepthFrameCrossesWithIntrinsicsAndPose) {
  // A synthetic renderer (no OSMesa in this test): a ramp, the camera at
  // the TCP, the robot time.
  ServerThread server({}, [](MujocoRobot& r) {
    r.set_depth_renderer([&r](const mjModel*, mjData* d, gift::DepthImage& img) {
      img.intrinsics = {64, 48, 60.0, 61.0, 31.5, 23.5};
      img.depth_m.resize(64 * 48);
      for (size_t i = 0; i < img.depth_m.size(); ++i) img.depth_m[i] = float(i % 7) * 0.25f;
      img.X_WC = r.tcp_pose();
      img.t_s = d->time;
      return gift::Status::Ok();
    });
  });
  gift::remote::RemoteRobot remote(server.endpoint(), client_options());
  gift::DepthImage img;
  EXPECT_EQ(remote.capture_depth(img).code, StatusCode::kNotReady) << "not started";
  ASSERT_TRUE(remote.start().ok());
  ASSERT_TRUE(remote.wait(0.05).ok());
  const Status s = remote.capture_depth(img);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(img.width(), 64);
  ASSERT_EQ(img.height(), 48);
  EXPECT_EQ(img.intrinsics.fy, 61.0);
  EXPECT_EQ(img.intrinsics.cx, 31.5);
  for (size_t i = 0; i < img.depth_m.size(); ++i) ASSERT_EQ(img.depth_m[i], float(i % 7) * 0.25f) << i;
  gift::RobotState st;
  ASSERT_TRUE(remote.read_state(st).ok());
  EXPECT_EQ(img.t_s, st.t_s);
  EXPECT_LT(gift::translation_distance(img.X_WC, st.X_WG), 1e-12);
}

TEST(RobotServer, HeartbeatsAreAnsweredDuringALongMotion) {
  RobotServerOptions o;
  o.real_time_factor = 1.0;  // a 1.2 s motion takes 1.2 s of wall time
  ServerThread server(o);
  gift::remote::RemoteRobot remote(server.endpoint(), client_options(0.3));
  ASSERT_TRUE(remote.start().ok());
  gift::RobotState s;
  ASSERT_TRUE(remote.read_state(s).ok());
  const auto t = gift::screw_motion(s.X_WG, gift::DualQuaternion::from_translation(Eigen::Vector3d(0, 0, -0.05)) * s.X_WG, 1.2);
  const uint64_t hb0 = remote.heartbeats_sent();
  const Status st = remote.follow_pose_trajectory(t);
  // Without answers from the server's network thread the call would have
  // failed after 0.3 s of silence.
  EXPECT_TRUE(st.ok()) << st.message();
  EXPECT_GT(remote.heartbeats_sent() - hb0, 10u);
  EXPECT_GT(server.server->stats().heartbeats, 10u);
}

TEST(RobotServer, MalformedMessagesAreRefusedAndTheServerKeepsServing) {
  RobotServerOptions o;
  o.max_message_bytes = 64 * 1024;
  o.hard_limit_bytes = 256 * 1024;
  ServerThread server(o);
  {
    RawClient raw(server.endpoint(), true);
    raw.expect_refused("hello, robot", "too_short");
    raw.expect_refused(std::string(40, 'x'), "bad_magic");
    std::string v2 = frame(MessageType::kStart, 1);
    v2[4] = 2;
    raw.send(v2);
    Message r;
    ASSERT_TRUE(raw.recv(r, 5000));
    EXPECT_EQ(r.header.value("error", ""), "version_mismatch");
    EXPECT_EQ(r.seq, 1u) << "the error reply names the refused request";
    EXPECT_EQ(r.version, gift::remote::kProtocolVersion) << "and says which version the server speaks";
    Message big;
    big.type = uint16_t(MessageType::kStart);
    big.seq = 2;
    big.payload.assign(100 * 1024, 'z');
    raw.expect_refused(gift::remote::encode(big), "oversized");
    raw.expect_refused(frame(MessageType::kStart, 3) + "trailing", "length_mismatch");
    std::string not_object = frame(MessageType::kStart, 4, nlohmann::json::object());
    not_object[24] = '7';  // header "7}" is no JSON object
    raw.expect_refused(not_object, "bad_json");
    raw.expect_refused(frame(MessageType(99), 5), "unknown_type");
    raw.expect_refused(frame(MessageType(uint16_t(MessageType::kStart) | 0x8000), 6), "unknown_type");
    // Out of order: 10 is served, then 7 is late.
    raw.send(frame(MessageType::kHeartbeat, 10));
    ASSERT_TRUE(raw.recv(r, 5000));
    EXPECT_EQ(r.type, uint16_t(MessageType::kHeartbeat) | 0x8000);
    raw.expect_refused(frame(MessageType::kReadState, 7), "stale_sequence");
    raw.expect_refused(frame(MessageType::kStart, 10), "stale_sequence");
    // Schema violations inside a well-formed frame.
    Message bad_traj;
    bad_traj.type = uint16_t(MessageType::kFollowPoseTrajectory);
    bad_traj.seq = 11;
    gift::remote::put_pose_trajectory(bad_traj, gift::PoseTrajectory(3));
    bad_traj.header["poses"] = 4;
    raw.send(frame(MessageType::kStart, 12));  // (started, so the command gets to the schema check)
    ASSERT_TRUE(raw.recv(r, 5000));
    bad_traj.seq = 13;
    raw.expect_refused(gift::remote::encode(bad_traj), "bad_field");
    raw.expect_refused(frame(MessageType::kWait, 14, {{"duration_s", "long"}}), "bad_field");
    raw.expect_refused(frame(MessageType::kMoveGripper, 15), "bad_field");
    // Two frames in one message.
    raw.send(frame(MessageType::kStart, 16), ZMQ_SNDMORE);
    raw.send(frame(MessageType::kStart, 17));
    ASSERT_TRUE(raw.recv(r, 5000));
    EXPECT_EQ(r.header.value("error", ""), "length_mismatch");
  }
  {
    // Beyond the hard limit: ZeroMQ drops the connection unread; no reply.
    RawClient raw(server.endpoint(), true);
    Message huge;
    huge.type = uint16_t(MessageType::kStart);
    huge.seq = 1;
    huge.payload.assign(300 * 1024, 'z');
    raw.send(gift::remote::encode(huge));
    Message r;
    EXPECT_FALSE(raw.recv(r, 500));
  }
  gift::remote::RemoteRobot remote(server.endpoint(), client_options());
  EXPECT_TRUE(remote.start().ok());
  gift::RobotState s;
  EXPECT_TRUE(remote.read_state(s).ok()) << "the server still serves";
  EXPECT_GE(server.server->stats().refused, 14u);
}

TEST(RobotServer, UnauthenticatedClientsAreRefused) {
  ServerThread server;
  {
    // No CURVE at all: the handshake fails, nothing is executed.
    RawClient plain(server.endpoint(), false);
    plain.send(frame(MessageType::kStart, 1));
    Message r;
    EXPECT_FALSE(plain.recv(r, 400));
  }
  EXPECT_EQ(server.server->stats().commands, 0u);
  // A key that is not in authorized_clients/: the ZAP handler says 400.
  gift::remote::ClientOptions intruder = client_options();
  intruder.keys_dir = keys_dir() + "/intruder";
  intruder.connect_timeout_s = 2.0;
  try {
    gift::remote::RemoteRobot r(server.endpoint(), intruder);
    FAIL() << "an unlisted key got in";
  } catch (const gift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("refused our CURVE key"), std::string::npos) << e.what();
  }
  EXPECT_GE(server.server->stats().auth_refused, 1u);
  EXPECT_EQ(server.server->stats().commands, 0u);
  {
    // Raw bytes on the TCP port (not even ZMTP).
    const std::string ep = server.endpoint();
    const int port = std::stoi(ep.substr(ep.rfind(':') + 1));
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(uint16_t(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    const char junk[] = "GET / HTTP/1.0\r\n\r\n\xff\x00\x13garbage";
    EXPECT_GT(::write(fd, junk, sizeof junk), 0);
    ::close(fd);
  }
  gift::remote::RemoteRobot ok(server.endpoint(), client_options());
  EXPECT_TRUE(ok.start().ok()) << "the server still serves";
  EXPECT_EQ(ok.welcome().value("user", ""), "client");
}

TEST(RobotServer, BusyWhileAMotionRunsAndStopAbortsIt) {
  RobotServerOptions o;
  o.real_time_factor = 1.0;
  ServerThread server(o);
  gift::remote::RemoteRobot a(server.endpoint(), client_options());
  gift::remote::RemoteRobot b(server.endpoint(), client_options());
  ASSERT_TRUE(a.start().ok());
  gift::RobotState s;
  ASSERT_TRUE(a.read_state(s).ok());
  const auto t = gift::screw_motion(s.X_WG, gift::DualQuaternion::from_translation(Eigen::Vector3d(0, 0, -0.1)) * s.X_WG, 3.0);
  Status motion;
  std::thread mover([&] { motion = a.follow_pose_trajectory(t); });
  // Wait until the server reports the motion running.
  Status busy;
  for (int k = 0; k < 200; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    busy = b.read_state(s);
    if (!busy.ok()) break;
  }
  EXPECT_EQ(busy.code, StatusCode::kNotReady) << busy.message();
  EXPECT_NE(busy.reason.find("busy"), std::string::npos) << busy.reason;
  EXPECT_TRUE(b.stop().ok());
  mover.join();
  EXPECT_EQ(motion.code, StatusCode::kFailed) << motion.message();
  EXPECT_NE(motion.reason.find("stop request"), std::string::npos) << motion.reason;
  // Stopped: motions are refused until start().
  EXPECT_EQ(a.wait(0.1).code, StatusCode::kNotReady);
  EXPECT_TRUE(a.start().ok());
}

TEST(RobotServer, SilentClientMotionIsAbortedAndTheRobotHolds) {
  RobotServerOptions o;
  o.real_time_factor = 1.0;
  o.client_timeout_s = 0.2;
  ServerThread server(o);
  gift::remote::RemoteRobot watcher(server.endpoint(), client_options());
  ASSERT_TRUE(watcher.start().ok());
  gift::RobotState s0;
  ASSERT_TRUE(watcher.read_state(s0).ok());
  // A client that sends a 3 s motion and then nothing (no heartbeat).
  RawClient raw(server.endpoint(), true);
  Message q;
  q.type = uint16_t(MessageType::kFollowPoseTrajectory);
  q.seq = 1;
  gift::remote::put_pose_trajectory(
      q, gift::screw_motion(s0.X_WG, gift::DualQuaternion::from_translation(Eigen::Vector3d(0, 0, -0.1)) * s0.X_WG, 3.0));
  raw.send(gift::remote::encode(q));
  Message r;
  ASSERT_TRUE(raw.recv(r, 10000));
  EXPECT_EQ(r.seq, 1u);
  const Status st = gift::remote::get_status(r.header);
  EXPECT_EQ(st.code, StatusCode::kFailed);
  EXPECT_NE(st.reason.find("went silent"), std::string::npos) << st.reason;
  gift::RobotState s1, s2;
  ASSERT_TRUE(watcher.read_state(s1).ok());
  EXPECT_LT(s1.t_s - s0.t_s, 3.0) << "aborted before the motion's end";
  EXPECT_GT(gift::translation_distance(s1.X_WG, s0.X_WG), 1e-4) << "it had started moving";
  // Holding: no physics runs until the next command; the pose stays.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(watcher.read_state(s2).ok());
  EXPECT_EQ(s2.t_s, s1.t_s);
  EXPECT_EQ(s2.joints.q, s1.joints.q);
  EXPECT_EQ(server.server->stats().aborted, 1u);
}

TEST(RobotServer, RefusesNonLoopbackBindUnlessAllowed) {
  RobotServerOptions o;
  o.bind = "tcp://0.0.0.0:5599";
  o.keys_dir = keys_dir();
  EXPECT_THROW(RobotServer(std::make_unique<MujocoRobot>(load_mjcf_file(kScene)), o), gift::InputError);
  EXPECT_TRUE(is_loopback_endpoint("tcp://127.0.0.1:5555"));
  EXPECT_TRUE(is_loopback_endpoint("tcp://localhost:*"));
  EXPECT_TRUE(is_loopback_endpoint("tcp://[::1]:5555"));
  EXPECT_FALSE(is_loopback_endpoint("tcp://*:5555"));
  EXPECT_FALSE(is_loopback_endpoint("tcp://192.168.1.2:5555"));
}

// A fake server (a bare ROUTER) shows the client's side of the rules.
struct FakeServer {
  FakeServer() {
    ctx = zmq_ctx_new();
    s = zmq_socket(ctx, ZMQ_ROUTER);
    const int one = 1, zero = 0;
    const auto key = gift::remote::read_key_file(keys_dir() + "/server.key", true);
    zmq_setsockopt(s, ZMQ_LINGER, &zero, sizeof zero);
    zmq_setsockopt(s, ZMQ_CURVE_SERVER, &one, sizeof one);
    zmq_setsockopt(s, ZMQ_CURVE_SECRETKEY, key.secret_z85.c_str(), 40);
    zmq_bind(s, "tcp://127.0.0.1:*");
    char ep[256];
    size_t len = sizeof ep;
    zmq_getsockopt(s, ZMQ_LAST_ENDPOINT, ep, &len);
    endpoint = ep;
  }
  ~FakeServer() {
    zmq_close(s);
    zmq_ctx_term(ctx);
  }
  // Next request (skipping heartbeats unless wanted): identity + message.
  bool next(std::string& id, Message& m, int timeout_ms, bool heartbeats = false) {
    for (;;) {
      zmq_pollitem_t item{s, 0, ZMQ_POLLIN, 0};
      if (zmq_poll(&item, 1, timeout_ms) <= 0) return false;
      char buf[1 << 16];
      const int n = zmq_recv(s, buf, sizeof buf, 0);
      id.assign(buf, size_t(n));
      const int k = zmq_recv(s, buf, sizeof buf, 0);
      gift::remote::decode(buf, size_t(k), sizeof buf, m);
      if (heartbeats || m.type != uint16_t(MessageType::kHeartbeat)) return true;
    }
  }
  void send(const std::string& id, const Message& m) {
    const std::string b = gift::remote::encode(m);
    zmq_send(s, id.data(), id.size(), ZMQ_SNDMORE);
    zmq_send(s, b.data(), b.size(), 0);
  }
  void welcome(std::string& id) {
    Message m;
    ASSERT_TRUE(next(id, m, 5000));
    ASSERT_EQ(m.type, uint16_t(MessageType::kHello));
    Message r;
    r.type = m.type | 0x8000;
    r.seq = m.seq;
    r.header = {{"status", "ok"}, {"lower_limits", {-1, -1}}, {"upper_limits", {1, 1}}};
    send(id, r);
  }
  void* ctx;
  void* s;
  std::string endpoint;
};

TEST(RemoteRobot, DiscardsLateRepliesAndDetectsSilence) {
  FakeServer fake;
  std::string id;
  std::thread server([&] {
    fake.welcome(id);
    Message m;
    ASSERT_TRUE(fake.next(id, m, 5000));  // read_state
    Message late;
    late.type = m.type | 0x8000;
    late.seq = m.seq - 1;  // a reply to an older request
    late.header = {{"status", "failed"}, {"reason", "stale"}};
    fake.send(id, late);
    Message r = late;
    r.seq = m.seq;
    r.header = gift::remote::robot_state_to_json(gift::RobotState{1.5, {Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)}, {}, 0.07, false});
    gift::remote::put_status(r.header, Status::Ok());
    fake.send(id, r);
    // Then: a wait that is never answered, and no heartbeat replies.
    ASSERT_TRUE(fake.next(id, m, 5000));
  });
  gift::remote::RemoteRobot robot(fake.endpoint, client_options(0.08));
  EXPECT_EQ(robot.num_joints(), 2);
  gift::RobotState s;
  const Status st = robot.read_state(s);
  EXPECT_TRUE(st.ok()) << st.message();
  EXPECT_EQ(s.t_s, 1.5);
  EXPECT_EQ(robot.late_replies(), 1u);
  const auto t0 = std::chrono::steady_clock::now();
  const Status w = robot.wait(5.0);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  server.join();
  EXPECT_EQ(w.code, StatusCode::kFailed);
  EXPECT_NE(w.reason.find("no message from the server"), std::string::npos) << w.reason;
  EXPECT_LT(took, 4.0) << "gave up long before the 5 s wait would have ended";
  EXPECT_TRUE(robot.link_lost());
  // Motion calls now refuse without commanding.
  EXPECT_EQ(robot.move_gripper(0.05).code, StatusCode::kFailed);
}

TEST(RemoteRobot, VersionMismatchReplyIsAClearError) {
  FakeServer fake;
  std::thread server([&] {
    std::string id;
    Message m;
    ASSERT_TRUE(fake.next(id, m, 5000));
    Message r;
    r.version = 2;
    r.type = m.type | 0x8000;
    r.seq = m.seq;
    fake.send(id, r);
  });
  try {
    gift::remote::RemoteRobot robot(fake.endpoint, client_options(0.5));
    FAIL();
  } catch (const gift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
  server.join();
}

TEST(RemoteRobot, BadEndpointAndMissingKeysAreInputErrors) {
  EXPECT_THROW(gift::remote::RemoteRobot("localhost:5555", client_options()), gift::InputError);
  gift::remote::ClientOptions c = client_options();
  c.keys_dir = "/nonexistent/keys";
  EXPECT_THROW(gift::remote::RemoteRobot("tcp://127.0.0.1:1", c), gift::InputError);
  c = client_options();
  c.connect_timeout_s = 0.3;
  EXPECT_THROW(gift::remote::RemoteRobot("tcp://127.0.0.1:1", c), gift::InputError) << "nobody listens";
}

// sim.depth_noise (what `gift perceive --backend` sends first): the served
// plain robot is rebuilt with the client's noise model and served, unless it
// already has it; bad fields and servers that cannot rebuild refuse. The
// rebuilt robot's renderer here writes its seed into the pixels.
TEST(RobotServer, DepthNoiseRequestRebuildsTheServedRobotOnlyWhenItChanges) {
  const ModelPtr model = load_mjcf_file(kScene);
  int rebuilt = 0;
  RobotServerOptions o;
  o.plain_noise.enabled = true;
  o.plain_noise.seed = 1;
  o.remake_robot = [&](const DepthNoiseOptions& noise) {
    ++rebuilt;
    MujocoRobotOptions ro;
    ro.depth_noise = noise;
    auto r = std::make_unique<MujocoRobot>(model, ro);
    const float mark = noise.enabled ? float(noise.seed) : -1.0f;
    r->set_depth_renderer([mark](const mjModel*, mjData*, gift::DepthImage& image) {
      image.intrinsics.width = 2, image.intrinsics.height = 2;
      image.intrinsics.fx = image.intrinsics.fy = 100.0, image.intrinsics.cx = image.intrinsics.cy = 1.0;
      image.depth_m.assign(4, mark);
      return Status::Ok();
    });
    return r;
  };
  ServerThread server(o);
  gift::remote::RemoteRobot robot(server.endpoint(), client_options());
  const auto noise = [&](nlohmann::json header) {
    Message q, r;
    q.type = uint16_t(MessageType::kSimDepthNoise);
    q.header = std::move(header);
    const Status s = robot.call(q, r, 5.0);
    return s.ok() ? gift::remote::get_status(r.header) : s;
  };
  ASSERT_TRUE(noise({{"enabled", true}, {"seed", 1}}).ok());
  EXPECT_EQ(rebuilt, 0);  // the noise it has: kept
  ASSERT_TRUE(noise({{"enabled", true}, {"seed", 42}}).ok());
  EXPECT_EQ(rebuilt, 1);
  gift::DepthImage image;
  EXPECT_FALSE(robot.capture_depth(image).ok()) << "rebuilt robots are not started";
  ASSERT_TRUE(robot.start().ok());
  ASSERT_TRUE(robot.capture_depth(image).ok());
  EXPECT_EQ(image.depth_m, std::vector<float>(4, 42.0f));  // the new robot serves
  ASSERT_TRUE(noise({{"enabled", false}, {"seed", 42}}).ok());
  EXPECT_EQ(rebuilt, 2);
  ASSERT_TRUE(noise({{"enabled", false}, {"seed", 42}}).ok());
  EXPECT_EQ(rebuilt, 2);
  for (const nlohmann::json& bad : {nlohmann::json{{"seed", 3}}, nlohmann::json{{"enabled", 1}, {"seed", 3}},
                                    nlohmann::json{{"enabled", true}, {"seed", -3}},
                                    nlohmann::json{{"enabled", true}, {"seed", "3"}}}) {
    const Status s = noise(bad);
    EXPECT_NE(s.message().find("bad_field"), std::string::npos) << bad.dump() << ": " << s.message();
  }
  EXPECT_EQ(rebuilt, 2);
  // A server that cannot rebuild its robot says so.
  ServerThread plain;
  gift::remote::RemoteRobot other(plain.endpoint(), client_options());
  Message q, r;
  q.type = uint16_t(MessageType::kSimDepthNoise);
  q.header = {{"enabled", true}, {"seed", 5}};
  const Status s = other.call(q, r, 5.0);
  EXPECT_NE(s.message().find("unsupported"), std::string::npos) << s.message();
}

// teach_samples is served at once also with no recording, and `teach`
// without a simulated person (no sim.teach) is refused with the reason.
TEST(RobotServer, TeachNeedsAPersonAndSamplesAnswerAtOnce) {
  ServerThread server;
  gift::remote::RemoteRobot robot(server.endpoint(), client_options());
  EXPECT_EQ(robot.welcome().value("teach", 0), gift::remote::kTeachVersion);
  ASSERT_TRUE(robot.start().ok());
  gift::remote::TeachRecording rec;
  const Status s = robot.teach({}, rec);
  EXPECT_NE(s.message().find("unsupported"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("sim.teach"), std::string::npos) << s.message();
  EXPECT_TRUE(rec.samples.empty());
  gift::remote::TeachRequest bad;
  bad.rate_hz = -1.0;
  EXPECT_EQ(robot.teach(bad, rec).code, StatusCode::kInvalidArgument);
  Message q, r;
  q.type = uint16_t(MessageType::kTeachSamples);
  q.header = {{"from", 0}};
  ASSERT_TRUE(robot.call(q, r, 5.0).ok());
  size_t from = 99;
  EXPECT_TRUE(gift::remote::get_teach_samples(r, from).empty());
  EXPECT_EQ(from, 0u);
  EXPECT_EQ(r.header["running"], false);
  gift::RobotState state;
  EXPECT_TRUE(robot.read_state(state).ok());  // still serving
}

}  // namespace
}  // namespace sim
