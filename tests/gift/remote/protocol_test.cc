#include "gift/remote/protocol.h"

#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

namespace gift::remote {
namespace {

Message sample() {
  Message m;
  m.type = uint16_t(MessageType::kWait);
  m.seq = 0x0102030405060708ull;
  m.header = {{"duration_s", 0.25}};
  m.payload = std::string("\x00\x01\x02\xff", 4);
  return m;
}

TEST(Protocol, FrameRoundTripAndLayout) {
  const Message m = sample();
  const std::string bytes = encode(m);
  ASSERT_GE(bytes.size(), kFrameHeaderBytes);
  EXPECT_EQ(bytes.substr(0, 4), "GIFT");
  uint16_t version, type;
  uint64_t seq;
  uint32_t j, b;
  std::memcpy(&version, &bytes[4], 2);
  std::memcpy(&type, &bytes[6], 2);
  std::memcpy(&seq, &bytes[8], 8);
  std::memcpy(&j, &bytes[16], 4);
  std::memcpy(&b, &bytes[20], 4);
  EXPECT_EQ(version, kProtocolVersion);
  EXPECT_EQ(type, 15);
  EXPECT_EQ(seq, m.seq);
  EXPECT_EQ(b, 4u);
  EXPECT_EQ(bytes.size(), 24u + j + b);
  Message back;
  const DecodeResult d = decode(bytes.data(), bytes.size(), 1 << 20, back);
  ASSERT_TRUE(d.ok()) << d.reason;
  EXPECT_EQ(back.type, m.type);
  EXPECT_EQ(back.seq, m.seq);
  EXPECT_EQ(back.header, m.header);
  EXPECT_EQ(back.payload, m.payload);
}

TEST(Protocol, EveryMalformedFrameIsNamed) {
  const std::string good = encode(sample());
  Message out;
  auto code = [&](const std::string& b, size_t max = 1 << 20) { return decode(b.data(), b.size(), max, out).code; };
  EXPECT_EQ(code(good.substr(0, 10)), ProtocolErrorCode::kTooShort);
  std::string bad = good;
  bad[0] = 'X';
  EXPECT_EQ(code(bad), ProtocolErrorCode::kBadMagic);
  bad = good;
  bad[4] = 2;  // version 2
  EXPECT_EQ(code(bad), ProtocolErrorCode::kVersionMismatch);
  EXPECT_EQ(out.version, 2);
  EXPECT_EQ(out.seq, sample().seq) << "the sequence number is still read for the error reply";
  EXPECT_EQ(code(good, 20), ProtocolErrorCode::kOversized);
  EXPECT_EQ(code(good + "x"), ProtocolErrorCode::kLengthMismatch);
  EXPECT_EQ(code(good.substr(0, good.size() - 1)), ProtocolErrorCode::kLengthMismatch);
  bad = good;
  const uint32_t huge = kMaxJsonBytes + 1;
  std::memcpy(&bad[16], &huge, 4);
  EXPECT_EQ(code(bad), ProtocolErrorCode::kLengthMismatch);
  Message m = sample();
  std::string js = encode(m);
  js[24] = '[';  // header "[..." is not an object
  EXPECT_EQ(code(js), ProtocolErrorCode::kBadJson);
}

// Property: no truncation or byte flip of a valid frame crashes the
// decoder; each either decodes or is refused with a reason.
TEST(Protocol, MutatedFramesNeverCrash) {
  Message m;
  m.type = uint16_t(MessageType::kFollowPoseTrajectory);
  m.seq = 7;
  PoseTrajectory t(5);
  for (size_t i = 0; i < t.size(); ++i) t[i].t_s = 0.01 * double(i);
  put_pose_trajectory(m, t);
  const std::string good = encode(m);
  Message out;
  for (size_t n = 0; n < good.size(); ++n) {
    const DecodeResult d = decode(good.data(), n, 1 << 20, out);
    EXPECT_FALSE(d.ok()) << n;
    EXPECT_FALSE(d.reason.empty());
  }
  std::mt19937 rng(3);
  int refused = 0, decoded = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string b = good;
    const int flips = 1 + int(rng() % 4);
    for (int f = 0; f < flips; ++f) b[rng() % b.size()] = char(rng());
    const DecodeResult d = decode(b.data(), b.size(), 1 << 20, out);
    if (!d.ok()) {
      ++refused;
      continue;
    }
    ++decoded;
    try {
      (void)get_pose_trajectory(out);
    } catch (const ProtocolError& e) {
      EXPECT_EQ(e.code(), ProtocolErrorCode::kBadField);
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(decoded, 0);
}

TEST(Protocol, PoseTrajectoryPayloadRoundTrip) {
  PoseTrajectory t;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 50; ++i) {
    Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
    q.normalize();
    t.push_back({0.01 * i, DualQuaternion::from_position_quaternion(Eigen::Vector3d(u(rng), u(rng), u(rng)), q)});
  }
  Message m;
  put_pose_trajectory(m, t);
  EXPECT_EQ(m.payload.size(), 50u * 64u);
  Message back;
  ASSERT_TRUE(decode(encode(m).data(), encode(m).size(), 1 << 20, back).ok());
  const PoseTrajectory r = get_pose_trajectory(back);
  ASSERT_EQ(r.size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(r[i].t_s, t[i].t_s);
    EXPECT_LT(translation_distance(r[i].X_WG, t[i].X_WG), 1e-15);
    EXPECT_TRUE(same_pose(r[i].X_WG, t[i].X_WG, 1e-15));
  }
}

TEST(Protocol, PayloadsOutsideTheSchemaAreBadFields) {
  PoseTrajectory t(3);
  Message m;
  put_pose_trajectory(m, t);
  Message wrong_count = m;
  wrong_count.header["poses"] = 4;
  EXPECT_THROW(get_pose_trajectory(wrong_count), ProtocolError);
  Message negative = m;
  negative.header["poses"] = -1;
  EXPECT_THROW(get_pose_trajectory(negative), ProtocolError);
  Message not_unit = m;
  const double two = 2.0;
  std::memcpy(&not_unit.payload[4 * 8], &two, 8);  // row 0 qw = 2
  EXPECT_THROW(get_pose_trajectory(not_unit), ProtocolError);
  Message nan = m;
  const double n = std::nan("");
  std::memcpy(&nan.payload[1 * 8], &n, 8);
  EXPECT_THROW(get_pose_trajectory(nan), ProtocolError);
  EXPECT_THROW(pose_from_json(nlohmann::json::array({1, 2, 3}), "X"), ProtocolError);
  EXPECT_THROW(pose_from_json(nlohmann::json::array({0, 0, 0, 1, 0, 0, "a"}), "X"), ProtocolError);
  EXPECT_THROW(number_from_json(nlohmann::json::object(), "width_m"), ProtocolError);
  EXPECT_THROW(number_from_json({{"width_m", "wide"}}, "width_m"), ProtocolError);
}

TEST(Protocol, JointTrajectoryStateReportDepthRoundTrip) {
  JointTrajectory jt;
  for (int k = 0; k < 4; ++k) jt.push_back({0.5 * k, Eigen::VectorXd::LinSpaced(7, 0.1 * k, 1.0 + k)});
  Message m;
  put_joint_trajectory(m, jt);
  const JointTrajectory jb = get_joint_trajectory(m);
  ASSERT_EQ(jb.size(), jt.size());
  for (size_t k = 0; k < jt.size(); ++k) {
    EXPECT_EQ(jb[k].t_s, jt[k].t_s);
    EXPECT_EQ(jb[k].q, jt[k].q);
  }

  RobotState s;
  s.t_s = 1.0 / 3.0;
  s.joints.q = Eigen::VectorXd::LinSpaced(7, -1.0 / 3.0, 2.0 / 7.0);
  s.joints.qd = Eigen::VectorXd::LinSpaced(7, 0.1, 0.7);
  s.X_WG = DualQuaternion::from_position_quaternion(Eigen::Vector3d(0.5, -0.1, 0.3),
                                                    Eigen::Quaterniond(0, 1, 0, 0));
  s.gripper_width_m = 0.0712345678901234;
  s.object_held = true;
  // Through the bytes, as on the wire: doubles survive the JSON text exactly.
  Message sm;
  sm.header = robot_state_to_json(s);
  Message sb;
  const std::string bytes = encode(sm);
  ASSERT_TRUE(decode(bytes.data(), bytes.size(), 1 << 20, sb).ok());
  const RobotState r = robot_state_from_json(sb.header);
  EXPECT_EQ(r.t_s, s.t_s);
  EXPECT_EQ(r.joints.q, s.joints.q);
  EXPECT_EQ(r.joints.qd, s.joints.qd);
  EXPECT_EQ(r.gripper_width_m, s.gripper_width_m);
  EXPECT_TRUE(r.object_held);
  EXPECT_TRUE(same_pose(r.X_WG, s.X_WG, 1e-15));

  TrackingReport tr;
  tr.max_position_error_m = 0.001234;
  tr.samples = 42;
  tr.duration_s = 2.5;
  const TrackingReport tb = tracking_report_from_json(tracking_report_to_json(tr));
  EXPECT_EQ(tb.max_position_error_m, tr.max_position_error_m);
  EXPECT_EQ(tb.samples, 42);

  DepthImage img;
  img.intrinsics = {4, 3, 500.0, 501.0, 2.0, 1.5};
  img.depth_m = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0.5f};
  img.t_s = 0.125;
  Message dm;
  put_depth_image(dm, img);
  const DepthImage db = get_depth_image(dm);
  EXPECT_EQ(db.depth_m, img.depth_m);
  EXPECT_EQ(db.width(), 4);
  EXPECT_EQ(db.intrinsics.fy, 501.0);
  Message short_depth = dm;
  short_depth.payload.pop_back();
  EXPECT_THROW(get_depth_image(short_depth), ProtocolError);
}

TEST(Protocol, ContactForceSpecAndReportRoundTrip) {
  ContactForceSpec spec;
  spec.direction_W = Eigen::Vector3d(0.6, 0.0, -0.8);
  spec.force_n = 2.5;
  spec.max_advance_m = 0.012;
  spec.max_yield_m = 0.0301;
  spec.admittance_m_s_per_n = 4e-3;
  spec.max_speed_m_s = 0.08;
  spec.advance_speed_m_s = 0.011;
  // Through the wire as text: every double survives to the last bit.
  const nlohmann::json wire = nlohmann::json::parse(contact_force_spec_to_json(spec).dump());
  const ContactForceSpec b = contact_force_spec_from_json(wire);
  EXPECT_EQ(b.direction_W, spec.direction_W);
  EXPECT_EQ(b.force_n, spec.force_n);
  EXPECT_EQ(b.max_advance_m, spec.max_advance_m);
  EXPECT_EQ(b.max_yield_m, spec.max_yield_m);
  EXPECT_EQ(b.admittance_m_s_per_n, spec.admittance_m_s_per_n);
  EXPECT_EQ(b.max_speed_m_s, spec.max_speed_m_s);
  EXPECT_EQ(b.advance_speed_m_s, spec.advance_speed_m_s);
  // Every field is required; wrong shapes are named bad fields.
  for (const auto& [key, value] : wire.items()) {
    nlohmann::json w = wire;
    w.erase(key);
    try {
      contact_force_spec_from_json(w);
      ADD_FAILURE() << "accepted a spec without " << key;
    } catch (const ProtocolError& e) {
      EXPECT_EQ(e.code(), ProtocolErrorCode::kBadField);
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  nlohmann::json w = wire;
  w["direction_W"] = {0.0, 1.0};
  EXPECT_THROW(contact_force_spec_from_json(w), ProtocolError);
  EXPECT_THROW(contact_force_spec_from_json(nlohmann::json::array()), ProtocolError);

  ContactForceReport r;
  r.max_force_n = 7.25;
  r.mean_force_n = 2.125;
  r.contact_fraction = 0.4;
  r.min_offset_m = -0.003;
  r.max_offset_m = 0.0105;
  r.final_offset_m = 0.01;
  const ContactForceReport rb =
      contact_force_report_from_json(nlohmann::json::parse(contact_force_report_to_json(r).dump()));
  EXPECT_EQ(rb.max_force_n, r.max_force_n);
  EXPECT_EQ(rb.mean_force_n, r.mean_force_n);
  EXPECT_EQ(rb.contact_fraction, r.contact_fraction);
  EXPECT_EQ(rb.min_offset_m, r.min_offset_m);
  EXPECT_EQ(rb.max_offset_m, r.max_offset_m);
  EXPECT_EQ(rb.final_offset_m, r.final_offset_m);
  EXPECT_TRUE(is_request_type(uint16_t(MessageType::kFollowPoseTrajectoryInContact)));
  EXPECT_STREQ(to_string(MessageType::kFollowPoseTrajectoryInContact), "follow_pose_trajectory_in_contact");
}

TEST(Protocol, StatusNamesRoundTrip) {
  for (int c = int(StatusCode::kOk); c <= int(StatusCode::kFailed); ++c) {
    nlohmann::json h;
    put_status(h, {StatusCode(c), c ? "why" : ""});
    const Status s = get_status(h);
    EXPECT_EQ(int(s.code), c);
  }
  EXPECT_EQ(get_status({{"status", "exploded"}}).code, StatusCode::kFailed);
  EXPECT_EQ(get_status(nlohmann::json::object()).code, StatusCode::kFailed);
}

}  // namespace
}  // namespace gift::remote
