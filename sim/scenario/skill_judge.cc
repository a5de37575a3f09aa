#include "sim/scenario/skill_judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gift/core/error.h"
#include "gift/objects/demo_regions.h"
#include "gift/objects/ground_truth.h"
#include "gift/objects/object_files.h"
#include "sim/scenario/object_rest.h"

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

DualQuaternion body_pose(const mjData* d, int b) {
  const mjtNum* p = d->xpos + 3 * b;
  const mjtNum* q = d->xquat + 4 * b;
  return DualQuaternion::from_position_quaternion(Eigen::Vector3d(p[0], p[1], p[2]),
                                                  Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
}

DualQuaternion site_pose(const mjData* d, int s) {
  const mjtNum* R = d->site_xmat + 9 * s;
  Eigen::Matrix3d Rm;
  Rm << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  return DualQuaternion::from_position_quaternion(
      Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]),
      Eigen::Quaterniond(Rm).normalized());
}

// Distance (m) from p to the outline of the square (centre c, side a, yaw).
double distance_to_square(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double a, double yaw) {
  const Eigen::Vector2d q = Eigen::Rotation2Dd(-yaw) * (p - c);
  const double h = 0.5 * a;
  const double dx = std::abs(q.x()) - h, dy = std::abs(q.y()) - h;
  if (dx <= 0 && dy <= 0) return -std::max(dx, dy);  // inside: to the nearest side
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

// The common part: which geoms are the object, the fingers, the robot, the
// table; contacts by class; touches recorded in O for the region check.
class JudgeBase : public SkillJudge {
 public:
  JudgeBase(const ScenarioSpec& spec, const BuiltScene& scene, const PlacedObject& target,
            gift::GeneratedObject object, Eigen::VectorXd region)
      : spec_(spec), j_(spec.judge), target_(target), object_(std::move(object)), region_(std::move(region)) {
    const mjModel* m = scene.model.get();
    model_ = scene.model;
    nbody_ = m->nbody;
    object_body_.assign(std::size_t(m->nbody), 0);
    finger_body_.assign(std::size_t(m->nbody), 0);
    robot_body_.assign(std::size_t(m->nbody), 0);
    const int fl = mj_name2id(m, mjOBJ_BODY, "pg70_finger_left");
    const int fr = mj_name2id(m, mjOBJ_BODY, "pg70_finger_right");
    const int base = mj_name2id(m, mjOBJ_BODY, "iiwa_link0");
    if (fl < 0 || fr < 0 || base < 0)
      throw gift::InputError("scene of '" + spec.file + "'", "has no robot (iiwa_link0, pg70_finger_left/right)");
    for (int b = 1; b < m->nbody; ++b) {
      for (int a = b; a > 0; a = m->body_parentid[a]) {
        if (a == target.body_id) object_body_[std::size_t(b)] = 1;
        if (a == fl) finger_body_[std::size_t(b)] = 1;
        if (a == fr) finger_body_[std::size_t(b)] = 2;
        if (a == base) robot_body_[std::size_t(b)] = 1;
      }
    }
    table_geom_ = mj_name2id(m, mjOBJ_GEOM, "table_top");
    tcp_site_ = mj_name2id(m, mjOBJ_SITE, "tcp");
    pad_geom_[0] = mj_name2id(m, mjOBJ_GEOM, "pg70_pad_left");
    pad_geom_[1] = mj_name2id(m, mjOBJ_GEOM, "pg70_pad_right");
  }

  using SkillJudge::verdict;
  void attach(MujocoRobot& robot) override {
    robot.set_observer([this](const mjModel* m, mjData* d) { observe(m, d); });
  }
  Verdict verdict(const MujocoRobot&) const override { return verdict(); }

  void observe(const mjModel* m, const mjData* d) override {
    Sample s;
    s.t = d->time;
    s.X_WO = body_pose(d, target_.body_id);
    if (tcp_site_ >= 0) s.X_WG = site_pose(d, tcp_site_);
    bool finger[2] = {false, false};
    bool pad_touch[2] = {false, false}, tool_touch = false;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.dist > 0.0) continue;
      const int g[2] = {con.geom1, con.geom2};
      for (int k = 0; k < 2; ++k) {
        const int mine = g[k], other = g[1 - k];
        const std::size_t bo = std::size_t(m->geom_bodyid[other]);
        if (!object_body_[std::size_t(m->geom_bodyid[mine])] || object_body_[bo]) continue;
        if (finger_body_[bo]) finger[finger_body_[bo] - 1] = true;
        if (other == table_geom_) s.on_table = true;
        if (other == surface_geom_) s.on_surface = true;
        if (robot_body_[bo]) tool_touch = true;
        for (int k = 0; k < 2; ++k)
          if (other == pad_geom_[k]) pad_touch[k] = true;
      }
    }
    // Where the robot touched, as the RIF defines it (demo_regions.h: the pad
    // centres; D4 the closed gripper's finger-tip centre, TCP + 2 cm along the
    // approach). MuJoCo's convex-convex contact points lie at arbitrary
    // corners of the patch, so they are not used. Every 10th step is enough.
    if (sample_count_ % 10 == 0 && touches_O_.size() < 5000) {
      const DualQuaternion X_OW = s.X_WO.conjugate();
      if (touch_by_any_robot_geom_) {
        if (tool_touch) touches_O_.push_back(X_OW.transform_point(s.X_WG.transform_point(Eigen::Vector3d(0, 0, 0.02))));
      } else {
        for (int k = 0; k < 2; ++k)
          if (pad_touch[k] && pad_geom_[k] >= 0) {
            const mjtNum* x = d->geom_xpos + 3 * pad_geom_[k];
            touches_O_.push_back(X_OW.transform_point(Eigen::Vector3d(x[0], x[1], x[2])));
          }
      }
    }
    s.held = finger[0] && finger[1];
    // GIFT_JUDGE_DEBUG=N: every N steps (1 or empty: 250), the TCP, the
    // object's pose and speed, the finger joints and each contact with its
    // normal force (N, from the last step's solution).
    if (const char* dbg = std::getenv("GIFT_JUDGE_DEBUG")) {
      const long period = std::max(1L, std::atol(dbg) > 1 ? std::atol(dbg) : 250L);
      if (sample_count_ % period == 0) {
        const int fj[2] = {mj_name2id(m, mjOBJ_JOINT, "pg70_finger_left"), mj_name2id(m, mjOBJ_JOINT, "pg70_finger_right")};
        const int dof = m->body_dofadr[target_.body_id];
        const double v_lin = dof >= 0 ? Eigen::Vector3d(d->qvel[dof], d->qvel[dof + 1], d->qvel[dof + 2]).norm() : 0.0;
        const double v_ang = dof >= 0 ? Eigen::Vector3d(d->qvel[dof + 3], d->qvel[dof + 4], d->qvel[dof + 5]).norm() : 0.0;
        const Eigen::Quaterniond q = s.X_WO.rotation();
        std::fprintf(stderr, "t %.3f tcp %.4f %.4f %.4f obj %.4f %.4f %.4f q %.4f %.4f %.4f %.4f v %.4f m/s w %.3f rad/s fingers %.4f %.4f\n",
                     d->time, s.X_WG.translation().x(), s.X_WG.translation().y(), s.X_WG.translation().z(),
                     s.X_WO.translation().x(), s.X_WO.translation().y(), s.X_WO.translation().z(), q.w(), q.x(), q.y(),
                     q.z(), v_lin, v_ang, fj[0] >= 0 ? d->qpos[m->jnt_qposadr[fj[0]]] : -1.0,
                     fj[1] >= 0 ? d->qpos[m->jnt_qposadr[fj[1]]] : -1.0);
        for (int c = 0; c < d->ncon; ++c) {
          mjtNum f[6] = {0, 0, 0, 0, 0, 0};
          mj_contactForce(m, d, c, f);
          std::fprintf(stderr, "   %s - %s at %.4f %.4f %.4f dist %.4f normal %.4f %.4f %.4f force %.3f N\n",
                       mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom1), mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom2),
                       d->contact[c].pos[0], d->contact[c].pos[1], d->contact[c].pos[2], d->contact[c].dist,
                       d->contact[c].frame[0], d->contact[c].frame[1], d->contact[c].frame[2], f[0]);
        }
      }
    }
    if (tcp_site_ >= 0) min_tcp_z_ = std::min(min_tcp_z_, s.X_WG.translation().z());
    ++sample_count_;
    record(m, d, s);
    last_ = s;
  }
  // The demo function carried without symmetries, for the plain figure.
  void set_plain_region(Eigen::VectorXd plain) { region_plain_ = std::move(plain); }

 protected:
  struct Sample {
    double t = 0;
    DualQuaternion X_WO, X_WG;
    bool held = false, on_table = false, on_surface = false;
  };
  virtual void record(const mjModel* m, const mjData* d, const Sample& s) = 0;

  // Fraction of recorded touches whose nearest object vertex carries the
  // region function >= region_min; the same touches against the plain
  // carried function (the canonical pads only), reported beside it.
  void region_figures(Verdict& v) const {
    int hits = 0, hits_plain = 0;
    for (const Eigen::Vector3d& p : touches_O_) {
      Eigen::Index best = 0;
      (object_.mesh.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
      if (region_(best) >= j_.region_min) ++hits;
      if (region_plain_(best) >= j_.region_min) ++hits_plain;
    }
    const double frac = touches_O_.empty() ? 0.0 : double(hits) / double(touches_O_.size());
    v.figures["region_hit_fraction_plain"] = touches_O_.empty() ? 0.0 : double(hits_plain) / double(touches_O_.size());
    v.figures["region_symmetric"] = j_.region_up_to_symmetry;
    v.figures["region_touches"] = touches_O_.size();
    v.figures["tcp_min_z_m"] = min_tcp_z_;
    if (!touches_O_.empty()) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& p : touches_O_) mean += p / double(touches_O_.size());
      v.figures["touch_mean_O"] = {mean.x(), mean.y(), mean.z()};
    }
    v.figures["region_hit_fraction"] = frac;
    v.figures["region_ok"] = frac >= 0.5;
  }
  // Success unless a reason was given, then the region check.
  Verdict finish(Verdict v, const std::string& reason) const {
    region_figures(v);
    v.failure_reason = reason;
    if (v.failure_reason.empty() && j_.require_region && !v.figures["region_ok"].get<bool>())
      v.failure_reason = "touch off the ground-truth region (" +
                         fmt("%.0f %% of touches on it)", 100.0 * v.figures["region_hit_fraction"].get<double>());
    v.success = v.failure_reason.empty();
    v.figures["object"] = target_.name;
    v.figures["skill"] = spec_.skill;
    return v;
  }

  ScenarioSpec spec_;
  JudgeParams j_;
  PlacedObject target_;
  gift::GeneratedObject object_;
  Eigen::VectorXd region_;        // nV, the ground-truth region the verdict uses (see make_judge)
  Eigen::VectorXd region_plain_;  // nV, the demo function carried without symmetries
  ModelPtr model_;
  int nbody_ = 0;
  std::vector<char> object_body_, finger_body_, robot_body_;
  int table_geom_ = -1, surface_geom_ = -1, tcp_site_ = -1;
  int pad_geom_[2] = {-1, -1};
  bool touch_by_any_robot_geom_ = false;
  long sample_count_ = 0;
  double min_tcp_z_ = 1e300;
  std::vector<Eigen::Vector3d> touches_O_;
  Sample last_;
};

// ---- D1: wipe coverage of the marked area -----------------------------------
class WipeJudge : public JudgeBase {
 public:
  using JudgeBase::JudgeBase;
  void init() {
    nx_ = std::max(1, int(std::lround(j_.area_size_m.x() / j_.area_cell_m)));
    ny_ = std::max(1, int(std::lround(j_.area_size_m.y() / j_.area_cell_m)));
    covered_.assign(std::size_t(nx_ * ny_), 0);
  }

 protected:
  void record(const mjModel*, const mjData*, const Sample& s) override {
    // The grasp holds from the first carry: both fingers touch the object
    // while it is lifted off the table, so the fingers bear its weight (issue 7's
    // "grasp held", measured as D3 does). Both pads touching the object on
    // the table is not yet a grasp: the open jaws of a 70 mm PG70 graze a
    // 60 mm block whose base is yawed under them (blocks_01 seed 1: both pads
    // at 0.5 N with the jaws at their open stop, 1.3 s before the squeeze),
    // and that touch flickered. From the carry on: the fingers never let go
    // for more than kGap (kSettle after the carry: the pads' contacts flicker
    // while the block settles in the jaws), D1 has no release, so a let-go at
    // any later time is a slip; and the object's position in the TCP frame
    // changes by at most drift_max_m from the settled carry to the end (the
    // press lets the block slide a few mm up the pads by design: d1_wipe.yaml).
    // Off the table = lifted kLift above its rest height at the start (the
    // table contact of a resting block flickers, so !on_table is not enough).
    constexpr double kGap = 0.05, kSettle = 0.5, kLift = 0.002;
    if (!has_rest_z_) rest_z_ = s.X_WO.translation().z(), has_rest_z_ = true;
    const bool lifted = s.X_WO.translation().z() > rest_z_ + kLift && !s.on_table;
    if (s.held && first_held_ < 0 && lifted) first_held_ = s.t;
    if (first_held_ < 0) return;
    if (s.held) {
      last_held_ = s.t;
      const Eigen::Vector3d p_GO = (s.X_WG.conjugate() * s.X_WO).translation();
      if (s.t - first_held_ >= kSettle) {
        if (!has_ref_) ref_GO_ = p_GO, has_ref_ = true;
        drift_ = std::max(drift_, (p_GO - ref_GO_).norm());
      }
    } else if (s.t - last_held_ > kGap && last_held_ >= first_held_ + kSettle) {
      if (lost_at_ < 0) lost_at_ = last_held_;
    }
    if (!(s.on_table && s.held)) return;
    // Footprint: object vertices within 2 mm of the table plane, their xy
    // convex hull marks the cells whose centres it contains.
    const Eigen::Matrix3d R = s.X_WO.rotation().toRotationMatrix();
    const Eigen::Vector3d t = s.X_WO.translation();
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < object_.mesh.num_vertices(); ++i) {
      const Eigen::Vector3d p = R * object_.mesh.V.row(i).transpose() + t;
      if (p.z() <= 0.002) pts.emplace_back(p.head<2>());
    }
    if (pts.size() < 3) return;
    ++contact_samples_;
    last_wipe_ = s.t;
    // Convex hull (monotone chain).
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
      h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, lo = k + 1; i-- > 0;) {
      while (k >= lo && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
      h[k++] = pts[i];
    }
    h.resize(k - 1);
    if (h.size() < 3) return;
    Eigen::Vector2d lo = h[0], hi = h[0];
    for (const auto& p : h) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector2d a0 = j_.area_centre_m - 0.5 * j_.area_size_m;
    const double cx = j_.area_size_m.x() / nx_, cy = j_.area_size_m.y() / ny_;
    const int i0 = std::max(0, int(std::floor((lo.x() - a0.x()) / cx))), i1 = std::min(nx_ - 1, int((hi.x() - a0.x()) / cx));
    const int k0 = std::max(0, int(std::floor((lo.y() - a0.y()) / cy))), k1 = std::min(ny_ - 1, int((hi.y() - a0.y()) / cy));
    for (int i = i0; i <= i1; ++i)
      for (int kk = k0; kk <= k1; ++kk) {
        const Eigen::Vector2d c = a0 + Eigen::Vector2d((i + 0.5) * cx, (kk + 0.5) * cy);
        bool inside = true;
        for (std::size_t e = 0; e < h.size() && inside; ++e) inside = cross(h[e], h[(e + 1) % h.size()], c) >= 0;
        if (inside) covered_[std::size_t(i * ny_ + kk)] = 1;
      }
  }

 public:
  Verdict verdict() const override {
    Verdict v;
    const double coverage = double(std::count(covered_.begin(), covered_.end(), 1)) / double(covered_.size());
    v.figures["coverage"] = coverage;
    v.figures["coverage_min"] = j_.coverage_min;
    // The grid, one string per row from +y_W (top) to -y_W, x_W left to right:
    // '#' swept, '.' missed (where the strokes leave gaps).
    nlohmann::json rows = nlohmann::json::array();
    for (int kk = ny_ - 1; kk >= 0; --kk) {
      std::string row;
      for (int i = 0; i < nx_; ++i) row += covered_[std::size_t(i * ny_ + kk)] ? '#' : '.';
      rows.push_back(row);
    }
    v.figures["coverage_map"] = rows;
    v.figures["contact_samples"] = contact_samples_;
    v.figures["held_from_s"] = first_held_;     // the first carry (both fingers, off the table)
    v.figures["lost_grasp_at_s"] = lost_at_;  // -1: held from the settled grasp to the end
    v.figures["drift_m"] = drift_;            // in the TCP frame, from the settled carry to the end
    v.figures["drift_max_m"] = j_.drift_max_m;
    v.figures["last_wipe_s"] = last_wipe_;
    std::string reason;
    if (first_held_ < 0) reason = "object never grasped (never carried off the table by both fingers)";
    else if (lost_at_ >= 0)
      reason = fmt(lost_at_ < last_wipe_ ? "slip: grasp lost at %.2f s, during the wipe (last contact %.2f s)"
                                         : "slip: grasp lost at %.2f s (last wipe contact %.2f s)",
                   lost_at_, last_wipe_);
    else if (drift_ > j_.drift_max_m)
      reason = fmt("slip: drift in hand %.1f mm (> %.0f mm)", 1e3 * drift_, 1e3 * j_.drift_max_m);
    else if (coverage < j_.coverage_min)
      reason = fmt("wiped %.1f %% of the area (< %.0f %%)", 100 * coverage, 100 * j_.coverage_min);
    return finish(v, reason);
  }

 private:
  int nx_ = 1, ny_ = 1;
  std::vector<char> covered_;
  double first_held_ = -1, last_held_ = -1, lost_at_ = -1, last_wipe_ = -1;
  long contact_samples_ = 0;
  bool has_ref_ = false, has_rest_z_ = false;
  Eigen::Vector3d ref_GO_ = Eigen::Vector3d::Zero();
  double drift_ = 0, rest_z_ = 0;
};

// ---- D2: tip trace against the square outline --------------------------------
class DrawJudge : public JudgeBase {
 public:
  DrawJudge(const ScenarioSpec& spec, const BuiltScene& scene, const PlacedObject& target,
            gift::GeneratedObject object, Eigen::VectorXd region)
      : JudgeBase(spec, scene, target, std::move(object), std::move(region)) {
    surface_geom_ = mj_name2id(scene.model.get(), mjOBJ_GEOM, "drawing_surface");
    if (surface_geom_ < 0) surface_geom_ = table_geom_;
    tip_O_ = Eigen::Vector3d(0, 0, object_.mesh.V.col(2).maxCoeff());
  }

 protected:
  void record(const mjModel* m, const mjData* d, const Sample& s) override {
    const Eigen::Vector3d tip = s.X_WO.transform_point(tip_O_);
    // Over the drawing surface: the tip inside the surface geom's footprint
    // (a box; its frame's x-y half sizes). A marker lying on the table top
    // beside the board has its tip as low as the board's surface (markers_01:
    // 4.1 mm against 5 mm) without touching the board.
    bool over = true;
    if (surface_geom_ >= 0 && m->geom_type[surface_geom_] == mjGEOM_BOX) {
      const mjtNum* x = d->geom_xpos + 3 * surface_geom_;
      const mjtNum* R = d->geom_xmat + 9 * surface_geom_;  // row-major, columns = geom axes in W
      const Eigen::Vector3d r(tip.x() - x[0], tip.y() - x[1], tip.z() - x[2]);
      const double lx = R[0] * r.x() + R[3] * r.y() + R[6] * r.z(), ly = R[1] * r.x() + R[4] * r.y() + R[7] * r.z();
      over = std::abs(lx) <= m->geom_size[3 * surface_geom_] && std::abs(ly) <= m->geom_size[3 * surface_geom_ + 1];
    }
    if (over) min_tip_height_ = std::min(min_tip_height_, tip.z() - j_.surface_z_m);
    if (std::getenv("GIFT_JUDGE_DEBUG") && sample_count_ % 100 == 0)
      std::fprintf(stderr, "t %.2f tip %.4f %.4f %.4f surface contact %d\n", s.t, tip.x(), tip.y(), tip.z(), int(s.on_surface));
    // On the surface: the tip within contact_height of it (MuJoCo's contact
    // between the nib and the board flickers at zero distance).
    if (!over || !(tip.z() - j_.surface_z_m <= j_.contact_height_m)) return;
    const Eigen::Vector2d p = tip.head<2>();
    if (!trace_.empty() && (trace_.back() - p).norm() < 0.0005) return;
    trace_.push_back(p);
  }

 public:
  Verdict verdict() const override {
    Verdict v;
    const double side = j_.square_side_m;
    const int n = std::max(4, int(std::lround(4 * side / 0.001)));
    const Eigen::Rotation2Dd R(j_.square_yaw_rad);
    int covered = 0;
    for (int i = 0; i < n; ++i) {
      const double u = 4.0 * i / n;  // perimeter parameter, 1 per side
      const int k = int(u);
      const double f = u - k;
      const Eigen::Vector2d corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      const Eigen::Vector2d q = 0.5 * side * ((1 - f) * corners[k] + f * corners[(k + 1) % 4]);
      const Eigen::Vector2d p = j_.square_centre_m + R * q;
      double best = 1e300;
      for (const auto& t : trace_) best = std::min(best, (t - p).norm());
      if (best <= j_.trace_tolerance_m) ++covered;
    }
    double stray = 0.0;
    for (const auto& t : trace_)
      stray = std::max(stray, distance_to_square(t, j_.square_centre_m, side, j_.square_yaw_rad));
    const double coverage = double(covered) / n;
    v.figures["outline_coverage"] = coverage;
    v.figures["max_stray_m"] = stray;
    v.figures["trace_points"] = trace_.size();
    v.figures["min_tip_height_m"] = min_tip_height_;
    std::string reason;
    if (trace_.empty()) reason = "the tip never touched the surface";
    else if (coverage < j_.trace_coverage_min)
      reason = fmt("traced %.1f %% of the square (< %.0f %%)", 100 * coverage, 100 * j_.trace_coverage_min);
    else if (stray > j_.stray_max_m) reason = fmt("trace strays %.1f mm from the square (> %.1f mm)", 1e3 * stray, 1e3 * j_.stray_max_m);
    return finish(v, reason);
  }

 private:
  Eigen::Vector3d tip_O_;
  std::vector<Eigen::Vector2d> trace_;
  double min_tip_height_ = 1e300;
};

// ---- D3: stirring: held without drift, turns, upright at the end --------------
class StirJudge : public JudgeBase {
 public:
  using JudgeBase::JudgeBase;

 protected:
  void record(const mjModel*, const mjData*, const Sample& s) override {
    if (s.held) {
      if (first_held_ < 0) first_held_ = s.t;
      last_held_ = s.t;
      const Eigen::Vector3d p_GO = (s.X_WG.conjugate() * s.X_WO).translation();
      // Reference once the grasp has settled (0.5 s after the first hold).
      if (s.t - first_held_ >= 0.5) {
        if (!has_ref_) ref_GO_ = p_GO, has_ref_ = true;
        drift_ = std::max(drift_, (p_GO - ref_GO_).norm());
      }
      if (std::getenv("GIFT_JUDGE_DEBUG") && ++debug_count_ % 250 == 0)
        std::fprintf(stderr, "t %.2f D3 p_GO %.4f %.4f %.4f drift so far %.4f\n", s.t, p_GO.x(), p_GO.y(), p_GO.z(), drift_);
      if (gap_start_ >= 0) max_gap_ = std::max(max_gap_, s.t - gap_start_), gap_start_ = -1;
    } else if (first_held_ >= 0 && gap_start_ < 0) {
      gap_start_ = s.t;
    }
    const Eigen::Vector3d a = s.X_WO.transform_vector(Eigen::Vector3d::UnitZ());
    const double tilt = std::acos(std::clamp(a.z(), -1.0, 1.0));
    max_tilt_ = std::max(max_tilt_, tilt);
    if (s.held && tilt >= j_.stir_tilt_min_rad) {
      const double az = std::atan2(a.y(), a.x());
      if (has_az_) {
        double d = az - last_az_;
        while (d > kPi) d -= 2 * kPi;
        while (d < -kPi) d += 2 * kPi;
        winding_ += d;
      }
      last_az_ = az, has_az_ = true;
    } else {
      has_az_ = false;  // untilted: the azimuth is undefined
    }
  }

 public:
  Verdict verdict() const override {
    Verdict v;
    const double turns = std::abs(winding_) / (2 * kPi);
    const Eigen::Vector3d a = last_.X_WO.transform_vector(Eigen::Vector3d::UnitZ());
    const double end_tilt = std::acos(std::clamp(a.z(), -1.0, 1.0));
    // A gap in the hold that lasts to the end is the release, not a slip.
    v.figures["turns"] = turns;
    v.figures["turns_required"] = j_.turns * j_.turns_fraction_min;
    v.figures["drift_m"] = drift_;
    v.figures["max_hold_gap_s"] = max_gap_;
    v.figures["end_tilt_deg"] = end_tilt * 180 / kPi;
    v.figures["max_tilt_deg"] = max_tilt_ * 180 / kPi;
    v.figures["end_on_table"] = last_.on_table;
    v.figures["end_held"] = last_.held;
    std::string reason;
    if (first_held_ < 0) reason = "object never grasped";
    else if (max_gap_ > 0.1) reason = fmt("slip: the grasp let go for %.2f s before the release", max_gap_);
    else if (drift_ > j_.drift_max_m) reason = fmt("slip: drift in hand %.1f mm (> %.0f mm)", 1e3 * drift_, 1e3 * j_.drift_max_m);
    else if (turns < j_.turns * j_.turns_fraction_min)
      reason = fmt("%.2f turns of %.2f", turns, j_.turns);
    else if (end_tilt > j_.upright_tilt_max_rad) reason = fmt("not upright at the end: tilt %.1f deg", end_tilt * 180 / kPi);
    else if (!last_.on_table || last_.held) reason = "not standing on the table at the end";
    return finish(v, reason);
  }

 private:
  double first_held_ = -1, last_held_ = -1, gap_start_ = -1, max_gap_ = 0;
  long debug_count_ = 0;
  bool has_ref_ = false, has_az_ = false;
  Eigen::Vector3d ref_GO_ = Eigen::Vector3d::Zero();
  double drift_ = 0, winding_ = 0, last_az_ = 0, max_tilt_ = 0;
};

// ---- D4: button joint past the switching point --------------------------------
class ButtonJudge : public JudgeBase {
 public:
  ButtonJudge(const ScenarioSpec& spec, const BuiltScene& scene, const PlacedObject& target,
              gift::GeneratedObject object, Eigen::VectorXd region)
      : JudgeBase(spec, scene, target, std::move(object), std::move(region)) {
    touch_by_any_robot_geom_ = true;
    if (target.button_joint_id < 0)
      throw gift::InputError("object '" + target.name + "'", "has no button joint in the scene");
    qadr_ = scene.model->jnt_qposadr[target.button_joint_id];
  }

 protected:
  void record(const mjModel*, const mjData* d, const Sample&) override {
    min_q_ = std::min(min_q_, double(d->qpos[qadr_]));
  }

 public:
  Verdict verdict() const override {
    Verdict v;
    v.figures["button_min_m"] = min_q_;
    v.figures["switch_point_m"] = -j_.switch_travel_m;
    std::string reason;
    if (!(min_q_ <= -j_.switch_travel_m))
      reason = fmt("button travelled %.1f mm (< %.1f mm switching point)", std::max(0.0, -1e3 * min_q_),
                   1e3 * j_.switch_travel_m);
    return finish(v, reason);
  }

 private:
  int qadr_ = 0;
  double min_q_ = 1e300;
};

}  // namespace

std::unique_ptr<SkillJudge> make_judge(const ScenarioSpec& spec, const BuiltScene& scene,
                                       const std::string& object_name, const std::string& objects_dir) {
  const PlacedObject* target = nullptr;
  for (const PlacedObject& o : scene.objects)
    if (o.name == object_name) target = &o;
  if (!target) throw gift::InputError("object '" + object_name + "'", "is not in the scene");
  gift::GeneratedObject object = gift::read_generated_object(objects_dir, target->category, object_name);
  const gift::GeneratedObject demo = gift::read_generated_object(objects_dir, target->category, spec.demo_object);
  // Ground truth: the demo's primary RIF carried to this object, up to the
  // category's symmetries unless judge.region_symmetric is false.
  const gift::DemoFunction* rif = nullptr;
  const std::vector<gift::DemoFunction> demo_f = gift::demo_functions(demo);
  for (const gift::DemoFunction& f : demo_f)
    if (f.kind == gift::FunctionKind::kRif && f.primary) rif = &f;
  if (!rif) throw gift::InputError("object '" + object_name + "'", "has no primary RIF (not a skill object)");
  Eigen::VectorXd plain = gift::carry_function(demo, object, rif->values);
  Eigen::VectorXd region = spec.judge.region_up_to_symmetry
                               ? gift::carry_function_up_to_symmetry(demo, object, rif->values)
                               : plain;
  std::unique_ptr<JudgeBase> j;
  if (spec.skill == "D1") {
    auto w = std::make_unique<WipeJudge>(spec, scene, *target, std::move(object), std::move(region));
    w->init();
    j = std::move(w);
  } else if (spec.skill == "D2") {
    j = std::make_unique<DrawJudge>(spec, scene, *target, std::move(object), std::move(region));
  } else if (spec.skill == "D3") {
    j = std::make_unique<StirJudge>(spec, scene, *target, std::move(object), std::move(region));
  } else if (spec.skill == "D4") {
    j = std::make_unique<ButtonJudge>(spec, scene, *target, std::move(object), std::move(region));
  } else {
    throw gift::InputError(spec.file + " 'skill'", "unknown skill '" + spec.skill + "'");
  }
  j->set_plain_region(std::move(plain));
  return j;
}

}  // namespace sim
