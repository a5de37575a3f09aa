#include "gift/pipeline/contact_task.h"

#include <algorithm>
#include <cstdio>

#include "gift/core/error.h"

namespace gift {

ContactTaskPlan plan_contact_task(const PoseTrajectory& path, const PoseTrajectory& demo_path,
                                  const std::vector<Eigen::Vector3d>& demo_force_W,
                                  const Eigen::Vector3d& surface_normal_W, const ContactTaskOptions& o) {
  if (!demo_force_W.empty() && (demo_force_W.size() != path.size() || demo_path.size() != path.size()))
    throw InputError("demo contact forces", "have " + std::to_string(demo_force_W.size()) + " values and " +
                                                std::to_string(demo_path.size()) + " demo poses for " +
                                                std::to_string(path.size()) + " path poses",
                     "one per pose, or none");
  if (!surface_normal_W.allFinite() || surface_normal_W.norm() < 0.5)
    throw InputError("surface normal", "must be a finite unit vector");
  ContactTaskPlan plan;
  const auto plain = [&](const std::string& why) {
    plan.parts = {{path, std::nullopt, "task"}};
    plan.note = why;
    return plan;
  };
  if (!o.enabled) return plain("contact force control off");
  if (demo_force_W.empty() || path.size() < 2) return plain("no demonstrated contact force: the press replayed as a depth");
  long i0 = -1, i1 = -1;
  for (size_t i = 0; i < path.size(); ++i)
    if (demo_force_W[i].norm() > o.contact_on_n) {
      if (i0 < 0) i0 = long(i);
      i1 = long(i);
    }
  if (i0 < 0 || path[size_t(i1)].t_s - path[size_t(i0)].t_s < o.min_contact_s)
    return plain("no demonstrated press (contact force above the threshold for less than min_contact_s)");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int cnt = 0;
  for (long i = i0; i <= i1; ++i)
    if (demo_force_W[size_t(i)].norm() > o.contact_on_n) mean += demo_force_W[size_t(i)], ++cnt;
  mean /= double(cnt);
  const Eigen::Vector3d d = -surface_normal_W.normalized();
  if (-d.dot(mean) < 0.5 * o.contact_on_n) return plain("the demonstrated contact forces do not push on the surface");
  // The press lasts until the demo path lifts off its contact height (TCP heights along the normal).
  const auto height = [&](long i) { return -d.dot(demo_path[size_t(i)].X_WG.translation()); };
  double h_contact = -1e300;
  for (long i = i0; i <= i1; ++i)
    if (demo_force_W[size_t(i)].norm() > o.contact_on_n) h_contact = std::max(h_contact, height(i));
  const long i1_force = i1;
  while (i1 + 1 < long(path.size()) && height(i1 + 1) <= h_contact + o.hold_height_m) ++i1;
  std::vector<double> push;
  for (long i = i0; i <= i1; ++i)
    if (demo_force_W[size_t(i)].norm() > o.contact_on_n) push.push_back(-d.dot(demo_force_W[size_t(i)]));
  std::nth_element(push.begin(), push.begin() + long(push.size() / 2), push.end());
  const double f_demo = push[push.size() / 2];
  const double f = std::clamp(f_demo, o.force_min_n, o.force_max_n);
  long a = i0;
  while (a > 0 && path[size_t(i0)].t_s - path[size_t(a)].t_s < o.lead_s) --a;
  ContactForceSpec spec;
  spec.direction_W = d;
  spec.force_n = f;
  spec.max_yield_m = o.max_yield_m;
  spec.admittance_m_s_per_n = o.admittance_m_s_per_n;
  spec.max_speed_m_s = o.max_speed_m_s;
  spec.advance_speed_m_s = o.advance_speed_m_s;
  ContactForceSpec limit = spec;
  limit.max_advance_m = 0.0;
  ContactForceSpec target = spec;
  target.max_advance_m = o.max_advance_m;
  const auto piece = [&](long from, long to) { return PoseTrajectory(path.begin() + from, path.begin() + to + 1); };
  const long n = long(path.size());
  if (a > 0) plan.parts.push_back({piece(0, a), limit, "before press"});
  plan.parts.push_back({piece(a, std::max(i1, a + 1)), target, "press"});
  if (std::max(i1, a + 1) < n - 1) plan.parts.push_back({piece(std::max(i1, a + 1), n - 1), limit, "after press"});
  const Eigen::Vector3d m = mean.normalized();
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "contact: demo pressed %.1f N (median) for %.2f s, kept its contact height %.2f s more (mean force "
                "direction (%.2f %.2f %.2f)); replayed along (%.2f %.2f %.2f) as %.1f N (limit before/after, target "
                "with up to %.0f mm of search in the press)",
                f_demo, path[size_t(i1_force)].t_s - path[size_t(i0)].t_s, path[size_t(i1)].t_s - path[size_t(i1_force)].t_s,
                m.x(), m.y(), m.z(), d.x(), d.y(), d.z(), f, 1e3 * o.max_advance_m);
  plan.note = buf;
  return plan;
}

}  // namespace gift
