#include "gift/remote/remote_robot.h"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include <zmq.h>

#include "gift/core/error.h"
#include "gift/remote/curve_keys.h"
#include "gift/robot/contact_offset.h"

namespace gift::remote {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

std::string ms(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f ms", 1e3 * s);
  return buf;
}

// Every live RemoteRobot needs a distinct monitor address in its context.
int next_monitor_id() {
  static std::atomic<int> id{0};
  return ++id;
}

bool recv_frame(void* socket, std::string& out, bool& more) {
  zmq_msg_t msg;
  zmq_msg_init(&msg);
  if (zmq_msg_recv(&msg, socket, ZMQ_DONTWAIT) < 0) {
    zmq_msg_close(&msg);
    return false;
  }
  out.assign(static_cast<const char*>(zmq_msg_data(&msg)), zmq_msg_size(&msg));
  more = zmq_msg_more(&msg);
  zmq_msg_close(&msg);
  return true;
}

}  // namespace

RemoteRobot::RemoteRobot(const std::string& endpoint, ClientOptions options)
    : endpoint_(endpoint), options_(std::move(options)) {
  const std::string name = "remote backend '" + endpoint_ + "'";
  if (endpoint_.rfind("tcp://", 0) != 0 && endpoint_.rfind("ipc://", 0) != 0) {
    throw InputError(name, "is not a ZeroMQ endpoint", "give tcp://HOST:PORT (e.g. tcp://127.0.0.1:5555) or sim");
  }
  if (!(options_.heartbeat_interval_s > 0 && options_.link_timeout_s > options_.heartbeat_interval_s)) {
    throw InputError(name, "link_timeout_s must exceed heartbeat_interval_s > 0");
  }
  const std::string dir = options_.keys_dir.empty() ? default_keys_dir() : options_.keys_dir;
  const CurveKeyPair mine =
      read_key_file((std::filesystem::path(dir) / (options_.client_key + ".key")).string(), true);
  const CurveKeyPair server = read_key_file((std::filesystem::path(dir) / "server.pub").string(), false);
  client_public_ = mine.public_z85;
  client_secret_ = mine.secret_z85;
  server_public_ = server.public_z85;
  context_ = zmq_ctx_new();
  Message hello, reply;
  hello.type = uint16_t(MessageType::kHello);
  hello.header = {{"client", "gift RemoteRobot"}, {"protocol", kProtocolVersion}};
  const Status s = call(hello, reply, options_.connect_timeout_s);
  if (!s.ok()) {
    close_socket();
    zmq_ctx_term(context_);
    context_ = nullptr;
    throw InputError(name, s.reason, "is `gift sim serve` running there, with keys from the same `gift sim keys`?");
  }
  link_lost_ = false;
  welcome_ = reply.header;
  try {
    lower_ = vector_from_json(welcome_.value("lower_limits", json()), "lower_limits");
    upper_ = vector_from_json(welcome_.value("upper_limits", json()), "upper_limits");
  } catch (const ProtocolError& e) {
    throw InputError(name, std::string("hello reply: ") + e.what());
  }
  if (lower_.size() != upper_.size()) throw InputError(name, "hello reply: limits differ in length");
}

RemoteRobot::~RemoteRobot() {
  close_socket();
  if (context_) zmq_ctx_term(context_);
}

void RemoteRobot::open_socket() {
  socket_ = zmq_socket(context_, ZMQ_DEALER);
  const int zero = 0, one = 1;
  const int64_t max_bytes = int64_t(options_.max_message_bytes);
  zmq_setsockopt(socket_, ZMQ_LINGER, &zero, sizeof zero);
  // Queue only on a finished handshake: a command is never delivered to a
  // server that (re)appears later.
  zmq_setsockopt(socket_, ZMQ_IMMEDIATE, &one, sizeof one);
  zmq_setsockopt(socket_, ZMQ_MAXMSGSIZE, &max_bytes, sizeof max_bytes);
  zmq_setsockopt(socket_, ZMQ_CURVE_SERVERKEY, server_public_.c_str(), 40);
  zmq_setsockopt(socket_, ZMQ_CURVE_PUBLICKEY, client_public_.c_str(), 40);
  zmq_setsockopt(socket_, ZMQ_CURVE_SECRETKEY, client_secret_.c_str(), 40);
  const std::string mon = "inproc://gift-remote-monitor-" + std::to_string(next_monitor_id()) + "-" +
                          std::to_string(++socket_generation_);
  zmq_socket_monitor(socket_, mon.c_str(),
                     ZMQ_EVENT_DISCONNECTED | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH |
                         ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL |
                         ZMQ_EVENT_HANDSHAKE_SUCCEEDED);
  monitor_ = zmq_socket(context_, ZMQ_PAIR);
  zmq_setsockopt(monitor_, ZMQ_LINGER, &zero, sizeof zero);
  zmq_connect(monitor_, mon.c_str());
  zmq_connect(socket_, endpoint_.c_str());
}

void RemoteRobot::close_socket() {
  if (socket_) {
    zmq_socket_monitor(socket_, nullptr, 0);
    zmq_close(socket_);
    socket_ = nullptr;
  }
  if (monitor_) {
    zmq_close(monitor_);
    monitor_ = nullptr;
  }
}

Status RemoteRobot::lost(const std::string& why) {
  close_socket();
  link_lost_ = true;
  lost_reason_ = why;
  return Status::Error(StatusCode::kFailed, "link to " + endpoint_ + " lost: " + why);
}

Status RemoteRobot::call(Message& request, Message& reply, double silence_timeout_s) {
  return call(request, reply, silence_timeout_s, nullptr);
}

Status RemoteRobot::call(Message& request, Message& reply, double silence_timeout_s, SideRequest* side) {
  if (!socket_) open_socket();
  const char* what = to_string(MessageType(request.type));
  request.seq = ++seq_;
  const std::string bytes = encode(request);
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_heard = t0;
  Clock::time_point next_heartbeat = t0 + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(options_.heartbeat_interval_s));
  bool sent = false, handshaken = false;
  uint64_t side_seq = 0;  // the outstanding side request (0: none)
  Clock::time_point next_side =  // the first fetch one interval after the request
      t0 + (side ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(side->interval_s))
                 : Clock::duration::zero());
  std::string frame;
  for (;;) {
    if (!sent) {
      // ZMQ_IMMEDIATE: EAGAIN until the connection and its handshake are up.
      if (zmq_send(socket_, bytes.data(), bytes.size(), ZMQ_DONTWAIT) >= 0) {
        sent = true;
      } else if (zmq_errno() != EAGAIN) {
        return lost(std::string("send: ") + zmq_strerror(zmq_errno()));
      }
    }
    zmq_pollitem_t items[2] = {{socket_, 0, ZMQ_POLLIN, 0}, {monitor_, 0, ZMQ_POLLIN, 0}};
    zmq_poll(items, 2, sent ? 5 : 1);
    // Connection events: a refused key or a closed connection end the call now.
    while (items[1].revents & ZMQ_POLLIN) {
      std::string ev, addr;
      bool more = false;
      if (!recv_frame(monitor_, ev, more)) break;
      if (more) recv_frame(monitor_, addr, more);
      if (ev.size() < 6) continue;
      uint16_t event;
      uint32_t value;
      std::memcpy(&event, ev.data(), 2);
      std::memcpy(&value, ev.data() + 2, 4);
      if (event == ZMQ_EVENT_HANDSHAKE_SUCCEEDED) {
        handshaken = true;
      } else if (event == ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) {
        return lost("the server refused our CURVE key (status " + std::to_string(value) +
                    "); is our public key in the server's authorized_clients/?");
      } else if (event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL || event == ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL) {
        return lost("CURVE handshake failed (wrong server.pub, or the server is not a gift server)");
      } else if (event == ZMQ_EVENT_DISCONNECTED && (sent || handshaken)) {
        return lost(std::string("the server closed the connection during ") + what);
      }
    }
    bool more = false;
    while (recv_frame(socket_, frame, more)) {
      while (more) {  // one frame per message: drain and refuse the rest
        std::string extra;
        if (!recv_frame(socket_, extra, more)) break;
      }
      last_heard = Clock::now();
      Message m;
      const DecodeResult d = decode(frame.data(), frame.size(), options_.max_message_bytes, m);
      if (!d.ok()) {
        if (d.code == ProtocolErrorCode::kVersionMismatch) {
          return lost("version mismatch: " + d.reason);
        }
        return lost(std::string("malformed reply (") + to_string(d.code) + "): " + d.reason);
      }
      // Heartbeat replies are signs of life; one is the reply only to a heartbeat request.
      if (m.type == (uint16_t(MessageType::kHeartbeat) | kReplyBit) && m.seq != request.seq) continue;
      if (side && side_seq != 0 && m.seq == side_seq) {
        side_seq = 0;
        next_side = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(side->interval_s));
        if (m.type != (uint16_t(MessageType::kError) | kReplyBit)) side->on_reply(m);
        continue;
      }
      if (m.seq != request.seq) {
        ++late_replies_;  // a reply to an earlier, abandoned request
        continue;
      }
      if (m.type == (uint16_t(MessageType::kError) | kReplyBit)) {
        Status s = get_status(m.header);
        const std::string err = m.header.value("error", std::string("error"));
        if (s.ok()) s.code = StatusCode::kFailed;
        s.reason = std::string("server refused ") + what + ": " + err + ": " + s.reason;
        if (err == "version_mismatch") s.code = StatusCode::kFailed;
        return s;
      }
      if (m.type != (request.type | kReplyBit)) {
        return lost(std::string("reply of type ") + std::to_string(m.type) + " to a " + what);
      }
      reply = std::move(m);
      return Status::Ok();
    }
    const Clock::time_point now = Clock::now();
    if (sent && now >= next_heartbeat) {
      Message hb;
      hb.type = uint16_t(MessageType::kHeartbeat);
      hb.seq = ++seq_;
      const std::string hbytes = encode(hb);
      if (zmq_send(socket_, hbytes.data(), hbytes.size(), ZMQ_DONTWAIT) >= 0) ++heartbeats_sent_;
      next_heartbeat = now + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(options_.heartbeat_interval_s));
    }
    if (side && sent && side_seq == 0 && now >= next_side) {
      Message sm = side->make();
      sm.seq = ++seq_;
      const std::string sbytes = encode(sm);
      if (zmq_send(socket_, sbytes.data(), sbytes.size(), ZMQ_DONTWAIT) >= 0) side_seq = sm.seq;
    }
    const double silent = std::chrono::duration<double>(now - last_heard).count();
    if (silent > silence_timeout_s) {
      if (!sent) return lost("no connection to the server within " + ms(silence_timeout_s));
      return lost("no message from the server for " + ms(silent) + " during " + what + " (heartbeat timeout " +
                  ms(silence_timeout_s) + ")");
    }
  }
}

Status RemoteRobot::motion_allowed() const {
  if (link_lost_) {
    return Status::Error(StatusCode::kFailed,
                         "link to " + endpoint_ + " was lost (" + lost_reason_ + "); start() reconnects");
  }
  return Status::Ok();
}

Status RemoteRobot::simple(MessageType type, json header, Message* reply_out) {
  Message req, reply;
  req.type = uint16_t(type);
  req.header = std::move(header);
  const Status s = call(req, reply, options_.link_timeout_s);
  if (!s.ok()) return s;
  if (reply_out) *reply_out = std::move(reply);
  return get_status(reply_out ? reply_out->header : reply.header);
}

Status RemoteRobot::start() {
  Message req, reply;
  req.type = uint16_t(MessageType::kStart);
  // A reconnect may need a new TCP + CURVE handshake.
  const Status s = call(req, reply, link_lost_ ? options_.connect_timeout_s : options_.link_timeout_s);
  if (!s.ok()) return s;
  const Status r = get_status(reply.header);
  if (r.ok()) link_lost_ = false;
  return r;
}

Status RemoteRobot::stop() { return simple(MessageType::kStop, json::object()); }

Status RemoteRobot::read_state(RobotState& state) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  Message reply;
  Status s = simple(MessageType::kReadState, json::object(), &reply);
  if (!s.ok()) return s;
  try {
    state = robot_state_from_json(reply.header);
  } catch (const ProtocolError& e) {
    return Status::Error(StatusCode::kFailed, std::string("state reply: ") + e.what());
  }
  return Status::Ok();
}

Status RemoteRobot::send_pose_trajectory(MessageType type, const PoseTrajectory& trajectory, const json& extra,
                                         TrackingReport* report, Message& reply) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  for (size_t i = 0; i < trajectory.size(); ++i) {
    if (!trajectory[i].X_WG.all_finite() || !trajectory[i].X_WG.is_unit(1e-6) || !std::isfinite(trajectory[i].t_s)) {
      return Status::Error(StatusCode::kInvalidArgument,
                           "trajectory pose " + std::to_string(i) + " is not a finite unit dual quaternion");
    }
  }
  Message req;
  req.type = uint16_t(type);
  // Exact dual quaternions to a sim-extension server (bit-identical physics).
  put_pose_trajectory(req, trajectory, welcome_.value("sim_extension", 0) >= 1);
  for (const auto& [key, value] : extra.items()) req.header[key] = value;
  req.header["want_report"] = report != nullptr;
  Status s = call(req, reply, options_.link_timeout_s);
  if (!s.ok()) return s;
  s = get_status(reply.header);
  if (report && reply.header.contains("report")) {
    try {
      *report = tracking_report_from_json(reply.header["report"]);
    } catch (const ProtocolError& e) {
      if (s.ok()) return Status::Error(StatusCode::kFailed, std::string("tracking report: ") + e.what());
    }
  }
  return s;
}

Status RemoteRobot::follow_pose_trajectory(const PoseTrajectory& trajectory, TrackingReport* report) {
  Message reply;
  return send_pose_trajectory(MessageType::kFollowPoseTrajectory, trajectory, json::object(), report, reply);
}

Status RemoteRobot::follow_pose_trajectory_in_contact(const PoseTrajectory& trajectory, const ContactForceSpec& spec,
                                                      TrackingReport* report, ContactForceReport* contact) {
  if (welcome_.value("contact_force", 0) < kContactForceVersion) {
    return Status::Error(StatusCode::kNotReady,
                         "the robot server offers no force-limited tracking (its hello has no contact_force)");
  }
  if (const std::string why = check_contact_force_spec(spec); !why.empty()) {
    return Status::Error(StatusCode::kInvalidArgument, why);
  }
  Message reply;
  Status s = send_pose_trajectory(MessageType::kFollowPoseTrajectoryInContact, trajectory,
                                  {{"contact", contact_force_spec_to_json(spec)}}, report, reply);
  if (contact && reply.header.contains("contact_report")) {
    try {
      *contact = contact_force_report_from_json(reply.header["contact_report"]);
    } catch (const ProtocolError& e) {
      if (s.ok()) return Status::Error(StatusCode::kFailed, std::string("contact report: ") + e.what());
    }
  }
  return s;
}

Status RemoteRobot::follow_joint_trajectory(const JointTrajectory& trajectory) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  Message req;
  req.type = uint16_t(MessageType::kFollowJointTrajectory);
  try {
    put_joint_trajectory(req, trajectory);
  } catch (const ProtocolError& e) {
    return Status::Error(StatusCode::kInvalidArgument, e.what());
  }
  Message reply;
  Status s = call(req, reply, options_.link_timeout_s);
  return s.ok() ? get_status(reply.header) : s;
}

Status RemoteRobot::wait(double duration_s) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  if (!std::isfinite(duration_s)) return Status::Error(StatusCode::kInvalidArgument, "wait duration is not finite");
  return simple(MessageType::kWait, {{"duration_s", duration_s}});
}

Status RemoteRobot::move_gripper(double width_m) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  if (!std::isfinite(width_m)) return Status::Error(StatusCode::kInvalidArgument, "gripper width is not finite");
  return simple(MessageType::kMoveGripper, {{"width_m", width_m}});
}

Status RemoteRobot::grasp(double force_n) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  if (!std::isfinite(force_n)) return Status::Error(StatusCode::kInvalidArgument, "grasp force is not finite");
  return simple(MessageType::kGrasp, {{"force_n", force_n}});
}

Status RemoteRobot::teach(const TeachRequest& request, TeachRecording& out,
                          const std::function<void(const TeachRecording&)>& progress) {
  out = TeachRecording();
  if (Status a = motion_allowed(); !a.ok()) return a;
  if (welcome_.value("teach", 0) < kTeachVersion) {
    return Status::Error(StatusCode::kInvalidArgument,
                         "the robot at " + endpoint_ + " has no teach mode (its hello has no \"teach\")");
  }
  if (!(request.rate_hz > 0.0 && std::isfinite(request.rate_hz)) ||
      !(request.max_duration_s >= 0.0 && std::isfinite(request.max_duration_s)) ||
      !(request.stream_interval_s > 0.0)) {
    return Status::Error(StatusCode::kInvalidArgument, "teach: rate_hz > 0, max_duration_s >= 0, stream interval > 0");
  }
  // Appends a teach_samples reply that continues where we are; a batch out
  // of order (it cannot be, replies are matched) or malformed is dropped.
  std::string stream_error;
  const auto append = [&](const Message& m) {
    try {
      size_t from = 0;
      std::vector<TeachSample> batch = get_teach_samples(m, from);
      if (from != out.samples.size()) return;
      if (!batch.empty() && !out.samples.empty() && !(batch.front().t_s > out.samples.back().t_s))
        throw ProtocolError(ProtocolErrorCode::kBadField, "teach samples: times must increase");
      out.samples.insert(out.samples.end(), batch.begin(), batch.end());
      if (m.header.contains("events")) out.events = teach_events_from_json(m.header["events"]);
      if (!batch.empty() && progress) progress(out);
    } catch (const ProtocolError& e) {
      stream_error = e.what();
    }
  };
  SideRequest side;
  side.interval_s = request.stream_interval_s;
  side.make = [&] {
    Message q;
    q.type = uint16_t(MessageType::kTeachSamples);
    q.header = {{"from", out.samples.size()}};
    return q;
  };
  side.on_reply = [&](const Message& m) {
    ++out.stream_fetches;
    append(m);
  };
  Message req, reply;
  req.type = uint16_t(MessageType::kTeach);
  req.header = {{"rate_hz", request.rate_hz}, {"max_duration_s", request.max_duration_s}};
  Status s = call(req, reply, options_.link_timeout_s, &side);
  if (!s.ok()) return s;
  out.reply = reply.header;
  s = get_status(reply.header);
  // The rest of the samples (also after a teach the robot aborted: what it
  // recorded), until a batch comes back empty with the teach over.
  for (;;) {
    Message q, r;
    q.type = uint16_t(MessageType::kTeachSamples);
    q.header = {{"from", out.samples.size()}};
    const size_t before = out.samples.size();
    const Status f = call(q, r, options_.link_timeout_s);
    if (!f.ok()) return f;
    append(r);
    if (!stream_error.empty()) break;
    if (out.samples.size() == before && !(r.header.contains("running") && r.header["running"] == true)) break;
  }
  const json& n = reply.header.contains("samples") ? reply.header["samples"] : json();
  if (s.ok() && (!n.is_number_unsigned() || n.get<uint64_t>() != out.samples.size()))
    stream_error = "the teach reply says " + n.dump() + " samples, we received " + std::to_string(out.samples.size());
  try {
    if (reply.header.contains("events")) out.events = teach_events_from_json(reply.header["events"]);
  } catch (const ProtocolError& e) {
    stream_error = e.what();
  }
  if (!stream_error.empty() && s.ok()) return Status::Error(StatusCode::kFailed, "teach samples: " + stream_error);
  return s;
}

Status RemoteRobot::capture_depth(DepthImage& image) {
  if (Status a = motion_allowed(); !a.ok()) return a;
  Message reply;
  Status s = simple(MessageType::kCaptureDepth, json::object(), &reply);
  if (!s.ok()) return s;
  try {
    image = get_depth_image(reply);
  } catch (const ProtocolError& e) {
    return Status::Error(StatusCode::kFailed, std::string("depth frame: ") + e.what());
  }
  return Status::Ok();
}

}  // namespace gift::remote
