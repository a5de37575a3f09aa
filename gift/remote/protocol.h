// The GIFT remote robot protocol, version 1: one ZeroMQ frame per message.
//
// Every message (docs/remote-protocol.md is the reference for bridge writers):
//   offset size  field (little-endian)
//   0      4     magic "GIFT"
//   4      2     protocol version (uint16, kProtocolVersion)
//   6      2     message type (uint16, MessageType; replies: request | 0x8000)
//   8      8     sequence number (uint64; strictly increasing per connection)
//   16     4     J: JSON header length (uint32, <= kMaxJsonBytes)
//   20     4     B: binary payload length (uint32)
//   24     J     JSON header (UTF-8, one object)
//   24+J   B     binary payload (trajectories: float64 rows; depth: float32 pixels)
// The frame is exactly 24 + J + B bytes; anything else is malformed.
//
// Decoding never throws on bytes from the network: it returns a
// ProtocolError that names what is wrong. The payload codecs below throw
// ProtocolError (a std::runtime_error) for a shape or a value outside the
// schema (wrong row count, NaN, a non-unit quaternion).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gift/robot/robot_interface.h"

namespace gift::remote {

constexpr uint16_t kProtocolVersion = 1;
constexpr size_t kFrameHeaderBytes = 24;
constexpr uint32_t kMaxJsonBytes = 64 * 1024;
constexpr uint16_t kReplyBit = 0x8000;
constexpr int kSimExtensionVersion = 1;  // hello reply field "sim_extension" (absent: none)
constexpr int kTeachVersion = 1;         // hello reply field "teach" (absent: no teach mode)
constexpr int kContactForceVersion = 1;  // hello reply field "contact_force" (absent: no force-limited tracking)

enum class MessageType : uint16_t {
  kHello = 1,
  kHeartbeat = 2,
  kStart = 10,
  kStop = 11,
  kReadState = 12,
  kFollowPoseTrajectory = 13,
  kFollowJointTrajectory = 14,
  kWait = 15,
  kMoveGripper = 16,
  kGrasp = 17,
  kCaptureDepth = 18,
  // Teach mode (optional; hello field "teach": 1): hand-guided recording.
  kTeach = 19,           // hand-guiding mode; the robot samples its state at rate_hz on its clock (blocks)
  kTeachSamples = 20,    // the samples recorded so far from index "from" (served at once, also during kTeach)
  // Force-limited tracking (optional; hello field "contact_force": 1): a
  // pose trajectory plus a ContactForceSpec {"contact": ...} (blocks).
  kFollowPoseTrajectoryInContact = 21,
  // The optional sim extension (version kSimExtensionVersion, docs/remote-protocol.md
  // "Sim extension"): what a scored simulator trial needs beyond the robot
  // interface. A bridge to a real robot answers them with an "unsupported"
  // error reply.
  kSimTrial = 32,        // (re)build the served world for a scenario trial {scenario, object, seed}
  kSimHoldObjects = 33,  // pin the free bodies (camera scans) {on: bool}
  kSimVerdict = 34,      // the server-side judge's verdict
  kSimPlaced = 35,       // true poses of the placed objects
  kSimTeach = 36,        // serve a scenario's demo scene with its simulated person for kTeach {scenario}
  kSimDepthNoise = 37,   // the served camera's depth noise model {enabled, seed} (plain scenes)
  kError = 0x7FFF,  // server -> client only, as kError | kReplyBit: a refused message
};

// "hello", "heartbeat", "start", ... "error"; "unknown" otherwise.
const char* to_string(MessageType type);
// True for the request types a client may send (everything but kError).
bool is_request_type(uint16_t type);
// True for the sim-extension requests (kSimTrial .. kSimDepthNoise).
bool is_sim_extension_type(uint16_t type);

struct Message {
  uint16_t version = kProtocolVersion;
  uint16_t type = 0;  // MessageType, | kReplyBit on replies
  uint64_t seq = 0;
  nlohmann::json header = nlohmann::json::object();
  std::string payload;  // raw bytes
};

// Why a frame was refused. The names (to_string) are the "error" field of
// an error reply.
enum class ProtocolErrorCode {
  kNone = 0,
  kTooShort,         // fewer than 24 bytes
  kBadMagic,         // not "GIFT"
  kVersionMismatch,  // another protocol version
  kOversized,        // larger than the receiver's limit
  kLengthMismatch,   // 24 + J + B != frame size, or J > kMaxJsonBytes
  kBadJson,          // header is not a JSON object
  kUnknownType,      // not a request type of this version
  kStaleSequence,    // sequence number not above the last one of this connection
  kBadField,         // a header field or the payload does not fit the schema
  kBusy,             // a motion is running; only heartbeat and stop are served
  kUnsupported,      // a sim-extension request to a server without it (a real robot, a plain scene)
};
const char* to_string(ProtocolErrorCode code);

struct DecodeResult {
  ProtocolErrorCode code = ProtocolErrorCode::kNone;
  std::string reason;  // for people: "frame of 12 bytes, the header alone is 24"
  bool ok() const { return code == ProtocolErrorCode::kNone; }
};

class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(ProtocolErrorCode code, const std::string& reason)
      : std::runtime_error(reason), code_(code) {}
  ProtocolErrorCode code() const { return code_; }

 private:
  ProtocolErrorCode code_;
};

std::string encode(const Message& message);
// Parses one frame of `size` bytes; max_bytes is the receiver's size limit.
// On a version mismatch, out.version and out.type/seq are still filled.
DecodeResult decode(const void* data, size_t size, size_t max_bytes, Message& out);

// ---- Values in JSON headers ----
// A pose is [x, y, z, qw, qx, qy, qz] (m, unit quaternion, Hamilton).
nlohmann::json pose_to_json(const DualQuaternion& X);
// Throws ProtocolError(kBadField) naming `field` unless 7 finite numbers
// with |q| within 1e-6 of 1.
DualQuaternion pose_from_json(const nlohmann::json& value, const std::string& field);
nlohmann::json vector_to_json(const Eigen::VectorXd& v);
Eigen::VectorXd vector_from_json(const nlohmann::json& value, const std::string& field);
double number_from_json(const nlohmann::json& header, const std::string& field);

// Status in a reply: "status" (to_string(StatusCode)) and "reason".
void put_status(nlohmann::json& header, const Status& status);
// kFailed with a reason if the fields are missing or unknown.
Status get_status(const nlohmann::json& header);

nlohmann::json tracking_report_to_json(const TrackingReport& r);
TrackingReport tracking_report_from_json(const nlohmann::json& value);

// Force-limited tracking (kFollowPoseTrajectoryInContact): the request's
// "contact" {"direction_W": [x, y, z], "force_n", "max_advance_m",
// "max_yield_m", "admittance_m_s_per_n", "max_speed_m_s",
// "advance_speed_m_s"} (every field required; the ranges are the robot's
// to check: check_contact_force_spec) and the reply's "contact_report"
// {"max_force_n", "mean_force_n", "contact_fraction", "min_offset_m",
// "max_offset_m", "final_offset_m"}. Throw ProtocolError(kBadField) for a
// missing or non-finite field.
nlohmann::json contact_force_spec_to_json(const ContactForceSpec& spec);
ContactForceSpec contact_force_spec_from_json(const nlohmann::json& value);
nlohmann::json contact_force_report_to_json(const ContactForceReport& r);
ContactForceReport contact_force_report_from_json(const nlohmann::json& value);

// Exact poses (sim extension): a pose field X may come with "X_dq", the
// dual quaternion's 8 coefficients [rw rx ry rz dw dx dy dz]. (x, y, z, q)
// -> dual quaternion does not round-trip to the last bit, and contact
// physics turns 1e-16 into 1e-5 m; with the coefficients a remote trial
// reproduces the in-process one bit for bit. A receiver uses X_dq when
// present and within 1e-9 of X (else bad_field); bridges may ignore it.
nlohmann::json dq_to_json(const DualQuaternion& X);
// `pose` unless header[field] exists; then that DQ, checked against pose.
DualQuaternion exact_pose(const nlohmann::json& header, const std::string& field, const DualQuaternion& pose);

nlohmann::json robot_state_to_json(const RobotState& s);  // t_s, q, qd, X_WG (+ X_WG_dq), gripper_width_m, object_held
RobotState robot_state_from_json(const nlohmann::json& header);

// ---- Binary payloads ----
// Pose trajectory: header {"poses": N}; payload N rows of 8 float64
// (t_s, x, y, z, qw, qx, qy, qz).
// exact (sim extension servers only): header "dq": true and rows of 16
// float64, the 8 above then the DQ coefficients rw rx ry rz dw dx dy dz.
void put_pose_trajectory(Message& m, const PoseTrajectory& trajectory, bool exact = false);
PoseTrajectory get_pose_trajectory(const Message& m);
// Joint trajectory: header {"points": N, "joints": n}; payload N rows of
// 1 + n float64 (t_s, q_1 .. q_n).
void put_joint_trajectory(Message& m, const JointTrajectory& trajectory);
JointTrajectory get_joint_trajectory(const Message& m);
// Depth frame: header {"width", "height", "fx", "fy", "cx", "cy", "X_WC",
// "t_s", "encoding": "float32_le_m"}; payload height x width float32
// (m, row-major, row 0 at the top, 0 = invalid).
void put_depth_image(Message& m, const DepthImage& image);
DepthImage get_depth_image(const Message& m);

// Teach samples (kTeachSamples reply): header {"from": i, "count": N,
// "columns": 18 | 21}; payload N rows of 18 (or 21) float64:
//   t_s  x y z qw qx qy qz  rw rx ry rz dw dx dy dz  gripper_width_m  object_held (0 | 1)
//   [fx fy fz]: the environment's force on the tool (N, W), when the robot
//   measures it (the sim does; an arm's external-wrench estimate would);
//   21 columns only when every sample of the batch has it.
// t_s: robot clock since the first sample (s); the pose is X_WG with its
// exact dual quaternion (as in "dq" trajectories; a bridge may repeat the
// pose's own coefficients); width: pad distance (m).
struct TeachSample {
  double t_s = 0.0;
  DualQuaternion X_WG;
  double gripper_width_m = 0.0;
  bool object_held = false;
  bool force_measured = false;                            // contact_force_W holds a measurement
  Eigen::Vector3d contact_force_W = Eigen::Vector3d::Zero();  // N, W: the environment's force on the tool
};
constexpr size_t kTeachSampleColumns = 18;           // without the force
constexpr size_t kTeachSampleColumnsWithForce = 21;  // + fx fy fz
void put_teach_samples(Message& m, size_t from, const std::vector<TeachSample>& samples);
// Throws ProtocolError(kBadField) for a shape or value outside the schema.
std::vector<TeachSample> get_teach_samples(const Message& m, size_t& from);
// A gripper event during teaching: {"t_s": s (robot clock), "action": "open" | "close"}.
struct TeachEvent {
  double t_s = 0.0;
  bool close = false;  // true: close (grasp), false: open
};
nlohmann::json teach_events_to_json(const std::vector<TeachEvent>& events);
std::vector<TeachEvent> teach_events_from_json(const nlohmann::json& value);

}  // namespace gift::remote
