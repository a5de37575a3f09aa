// The admittance law of force-limited tracking (ContactForceSpec in
// robot_interface.h), for any backend that measures the contact force:
//   ds/dt = clamp(k (force_n - F), -max_speed, advance_speed),  s in [-max_yield_m, max_advance_m],
// integrated explicitly per control step. The offset s (m) moves the
// reference pose along the push direction d: p_ref' = p_ref + s d.
#pragma once

#include "gift/robot/robot_interface.h"

namespace gift {

// "" or what is wrong with the spec (direction not unit/finite, force <= 0,
// negative bounds, admittance or speed <= 0).
std::string check_contact_force_spec(const ContactForceSpec& spec);

class ContactOffset {
 public:
  explicit ContactOffset(const ContactForceSpec& spec) : spec_(spec) {}
  // One control step of dt_s with the measured push F (N); returns the new s (m).
  double update(double force_n, double dt_s);
  double offset_m() const { return s_; }
  double speed_m_s() const { return v_; }  // ds/dt of the last step (m/s)
  // Statistics for ContactForceReport (contact: F > 0.5 N).
  void note(double force_n);
  ContactForceReport report() const;

 private:
  ContactForceSpec spec_;
  double s_ = 0.0, v_ = 0.0;
  double max_f_ = 0.0, sum_f_ = 0.0, min_s_ = 0.0, max_s_ = 0.0;
  long steps_ = 0, contact_steps_ = 0;
};

}  // namespace gift
