#include "gift/robot/contact_offset.h"

#include <algorithm>
#include <cmath>

namespace gift {

std::string check_contact_force_spec(const ContactForceSpec& s) {
  if (!s.direction_W.allFinite() || std::abs(s.direction_W.norm() - 1.0) > 1e-6)
    return "contact push direction must be a finite unit vector";
  if (!std::isfinite(s.force_n) || s.force_n <= 0.0) return "contact force must be finite and > 0 N";
  if (!std::isfinite(s.max_advance_m) || s.max_advance_m < 0.0 || !std::isfinite(s.max_yield_m) || s.max_yield_m < 0.0)
    return "contact max_advance_m and max_yield_m must be finite and >= 0";
  if (!std::isfinite(s.admittance_m_s_per_n) || s.admittance_m_s_per_n <= 0.0 || !std::isfinite(s.max_speed_m_s) ||
      s.max_speed_m_s <= 0.0 || !std::isfinite(s.advance_speed_m_s) || s.advance_speed_m_s <= 0.0)
    return "contact admittance and max speed must be finite and > 0";
  return "";
}

double ContactOffset::update(double force_n, double dt_s) {
  v_ = std::clamp(spec_.admittance_m_s_per_n * (spec_.force_n - force_n), -spec_.max_speed_m_s, spec_.advance_speed_m_s);
  const double s = std::clamp(s_ + v_ * dt_s, -spec_.max_yield_m, spec_.max_advance_m);
  v_ = dt_s > 0.0 ? (s - s_) / dt_s : 0.0;
  s_ = s;
  min_s_ = std::min(min_s_, s_);
  max_s_ = std::max(max_s_, s_);
  return s_;
}

void ContactOffset::note(double force_n) {
  ++steps_;
  max_f_ = std::max(max_f_, force_n);
  if (force_n > 0.5) ++contact_steps_, sum_f_ += force_n;
}

ContactForceReport ContactOffset::report() const {
  ContactForceReport r;
  r.max_force_n = max_f_;
  r.mean_force_n = contact_steps_ > 0 ? sum_f_ / double(contact_steps_) : 0.0;
  r.contact_fraction = steps_ > 0 ? double(contact_steps_) / double(steps_) : 0.0;
  r.min_offset_m = min_s_;
  r.max_offset_m = max_s_;
  r.final_offset_m = s_;
  return r;
}

}  // namespace gift
