#include "gift/remote/protocol.h"

#include <cmath>
#include <cstring>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the wire format is little-endian and encoded with memcpy");

namespace gift::remote {
namespace {

using nlohmann::json;

template <typename T>
void put_le(std::string& out, size_t offset, T value) {
  std::memcpy(&out[offset], &value, sizeof(T));
}

template <typename T>
T get_le(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

[[noreturn]] void bad_field(const std::string& what) { throw ProtocolError(ProtocolErrorCode::kBadField, what); }

// Rows of float64 from the payload, with the exact size the header promises.
std::vector<double> doubles_of(const Message& m, size_t rows, size_t cols, const std::string& what) {
  const size_t want = rows * cols * sizeof(double);
  if (m.payload.size() != want) {
    bad_field(what + ": payload has " + std::to_string(m.payload.size()) + " bytes, " + std::to_string(rows) +
              " rows of " + std::to_string(cols) + " float64 need " + std::to_string(want));
  }
  std::vector<double> v(rows * cols);
  if (want) std::memcpy(v.data(), m.payload.data(), want);
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) bad_field(what + ": row " + std::to_string(i / cols) + " is not finite");
  }
  return v;
}

size_t count_field(const json& h, const std::string& field, size_t max) {
  if (!h.contains(field) || !h[field].is_number_integer() ||
      (!h[field].is_number_unsigned() && h[field].get<int64_t>() < 0)) {
    bad_field("header field '" + field + "' must be a non-negative integer");
  }
  const uint64_t n = h[field].get<uint64_t>();
  if (n > max) bad_field("header field '" + field + "' = " + std::to_string(n) + " exceeds " + std::to_string(max));
  return size_t(n);
}

DualQuaternion pose_from_numbers(const double* v, const std::string& what) {
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (!(std::abs(q.norm() - 1.0) < 1e-6)) bad_field(what + ": quaternion norm " + std::to_string(q.norm()) + " is not 1");
  return DualQuaternion::from_position_quaternion(Eigen::Vector3d(v[0], v[1], v[2]), q);
}

void pose_to_numbers(const DualQuaternion& X, double* v) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond& q = X.rotation();
  v[0] = p.x(); v[1] = p.y(); v[2] = p.z();
  v[3] = q.w(); v[4] = q.x(); v[5] = q.y(); v[6] = q.z();
}

}  // namespace

const char* to_string(MessageType type) {
  switch (type) {
    case MessageType::kHello: return "hello";
    case MessageType::kHeartbeat: return "heartbeat";
    case MessageType::kStart: return "start";
    case MessageType::kStop: return "stop";
    case MessageType::kReadState: return "read_state";
    case MessageType::kFollowPoseTrajectory: return "follow_pose_trajectory";
    case MessageType::kFollowJointTrajectory: return "follow_joint_trajectory";
    case MessageType::kWait: return "wait";
    case MessageType::kMoveGripper: return "move_gripper";
    case MessageType::kGrasp: return "grasp";
    case MessageType::kCaptureDepth: return "capture_depth";
    case MessageType::kTeach: return "teach";
    case MessageType::kTeachSamples: return "teach_samples";
    case MessageType::kFollowPoseTrajectoryInContact: return "follow_pose_trajectory_in_contact";
    case MessageType::kSimTrial: return "sim.trial";
    case MessageType::kSimHoldObjects: return "sim.hold_objects";
    case MessageType::kSimVerdict: return "sim.verdict";
    case MessageType::kSimPlaced: return "sim.placed";
    case MessageType::kSimTeach: return "sim.teach";
    case MessageType::kSimDepthNoise: return "sim.depth_noise";
    case MessageType::kError: return "error";
  }
  return "unknown";
}

bool is_request_type(uint16_t type) {
  switch (MessageType(type)) {
    case MessageType::kHello:
    case MessageType::kHeartbeat:
    case MessageType::kStart:
    case MessageType::kStop:
    case MessageType::kReadState:
    case MessageType::kFollowPoseTrajectory:
    case MessageType::kFollowJointTrajectory:
    case MessageType::kWait:
    case MessageType::kMoveGripper:
    case MessageType::kGrasp:
    case MessageType::kCaptureDepth:
    case MessageType::kTeach:
    case MessageType::kTeachSamples:
    case MessageType::kFollowPoseTrajectoryInContact:
      return true;
    default:
      return is_sim_extension_type(type);
  }
}

bool is_sim_extension_type(uint16_t type) {
  return type >= uint16_t(MessageType::kSimTrial) && type <= uint16_t(MessageType::kSimDepthNoise);
}

const char* to_string(ProtocolErrorCode code) {
  switch (code) {
    case ProtocolErrorCode::kNone: return "none";
    case ProtocolErrorCode::kTooShort: return "too_short";
    case ProtocolErrorCode::kBadMagic: return "bad_magic";
    case ProtocolErrorCode::kVersionMismatch: return "version_mismatch";
    case ProtocolErrorCode::kOversized: return "oversized";
    case ProtocolErrorCode::kLengthMismatch: return "length_mismatch";
    case ProtocolErrorCode::kBadJson: return "bad_json";
    case ProtocolErrorCode::kUnknownType: return "unknown_type";
    case ProtocolErrorCode::kStaleSequence: return "stale_sequence";
    case ProtocolErrorCode::kBadField: return "bad_field";
    case ProtocolErrorCode::kBusy: return "busy";
    case ProtocolErrorCode::kUnsupported: return "unsupported";
  }
  return "unknown";
}

std::string encode(const Message& message) {
  const std::string j = message.header.dump();
  std::string out(kFrameHeaderBytes + j.size() + message.payload.size(), '\0');
  std::memcpy(&out[0], "GIFT", 4);
  put_le<uint16_t>(out, 4, message.version);
  put_le<uint16_t>(out, 6, message.type);
  put_le<uint64_t>(out, 8, message.seq);
  put_le<uint32_t>(out, 16, uint32_t(j.size()));
  put_le<uint32_t>(out, 20, uint32_t(message.payload.size()));
  std::memcpy(&out[kFrameHeaderBytes], j.data(), j.size());
  if (!message.payload.empty()) {
    std::memcpy(&out[kFrameHeaderBytes + j.size()], message.payload.data(), message.payload.size());
  }
  return out;
}

DecodeResult decode(const void* data, size_t size, size_t max_bytes, Message& out) {
  const auto* p = static_cast<const unsigned char*>(data);
  if (size > max_bytes) {
    return {ProtocolErrorCode::kOversized,
            "message of " + std::to_string(size) + " bytes exceeds the limit of " + std::to_string(max_bytes)};
  }
  if (size < kFrameHeaderBytes) {
    return {ProtocolErrorCode::kTooShort,
            "frame of " + std::to_string(size) + " bytes; the fixed header alone is 24"};
  }
  if (std::memcmp(p, "GIFT", 4) != 0) {
    return {ProtocolErrorCode::kBadMagic, "frame does not start with the magic \"GIFT\""};
  }
  out.version = get_le<uint16_t>(p + 4);
  out.type = get_le<uint16_t>(p + 6);
  out.seq = get_le<uint64_t>(p + 8);
  if (out.version != kProtocolVersion) {
    return {ProtocolErrorCode::kVersionMismatch, "protocol version " + std::to_string(out.version) +
                                                     ", this end speaks version " +
                                                     std::to_string(kProtocolVersion)};
  }
  const uint32_t j = get_le<uint32_t>(p + 16);
  const uint32_t b = get_le<uint32_t>(p + 20);
  if (j > kMaxJsonBytes) {
    return {ProtocolErrorCode::kLengthMismatch,
            "JSON header of " + std::to_string(j) + " bytes exceeds " + std::to_string(kMaxJsonBytes)};
  }
  if (uint64_t(kFrameHeaderBytes) + j + b != size) {
    return {ProtocolErrorCode::kLengthMismatch, "lengths say 24 + " + std::to_string(j) + " + " +
                                                    std::to_string(b) + " bytes, the frame has " +
                                                    std::to_string(size)};
  }
  const char* js = reinterpret_cast<const char*>(p + kFrameHeaderBytes);
  out.header = json::parse(js, js + j, nullptr, /*allow_exceptions=*/false);
  if (out.header.is_discarded() || !out.header.is_object()) {
    return {ProtocolErrorCode::kBadJson, "JSON header is not a JSON object"};
  }
  out.payload.assign(js + j, b);
  return {};
}

json pose_to_json(const DualQuaternion& X) {
  double v[7];
  pose_to_numbers(X, v);
  return json(std::vector<double>(v, v + 7));
}

DualQuaternion pose_from_json(const json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 7) bad_field("'" + field + "' must be [x, y, z, qw, qx, qy, qz]");
  double v[7];
  for (size_t i = 0; i < 7; ++i) {
    if (!value[i].is_number()) bad_field("'" + field + "' must hold 7 numbers");
    v[i] = value[i].get<double>();
    if (!std::isfinite(v[i])) bad_field("'" + field + "' is not finite");
  }
  return pose_from_numbers(v, "'" + field + "'");
}

json vector_to_json(const Eigen::VectorXd& v) { return json(std::vector<double>(v.data(), v.data() + v.size())); }

Eigen::VectorXd vector_from_json(const json& value, const std::string& field) {
  if (!value.is_array() || value.size() > 64) bad_field("'" + field + "' must be an array of at most 64 numbers");
  Eigen::VectorXd v(long(value.size()));
  for (size_t i = 0; i < value.size(); ++i) {
    if (!value[i].is_number()) bad_field("'" + field + "' must hold numbers");
    v[long(i)] = value[i].get<double>();
  }
  return v;
}

double number_from_json(const json& header, const std::string& field) {
  if (!header.contains(field) || !header[field].is_number()) bad_field("header field '" + field + "' must be a number");
  const double v = header[field].get<double>();
  if (!std::isfinite(v)) bad_field("header field '" + field + "' is not finite");
  return v;
}

void put_status(json& header, const Status& status) {
  header["status"] = to_string(status.code);
  header["reason"] = status.reason;
}

Status get_status(const json& header) {
  if (!header.contains("status") || !header["status"].is_string()) {
    return Status::Error(StatusCode::kFailed, "reply without a status field");
  }
  const std::string s = header["status"].get<std::string>();
  const std::string reason = header.contains("reason") && header["reason"].is_string()
                                 ? header["reason"].get<std::string>()
                                 : std::string();
  for (int c = int(StatusCode::kOk); c <= int(StatusCode::kFailed); ++c) {
    if (s == to_string(StatusCode(c))) return {StatusCode(c), reason};
  }
  return Status::Error(StatusCode::kFailed, "unknown status '" + s + "': " + reason);
}

json tracking_report_to_json(const TrackingReport& r) {
  return {{"max_position_error_m", r.max_position_error_m},
          {"mean_position_error_m", r.mean_position_error_m},
          {"max_rotation_error_rad", r.max_rotation_error_rad},
          {"mean_rotation_error_rad", r.mean_rotation_error_rad},
          {"final_position_error_m", r.final_position_error_m},
          {"final_rotation_error_rad", r.final_rotation_error_rad},
          {"duration_s", r.duration_s},
          {"samples", r.samples}};
}

TrackingReport tracking_report_from_json(const json& v) {
  if (!v.is_object()) bad_field("'report' must be an object");
  TrackingReport r;
  r.max_position_error_m = number_from_json(v, "max_position_error_m");
  r.mean_position_error_m = number_from_json(v, "mean_position_error_m");
  r.max_rotation_error_rad = number_from_json(v, "max_rotation_error_rad");
  r.mean_rotation_error_rad = number_from_json(v, "mean_rotation_error_rad");
  r.final_position_error_m = number_from_json(v, "final_position_error_m");
  r.final_rotation_error_rad = number_from_json(v, "final_rotation_error_rad");
  r.duration_s = number_from_json(v, "duration_s");
  r.samples = int(number_from_json(v, "samples"));
  return r;
}

json contact_force_spec_to_json(const ContactForceSpec& s) {
  return {{"direction_W", {s.direction_W.x(), s.direction_W.y(), s.direction_W.z()}},
          {"force_n", s.force_n},
          {"max_advance_m", s.max_advance_m},
          {"max_yield_m", s.max_yield_m},
          {"admittance_m_s_per_n", s.admittance_m_s_per_n},
          {"max_speed_m_s", s.max_speed_m_s},
          {"advance_speed_m_s", s.advance_speed_m_s}};
}

ContactForceSpec contact_force_spec_from_json(const json& v) {
  if (!v.is_object()) bad_field("'contact' must be an object");
  ContactForceSpec s;
  const Eigen::VectorXd d = vector_from_json(v.contains("direction_W") ? v["direction_W"] : json(), "contact.direction_W");
  if (d.size() != 3) bad_field("'contact.direction_W' must be 3 numbers");
  s.direction_W = d;
  s.force_n = number_from_json(v, "force_n");
  s.max_advance_m = number_from_json(v, "max_advance_m");
  s.max_yield_m = number_from_json(v, "max_yield_m");
  s.admittance_m_s_per_n = number_from_json(v, "admittance_m_s_per_n");
  s.max_speed_m_s = number_from_json(v, "max_speed_m_s");
  s.advance_speed_m_s = number_from_json(v, "advance_speed_m_s");
  return s;
}

json contact_force_report_to_json(const ContactForceReport& r) {
  return {{"max_force_n", r.max_force_n},       {"mean_force_n", r.mean_force_n},
          {"contact_fraction", r.contact_fraction}, {"min_offset_m", r.min_offset_m},
          {"max_offset_m", r.max_offset_m},     {"final_offset_m", r.final_offset_m}};
}

ContactForceReport contact_force_report_from_json(const json& v) {
  if (!v.is_object()) bad_field("'contact_report' must be an object");
  ContactForceReport r;
  r.max_force_n = number_from_json(v, "max_force_n");
  r.mean_force_n = number_from_json(v, "mean_force_n");
  r.contact_fraction = number_from_json(v, "contact_fraction");
  r.min_offset_m = number_from_json(v, "min_offset_m");
  r.max_offset_m = number_from_json(v, "max_offset_m");
  r.final_offset_m = number_from_json(v, "final_offset_m");
  return r;
}

json dq_to_json(const DualQuaternion& X) {
  const Eigen::Quaterniond& r = X.real();
  const Eigen::Quaterniond& d = X.dual();
  return {r.w(), r.x(), r.y(), r.z(), d.w(), d.x(), d.y(), d.z()};
}

namespace {
DualQuaternion dq_from_numbers(const double* c, const DualQuaternion& pose, const std::string& what) {
  const DualQuaternion X(Eigen::Quaterniond(c[0], c[1], c[2], c[3]), Eigen::Quaterniond(c[4], c[5], c[6], c[7]));
  if (!X.all_finite() || !same_pose(X, pose, 1e-9)) bad_field(what + ": dual quaternion does not match the pose");
  return X;
}
}  // namespace

DualQuaternion exact_pose(const json& header, const std::string& field, const DualQuaternion& pose) {
  if (!header.contains(field)) return pose;
  const json& a = header[field];
  if (!a.is_array() || a.size() != 8) bad_field("'" + field + "' must be 8 numbers");
  double c[8];
  for (size_t i = 0; i < 8; ++i) {
    if (!a[i].is_number()) bad_field("'" + field + "' must be 8 numbers");
    c[i] = a[i].get<double>();
  }
  return dq_from_numbers(c, pose, field);
}

json robot_state_to_json(const RobotState& s) {
  return {{"t_s", s.t_s},
          {"q", vector_to_json(s.joints.q)},
          {"qd", vector_to_json(s.joints.qd)},
          {"X_WG", pose_to_json(s.X_WG)},
          {"X_WG_dq", dq_to_json(s.X_WG)},
          {"gripper_width_m", s.gripper_width_m},
          {"object_held", s.object_held}};
}

RobotState robot_state_from_json(const json& h) {
  RobotState s;
  s.t_s = number_from_json(h, "t_s");
  if (!h.contains("q") || !h.contains("qd") || !h.contains("X_WG")) bad_field("state needs q, qd and X_WG");
  s.joints.q = vector_from_json(h["q"], "q");
  s.joints.qd = vector_from_json(h["qd"], "qd");
  if (s.joints.q.size() != s.joints.qd.size()) bad_field("state: q and qd differ in length");
  s.X_WG = exact_pose(h, "X_WG_dq", pose_from_json(h["X_WG"], "X_WG"));
  s.gripper_width_m = number_from_json(h, "gripper_width_m");
  if (!h.contains("object_held") || !h["object_held"].is_boolean()) bad_field("'object_held' must be a boolean");
  s.object_held = h["object_held"].get<bool>();
  return s;
}

void put_pose_trajectory(Message& m, const PoseTrajectory& trajectory, bool exact) {
  m.header["poses"] = trajectory.size();
  if (exact) m.header["dq"] = true;
  const size_t cols = exact ? 16 : 8;
  m.payload.assign(trajectory.size() * cols * sizeof(double), '\0');
  for (size_t i = 0; i < trajectory.size(); ++i) {
    double row[16];
    row[0] = trajectory[i].t_s;
    pose_to_numbers(trajectory[i].X_WG, row + 1);
    if (exact) {
      const auto c = trajectory[i].X_WG.coeffs();  // rw rx ry rz dw dx dy dz
      for (int k = 0; k < 8; ++k) row[8 + k] = c[k];
    }
    std::memcpy(&m.payload[i * cols * sizeof(double)], row, cols * sizeof(double));
  }
}

PoseTrajectory get_pose_trajectory(const Message& m) {
  const size_t n = count_field(m.header, "poses", size_t(1) << 26);
  const bool exact = m.header.contains("dq") && m.header["dq"] == true;
  const size_t cols = exact ? 16 : 8;
  const std::vector<double> v = doubles_of(m, n, cols, "pose trajectory");
  PoseTrajectory t(n);
  for (size_t i = 0; i < n; ++i) {
    const std::string what = "pose trajectory row " + std::to_string(i);
    t[i].t_s = v[i * cols];
    t[i].X_WG = pose_from_numbers(&v[i * cols + 1], what);
    if (exact) t[i].X_WG = dq_from_numbers(&v[i * cols + 8], t[i].X_WG, what);
  }
  return t;
}

void put_joint_trajectory(Message& m, const JointTrajectory& trajectory) {
  const size_t n = trajectory.empty() ? 0 : size_t(trajectory[0].q.size());
  m.header["points"] = trajectory.size();
  m.header["joints"] = n;
  m.payload.assign(trajectory.size() * (1 + n) * sizeof(double), '\0');
  std::vector<double> row(1 + n);
  for (size_t k = 0; k < trajectory.size(); ++k) {
    if (size_t(trajectory[k].q.size()) != n) bad_field("joint trajectory points differ in length");
    row[0] = trajectory[k].t_s;
    for (size_t i = 0; i < n; ++i) row[1 + i] = trajectory[k].q[long(i)];
    std::memcpy(&m.payload[k * row.size() * sizeof(double)], row.data(), row.size() * sizeof(double));
  }
}

JointTrajectory get_joint_trajectory(const Message& m) {
  const size_t n = count_field(m.header, "points", size_t(1) << 24);
  const size_t joints = count_field(m.header, "joints", 64);
  const std::vector<double> v = doubles_of(m, n, 1 + joints, "joint trajectory");
  JointTrajectory t(n);
  for (size_t k = 0; k < n; ++k) {
    t[k].t_s = v[k * (1 + joints)];
    t[k].q = Eigen::Map<const Eigen::VectorXd>(&v[k * (1 + joints) + 1], long(joints));
  }
  return t;
}

void put_depth_image(Message& m, const DepthImage& image) {
  const CameraIntrinsics& k = image.intrinsics;
  m.header["width"] = k.width;
  m.header["height"] = k.height;
  m.header["fx"] = k.fx;
  m.header["fy"] = k.fy;
  m.header["cx"] = k.cx;
  m.header["cy"] = k.cy;
  m.header["X_WC"] = pose_to_json(image.X_WC);
  m.header["X_WC_dq"] = dq_to_json(image.X_WC);
  m.header["t_s"] = image.t_s;
  m.header["encoding"] = "float32_le_m";
  m.payload.assign(reinterpret_cast<const char*>(image.depth_m.data()), image.depth_m.size() * sizeof(float));
}

DepthImage get_depth_image(const Message& m) {
  DepthImage image;
  if (!m.header.contains("encoding") || m.header["encoding"] != "float32_le_m") {
    bad_field("depth frame: 'encoding' must be \"float32_le_m\"");
  }
  const size_t w = count_field(m.header, "width", 16384);
  const size_t h = count_field(m.header, "height", 16384);
  CameraIntrinsics& k = image.intrinsics;
  k.width = int(w);
  k.height = int(h);
  k.fx = number_from_json(m.header, "fx");
  k.fy = number_from_json(m.header, "fy");
  k.cx = number_from_json(m.header, "cx");
  k.cy = number_from_json(m.header, "cy");
  if (!(k.fx > 0 && k.fy > 0)) bad_field("depth frame: fx and fy must be > 0");
  if (!m.header.contains("X_WC")) bad_field("depth frame needs X_WC");
  image.X_WC = exact_pose(m.header, "X_WC_dq", pose_from_json(m.header["X_WC"], "X_WC"));
  image.t_s = number_from_json(m.header, "t_s");
  if (m.payload.size() != w * h * sizeof(float)) {
    bad_field("depth frame: payload has " + std::to_string(m.payload.size()) + " bytes, " + std::to_string(w) +
              " x " + std::to_string(h) + " float32 need " + std::to_string(w * h * sizeof(float)));
  }
  image.depth_m.resize(w * h);
  if (!image.depth_m.empty()) std::memcpy(image.depth_m.data(), m.payload.data(), m.payload.size());
  return image;
}

void put_teach_samples(Message& m, size_t from, const std::vector<TeachSample>& samples) {
  m.header["from"] = from;
  m.header["count"] = samples.size();
  bool with_force = !samples.empty();
  for (const TeachSample& x : samples) with_force = with_force && x.force_measured;
  const size_t cols = with_force ? kTeachSampleColumnsWithForce : kTeachSampleColumns;
  m.header["columns"] = cols;
  m.payload.assign(samples.size() * cols * sizeof(double), '\0');
  for (size_t i = 0; i < samples.size(); ++i) {
    double row[kTeachSampleColumnsWithForce];
    row[0] = samples[i].t_s;
    pose_to_numbers(samples[i].X_WG, row + 1);
    const auto c = samples[i].X_WG.coeffs();  // rw rx ry rz dw dx dy dz
    for (int k = 0; k < 8; ++k) row[8 + k] = c[k];
    row[16] = samples[i].gripper_width_m;
    row[17] = samples[i].object_held ? 1.0 : 0.0;
    for (int k = 0; k < 3; ++k) row[18 + k] = samples[i].contact_force_W[k];
    std::memcpy(&m.payload[i * cols * sizeof(double)], row, cols * sizeof(double));
  }
}

std::vector<TeachSample> get_teach_samples(const Message& m, size_t& from) {
  from = count_field(m.header, "from", size_t(1) << 30);
  const size_t n = count_field(m.header, "count", size_t(1) << 24);
  const size_t cols = count_field(m.header, "columns", 64);
  if (cols != kTeachSampleColumns && cols != kTeachSampleColumnsWithForce)
    bad_field("teach samples: 'columns' must be " + std::to_string(kTeachSampleColumns) + " or " +
              std::to_string(kTeachSampleColumnsWithForce) + " (with the contact force)");
  const std::vector<double> v = doubles_of(m, n, cols, "teach samples");
  std::vector<TeachSample> out(n);
  for (size_t i = 0; i < n; ++i) {
    const double* row = &v[i * cols];
    const std::string what = "teach sample " + std::to_string(from + i);
    out[i].t_s = row[0];
    out[i].X_WG = dq_from_numbers(row + 8, pose_from_numbers(row + 1, what), what);
    out[i].gripper_width_m = row[16];
    if (row[17] != 0.0 && row[17] != 1.0) bad_field(what + ": object_held must be 0 or 1");
    out[i].object_held = row[17] == 1.0;
    out[i].force_measured = cols == kTeachSampleColumnsWithForce;
    if (out[i].force_measured) out[i].contact_force_W = Eigen::Vector3d(row[18], row[19], row[20]);
    if (i > 0 && !(out[i].t_s > out[i - 1].t_s)) bad_field(what + ": times must increase");
  }
  return out;
}

json teach_events_to_json(const std::vector<TeachEvent>& events) {
  json a = json::array();
  for (const TeachEvent& e : events) a.push_back({{"t_s", e.t_s}, {"action", e.close ? "close" : "open"}});
  return a;
}

std::vector<TeachEvent> teach_events_from_json(const json& value) {
  if (!value.is_array()) bad_field("'events' must be an array");
  std::vector<TeachEvent> out;
  for (const json& e : value) {
    if (!e.is_object() || !e.contains("action") || !(e["action"] == "open" || e["action"] == "close"))
      bad_field("a teach event is {\"t_s\": s, \"action\": \"open\" | \"close\"}");
    TeachEvent t;
    t.t_s = number_from_json(e, "t_s");
    t.close = e["action"] == "close";
    out.push_back(t);
  }
  return out;
}

}  // namespace gift::remote
