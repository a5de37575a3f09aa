#include "sim/remote/robot_server.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include <zmq.h>

#include "gift/core/error.h"
#include "gift/remote/curve_keys.h"
#include "gift/remote/protocol.h"
#include "sim/perception/hold_free_bodies.h"
#include "sim/pipeline/demo_record.h"
#include "sim/remote/remote_trial_world.h"
#include "sim/scenario/scenario_spec.h"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;
using gift::Status;
using gift::StatusCode;
using gift::remote::Message;
using gift::remote::MessageType;
using gift::remote::ProtocolError;
using gift::remote::ProtocolErrorCode;
using gift::remote::kReplyBit;
using nlohmann::json;

enum AbortKind : int { kNoAbort = 0, kClientSilent = 1, kStopRequest = 2, kShutdown = 3 };

// Thrown from the pre-step hook to end a running command between two steps.
struct MotionAborted {
  int kind;
};

struct Frame {
  std::string data;
  std::string user_id;  // ZAP user id (the authorized key's file name)
};

// All frames of one message; false if none was waiting.
bool recv_multipart(void* socket, std::vector<Frame>& frames, int flags) {
  frames.clear();
  for (;;) {
    zmq_msg_t msg;
    zmq_msg_init(&msg);
    if (zmq_msg_recv(&msg, socket, frames.empty() ? flags : 0) < 0) {
      zmq_msg_close(&msg);
      return !frames.empty();
    }
    Frame f;
    f.data.assign(static_cast<const char*>(zmq_msg_data(&msg)), zmq_msg_size(&msg));
    if (const char* u = zmq_msg_gets(&msg, "User-Id")) f.user_id = u;
    const bool more = zmq_msg_more(&msg);
    zmq_msg_close(&msg);
    frames.push_back(std::move(f));
    if (!more) return true;
  }
}

void send_multipart(void* socket, const std::vector<std::string>& parts) {
  for (size_t i = 0; i < parts.size(); ++i) {
    zmq_send(socket, parts[i].data(), parts[i].size(), (i + 1 < parts.size() ? ZMQ_SNDMORE : 0) | ZMQ_DONTWAIT);
  }
}

std::string hex_id(const std::string& identity) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (unsigned char c : identity) {
    s += digits[c >> 4];
    s += digits[c & 15];
  }
  return s;
}

}  // namespace

bool is_loopback_endpoint(const std::string& endpoint) {
  if (endpoint.rfind("ipc://", 0) == 0 || endpoint.rfind("inproc://", 0) == 0) return true;
  if (endpoint.rfind("tcp://", 0) != 0) return false;
  std::string host = endpoint.substr(6);
  const size_t colon = host.rfind(':');
  if (colon == std::string::npos) return false;
  host.resize(colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

struct RobotServer::Impl {
  std::unique_ptr<MujocoRobot> owned_robot;  // a plain scene, or
  std::unique_ptr<MujocoTrial> trial;        // a scenario trial (judge attached), or
  std::unique_ptr<MujocoDemo> demo;          // a scenario's demo scene with its simulated person (sim.teach)
  TeachOptions person;                       // sim.teach: the simulated person's hand and gripper use
  MujocoRobot* robot = nullptr;              // the served one (robot thread after construction)
  MujocoRobot::StepHook hold;                // sim.hold_objects on: the free-body hold (robot thread)
  RobotServerOptions options;
  std::map<std::string, std::string> authorized;  // public key (Z85) -> name
  void* ctx = nullptr;
  void* router = nullptr;
  void* zap = nullptr;
  void* pair_io = nullptr;
  void* pair_robot = nullptr;
  std::thread robot_thread;
  json welcome;

  // The teach stream: written by the robot thread while `teach` runs, read
  // by the network thread (teach_samples).
  std::mutex teach_mutex;
  std::vector<gift::remote::TeachSample> teach_samples;
  std::vector<gift::remote::TeachEvent> teach_events;
  bool teach_running = false;

  std::atomic<int> abort_kind{kNoAbort};
  std::atomic<uint64_t> n_commands{0}, n_heartbeats{0}, n_refused{0}, n_auth_refused{0}, n_aborted{0};

  // Network thread only.
  struct Client {
    uint64_t last_seq = 0;
    Clock::time_point last_heard;
    std::string user;
  };
  std::map<std::string, Client> clients;  // by ROUTER identity
  bool busy = false;
  std::string busy_identity;
  uint16_t busy_type = 0;
  Clock::time_point busy_since;

  Clock::time_point log_window_start;
  int log_window_count = 0;
  uint64_t log_suppressed = 0;

  // Robot thread: pacing of robot time against wall time.
  Clock::time_point job_wall0;
  double job_sim0 = 0.0;

  void log(const std::string& line) const {
    if (options.log) {
      options.log(line);
    } else {
      std::fprintf(stderr, "gift sim serve: %s\n", line.c_str());
    }
  }

  void refuse(const std::string& identity, uint64_t seq, ProtocolErrorCode code, const std::string& reason,
              StatusCode status = StatusCode::kInvalidArgument) {
    Message r;
    r.type = uint16_t(MessageType::kError) | kReplyBit;
    r.seq = seq;
    gift::remote::put_status(r.header, Status::Error(status, reason));
    r.header["error"] = gift::remote::to_string(code);
    send_multipart(router, {identity, gift::remote::encode(r)});
    ++n_refused;
    // At most 20 lines a second: a flood of garbage must not flood the log.
    const Clock::time_point now = Clock::now();
    if (now - log_window_start > std::chrono::seconds(1)) {
      if (log_suppressed > 0) log(std::to_string(log_suppressed) + " more refused messages not logged");
      log_window_start = now;
      log_window_count = 0;
      log_suppressed = 0;
    }
    if (++log_window_count > 20) {
      ++log_suppressed;
      return;
    }
    log(std::string("refused a message from ") + hex_id(identity) + ": " + gift::remote::to_string(code) + ": " +
        reason);
  }

  void reply(const std::string& identity, Message& r) { send_multipart(router, {identity, gift::remote::encode(r)}); }

  // ZAP (RFC 27): only the authorized CURVE public keys pass.
  void handle_zap() {
    std::vector<Frame> f;
    if (!recv_multipart(zap, f, ZMQ_DONTWAIT)) return;
    std::string status = "400", text = "CURVE key required", user;
    if (f.size() >= 7 && f[5].data == "CURVE" && f[6].data.size() == 32) {
      char z85[41];
      zmq_z85_encode(z85, reinterpret_cast<const uint8_t*>(f[6].data.data()), 32);
      const auto it = authorized.find(z85);
      if (it != authorized.end()) {
        status = "200";
        text = "OK";
        user = it->second;
      } else {
        text = "key not authorized";
        ++n_auth_refused;
        log(std::string("refused CURVE key ") + z85 + " from " + (f.size() > 3 ? f[3].data : "?") +
            " (not in authorized_clients/)");
      }
    } else {
      ++n_auth_refused;
      log("refused a connection without a CURVE key");
    }
    send_multipart(zap, {"1.0", f.size() > 1 ? f[1].data : "", status, text, user, ""});
  }

  void handle_request(const std::vector<Frame>& frames) {
    const std::string& identity = frames[0].data;
    Client& c = clients[identity];
    const Clock::time_point now = Clock::now();
    c.last_heard = now;
    for (const Frame& f : frames) {
      if (!f.user_id.empty()) c.user = f.user_id;  // ZAP's user id rides on the data frames
    }
    if (frames.size() != 2) {
      refuse(identity, 0, ProtocolErrorCode::kLengthMismatch,
             "a message is one frame; got " + std::to_string(frames.size() - 1));
      return;
    }
    const std::string& bytes = frames[1].data;
    Message m;
    const gift::remote::DecodeResult d =
        gift::remote::decode(bytes.data(), bytes.size(), options.max_message_bytes, m);
    if (!d.ok()) {
      refuse(identity, d.code == ProtocolErrorCode::kVersionMismatch ? m.seq : 0, d.code, d.reason,
             d.code == ProtocolErrorCode::kVersionMismatch ? StatusCode::kFailed : StatusCode::kInvalidArgument);
      return;
    }
    if (!gift::remote::is_request_type(m.type)) {
      refuse(identity, m.seq, ProtocolErrorCode::kUnknownType,
             "message type " + std::to_string(m.type) + " is not a request of protocol version 1");
      return;
    }
    if (m.seq <= c.last_seq) {
      refuse(identity, m.seq, ProtocolErrorCode::kStaleSequence,
             "sequence " + std::to_string(m.seq) + " after " + std::to_string(c.last_seq) +
                 " on this connection (late, reordered or replayed)");
      return;
    }
    c.last_seq = m.seq;
    const MessageType type = MessageType(m.type);
    Message r;
    r.type = m.type | kReplyBit;
    r.seq = m.seq;
    if (type == MessageType::kHeartbeat) {
      r.header = {{"status", "ok"}, {"busy", busy}};
      if (busy) r.header["running"] = gift::remote::to_string(MessageType(busy_type));
      ++n_heartbeats;
      reply(identity, r);
      return;
    }
    if (type == MessageType::kTeachSamples) {
      answer_teach_samples(m, r);
      reply(identity, r);
      return;
    }
    if (type == MessageType::kHello) {
      r.header = welcome;
      r.header["user"] = c.user;
      reply(identity, r);
      log("hello from " + (c.user.empty() ? hex_id(identity) : c.user));
      return;
    }
    if (busy) {
      if (type == MessageType::kStop) {
        abort_kind = kStopRequest;
        gift::remote::put_status(r.header, Status::Ok());
        r.header["aborted"] = gift::remote::to_string(MessageType(busy_type));
        reply(identity, r);
        log(std::string("stop request: aborting ") + gift::remote::to_string(MessageType(busy_type)));
        return;
      }
      refuse(identity, m.seq, ProtocolErrorCode::kBusy,
             std::string("robot busy with ") + gift::remote::to_string(MessageType(busy_type)) +
                 "; only heartbeat, hello, stop and teach_samples are served meanwhile",
             StatusCode::kNotReady);
      return;
    }
    abort_kind = kNoAbort;
    busy = true;
    busy_identity = identity;
    busy_type = m.type;
    busy_since = now;
    send_multipart(pair_io, {identity, bytes});
  }

  // teach_samples {from}: the recorded samples [from, from + 20000) and all
  // events so far; "total" and "running" say what is still to come.
  void answer_teach_samples(const Message& m, Message& r) {
    size_t from = 0;
    if (m.header.contains("from") && m.header["from"].is_number_unsigned())
      from = size_t(std::min<uint64_t>(m.header["from"].get<uint64_t>(), uint64_t(1) << 40));
    std::vector<gift::remote::TeachSample> batch;
    std::lock_guard<std::mutex> lock(teach_mutex);
    const size_t total = teach_samples.size();
    const size_t begin = std::min(from, total), end = std::min(total, begin + 20000);
    batch.assign(teach_samples.begin() + long(begin), teach_samples.begin() + long(end));
    gift::remote::put_teach_samples(r, begin, batch);
    r.header["total"] = total;
    r.header["running"] = teach_running;
    r.header["events"] = gift::remote::teach_events_to_json(teach_events);
    gift::remote::put_status(r.header, Status::Ok());
  }

  // ---- Robot thread ----
  void pre_step(const mjData* d) {
    const int a = abort_kind.load();
    if (a != kNoAbort) throw MotionAborted{a};
    if (options.real_time_factor > 0.0) {
      const auto target = job_wall0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                          (d->time - job_sim0) / options.real_time_factor));
      if (Clock::now() < target) std::this_thread::sleep_until(target);
    }
  }

  // The server's pre-step hook: abort and pacing (no state change), then the
  // free-body hold when sim.hold_objects is on.
  void install_hooks(MujocoRobot& R) {
    R.set_pre_step([this](const mjModel* m, mjData* d) {
      pre_step(d);
      if (hold) hold(m, d);
    });
  }

  [[noreturn]] void unsupported(const Message& q, const std::string& why) {
    throw ProtocolError(ProtocolErrorCode::kUnsupported,
                        std::string(gift::remote::to_string(MessageType(q.type))) + " is not served here: " + why);
  }

  // A name field of a sim-extension request: a plain name, never a path.
  static std::string plain_name(const json& h, const char* f) {
    if (!h.contains(f) || !h[f].is_string() || !is_trial_name(h[f].get<std::string>()))
      throw ProtocolError(ProtocolErrorCode::kBadField,
                          std::string("'") + f + "' must be a plain name (1-64 of A-Z a-z 0-9 _ -)");
    return h[f].get<std::string>();
  }

  // The scenario file a request names, under --scenarios, and its digest;
  // refused when missing or when the client's scenario_fnv1a64 differs.
  struct ServedScenario {
    std::string path, digest;
  };
  ServedScenario served_scenario(const json& h, const std::string& scenario) const {
    ServedScenario out;
    out.path = (std::filesystem::path(options.scenarios_dir) / (scenario + ".yaml")).string();
    if (!std::filesystem::is_regular_file(out.path))
      throw ProtocolError(ProtocolErrorCode::kBadField, "no scenario '" + scenario + "' on the server");
    out.digest = file_digest(out.path);
    if (h.contains("scenario_fnv1a64") && h["scenario_fnv1a64"] != out.digest)
      throw ProtocolError(ProtocolErrorCode::kBadField, "the server's scenario '" + scenario +
                                                            "' differs from the client's (FNV-1a " + out.digest + ")");
    return out;
  }

  // The placed objects' names and poses, as sim.trial and sim.teach answer them.
  static json placed_json(const std::vector<PlacedObject>& objects) {
    json placed = json::array();
    for (const PlacedObject& o : objects) placed.push_back({{"name", o.name}, {"X_WO", gift::remote::pose_to_json(o.X_WO)}});
    return placed;
  }

  // sim.trial {scenario, scenario_fnv1a64?, object, seed}: names only.
  void start_trial(const Message& q, Message& r) {
    if (options.scenarios_dir.empty())
      unsupported(q, "the server was started without --scenarios (it serves one scene)");
    const json& h = q.header;
    const std::string scenario = plain_name(h, "scenario"), object = plain_name(h, "object");
    if (!h.contains("seed") || !h["seed"].is_number_unsigned() || h["seed"].get<uint64_t>() > 0xffffffffull)
      throw ProtocolError(ProtocolErrorCode::kBadField, "'seed' must be an unsigned 32-bit integer");
    const unsigned seed = unsigned(h["seed"].get<uint64_t>());
    const auto [path, digest] = served_scenario(h, scenario);
    auto next = std::make_unique<MujocoTrial>(load_scenario(path), object, seed, options.objects_dir);
    hold = nullptr;
    install_hooks(*next->robot);
    robot = next->robot.get();
    trial = std::move(next);  // the previous world goes here
    owned_robot.reset();
    demo.reset();
    r.header["placed"] = placed_json(trial->scene.objects);
    r.header["scenario_fnv1a64"] = digest;
    r.header["scene"] = scenario + "/" + object + "/seed " + std::to_string(seed);
    log("trial " + r.header["scene"].get<std::string>());
  }

  // An optional number field within [lo, hi].
  static double number_in(const json& h, const char* f, double fallback, double lo, double hi) {
    if (!h.contains(f)) return fallback;
    if (!h[f].is_number() || !std::isfinite(h[f].get<double>()) || h[f].get<double>() < lo || h[f].get<double>() > hi)
      throw ProtocolError(ProtocolErrorCode::kBadField, std::string("'") + f + "' must be a number in [" +
                                                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return h[f].get<double>();
  }

  // sim.teach {scenario, scenario_fnv1a64?, grasp_force_n?, open_width_m?,
  // tail_s?, weld_timeconst_s?, weld_dampratio?}: the scenario's demo scene
  // (build_demo_scene) served for the scan, its hand path the person of the
  // next `teach`. Names only, resolved under --scenarios.
  void start_demo(const Message& q, Message& r) {
    if (options.scenarios_dir.empty())
      unsupported(q, "the server was started without --scenarios (it serves one scene)");
    const json& h = q.header;
    const std::string scenario = plain_name(h, "scenario");
    const auto [path, digest] = served_scenario(h, scenario);
    TeachOptions p;
    p.grasp_force_n = number_in(h, "grasp_force_n", p.grasp_force_n, 0.0, 200.0);
    p.open_width_m = number_in(h, "open_width_m", p.open_width_m, 0.0, 0.2);
    p.tail_s = number_in(h, "tail_s", p.tail_s, 0.0, 60.0);
    p.weld_timeconst_s = number_in(h, "weld_timeconst_s", p.weld_timeconst_s, 0.002, 1.0);
    p.weld_dampratio = number_in(h, "weld_dampratio", p.weld_dampratio, 0.1, 10.0);
    auto next = std::make_unique<MujocoDemo>(load_scenario(path), options.objects_dir);
    if (next->spec.hand_path.empty()) throw ProtocolError(ProtocolErrorCode::kBadField, "scenario '" + scenario + "' has no hand path");
    hold = nullptr;
    install_hooks(*next->robot);
    robot = next->robot.get();
    demo = std::move(next);
    trial.reset();
    owned_robot.reset();
    person = p;
    {
      std::lock_guard<std::mutex> lock(teach_mutex);
      teach_samples.clear();
      teach_events.clear();
    }
    r.header["placed"] = placed_json(demo->scene.objects);
    r.header["scenario_fnv1a64"] = digest;
    r.header["scene"] = scenario + "/demo";
    r.header["guide_s"] = demo->spec.hand_path.back().t_s + person.tail_s;
    log("demo scene " + scenario + " (sim.teach): the simulated hand is the person of the next teach");
  }

  // teach {rate_hz, max_duration_s?}: the kinesthetic teacher of the served
  // demo (its hand drags the compliant arm), samples at rate_hz in simulated
  // time streamed into teach_samples; abort and pacing as for any motion.
  void run_teach(const Message& q, Message& r) {
    if (!demo)
      unsupported(q, "no person to guide the arm in simulation: send sim.teach {scenario} first");
    const double rate_hz = number_in(q.header, "rate_hz", -1.0, 1.0, 1000.0);
    if (rate_hz < 0.0) throw ProtocolError(ProtocolErrorCode::kBadField, "'rate_hz' is required");
    const double max_s = number_in(q.header, "max_duration_s", 0.0, 0.0, 3600.0);
    TeachOptions o = person;
    o.rate_hz = rate_hz;
    o.max_duration_s = max_s;
    // Pace from the teaching model's first step (loading it takes a while).
    bool anchored = false;
    o.before_step = [this, &anchored](const mjModel*, mjData* d) {
      if (!anchored) job_wall0 = Clock::now(), job_sim0 = d->time, anchored = true;
      pre_step(d);
    };
    o.on_sample = [this](const Demonstration& dm) {
      gift::remote::TeachSample x;
      x.t_s = dm.poses.back().t_s;
      x.X_WG = dm.poses.back().X_WG;
      x.gripper_width_m = dm.gripper_width_m.back();
      x.object_held = dm.object_held.back() != 0;
      if (!dm.contact_force_W.empty()) x.force_measured = true, x.contact_force_W = dm.contact_force_W.back();
      std::lock_guard<std::mutex> lock(teach_mutex);
      teach_samples.push_back(x);
      while (teach_events.size() < dm.events.size()) {
        const GripperEvent& e = dm.events[teach_events.size()];
        teach_events.push_back({e.t_s, e.action == GripperAction::kClose});
      }
    };
    {
      std::lock_guard<std::mutex> lock(teach_mutex);
      teach_samples.clear();
      teach_events.clear();
      teach_running = true;
    }
    struct Done {  // the stream says "not running" however the teach ends
      Impl* I;
      ~Done() {
        std::lock_guard<std::mutex> lock(I->teach_mutex);
        I->teach_running = false;
      }
    } done{this};
    const TeachResult t = demo->teach(o, "gift_teach_" + std::filesystem::path(demo->spec.file).stem().string() + ".xml");
    const double guide_s = demo->spec.hand_path.back().t_s + person.tail_s;
    {
      std::lock_guard<std::mutex> lock(teach_mutex);
      // Events after the last sample (none in practice) still count.
      for (size_t k = teach_events.size(); k < t.demo.events.size(); ++k)
        teach_events.push_back({t.demo.events[k].t_s, t.demo.events[k].action == GripperAction::kClose});
      r.header["samples"] = teach_samples.size();
      r.header["events"] = gift::remote::teach_events_to_json(teach_events);
      r.header["duration_s"] = teach_samples.empty() ? 0.0 : teach_samples.back().t_s;
    }
    r.header["rate_hz"] = rate_hz;
    r.header["end"] = max_s > 0.0 && max_s < guide_s ? "max_duration" : "guide finished";
    r.header["source"] = t.demo.source;
    r.header["max_guide_offset_m"] = t.max_hand_offset_m;
    gift::remote::put_status(r.header, t.status);
  }

  // sim.depth_noise {enabled, seed}: a plain scene's robot rebuilt with that
  // noise model (not started: send start next), as `gift perceive --noise
  // --seed` builds it in process.
  void set_depth_noise(const Message& q) {
    if (!owned_robot || !options.remake_robot)
      unsupported(q, trial || demo ? "a scenario trial or demo scene keeps the default noise model"
                                   : "this server cannot rebuild its robot");
    const json& h = q.header;
    if (!h.contains("enabled") || !h["enabled"].is_boolean())
      throw ProtocolError(ProtocolErrorCode::kBadField, "'enabled' must be true or false");
    if (!h.contains("seed") || !h["seed"].is_number_unsigned())
      throw ProtocolError(ProtocolErrorCode::kBadField, "'seed' must be an unsigned 64-bit integer");
    DepthNoiseOptions n;
    n.enabled = h["enabled"].get<bool>();
    n.seed = h["seed"].get<uint64_t>();
    // The same model: keep the robot (start() restarts its noise stream from the seed).
    if (n.enabled == options.plain_noise.enabled && n.seed == options.plain_noise.seed) {
      hold = nullptr;
      robot->stop();
      return;
    }
    std::unique_ptr<MujocoRobot> next = options.remake_robot(n);
    options.plain_noise.enabled = n.enabled;
    options.plain_noise.seed = n.seed;
    hold = nullptr;
    install_hooks(*next);
    robot = next.get();
    owned_robot = std::move(next);
    log(std::string("depth noise ") + (n.enabled ? "on" : "off") + ", seed " + std::to_string(n.seed) +
        " (sim.depth_noise): robot rebuilt, not started");
  }

  void execute(const Message& q, Message& r) {
    MujocoRobot& R = *robot;
    Status s;
    switch (MessageType(q.type)) {
      case MessageType::kSimTrial: start_trial(q, r); break;
      case MessageType::kSimTeach: start_demo(q, r); break;
      case MessageType::kSimDepthNoise: set_depth_noise(q); break;
      case MessageType::kTeach: run_teach(q, r); return;  // its own status
      case MessageType::kSimHoldObjects: {
        if (!q.header.contains("on") || !q.header["on"].is_boolean())
          throw ProtocolError(ProtocolErrorCode::kBadField, "'on' must be true or false");
        hold = q.header["on"].get<bool>() ? free_body_hold(R) : MujocoRobot::StepHook();
        break;
      }
      case MessageType::kSimVerdict: {
        if (!trial && !demo) unsupported(q, "no scenario trial is served (sim.trial or sim.teach first)");
        const Verdict v = trial ? trial->world.verdict() : demo->world->verdict();
        r.header["success"] = v.success;
        r.header["failure_reason"] = v.failure_reason;
        r.header["figures"] = v.figures;
        break;
      }
      case MessageType::kSimPlaced: {
        // A trial: its placed objects. A plain scene: every free body (name
        // = body name, category ""). Both with the free joint's raw qpos [7].
        json objects = json::array();
        const mjModel* m = R.model();
        const mjData* d = R.data();
        const auto qpos_of = [&](int body) {
          for (int j = 0; j < m->njnt; ++j) {
            if (m->jnt_type[j] != mjJNT_FREE || m->jnt_bodyid[j] != body) continue;
            const mjtNum* q = d->qpos + m->jnt_qposadr[j];
            return json{q[0], q[1], q[2], q[3], q[4], q[5], q[6]};
          }
          return json();
        };
        if (trial || demo) {
          TrialWorld& w = trial ? static_cast<TrialWorld&>(trial->world) : *demo->world;
          const BuiltScene& sc = trial ? trial->scene : demo->scene;
          objects = placed_to_json(w.placed());
          for (size_t i = 0; i < objects.size(); ++i) objects[i]["qpos"] = qpos_of(sc.objects[i].body_id);
        } else {
          for (int j = 0; j < m->njnt; ++j) {
            if (m->jnt_type[j] != mjJNT_FREE) continue;
            const int b = m->jnt_bodyid[j];
            const char* name = mj_id2name(m, mjOBJ_BODY, b);
            const mjtNum* x = d->xpos + 3 * b;
            const mjtNum* xq = d->xquat + 4 * b;
            objects.push_back({{"name", name ? name : ""}, {"category", ""}, {"p_WO", {x[0], x[1], x[2]}},
                               {"q_WO", {xq[0], xq[1], xq[2], xq[3]}}, {"qpos", qpos_of(b)}});
          }
        }
        r.header["objects"] = objects;
        r.header["t_s"] = R.time_s();
        break;
      }
      case MessageType::kStart: s = R.start(); break;
      case MessageType::kStop: s = R.stop(); break;
      case MessageType::kReadState: {
        gift::RobotState state;
        s = R.read_state(state);
        if (s.ok()) r.header = gift::remote::robot_state_to_json(state);
        break;
      }
      case MessageType::kFollowPoseTrajectory: {
        const gift::PoseTrajectory t = gift::remote::get_pose_trajectory(q);
        gift::TrackingReport report;
        s = R.follow_pose_trajectory(t, &report);
        r.header["report"] = gift::remote::tracking_report_to_json(report);
        break;
      }
      case MessageType::kFollowPoseTrajectoryInContact: {
        if (!options.offer_contact_force)
          throw ProtocolError(ProtocolErrorCode::kUnsupported, "this server offers no force-limited tracking");
        const gift::PoseTrajectory t = gift::remote::get_pose_trajectory(q);
        if (!q.header.contains("contact")) throw ProtocolError(ProtocolErrorCode::kBadField, "'contact' is missing");
        const gift::ContactForceSpec spec = gift::remote::contact_force_spec_from_json(q.header["contact"]);
        gift::TrackingReport report;
        gift::ContactForceReport contact;
        s = R.follow_pose_trajectory_in_contact(t, spec, &report, &contact);
        r.header["report"] = gift::remote::tracking_report_to_json(report);
        r.header["contact_report"] = gift::remote::contact_force_report_to_json(contact);
        break;
      }
      case MessageType::kFollowJointTrajectory: s = R.follow_joint_trajectory(gift::remote::get_joint_trajectory(q)); break;
      case MessageType::kWait: s = R.wait(gift::remote::number_from_json(q.header, "duration_s")); break;
      case MessageType::kMoveGripper: s = R.move_gripper(gift::remote::number_from_json(q.header, "width_m")); break;
      case MessageType::kGrasp: s = R.grasp(gift::remote::number_from_json(q.header, "force_n")); break;
      case MessageType::kCaptureDepth: {
        gift::DepthImage image;
        s = R.capture_depth(image);
        if (s.ok()) gift::remote::put_depth_image(r, image);
        break;
      }
      default:
        throw ProtocolError(ProtocolErrorCode::kUnknownType, "not a robot command");
    }
    gift::remote::put_status(r.header, s);
  }

  void robot_loop() {
    std::vector<Frame> f;
    for (;;) {
      if (!recv_multipart(pair_robot, f, 0)) continue;
      if (f.size() != 2) break;  // the quit message
      Message q;
      gift::remote::decode(f[1].data.data(), f[1].data.size(), f[1].data.size(), q);  // checked by the network thread
      Message r;
      r.type = q.type | kReplyBit;
      r.seq = q.seq;
      job_wall0 = Clock::now();
      job_sim0 = robot->time_s();
      try {
        execute(q, r);
      } catch (const ProtocolError& e) {
        r = Message();
        r.type = uint16_t(MessageType::kError) | kReplyBit;
        r.seq = q.seq;
        gift::remote::put_status(r.header, Status::Error(StatusCode::kInvalidArgument, e.what()));
        r.header["error"] = gift::remote::to_string(e.code());
        ++n_refused;
      } catch (const MotionAborted& a) {
        robot->hold_current();
        ++n_aborted;
        std::string why = a.kind == kClientSilent ? "the client went silent (no heartbeat)"
                          : a.kind == kStopRequest ? "a stop request"
                                                   : "the server shutting down";
        if (a.kind == kStopRequest) robot->stop();
        char buf[96];
        std::snprintf(buf, sizeof buf, " at robot time %.3f s; the robot holds its pose", robot->time_s());
        r.header = json::object();
        gift::remote::put_status(r.header, Status::Error(StatusCode::kFailed,
                                                         std::string(gift::remote::to_string(MessageType(q.type))) +
                                                             " aborted by " + why + buf));
        log(r.header["reason"].get<std::string>());
      } catch (const gift::InputError& e) {
        r.header = json::object();  // a trial the server cannot build (unknown object, missing files)
        gift::remote::put_status(r.header, Status::Error(StatusCode::kInvalidArgument, std::string("server: ") + e.what()));
      } catch (const std::exception& e) {
        r.header = json::object();
        gift::remote::put_status(r.header, Status::Error(StatusCode::kFailed, std::string("server: ") + e.what()));
      }
      ++n_commands;
      send_multipart(pair_robot, {f[0].data, gift::remote::encode(r)});
    }
  }
};

RobotServer::RobotServer(std::unique_ptr<MujocoRobot> robot, RobotServerOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->owned_robot = std::move(robot);
  impl_->robot = impl_->owned_robot.get();
  impl_->options = std::move(options);
  init();
}

RobotServer::RobotServer(std::unique_ptr<MujocoTrial> trial, RobotServerOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->trial = std::move(trial);
  impl_->robot = impl_->trial->robot.get();
  impl_->options = std::move(options);
  init();
}

void RobotServer::init() {
  Impl& I = *impl_;
  const std::string name = "--bind '" + I.options.bind + "'";
  if (!I.options.allow_non_loopback && !is_loopback_endpoint(I.options.bind)) {
    throw gift::InputError(name, "is not a loopback address",
                           "bind to 127.0.0.1, or pass --allow-remote on a network you trust (CURVE still applies)");
  }
  const std::string dir = I.options.keys_dir.empty() ? gift::remote::default_keys_dir() : I.options.keys_dir;
  const gift::remote::CurveKeyPair server =
      gift::remote::read_key_file((std::filesystem::path(dir) / "server.key").string(), true);
  {
    const std::vector<std::string> keys = gift::remote::read_authorized_keys(dir);
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(dir) / "authorized_clients")) {
      if (e.path().extension() == ".pub") files.push_back(e.path().stem().string());
    }
    std::sort(files.begin(), files.end());
    for (size_t i = 0; i < keys.size(); ++i) I.authorized[keys[i]] = i < files.size() ? files[i] : "client";
  }

  I.ctx = zmq_ctx_new();
  const int zero = 0, one = 1;
  // The ZAP handler must be bound before any CURVE socket handshakes.
  I.zap = zmq_socket(I.ctx, ZMQ_REP);
  zmq_setsockopt(I.zap, ZMQ_LINGER, &zero, sizeof zero);
  if (zmq_bind(I.zap, "inproc://zeromq.zap.01") != 0) throw std::runtime_error("ZAP handler bind failed");
  I.router = zmq_socket(I.ctx, ZMQ_ROUTER);
  const int64_t hard = int64_t(I.options.hard_limit_bytes);
  const int handshake_ms = 2000;
  zmq_setsockopt(I.router, ZMQ_LINGER, &zero, sizeof zero);
  zmq_setsockopt(I.router, ZMQ_MAXMSGSIZE, &hard, sizeof hard);
  zmq_setsockopt(I.router, ZMQ_HANDSHAKE_IVL, &handshake_ms, sizeof handshake_ms);
  zmq_setsockopt(I.router, ZMQ_CURVE_SERVER, &one, sizeof one);
  zmq_setsockopt(I.router, ZMQ_CURVE_SECRETKEY, server.secret_z85.c_str(), 40);
  zmq_setsockopt(I.router, ZMQ_ZAP_DOMAIN, "gift", 4);
  if (zmq_bind(I.router, I.options.bind.c_str()) != 0) {
    const std::string err = zmq_strerror(zmq_errno());
    zmq_close(I.router);
    zmq_close(I.zap);
    zmq_ctx_term(I.ctx);
    I.ctx = nullptr;
    throw gift::InputError(name, "cannot bind: " + err, "is another server on that port? try tcp://127.0.0.1:*");
  }
  char last[256];
  size_t len = sizeof last;
  zmq_getsockopt(I.router, ZMQ_LAST_ENDPOINT, last, &len);
  endpoint_ = last;

  const std::string pair = "inproc://gift-robot-" + std::to_string(reinterpret_cast<uintptr_t>(this));
  I.pair_io = zmq_socket(I.ctx, ZMQ_PAIR);
  I.pair_robot = zmq_socket(I.ctx, ZMQ_PAIR);
  zmq_setsockopt(I.pair_io, ZMQ_LINGER, &zero, sizeof zero);
  zmq_setsockopt(I.pair_robot, ZMQ_LINGER, &zero, sizeof zero);
  zmq_bind(I.pair_io, pair.c_str());
  zmq_connect(I.pair_robot, pair.c_str());

  MujocoRobot& R = *I.robot;
  I.welcome = {{"server", "gift sim serve 0.1.0"},
               {"protocol", gift::remote::kProtocolVersion},
               {"robot", I.options.robot_name},
               {"scene", I.options.scene},
               {"num_joints", R.num_joints()},
               {"lower_limits", gift::remote::vector_to_json(R.lower_limits())},
               {"upper_limits", gift::remote::vector_to_json(R.upper_limits())},
               {"max_message_bytes", I.options.max_message_bytes},
               {"client_timeout_s", I.options.client_timeout_s},
               {"real_time_factor", I.options.real_time_factor},
               {"sim_extension", gift::remote::kSimExtensionVersion},
               {"teach", gift::remote::kTeachVersion},
               {"trials", !I.options.scenarios_dir.empty()}};
  if (I.options.offer_contact_force) I.welcome["contact_force"] = gift::remote::kContactForceVersion;
  gift::remote::put_status(I.welcome, Status::Ok());
  I.install_hooks(R);
  I.robot_thread = std::thread([impl = impl_.get()] { impl->robot_loop(); });
}

RobotServer::~RobotServer() {
  Impl& I = *impl_;
  if (!I.ctx) return;
  I.abort_kind = kShutdown;
  send_multipart(I.pair_io, {"quit"});
  if (I.robot_thread.joinable()) I.robot_thread.join();
  zmq_close(I.pair_io);
  zmq_close(I.pair_robot);
  zmq_close(I.router);
  zmq_close(I.zap);
  zmq_ctx_term(I.ctx);
}

void RobotServer::run() {
  Impl& I = *impl_;
  std::vector<Frame> frames;
  while (!stop_requested_) {
    zmq_pollitem_t items[3] = {{I.router, 0, ZMQ_POLLIN, 0}, {I.zap, 0, ZMQ_POLLIN, 0}, {I.pair_io, 0, ZMQ_POLLIN, 0}};
    zmq_poll(items, 3, 5);
    if (items[1].revents & ZMQ_POLLIN) I.handle_zap();
    if (items[2].revents & ZMQ_POLLIN) {
      while (recv_multipart(I.pair_io, frames, ZMQ_DONTWAIT)) {
        if (frames.size() == 2) send_multipart(I.router, {frames[0].data, frames[1].data});
        I.busy = false;
      }
    }
    if (items[0].revents & ZMQ_POLLIN) {
      for (int k = 0; k < 64 && recv_multipart(I.router, frames, ZMQ_DONTWAIT); ++k) I.handle_request(frames);
    }
    if (I.busy && I.abort_kind == kNoAbort) {
      const double silent =
          std::chrono::duration<double>(Clock::now() - I.clients[I.busy_identity].last_heard).count();
      if (silent > I.options.client_timeout_s) {
        I.abort_kind = kClientSilent;
        char buf[160];
        std::snprintf(buf, sizeof buf, "no heartbeat from the client for %.0f ms during %s: aborting, holding still",
                      1e3 * silent, gift::remote::to_string(gift::remote::MessageType(I.busy_type)));
        I.log(buf);
      }
    }
    // Forget idle connections that said nothing for a minute (bounded memory).
    if (I.clients.size() > 256) {
      const Clock::time_point now = Clock::now();
      for (auto it = I.clients.begin(); it != I.clients.end();) {
        const bool old = now - it->second.last_heard > std::chrono::seconds(60);
        it = old && !(I.busy && it->first == I.busy_identity) ? I.clients.erase(it) : std::next(it);
      }
    }
  }
}

RobotServerStats RobotServer::stats() const {
  const Impl& I = *impl_;
  return {I.n_commands.load(), I.n_heartbeats.load(), I.n_refused.load(), I.n_auth_refused.load(),
          I.n_aborted.load()};
}

}  // namespace sim
