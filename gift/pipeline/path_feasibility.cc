#include "gift/pipeline/path_feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gift/core/error.h"
#include "gift/core/screw.h"
#include "gift/motion/blend.h"

namespace gift {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance from p to the segment [a, b].
double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double L2 = ab.squaredNorm();
  const double u = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

// The smallest capsule distance to the plane and the points (m); *which:
// the 0-based capsule it belongs to (link which + 1), when not null.
double clearance_to(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segs, const ArmCapsules& c,
                    const Eigen::Vector4d& plane, const Eigen::Matrix3Xd& pts, double stop_below, int* which = nullptr) {
  double best = kInf;
  const Eigen::Vector3d n = plane.head<3>();
  const auto keep = [&](double d, size_t k) {
    if (d < best) {
      best = d;
      if (which) *which = int(k);
    }
  };
  for (size_t k = size_t(std::max(0, c.first_checked)); k < segs.size(); ++k) {
    const auto& [a, b] = segs[k];
    const double r = c.radius_m[k];
    keep(std::min(n.dot(a), n.dot(b)) + plane[3] - r, k);
    const Eigen::Vector3d lo = a.cwiseMin(b).array() - (r + stop_below + 0.05);
    const Eigen::Vector3d hi = a.cwiseMax(b).array() + (r + stop_below + 0.05);
    for (Eigen::Index i = 0; i < pts.cols(); ++i) {
      const Eigen::Vector3d p = pts.col(i);
      if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
      keep(segment_distance(p, a, b) - r, k);
    }
  }
  return best;
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> capsule_segments(const UrdfKinematics& kin,
                                                                          const Eigen::Isometry3d& X_WB,
                                                                          const Eigen::VectorXd& q,
                                                                          const ArmCapsules& c) {
  const std::vector<Eigen::Isometry3d> F = kin.joint_frames(q);  // dof + 1 (tip last)
  const int dof = kin.dof();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segs;
  for (int k = 0; k < dof; ++k) {
    const Eigen::Vector3d a = X_WB * F[size_t(k)].translation();
    const Eigen::Vector3d b = k + 1 < dof ? Eigen::Vector3d(X_WB * F[size_t(k + 1)].translation())
                                          : Eigen::Vector3d(a + X_WB.linear() * F[size_t(k)].linear().col(2) * c.last_length_m);
    segs.push_back({a, b});
  }
  return segs;
}

struct Limits {
  Eigen::VectorXd lo, hi;  // the tracking's bounds (the robot's, inside by its freeze margin)
  Eigen::VectorXd true_lo, true_hi;
};

Limits limits_of(const UrdfKinematics& kin) {
  Limits L;
  L.true_lo = kin.lower_limits();
  L.true_hi = kin.upper_limits();
  for (int i = 0; i < kin.dof(); ++i) {
    if (!std::isfinite(L.true_lo[i])) L.true_lo[i] = -2 * M_PI;
    if (!std::isfinite(L.true_hi[i])) L.true_hi[i] = 2 * M_PI;
  }
  // The robot's diff IK freezes a joint 0.035 rad inside its limit (sim/backend/diff_ik.h).
  L.lo = L.true_lo.array() + 0.035;
  L.hi = L.true_hi.array() - 0.035;
  return L;
}

double limit_margin(const Limits& L, const Eigen::VectorXd& q, int* which) {
  double m = kInf;
  for (int i = 0; i < q.size(); ++i) {
    const double d = std::min(q[i] - L.true_lo[i], L.true_hi[i] - q[i]);
    if (d < m) m = d, *which = i;
  }
  return m;
}

}  // namespace

JointMoveTarget joint_move_target(const UrdfKinematics& kin, const Eigen::Isometry3d& X_WB,
                                  const Eigen::VectorXd& q_now, const DualQuaternion& X_WG_now,
                                  const PoseTrajectory& path, double min_m, double min_deg, const IkOptions& ik) {
  JointMoveTarget t;
  if (path.size() < 2 || q_now.size() != kin.dof()) return t;
  if (!(translation_distance(X_WG_now, path.front().X_WG) > min_m ||
        rotation_angle_between(X_WG_now, path.front().X_WG) > min_deg * M_PI / 180.0))
    return t;
  t.needed = true;
  size_t lowest = 0;
  for (size_t i = 1; i < path.size(); ++i)
    if (path[i].X_WG.translation().z() < path[lowest].X_WG.translation().z()) lowest = i;
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  t.lowest = solve_ik(kin, X_BW * path[lowest].X_WG.isometry(), q_now, ik);
  t.start = solve_ik(kin, X_BW * path.front().X_WG.isometry(), t.lowest.success ? t.lowest.q : q_now, ik);
  return t;
}

double arm_clearance_m(const UrdfKinematics& kin, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q,
                       const Eigen::Vector4d& table_plane_W, const Eigen::Matrix3Xd& obstacles_W,
                       const ArmCapsules& capsules) {
  if (int(capsules.radius_m.size()) != kin.dof())
    throw InputError("ArmCapsules::radius_m", "has " + std::to_string(capsules.radius_m.size()) + " radii for a " +
                                                  std::to_string(kin.dof()) + "-joint chain", "one per joint");
  return clearance_to(capsule_segments(kin, X_WB, q, capsules), capsules, table_plane_W, obstacles_W, 0.0);
}

PathFeasibility check_arm_path(const UrdfKinematics& kin, const Eigen::Isometry3d& X_WB,
                               const Eigen::VectorXd& q_start, const std::vector<ArmPathPart>& parts,
                               const Eigen::Vector4d& table_plane_W, const Eigen::Matrix3Xd& obstacles_W,
                               const Eigen::Matrix3Xd& target_W, const PathFeasibilityOptions& o) {
  const int dof = kin.dof();
  if (q_start.size() != dof)
    throw InputError("q_start", "has " + std::to_string(q_start.size()) + " values for a " + std::to_string(dof) +
                                    "-joint chain");
  if (int(o.capsules.radius_m.size()) != dof)
    throw InputError("PathFeasibilityOptions::capsules.radius_m", "has " + std::to_string(o.capsules.radius_m.size()) +
                                                                      " radii for a " + std::to_string(dof) + "-joint chain",
                     "one per joint");
  if (!(o.max_step_m > 0) || !(o.max_step_rad > 0) || !(o.joint_step_rad > 0) || o.track_iterations < 1 ||
      o.collision_every < 1)
    throw InputError("PathFeasibilityOptions", "steps must be > 0 and iteration counts >= 1");
  if (o.q_posture.size() != 0 && o.q_posture.size() != dof)
    throw InputError("PathFeasibilityOptions::q_posture", "has " + std::to_string(o.q_posture.size()) + " values");

  const Limits L = limits_of(kin);
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  PathFeasibility r;
  r.min_limit_margin_rad = kInf;
  r.min_clearance_m = kInf;
  Eigen::VectorXd q = q_start;
  const double lambda2 = o.track_damping * o.track_damping;
  char buf[300];
  std::string part_now;  // the part being tracked
  bool collision_now = false;
  const auto fail = [&](const std::string& why) {
    r.feasible = false;
    r.reason = why;
    r.failed_part = part_now;
    r.collision = collision_now;
    r.q_end = q;
    return r;
  };
  const auto collides = [&](const ArmPathPart& part, const std::string& where) -> std::string {
    const auto segs = capsule_segments(kin, X_WB, q, o.capsules);
    int link = 0, link_target = 0;
    double c = clearance_to(segs, o.capsules, table_plane_W, obstacles_W, o.clearance_m, &link);
    if (part.target_in_place && target_W.cols() > 0) {
      const double ct = clearance_to(segs, o.capsules, Eigen::Vector4d(0, 0, 1, 1e9), target_W, o.clearance_m, &link_target);
      if (ct < c) c = ct, link = link_target;
    }
    r.min_clearance_m = std::min(r.min_clearance_m, c);
    if (c >= o.clearance_m) return "";
    // Name what it hits: the table or a point, and which link (capsule k is link k + 1).
    const double ct = clearance_to(segs, o.capsules, table_plane_W, Eigen::Matrix3Xd(3, 0), 0.0);
    std::snprintf(buf, sizeof buf, "%s: arm link %d comes %.1f mm from %s (clearance %.1f mm wanted)", where.c_str(),
                  link + 1, 1e3 * c, ct <= c + 1e-9 ? "the table" : "a scanned object", 1e3 * o.clearance_m);
    return buf;
  };
  const auto margin_ok = [&](const std::string& where) -> std::string {
    int j = 0;
    const double m = limit_margin(L, q, &j);
    r.min_limit_margin_rad = std::min(r.min_limit_margin_rad, m);
    if (m >= o.limit_margin_rad) return "";
    std::snprintf(buf, sizeof buf, "%s: joint %d within %.3f rad of its limit (margin %.3f wanted)", where.c_str(),
                  j + 1, m, o.limit_margin_rad);
    return buf;
  };

  for (const ArmPathPart& part : parts) {
    if (part.path.empty()) continue;
    part_now = part.name;
    for (size_t i = 0; i < part.path.size(); ++i)
      if (!part.path[i].X_WG.all_finite() || !std::isfinite(part.path[i].t_s))
        return fail(part.name + ": pose " + std::to_string(i) + " is not finite");
    if (!q.allFinite()) return fail(part.name + ": the joints at its start are not finite");
    DualQuaternion X_now = DualQuaternion::from_isometry(X_WB * kin.forward(q));
    if (part.joint_move) {
      const JointMoveTarget t = joint_move_target(kin, X_WB, q, X_now, part.path, o.joint_move_min_m,
                                                  o.joint_move_min_deg, o.joint_move_ik);
      // Without an IK solution at the start the robot blends in from where it
      // is (imitation.cc's follow_from_here): tracked below like any part.
      if (t.needed && t.start.success) {
        const Eigen::VectorXd q0 = q;
        const double span = (t.start.q - q0).cwiseAbs().maxCoeff();
        const int n = std::max(1, int(std::ceil(span / o.joint_step_rad)));
        for (int k = 1; k <= n; ++k) {
          q = q0 + (t.start.q - q0) * (double(k) / n);
          std::snprintf(buf, sizeof buf, "%s, joint move %.0f %%", part.name.c_str(), 100.0 * k / n);
          const std::string c = collides(part, buf);
          if (!c.empty()) return collision_now = true, fail(c);
        }
        const std::string m = margin_ok(part.name + ", joint move's end");
        if (!m.empty()) return fail(m);
        X_now = DualQuaternion::from_isometry(X_WB * kin.forward(q));
      }
    }
    // The part as the robot runs it: blended in from where the arm is.
    PoseTrajectory path = part.path;
    if (path.size() >= 2) {
      BlendOptions b;
      b.duration_s = std::min(o.blend_s, 0.9 * (path.back().t_s - path.front().t_s));
      if (b.duration_s > 0) path = blend_from_start(path, X_now, b);
    } else {
      path.insert(path.begin(), TimedPose{path.front().t_s - 1.0, X_now});
    }
    DualQuaternion prev = X_now;
    double t_prev = path.front().t_s;
    int since_check = 0;
    for (size_t i = 0; i < path.size(); ++i) {
      const DualQuaternion& target = path[i].X_WG;
      const double dist = translation_distance(prev, target), ang = rotation_angle_between(prev, target);
      const int n = std::max(1, int(std::ceil(std::max(dist / o.max_step_m, ang / o.max_step_rad))));
      for (int k = 1; k <= n; ++k) {
        const DualQuaternion X = n == 1 ? target : sclerp(prev, target, double(k) / n).normalized();
        const double t = t_prev + (path[i].t_s - t_prev) * double(k) / n;
        const Eigen::Isometry3d X_BT = X_BW * X.isometry();
        // One control interval of the robot's diff IK: the null-space posture
        // pull (k dt (q_posture - q), projected), then DLS to the pose.
        const double dt = std::max(0.0, (path[i].t_s - t_prev) / n);
        Eigen::Matrix<double, 6, 1> e = pose_error(kin.forward(q), X_BT);
        for (int it = 0; it < o.track_iterations; ++it) {
          if (e.head<3>().norm() < 1e-4 && e.tail<3>().norm() < 1e-3 && !(it == 0 && o.q_posture.size() == dof)) break;
          const Eigen::Matrix<double, 6, Eigen::Dynamic> J = kin.jacobian(q);
          const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
          Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
          if (it == 0 && o.q_posture.size() == dof && o.posture_gain_per_s > 0) {
            const Eigen::VectorXd z = std::min(1.0, o.posture_gain_per_s * dt) * (o.q_posture - q);
            dq += z - J.transpose() * A.ldlt().solve(J * z);
          }
          const double step = dq.cwiseAbs().maxCoeff();
          if (step > 0.3) dq *= 0.3 / step;
          // The robot's bounds, except that a joint already beyond one stays
          // where it is (its diff IK only stops motion further out).
          q = (q + dq).cwiseMax(L.lo.cwiseMin(q)).cwiseMin(L.hi.cwiseMax(q));
          e = pose_error(kin.forward(q), X_BT);
        }
        ++r.tracked_poses;
        std::snprintf(buf, sizeof buf, "%s at t = %.2f s (pose %zu of %zu)", part.name.c_str(), t - path.front().t_s,
                      i + 1, path.size());
        if (e.head<3>().norm() > o.track_tolerance_m || e.tail<3>().norm() > o.track_tolerance_rad) {
          int j = 0;
          const double m = limit_margin(L, q, &j);
          char why[400];
          std::snprintf(why, sizeof why, "%s: IK lost the path (%.1f mm / %.1f deg off; joint %d %.3f rad from its limit)",
                        buf, 1e3 * e.head<3>().norm(), e.tail<3>().norm() * 180 / M_PI, j + 1, m);
          return fail(why);
        }
        const std::string m = margin_ok(buf);
        if (!m.empty()) return fail(m);
        if (++since_check >= o.collision_every || (i + 1 == path.size() && k == n)) {
          since_check = 0;
          const std::string c = collides(part, buf);
          if (!c.empty()) return collision_now = true, fail(c);
        }
      }
      prev = target;
      t_prev = path[i].t_s;
    }
  }
  r.feasible = true;
  r.q_end = q;
  return r;
}

size_t feasible_prefix(const UrdfKinematics& kin, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q_from,
                       const ArmPathPart& part, const Eigen::Vector4d& table_plane_W,
                       const Eigen::Matrix3Xd& obstacles_W, const Eigen::Matrix3Xd& target_W,
                       const PathFeasibilityOptions& options, double margin_rad) {
  if (!(margin_rad >= 0)) throw InputError("margin_rad", "must be >= 0 (rad)");
  PathFeasibilityOptions po = options;
  po.limit_margin_rad = std::max(po.limit_margin_rad, margin_rad);
  const auto passes = [&](size_t n) {
    ArmPathPart p = part;
    p.path.assign(part.path.begin(), part.path.begin() + long(n));
    return check_arm_path(kin, X_WB, q_from, {p}, table_plane_W, obstacles_W, target_W, po).feasible;
  };
  const size_t N = part.path.size();
  if (N <= 1) return N;
  if (passes(N)) return N;
  size_t lo = 1, hi = N;  // prefix lo passes (or is the start), prefix hi does not
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (passes(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace gift

namespace gift {

std::string choose_feasible_grasp(std::vector<GraspCandidateOption>& candidates, const std::function<bool()>& more,
                                  const std::function<void(const GraspCandidateOption&)>& set,
                                  const std::function<std::string()>& plan,
                                  const std::function<std::vector<ArmPathPart>()>& parts, const PathCheckSetup* check,
                                  std::vector<std::string>* notes) {
  const auto describe = [&](size_t i) {
    const GraspCandidateOption& c = candidates[i];
    char buf[200];
    if (c.planner_rank >= 0)
      std::snprintf(buf, sizeof buf, "grasp candidate %zu (RIF turned %.0f deg, planner grasp %d of %d, cost %.4f)", i,
                    c.turn_rad * 180 / M_PI, c.planner_rank, c.planner_count, c.cost);
    else
      std::snprintf(buf, sizeof buf, "grasp candidate %zu (from the finger regions)", i);
    return std::string(buf);
  };
  std::string first_error, first_infeasible;
  long first_planned = -1, best = -1;
  double best_margin = -kInf;
  std::string best_note;
  int checked = 0;
  for (size_t i = 0;; ++i) {
    // Further turns only while no candidate is feasible: a turned RIF is a
    // guess (axial_symmetry.h), not worth a better joint margin.
    while (i >= candidates.size() && best < 0 && (check || first_planned < 0) && more()) {
    }
    if (i >= candidates.size()) break;
    set(candidates[i]);
    const size_t n0 = notes->size();
    const std::string err = plan();
    notes->resize(n0);  // the chosen one is planned again at the end, with its notes
    if (!err.empty()) {
      if (first_error.empty()) first_error = err;
      notes->push_back(describe(i) + ": not planned: " + err);
      continue;
    }
    if (first_planned < 0) first_planned = long(i);
    if (!check || !check->kinematics) {
      best = long(i);
      best_note = describe(i) + ": taken (no path check)";
      break;
    }
    if (checked >= check->max_checked) break;
    ++checked;
    const PathFeasibility f = check_arm_path(*check->kinematics, check->X_WB, check->q_start, parts(),
                                             check->table_plane_W, check->obstacles_W, check->target_W, check->options);
    if (!f.feasible) {
      if (first_infeasible.empty()) first_infeasible = f.reason;
      notes->push_back(describe(i) + ": path infeasible: " + f.reason);
      continue;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, ": whole path feasible (%d poses tracked, joint margin %.3f rad, clearance %.1f mm)",
                  f.tracked_poses, f.min_limit_margin_rad, 1e3 * f.min_clearance_m);
    if (f.min_limit_margin_rad > best_margin) best_margin = f.min_limit_margin_rad, best = long(i), best_note = describe(i) + buf;
    if (f.min_limit_margin_rad >= check->preferred_margin_rad) break;
    notes->push_back(describe(i) + buf + ", below the preferred margin: looking further");
  }
  // Candidates planned but none ran clear: fail here, with the first one's
  // reason (executing it anyway put link 6 on the table at 600-700 N in D3:
  // on hardware a collision).
  if (best < 0 && first_planned >= 0)
    return "no grasp candidate's whole path passed the arm check (" + std::to_string(checked) + " of " +
           std::to_string(candidates.size()) + " checked; the first: " + first_infeasible + ")";
  if (best < 0) return first_error.empty() ? std::string("no grasp candidate") : first_error;
  set(candidates[size_t(best)]);
  notes->push_back(best_note);
  const std::string err = plan();
  return err;
}

}  // namespace gift
