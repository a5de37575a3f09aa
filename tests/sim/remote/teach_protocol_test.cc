// The teach-mode part of the protocol codec (gift/remote/protocol.h):
// teach samples and events round-trip exactly (poses to the bit, through
// their dual quaternions), and rows outside the schema are refused with
// bad_field. Pure, fast.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "gift/core/screw.h"
#include "gift/remote/protocol.h"

namespace gift::remote {
namespace {

std::vector<TeachSample> some_samples(size_t n) {
  std::vector<TeachSample> v;
  const DualQuaternion A = DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(0.5, -0.1, 0.3), Eigen::Quaterniond(0.0, 0.3, 0.9, 0.1).normalized());
  const DualQuaternion B = DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(0.4, 0.2, 0.1), Eigen::Quaterniond(0.2, -0.7, 0.6, 0.3).normalized());
  for (size_t i = 0; i < n; ++i) {
    TeachSample x;
    x.t_s = double(i) / 100.0;
    x.X_WG = sclerp(A, B, double(i) / double(n)).normalized();  // last bits of a computed pose
    x.gripper_width_m = 0.07 - 0.001 * double(i);
    x.object_held = i % 3 == 0;
    v.push_back(x);
  }
  return v;
}

TEST(TeachProtocol, SamplesRoundTripToTheBitThroughAFrame) {
  const std::vector<TeachSample> v = some_samples(37);
  Message m;
  m.type = uint16_t(MessageType::kTeachSamples) | kReplyBit;
  m.seq = 9;
  put_teach_samples(m, 120, v);
  EXPECT_EQ(m.payload.size(), 37 * kTeachSampleColumns * sizeof(double));
  Message back;
  const std::string bytes = encode(m);
  ASSERT_TRUE(decode(bytes.data(), bytes.size(), bytes.size(), back).ok());
  size_t from = 0;
  const std::vector<TeachSample> w = get_teach_samples(back, from);
  EXPECT_EQ(from, 120u);
  ASSERT_EQ(w.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(w[i].t_s, v[i].t_s);
    EXPECT_TRUE(w[i].X_WG.coeffs() == v[i].X_WG.coeffs()) << i;  // exact, not only close
    EXPECT_EQ(w[i].gripper_width_m, v[i].gripper_width_m);
    EXPECT_EQ(w[i].object_held, v[i].object_held);
  }
  // An empty batch is a valid answer ("nothing new yet").
  Message e;
  put_teach_samples(e, 5, {});
  EXPECT_TRUE(get_teach_samples(e, from).empty());
  EXPECT_EQ(from, 5u);
}

// The contact force travels when every sample has it (21 columns), to the
// bit; a batch where one sample lacks it goes without (18 columns).
TEST(TeachProtocol, ContactForceRoundTripsWhenMeasured) {
  std::vector<TeachSample> v = some_samples(6);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i].force_measured = true;
    v[i].contact_force_W = Eigen::Vector3d(0.1 * double(i), -2.5, 12.0 + 1.0 / 3.0);
  }
  Message m;
  put_teach_samples(m, 0, v);
  EXPECT_EQ(m.header["columns"], kTeachSampleColumnsWithForce);
  size_t from = 0;
  const std::vector<TeachSample> w = get_teach_samples(m, from);
  ASSERT_EQ(w.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_TRUE(w[i].force_measured);
    EXPECT_TRUE(w[i].contact_force_W == v[i].contact_force_W) << i;
    EXPECT_TRUE(w[i].X_WG.coeffs() == v[i].X_WG.coeffs()) << i;
    EXPECT_EQ(w[i].object_held, v[i].object_held);
  }
  v[3].force_measured = false;
  Message partial;
  put_teach_samples(partial, 0, v);
  EXPECT_EQ(partial.header["columns"], kTeachSampleColumns);
  for (const TeachSample& x : get_teach_samples(partial, from)) EXPECT_FALSE(x.force_measured);
}

TEST(TeachProtocol, RowsOutsideTheSchemaAreRefused) {
  const auto refused = [](Message m, const char* what) {
    size_t from = 0;
    try {
      get_teach_samples(m, from);
    } catch (const ProtocolError& e) {
      EXPECT_EQ(e.code(), ProtocolErrorCode::kBadField) << what;
      return true;
    }
    return false;
  };
  Message good;
  put_teach_samples(good, 0, some_samples(4));
  Message m = good;
  m.payload.pop_back();
  EXPECT_TRUE(refused(m, "short payload"));
  m = good;
  m.header["count"] = 5;
  EXPECT_TRUE(refused(m, "count vs payload"));
  m = good;
  m.header["columns"] = 8;
  EXPECT_TRUE(refused(m, "columns"));
  const auto poke = [&](size_t row, size_t col, double value) {
    Message p = good;
    std::memcpy(&p.payload[(row * kTeachSampleColumns + col) * sizeof(double)], &value, sizeof value);
    return p;
  };
  EXPECT_TRUE(refused(poke(1, 0, std::numeric_limits<double>::quiet_NaN()), "NaN time"));
  EXPECT_TRUE(refused(poke(2, 0, 0.0), "time going back"));
  EXPECT_TRUE(refused(poke(1, 4, 3.0), "non-unit quaternion"));
  EXPECT_TRUE(refused(poke(1, 9, 0.5), "dual quaternion off the pose"));
  EXPECT_TRUE(refused(poke(3, 17, 0.5), "held neither 0 nor 1"));
  EXPECT_FALSE(refused(good, "the good one"));
}

TEST(TeachProtocol, EventsRoundTripAndBadOnesAreRefused) {
  const std::vector<TeachEvent> ev = {{0.5, true}, {3.25, false}};
  const std::vector<TeachEvent> back = teach_events_from_json(teach_events_to_json(ev));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].t_s, 0.5);
  EXPECT_TRUE(back[0].close);
  EXPECT_FALSE(back[1].close);
  EXPECT_THROW(teach_events_from_json(nlohmann::json::parse(R"([{"t_s": 1, "action": "rm -rf"}])")), ProtocolError);
  EXPECT_THROW(teach_events_from_json(nlohmann::json::parse(R"([{"action": "open"}])")), ProtocolError);
  EXPECT_THROW(teach_events_from_json(nlohmann::json::object()), ProtocolError);
}

TEST(TeachProtocol, TeachTypesAreRequestsAndTheSimOnesAreSimExtension) {
  for (MessageType t : {MessageType::kTeach, MessageType::kTeachSamples}) {
    EXPECT_TRUE(is_request_type(uint16_t(t)));
    EXPECT_FALSE(is_sim_extension_type(uint16_t(t)));
  }
  for (MessageType t : {MessageType::kSimTeach, MessageType::kSimDepthNoise}) {
    EXPECT_TRUE(is_request_type(uint16_t(t)));
    EXPECT_TRUE(is_sim_extension_type(uint16_t(t)));
  }
  EXPECT_STREQ(to_string(MessageType::kTeach), "teach");
  EXPECT_STREQ(to_string(MessageType::kTeachSamples), "teach_samples");
  EXPECT_STREQ(to_string(MessageType::kSimTeach), "sim.teach");
  EXPECT_STREQ(to_string(MessageType::kSimDepthNoise), "sim.depth_noise");
  EXPECT_FALSE(is_request_type(38));
}

}  // namespace
}  // namespace gift::remote
