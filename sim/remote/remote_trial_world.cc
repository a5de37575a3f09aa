#include "sim/remote/remote_trial_world.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "gift/core/error.h"
#include "gift/remote/protocol.h"

namespace sim {
namespace {

using gift::remote::Message;
using gift::remote::MessageType;
using gift::remote::ProtocolError;
using gift::remote::ProtocolErrorCode;
using nlohmann::json;

double finite_at(const json& a, size_t i, const std::string& what) {
  if (!a.is_array() || i >= a.size() || !a[i].is_number() || !std::isfinite(a[i].get<double>()))
    throw ProtocolError(ProtocolErrorCode::kBadField, what + " must be an array of finite numbers");
  return a[i].get<double>();
}

}  // namespace

std::string file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw gift::InputError("scenario '" + path + "'", "cannot be read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h);
  return hex;
}

bool is_trial_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

json placed_to_json(const std::vector<PlacedPose>& placed) {
  json a = json::array();
  for (const PlacedPose& p : placed) {
    a.push_back({{"name", p.name},
                 {"category", p.category},
                 {"p_WO", {p.p_WO.x(), p.p_WO.y(), p.p_WO.z()}},
                 {"q_WO", {p.q_WO.w(), p.q_WO.x(), p.q_WO.y(), p.q_WO.z()}}});
  }
  return a;
}

std::vector<PlacedPose> placed_from_json(const json& value) {
  if (!value.is_array()) throw ProtocolError(ProtocolErrorCode::kBadField, "'objects' must be an array");
  std::vector<PlacedPose> out;
  for (const json& o : value) {
    if (!o.is_object() || !o.contains("name") || !o["name"].is_string() || !o.contains("category") ||
        !o["category"].is_string() || !o.contains("p_WO") || !o.contains("q_WO"))
      throw ProtocolError(ProtocolErrorCode::kBadField, "a placed object needs name, category, p_WO, q_WO");
    PlacedPose p;
    p.name = o["name"].get<std::string>();
    p.category = o["category"].get<std::string>();
    if (!is_trial_name(p.name) || !(p.category.empty() || is_trial_name(p.category)))
      throw ProtocolError(ProtocolErrorCode::kBadField, "placed object name '" + p.name + "' is not a plain name");
    const json& x = o["p_WO"];
    const json& q = o["q_WO"];
    if (x.size() != 3 || q.size() != 4) throw ProtocolError(ProtocolErrorCode::kBadField, "p_WO [3], q_WO [4]");
    p.p_WO = Eigen::Vector3d(finite_at(x, 0, "p_WO"), finite_at(x, 1, "p_WO"), finite_at(x, 2, "p_WO"));
    p.q_WO = Eigen::Quaterniond(finite_at(q, 0, "q_WO"), finite_at(q, 1, "q_WO"), finite_at(q, 2, "q_WO"),
                                finite_at(q, 3, "q_WO"));
    if (!(std::abs(p.q_WO.norm() - 1.0) < 1e-6))
      throw ProtocolError(ProtocolErrorCode::kBadField, "q_WO of '" + p.name + "' is not a unit quaternion");
    out.push_back(std::move(p));
  }
  return out;
}

RemoteTrialWorld::RemoteTrialWorld(gift::remote::RemoteRobot& robot, const ScenarioSpec& spec,
                                   const std::string& object_name, unsigned seed)
    : robot_(robot) {
  const std::string backend = "--backend '" + robot.endpoint() + "'";
  if (robot.welcome().value("sim_extension", 0) < 1) {
    throw gift::InputError(backend, "has no sim extension (a real robot bridge, or an older server)",
                           "scored trials need `gift sim serve --scenarios DIR --objects DIR`; or use --backend sim");
  }
  const std::string name = std::filesystem::path(spec.file).stem().string();
  if (!is_trial_name(name) || !is_trial_name(object_name)) {
    throw gift::InputError("scenario '" + name + "' / object '" + object_name + "'",
                           "cannot be named to a server (letters, digits, _ and - only)");
  }
  Message req, reply;
  req.type = uint16_t(MessageType::kSimTrial);
  req.header = {{"scenario", name}, {"scenario_fnv1a64", file_digest(spec.file)}, {"object", object_name}, {"seed", seed}};
  // Building the scene takes a while; the server answers heartbeats meanwhile.
  gift::Status s = robot_.call(req, reply, robot_.options().link_timeout_s);
  if (s.ok()) s = gift::remote::get_status(reply.header);
  if (!s.ok()) throw gift::InputError(backend, "refused the trial: " + s.message(),
                                      "start the server with --scenarios (the directory of " + spec.file +
                                          ") and --objects");
  resting_ = reply.header.value("placed", json::array());
}

RemoteTrialWorld::RemoteTrialWorld(gift::remote::RemoteRobot& robot) : robot_(robot) {
  if (robot.welcome().value("sim_extension", 0) < 1) {
    throw gift::InputError("--backend '" + robot.endpoint() + "'",
                           "has no sim extension (a real robot bridge, or an older server)",
                           "this needs `gift sim serve --scenarios DIR --objects DIR`; or use --backend sim");
  }
}

json RemoteTrialWorld::ask(MessageType type, json header) {
  Message req, reply;
  req.type = uint16_t(type);
  req.header = std::move(header);
  gift::Status s = robot_.call(req, reply, robot_.options().link_timeout_s);
  if (s.ok()) s = gift::remote::get_status(reply.header);
  if (!s.ok()) throw std::runtime_error(std::string(gift::remote::to_string(type)) + ": " + s.message());
  return reply.header;
}

gift::Status RemoteTrialWorld::hold_objects(bool on) {
  Message req, reply;
  req.type = uint16_t(MessageType::kSimHoldObjects);
  req.header = {{"on", on}};
  const gift::Status s = robot_.call(req, reply, robot_.options().link_timeout_s);
  return s.ok() ? gift::remote::get_status(reply.header) : s;
}

std::vector<PlacedPose> RemoteTrialWorld::placed() {
  return placed_from_json(ask(MessageType::kSimPlaced, json::object()).value("objects", json()));
}

Verdict RemoteTrialWorld::verdict() {
  const json h = ask(MessageType::kSimVerdict, json::object());
  Verdict v;
  v.success = h.value("success", false);
  v.failure_reason = h.value("failure_reason", std::string());
  v.figures = h.value("figures", json::object());
  return v;
}

double RemoteTrialWorld::time_s() {
  // From sim.placed, not read_state: the simulator's read_state runs forward
  // kinematics (MujocoRobot::tcp_pose), which rewrites the derived body poses
  // in the last bits; in process time_s() reads the clock only, so must we.
  const json h = ask(MessageType::kSimPlaced, json::object());
  if (!h.contains("t_s") || !h["t_s"].is_number()) throw std::runtime_error("sim.placed: no t_s in the reply");
  return h["t_s"].get<double>();
}

}  // namespace sim
