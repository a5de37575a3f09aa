#include "gift/robot/contact_offset.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace gift {
namespace {

// A stiff surface at depth `surface_m` along the push direction: F = K (s - surface)+.
double spring_push(double s, double surface_m, double K) { return std::max(0.0, K * (s - surface_m)); }

ContactForceSpec spec_with(double force_n, double advance_m, double yield_m) {
  ContactForceSpec s;
  s.force_n = force_n;
  s.max_advance_m = advance_m;
  s.max_yield_m = yield_m;
  s.admittance_m_s_per_n = 1e-3;
  s.max_speed_m_s = 0.05;
  s.advance_speed_m_s = 0.02;
  return s;
}

TEST(ContactOffset, LimitNeverAdvancesPastThePath) {
  ContactOffset off(spec_with(10.0, 0.0, 0.03));
  for (int k = 0; k < 2000; ++k) {
    off.update(0.0, 0.001);  // free air: wants to push on, may not
    EXPECT_LE(off.offset_m(), 0.0);
  }
  EXPECT_DOUBLE_EQ(off.offset_m(), 0.0);
}

TEST(ContactOffset, SettlesOnTheTargetForceWhereverTheSurfaceIs) {
  // Property: for surfaces deeper and shallower than the path (within the
  // bounds) and for several stiffnesses, the offset settles where F = target.
  for (double surface : {-0.02, -0.005, 0.0, 0.004, 0.009}) {
    for (double K : {2e3, 1e4, 4e4}) {
      ContactOffset off(spec_with(8.0, 0.012, 0.03));
      double F = 0.0;
      for (int k = 0; k < 5000; ++k) {
        F = spring_push(off.offset_m(), surface, K);
        off.update(F, 0.001);
      }
      const double s_eq = surface + 8.0 / K;
      if (s_eq <= 0.012) {
        EXPECT_NEAR(F, 8.0, 0.2) << "surface " << surface << " K " << K;
        EXPECT_NEAR(off.offset_m(), s_eq, 1e-4);
      } else {  // the search bound stops it short of the target
        EXPECT_NEAR(off.offset_m(), 0.012, 1e-12);
        EXPECT_LT(F, 8.0);
      }
    }
  }
}

TEST(ContactOffset, BoundsAndSpeedHold) {
  ContactOffset off(spec_with(5.0, 0.01, 0.02));
  double prev = 0.0;
  for (int k = 0; k < 3000; ++k) {
    off.update(k < 1500 ? 0.0 : 1e4, 0.001);  // search in free air, then a huge push
    EXPECT_LE(off.offset_m() - prev, 0.02 * 0.001 + 1e-12);  // search speed
    EXPECT_LE(prev - off.offset_m(), 0.05 * 0.001 + 1e-12);  // yield speed
    EXPECT_LE(off.offset_m(), 0.01 + 1e-12);
    EXPECT_GE(off.offset_m(), -0.02 - 1e-12);
    prev = off.offset_m();
  }
  EXPECT_NEAR(off.offset_m(), -0.02, 1e-9);
}

TEST(ContactOffset, ReportCountsContactSteps) {
  ContactOffset off(spec_with(5.0, 0.0, 0.02));
  for (int k = 0; k < 10; ++k) off.note(k < 4 ? 0.0 : 6.0);
  const ContactForceReport r = off.report();
  EXPECT_DOUBLE_EQ(r.max_force_n, 6.0);
  EXPECT_DOUBLE_EQ(r.mean_force_n, 6.0);
  EXPECT_DOUBLE_EQ(r.contact_fraction, 0.6);
}

TEST(ContactOffset, BadSpecsAreNamed) {
  EXPECT_EQ(check_contact_force_spec(ContactForceSpec{}), "");
  ContactForceSpec s;
  s.direction_W = Eigen::Vector3d(0, 0, -2);
  EXPECT_NE(check_contact_force_spec(s), "");
  s = ContactForceSpec{};
  s.force_n = 0.0;
  EXPECT_NE(check_contact_force_spec(s), "");
  s = ContactForceSpec{};
  s.max_advance_m = -0.01;
  EXPECT_NE(check_contact_force_spec(s), "");
  s = ContactForceSpec{};
  s.admittance_m_s_per_n = std::nan("");
  EXPECT_NE(check_contact_force_spec(s), "");
}

}  // namespace
}  // namespace gift
