#include "gift/grasp/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "gift/core/error.h"
#include "gift/grasp/point_index.h"

namespace gift {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt_m(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

void check_options(const GraspPlannerOptions& o, int n) {
  auto positive = [](double v, const char* name, const char* hint) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(std::string("options.") + name, "must be a positive number", hint);
  };
  positive(o.friction_coefficient, "friction_coefficient", "a pad-object friction such as 0.5");
  positive(o.sample_spacing_m, "sample_spacing_m", "a few millimetres, e.g. 0.004");
  positive(o.surface_radius_m, "surface_radius_m", "about half a pad, e.g. 0.015");
  positive(o.zero_moment_sigma_m, "zero_moment_sigma_m", "e.g. 0.01");
  positive(o.gripper.max_opening_m, "gripper.max_opening_m", "the PG70 opens 0.07 m");
  positive(o.cone_rotation_step_rad, "cone_rotation_step_rad", "e.g. 10 deg = 0.1745");
  if (o.num_samples < 2) throw InputError("options.num_samples", "must be at least 2");
  if (o.min_samples < 0) throw InputError("options.min_samples", "must be >= 0");
  if (o.num_rotations < 1) throw InputError("options.num_rotations", "must be at least 1");
  if (o.max_pairs < 1) throw InputError("options.max_pairs", "must be at least 1");
  if (o.max_grasps < 1) throw InputError("options.max_grasps", "must be at least 1");
  for (double v : {o.min_opening_m, o.clearance_m, o.patch_depth_m, o.approach_clearance_m,
                   o.nms_distance_m, o.nms_angle_rad, o.table_clearance_m, o.pad_edge_margin_m})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InputError("options", "lengths and angles must be finite and >= 0",
                       "check min_opening_m, clearance_m, patch_depth_m, approach_clearance_m, nms_*, "
                       "table_clearance_m, pad_edge_margin_m");
  if (o.pregrasp_opening_m > o.gripper.max_opening_m)
    throw InputError("options.pregrasp_opening_m",
                     "exceeds the gripper's maximum opening " + fmt_m(o.gripper.max_opening_m) + " m");
  if (!o.table_plane_W.allFinite()) throw InputError("options.table_plane_W", "contains NaN or Inf");
  if (o.table_plane_W.head<3>().norm() == 0.0 && o.table_plane_W[3] != 0.0)
    throw InputError("options.table_plane_W", "has a zero normal", "give (nx, ny, nz, d) with n != 0, or all zero");
  if (!o.approach_W.allFinite()) throw InputError("options.approach_W", "contains NaN or Inf");
  if (!(o.approach_max_angle_rad >= 0.0))
    throw InputError("options.approach_max_angle_rad", "must be an angle >= 0 (rad)");
  if (o.region_weights.size() != 0) {
    if (o.region_weights.size() != n)
      throw InputError("options.region_weights",
                       "has " + std::to_string(o.region_weights.size()) + " weights for " +
                           std::to_string(n) + " points",
                       "give one weight per point, or none");
    if (!o.region_weights.allFinite())
      throw InputError("options.region_weights", "contains NaN or Inf");
    if (!std::isfinite(o.region_threshold))
      throw InputError("options.region_threshold", "must be finite");
  }
}

// Seeded Fisher-Yates (mt19937_64 is fully specified, so the order is the
// same on every platform).
std::vector<int> seeded_order(std::vector<int> items, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int i = int(items.size()) - 1; i > 0; --i) std::swap(items[i], items[rng() % std::uint64_t(i + 1)]);
  return items;
}

// Poisson-disk thinning in the given order: a point is kept when no kept
// point is closer than `spacing`. The hash grid only accelerates the exact
// distance test, so the result depends on distances and order alone.
std::vector<int> thin(const Eigen::Matrix3Xd& P, const std::vector<int>& order, double spacing,
                      int max_count) {
  struct Key {
    std::int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      return size_t(k.x * 73856093) ^ size_t(k.y * 19349663) ^ size_t(k.z * 83492791);
    }
  };
  std::unordered_map<Key, std::vector<int>, Hash> grid;
  auto key_of = [&](const Eigen::Vector3d& p) {
    return Key{std::int64_t(std::floor(p.x() / spacing)), std::int64_t(std::floor(p.y() / spacing)),
               std::int64_t(std::floor(p.z() / spacing))};
  };
  const double s2 = spacing * spacing;
  std::vector<int> kept;
  for (int i : order) {
    if (int(kept.size()) >= max_count) break;
    const Eigen::Vector3d p = P.col(i);
    const Key k = key_of(p);
    bool free = true;
    for (std::int64_t dx = -1; dx <= 1 && free; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && free; ++dy)
        for (std::int64_t dz = -1; dz <= 1 && free; ++dz) {
          auto it = grid.find(Key{k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((P.col(j) - p).squaredNorm() < s2) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[k].push_back(i);
    kept.push_back(i);
  }
  return kept;
}

// Contact profile of one sample: LoCoMo's zero-moment shift in the sphere.
struct Profile {
  double zms_score = 0.0;   // exp(-|z_t|^2 / (2 sigma^2))
  double planarity = 0.0;   // 1 - 3 lambda_min / trace, in [0, 1]
};

struct Pair {
  int a = 0, b = 0;         // indices into the samples; a is on the +axis side
  double pre_score = 0.0;
};

// A pose candidate before the exact collision check.
struct Pose {
  Eigen::Matrix3d R_WG;
  Eigen::Vector3d p_WG;
  double opening = 0.0, score = 0.0;
  Eigen::Vector3d contact_a, contact_b;
};

// Per-pair coordinates of a point: along the contact axis u (y), and in the
// plane normal to it on the basis (e0, e1).
struct PairCoords {
  double y, a, b;
  int index;
};

// The pads at one pose: where they stop, the patches, the score.
struct PadResult {
  enum Reason { kNone, kMissing, kPlate, kOpening, kCone, kRegion };
  bool ok = false;
  Reason reason = kNone;
  double centre = 0.0, opening = 0.0, score = 0.0;  // centre: G's offset along u from the pair midpoint
  Eigen::Vector3d ca_G = Eigen::Vector3d::Zero(), cb_G = Eigen::Vector3d::Zero();  // patch centroids, unflipped G
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();
  PadResult fail(Reason why) {
    ok = false;
    reason = why;
    return *this;
  }
};

bool in_box(const GripperBox& box, double x, double y, double z) {
  return x >= box.min_G.x() && x <= box.max_G.x() && y >= box.min_G.y() && y <= box.max_G.y() &&
         z >= box.min_G.z() && z <= box.max_G.z();
}

}  // namespace

void check_oriented_cloud(const Eigen::Matrix3Xd& points_W, const Eigen::Matrix3Xd& normals_W,
                          const std::string& name, int min_points) {
  const std::string pts = name.empty() ? "points_W" : name + " points";
  const std::string nrm = name.empty() ? "normals_W" : name + " normals";
  const int n = int(points_W.cols());
  if (n == 0) throw InputError(pts, "is empty", "give an oriented cloud of the object's surface");
  if (n < min_points)
    throw InputError(pts, "has " + std::to_string(n) + " point" + (n == 1 ? "" : "s") +
                              "; the planner needs at least " + std::to_string(min_points),
                     "give a denser cloud of the object's surface");
  if (normals_W.cols() == 0)
    throw InputError(nrm, "missing (the cloud has no normals)",
                     "give one outward normal per point (nx ny nz)");
  if (normals_W.cols() != n)
    throw InputError(nrm, "has " + std::to_string(normals_W.cols()) + " normals for " +
                              std::to_string(n) + " points",
                     "give one outward normal per point");
  for (int i = 0; i < n; ++i) {
    if (!points_W.col(i).allFinite())
      throw InputError(pts, "point " + std::to_string(i) + " is NaN or Inf",
                       "remove invalid points first");
    if (!normals_W.col(i).allFinite())
      throw InputError(nrm, "normal " + std::to_string(i) + " is NaN or Inf",
                       "remove invalid points first");
    if (!(normals_W.col(i).norm() > 1e-12))
      throw InputError(nrm, "normal " + std::to_string(i) + " is zero", "estimate normals first");
  }
}

GraspPlan plan_grasps_report(const Eigen::Matrix3Xd& P, const Eigen::Matrix3Xd& normals_W,
                             const GraspPlannerOptions& o) {
  check_oriented_cloud(P, normals_W, "");
  const int n = int(P.cols());
  check_options(o, n);
  GraspPlan plan;
  GraspPlanStats& st = plan.stats;
  st.points = n;
  st.extent_m = (P.rowwise().maxCoeff() - P.rowwise().minCoeff()).maxCoeff();
  Eigen::Matrix3Xd N = normals_W.colwise().normalized();

  const GripperModel& g = o.gripper;
  const double pregrasp = o.pregrasp_opening_m > 0.0 ? o.pregrasp_opening_m : g.max_opening_m;
  const double q_open = 0.5 * pregrasp;
  const double max_pair = pregrasp - 2.0 * o.clearance_m;
  const double cos_cone = std::cos(std::atan(o.friction_coefficient));
  const double cone = std::atan(o.friction_coefficient);
  const double two_s2 = 2.0 * o.zero_moment_sigma_m * o.zero_moment_sigma_m;

  const bool use_table = o.table_plane_W.head<3>().norm() > 0.0;
  const Eigen::Vector3d table_n = use_table ? Eigen::Vector3d(o.table_plane_W.head<3>().normalized()) : Eigen::Vector3d::UnitZ();
  const double table_d = use_table ? o.table_plane_W[3] / o.table_plane_W.head<3>().norm() : 0.0;
  const bool use_cone = o.approach_W.norm() > 0.0;
  const Eigen::Vector3d approach_ref = use_cone ? Eigen::Vector3d(o.approach_W.normalized()) : Eigen::Vector3d::Zero();
  const double cos_approach = std::cos(std::min(o.approach_max_angle_rad, kPi));
  // z_G is normal to the contact axis u, so the best approach of a pair is
  // asin(|u . ref|) off the reference: pairs beyond the cone are skipped.
  const double max_axis_dot = std::sin(std::min(o.approach_max_angle_rad, 0.5 * kPi)) + 1e-12;

  // 1. Contact samples.
  std::vector<int> eligible;
  eligible.reserve(n);
  for (int i = 0; i < n; ++i)
    if (o.region_weights.size() == 0 || o.region_weights[i] >= o.region_threshold) eligible.push_back(i);
  if (eligible.empty()) {
    plan.message = "no point has a region weight >= " + fmt_m(o.region_threshold);
    return plan;
  }
  const std::vector<int> sample_order = seeded_order(eligible, o.seed);
  std::vector<int> samples = thin(P, sample_order, o.sample_spacing_m, o.num_samples);
  // A small region (a transferred RIF under two pads): a finer spacing, so
  // that both pads' spots get samples to pair.
  for (int k = 1; k <= 2 && int(samples.size()) < std::min(o.min_samples, int(eligible.size())); ++k)
    samples = thin(P, sample_order, o.sample_spacing_m / double(1 << k), o.num_samples);
  const int m = int(samples.size());
  st.samples = m;

  // 2. Contact profiles (sphere of surface_radius_m in the full cloud).
  const PointIndex index(P);
  std::vector<Profile> profile(m);
  std::vector<int> nb;
  for (int s = 0; s < m; ++s) {
    const Eigen::Vector3d p = P.col(samples[s]);
    const Eigen::Vector3d nrm = N.col(samples[s]);
    index.radius(p, o.surface_radius_m, nb, false);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : nb) mean += P.col(j);
    mean /= double(nb.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int j : nb) C += (P.col(j) - mean) * (P.col(j) - mean).transpose();
    const Eigen::Vector3d z = mean - p;
    const Eigen::Vector3d z_t = z - z.dot(nrm) * nrm;  // zero-moment shift in the tangent plane
    profile[s].zms_score = std::exp(-z_t.squaredNorm() / two_s2);
    const double tr = C.trace();
    if (nb.size() >= 3 && tr > 0.0) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C, Eigen::EigenvaluesOnly);
      profile[s].planarity = std::clamp(1.0 - 3.0 * es.eigenvalues()[0] / tr, 0.0, 1.0);
    }
  }

  // 3. Antipodal pairs among the samples (kd-tree radius search).
  Eigen::Matrix3Xd S(3, m);
  for (int s = 0; s < m; ++s) S.col(s) = P.col(samples[s]);
  const PointIndex sample_index(S);
  std::vector<Pair> pairs;
  int pairs_outside_cone = 0;
  for (int a = 0; a < m; ++a) {
    sample_index.radius(S.col(a), max_pair, nb);
    for (int b : nb) {
      if (b <= a) continue;  // each unordered pair once (the test below is symmetric in a, b)
      const Eigen::Vector3d d = S.col(a) - S.col(b);  // from b to a: a is on the +u side
      const double len = d.norm();
      if (len < o.min_opening_m || len > max_pair) continue;
      const Eigen::Vector3d u = d / len;
      const double ca = N.col(samples[a]).dot(u), cb = -N.col(samples[b]).dot(u);
      if (ca < cos_cone || cb < cos_cone) continue;  // outside a friction cone
      if (use_cone && std::abs(u.dot(approach_ref)) > max_axis_dot) {  // no approach in the cone
        ++pairs_outside_cone;
        continue;
      }
      const double margin = 1.0 - std::max(std::acos(std::min(1.0, ca)), std::acos(std::min(1.0, cb))) / cone;
      Pair pr{a, b, 0.0};
      pr.pre_score = profile[a].zms_score * profile[b].zms_score *
                     (0.5 + 0.25 * (profile[a].planarity + profile[b].planarity)) * (0.5 + 0.5 * margin);
      pairs.push_back(pr);
    }
  }
  st.pairs = int(pairs.size());
  if (pairs.empty()) {
    std::ostringstream msg;
    msg << "no antipodal contact pair within the pre-grasp opening (" << fmt_m(max_pair)
        << " m after clearance) and the friction cone (mu = " << o.friction_coefficient << ", "
        << fmt_m(cone * 180.0 / kPi) << " deg) among " << m << " contact samples; the cloud spans "
        << fmt_m(st.extent_m) << " m";
    if (pairs_outside_cone > 0)
      msg << "; " << pairs_outside_cone << " antipodal pairs have no approach within "
          << fmt_m(o.approach_max_angle_rad * 180.0 / kPi) << " deg of the reference approach";
    else if (st.extent_m > max_pair)
      msg << " (wider than the gripper's stroke?)";
    plan.message = msg.str();
    return plan;
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& x, const Pair& y) { return x.pre_score > y.pre_score; });
  // Pair-level suppression: a pair whose midpoint is within a sample spacing
  // of a better pair's, with a nearly parallel axis, adds nothing new.
  {
    std::vector<Pair> kept;
    std::vector<Eigen::Vector3d> kept_mid, kept_axis;
    const double cos_axis = std::cos(0.15);
    for (const Pair& pr : pairs) {
      if (int(kept.size()) >= o.max_pairs) break;
      const Eigen::Vector3d mid = 0.5 * (S.col(pr.a) + S.col(pr.b));
      const Eigen::Vector3d axis = (S.col(pr.a) - S.col(pr.b)).normalized();
      bool dup = false;
      for (size_t k = 0; k < kept.size() && !dup; ++k)
        dup = (kept_mid[k] - mid).squaredNorm() < o.sample_spacing_m * o.sample_spacing_m &&
              std::abs(kept_axis[k].dot(axis)) > cos_axis;
      if (dup) continue;
      kept.push_back(pr);
      kept_mid.push_back(mid);
      kept_axis.push_back(axis);
    }
    pairs.swap(kept);
  }

  // Collision cloud: the full cloud thinned (in index order) for a quick
  // rejection; the ranked survivors are checked against every point.
  const double coll_spacing = 0.5 * (g.pad_thickness_m + g.finger_thickness_m);
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  const std::vector<int> coll_ids = thin(P, all, coll_spacing, n);
  Eigen::Matrix3Xd Pc(3, coll_ids.size());
  for (size_t i = 0; i < coll_ids.size(); ++i) Pc.col(int(i)) = P.col(coll_ids[i]);
  const PointIndex coll_index(Pc);

  const std::vector<GripperBox> boxes = gripper_boxes(g, pregrasp, o.approach_clearance_m);
  const double r_bound = gripper_bounding_radius(g, pregrasp, o.approach_clearance_m);
  const double z_face = -g.tcp_offset_m + g.palm_size_m.z();  // palm face in G
  const double hw = 0.5 * g.pad_width_m, hl = 0.5 * g.pad_length_m;
  // With a table, G may slide in the pad plane (at most this far) to clear it.
  const double max_shift = use_table ? std::hypot(std::max(0.0, hw - o.pad_edge_margin_m),
                                                  std::max(0.0, hl - o.pad_edge_margin_m)) : 0.0;
  const double rho_fp = std::sqrt(hw * hw + z_face * z_face) + max_shift;
  const double rho_fp2 = rho_fp * rho_fp;  // footprint corner distance from the axis, squared
  const double r_fp = std::sqrt(4.0 * q_open * q_open + rho_fp2) + 1e-9;
  // The gripper's extent along y_G (for skipping collision points).
  double y_reach = 0.0;
  for (const GripperBox& b : boxes) y_reach = std::max({y_reach, std::abs(b.min_G.y()), std::abs(b.max_G.y())});

  const Eigen::Vector3d centroid = P.rowwise().mean();
  // Principal axes of the cloud: the fallback reference for the rotation
  // origin when the pair's midpoint lies on the centroid's line.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) cov += (P.col(i) - centroid) * (P.col(i) - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(cov);

  struct FootPoint {
    double x, y, z;
    int index;
  };
  std::vector<Pose> poses;
  std::vector<PairCoords> fp_pts, coll_pts;
  std::vector<FootPoint> foot;
  std::vector<double> rotations;
  for (const Pair& pr : pairs) {
    const Eigen::Vector3d pa = S.col(pr.a), pb = S.col(pr.b);
    // The jaw axis u: closing pads turn the object until its surface normals
    // at the contacts face them, so in the pose it settles in u lies along
    // n_a - n_b (outward normals), not along the line between two samples at
    // different heights of a cylinder (a marker turned 6.7 deg in yaw on the
    // table as the jaws closed, and the plan, which assumed it would not,
    // put its tip 13 mm off). Both normals lie in the line's friction cone,
    // so their mean direction does too (checked: else the line is kept).
    Eigen::Vector3d u = (pa - pb).normalized();
    if (o.jaw_axis_from_normals) {
      const Eigen::Vector3d n_ab = N.col(samples[pr.a]) - N.col(samples[pr.b]);
      if (n_ab.norm() > 1e-9 && n_ab.normalized().dot(u) >= cos_cone) u = n_ab.normalized();
    }
    const Eigen::Vector3d mid = 0.5 * (pa + pb);
    // Rotation origin e0: the approach nearest to the reference approach if
    // one is given, else towards the cloud centroid; normal to u.
    Eigen::Vector3d e0 = use_cone ? approach_ref : Eigen::Vector3d(centroid - mid);
    e0 -= e0.dot(u) * u;
    if (use_cone && e0.norm() < 1e-9) e0 = centroid - mid - (centroid - mid).dot(u) * u;
    if (e0.norm() < 1e-6 * std::max(st.extent_m, 1e-9)) {
      for (int k = 2; k >= 0; --k) {
        e0 = pca.eigenvectors().col(k) - pca.eigenvectors().col(k).dot(u) * u;
        if (e0.norm() > 1e-3) break;
      }
      if (e0.norm() <= 1e-3) e0 = u.unitOrthogonal();
    }
    e0.normalize();
    const Eigen::Vector3d e1 = u.cross(e0);

    // Points that can fall in a pad's or plate's footprint at some rotation.
    index.radius(mid, r_fp, nb, false);
    fp_pts.clear();
    for (int j : nb) {
      const Eigen::Vector3d d = P.col(j) - mid;
      const PairCoords q{d.dot(u), d.dot(e0), d.dot(e1), j};
      if (q.a * q.a + q.b * q.b <= rho_fp2 && std::abs(q.y) < 2.0 * q_open) fp_pts.push_back(q);
    }
    // Points that can be inside the gripper at some rotation.
    coll_index.radius(mid, r_bound + q_open + max_shift, nb, false);
    coll_pts.clear();
    for (int j : nb) {
      const Eigen::Vector3d d = Pc.col(j) - mid;
      const PairCoords q{d.dot(u), d.dot(e0), d.dot(e1), j};
      if (std::abs(q.y) <= y_reach + q_open) coll_pts.push_back(q);
    }
    int last_hit = 0;  // the last colliding point is tried first (collisions cluster)

    // Rotations about u: with an approach cone, evenly over the arc inside
    // it (z_G(phi) = cos(phi) e0 + sin(phi) e1 makes angle acos(cos(phi) |ref_perp|)
    // with the reference, so |phi| <= acos(cos(theta) / |ref_perp|)); else
    // num_rotations around the full circle from e0.
    rotations.clear();
    const double ref_perp = use_cone ? (approach_ref - approach_ref.dot(u) * u).norm() : 1.0;
    const double phi_max = use_cone ? std::acos(std::clamp(cos_approach / std::max(ref_perp, 1e-12), -1.0, 1.0)) : kPi;
    if (phi_max >= kPi - 1e-9 || !use_cone) {
      for (int k = 0; k < o.num_rotations; ++k) rotations.push_back(2.0 * kPi * k / o.num_rotations);
    } else {
      int half = int(std::floor(phi_max / o.cone_rotation_step_rad + 1e-9));
      double step = o.cone_rotation_step_rad;
      if (2 * half + 1 > o.num_rotations) half = (o.num_rotations - 1) / 2, step = half > 0 ? phi_max / half : 0.0;
      rotations.push_back(0.0);
      for (int k = 1; k <= half; ++k) rotations.push_back(k * step), rotations.push_back(-k * step);
      st.outside_cone += o.num_rotations - int(rotations.size());
    }

    for (const double th : rotations) {
      const double c = std::cos(th), s = std::sin(th);
      // G axes for the unflipped pose: y = u, z = c e0 + s e1, x = y x z = c e1 - s e0.
      if (use_cone && (c * e0 + s * e1).dot(approach_ref) < cos_approach - 1e-9) {
        ++st.outside_cone;
        continue;
      }
      const Eigen::Vector3d zG = c * e0 + s * e1, xG = c * e1 - s * e0;
      Eigen::Matrix3d R;
      R.col(0) = xG;
      R.col(1) = u;
      R.col(2) = zG;

      // The pads with G shifted by (sx, 0, sz) in the unflipped G axes (the
      // contact slides the other way on the pads): footprint, stops (re-centred
      // twice: the jaws stop at the extreme points of the footprint, G goes
      // midway between them), patches, friction, region, score.
      const auto eval_pads = [&](double sx, double sz) {
        PadResult r;
        foot.clear();
        for (const PairCoords& q : fp_pts) {
          const double x = -q.a * s + q.b * c - sx, z = q.a * c + q.b * s - sz;
          if (std::abs(x) <= hw && z <= hl && z >= z_face) foot.push_back({x, q.y, z, q.index});
        }
        double centre = 0.0, y_max = 0.0, y_min = 0.0;
        bool ok = false, plate_hit = false;
        for (int iter = 0; iter < 2; ++iter) {
          double pad_max = -1e9, pad_min = 1e9, plate_max = -1e9, plate_min = 1e9;
          for (const FootPoint& f : foot) {
            const double y = f.y - centre;
            if (std::abs(y) >= q_open) continue;
            if (f.z >= -hl) {
              pad_max = std::max(pad_max, y);
              pad_min = std::min(pad_min, y);
            } else {
              plate_max = std::max(plate_max, y);
              plate_min = std::min(plate_min, y);
            }
          }
          ok = pad_max > pad_min;
          if (!ok) break;
          // The plate (behind the pad, pad_thickness further out) must not
          // touch before the pad does.
          plate_hit = plate_max - g.pad_thickness_m > pad_max || plate_min + g.pad_thickness_m < pad_min;
          y_max = pad_max + centre;
          y_min = pad_min + centre;
          centre = 0.5 * (y_max + y_min);
        }
        r.centre = centre;
        r.opening = y_max - y_min;
        if (!ok) return r.fail(PadResult::kMissing);
        if (plate_hit) return r.fail(PadResult::kPlate);
        if (r.opening < o.min_opening_m || r.opening > max_pair) return r.fail(PadResult::kOpening);
        // Contact patches.
        Eigen::Vector3d sum_a = Eigen::Vector3d::Zero(), sum_b = Eigen::Vector3d::Zero();
        Eigen::Vector3d nrm_a = Eigen::Vector3d::Zero(), nrm_b = Eigen::Vector3d::Zero();
        int cnt_a = 0, cnt_b = 0;
        // Pad grid occupancy bits, 3 (x) x 5 (z) cells: odd counts, so the pad
        // centre (where the sampled contacts lie) is inside a cell, not on a border.
        unsigned cells_a = 0, cells_b = 0;
        for (const FootPoint& f : foot) {
          const double y = f.y - centre;
          if (std::abs(y) >= q_open || f.z < -hl) continue;
          const int cx = std::clamp(int((f.x + hw) / g.pad_width_m * 3.0), 0, 2);
          const int cz = std::clamp(int((f.z + hl) / g.pad_length_m * 5.0), 0, 4);
          if (y >= y_max - centre - o.patch_depth_m) {
            sum_a += Eigen::Vector3d(f.x, y, f.z);
            nrm_a += N.col(f.index);
            ++cnt_a;
            cells_a |= 1u << (cz * 3 + cx);
          }
          if (y <= y_min - centre + o.patch_depth_m) {
            sum_b += Eigen::Vector3d(f.x, y, f.z);
            nrm_b += N.col(f.index);
            ++cnt_b;
            cells_b |= 1u << (cz * 3 + cx);
          }
        }
        // Friction: the patch normals (outward, W) against the pad normals ±y_G.
        const double ang_a = std::acos(std::clamp(nrm_a.normalized().dot(u), -1.0, 1.0));
        const double ang_b = std::acos(std::clamp(-nrm_b.normalized().dot(u), -1.0, 1.0));
        if (cnt_a == 0 || cnt_b == 0) return r.fail(PadResult::kMissing);
        if (ang_a > cone || ang_b > cone) return r.fail(PadResult::kCone);
        r.ca_G = sum_a / cnt_a;
        r.cb_G = sum_b / cnt_b;
        r.p_WG = mid + centre * u + sx * xG + sz * zG;
        if (o.region_weights.size() != 0) {
          // Both contacts in the region: the cloud point nearest to each patch
          // centroid must carry a weight >= delta.
          const int na = index.nearest(r.p_WG + R * r.ca_G);
          const int nb_ = index.nearest(r.p_WG + R * r.cb_G);
          if (o.region_weights[na] < o.region_threshold || o.region_weights[nb_] < o.region_threshold)
            return r.fail(PadResult::kRegion);
        }
        // Zero-moment shift of each pad: the patch centroid off the pad centre.
        const double shift2 = Eigen::Vector2d(r.ca_G.x(), r.ca_G.z()).squaredNorm() +
                              Eigen::Vector2d(r.cb_G.x(), r.cb_G.z()).squaredNorm();
        const double coverage = 0.5 * (__builtin_popcount(cells_a) + __builtin_popcount(cells_b)) / 15.0;
        r.score = std::exp(-shift2 / (2.0 * two_s2)) * (0.5 + 0.5 * coverage) *
                  (1.0 - 0.5 * std::max(ang_a, ang_b) / cone);
        r.ok = true;
        return r;
      };
      // Lowest box corner above the table (m; > 0 clears it) for a flip at G = p.
      const auto table_height = [&](int flip, const Eigen::Vector3d& p) {
        double lowest = 1e300;
        for (const GripperBox& bx : boxes)
          for (int cn = 0; cn < 8; ++cn) {
            const double x = (cn & 1) ? bx.max_G.x() : bx.min_G.x(), y = (cn & 2) ? bx.max_G.y() : bx.min_G.y(),
                         z = (cn & 4) ? bx.max_G.z() : bx.min_G.z();
            lowest = std::min(lowest, table_n.dot(p + flip * x * xG + flip * y * u + z * zG) + table_d);
          }
        return lowest;
      };

      ++st.poses;
      const PadResult centred = eval_pads(0.0, 0.0);
      if (!centred.ok) {
        st.count_pad_failure(centred.reason);
        continue;
      }
      // Both flips about z_G (the camera housing makes them differ).
      for (int flip : {1, -1}) {
        PadResult pads = centred;
        double sx = 0.0, sz = 0.0;
        if (use_table) {
          const double h = table_height(flip, centred.p_WG);
          if (h < 0.0) {
            // Below the table: slide G away from it within the pad plane (the
            // contact slides towards the pads' far edge, e.g. up the fingers
            // for a top grasp of a thin object lying on the table), just
            // enough to clear it by table_clearance_m, while the pair's contact
            // line (G's old place) stays on the pad, pad_edge_margin_m inside.
            const Eigen::Vector3d t_W = table_n - table_n.dot(u) * u;  // in the x_G z_G plane
            const double rise = t_W.norm();                             // height gained per m of shift
            const double d = rise > 1e-3 ? (o.table_clearance_m - h) / (rise * rise) : 1e300;
            sx = d * t_W.dot(xG);
            sz = d * t_W.dot(zG);
            if (!(std::abs(sx) <= hw - o.pad_edge_margin_m && std::abs(sz) <= hl - o.pad_edge_margin_m)) {
              ++st.below_table;
              continue;
            }
            pads = eval_pads(sx, sz);
            if (!pads.ok) {
              st.count_pad_failure(pads.reason);
              continue;
            }
            if (table_height(flip, pads.p_WG) < 0.0) {
              ++st.below_table;
              continue;
            }
            ++st.lifted;
          }
        }
        const double centre = pads.centre;
        auto collides = [&](const PairCoords& q) {
          const double x = flip * (-q.a * s + q.b * c - sx), z = q.a * c + q.b * s - sz;
          const double y = flip * (q.y - centre);
          for (const GripperBox& bx : boxes)
            if (in_box(bx, x, y, z)) return true;
          return false;
        };
        bool hit = !coll_pts.empty() && last_hit < int(coll_pts.size()) && collides(coll_pts[last_hit]);
        for (int i = 0; i < int(coll_pts.size()) && !hit; ++i)
          if (collides(coll_pts[i])) {
            hit = true;
            last_hit = i;
          }
        if (hit) {
          ++st.collisions;
          continue;
        }
        Pose pose;
        pose.R_WG = R;
        if (flip < 0) {
          pose.R_WG.col(0) = -xG;
          pose.R_WG.col(1) = -u;
        }
        pose.p_WG = pads.p_WG;
        pose.opening = pads.opening;
        pose.score = pads.score;
        const Eigen::Vector3d ca_W = pads.p_WG + R * pads.ca_G, cb_W = pads.p_WG + R * pads.cb_G;
        pose.contact_a = flip > 0 ? ca_W : cb_W;  // a: the +y_G (left) pad
        pose.contact_b = flip > 0 ? cb_W : ca_W;
        poses.push_back(pose);
      }
    }
  }
  // Rank, suppress near-duplicates, check the survivors against every point.
  std::vector<int> order(poses.size());
  std::iota(order.begin(), order.end(), 0);
  // Scores quantised to 1e-9 before ranking, ties in creation order (pair,
  // rotation, flip): neighbouring approaches on a body of revolution score the
  // same up to rounding, and a rigid motion of the cloud must not reorder them.
  std::vector<long long> rank_key(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) rank_key[i] = std::llround(poses[i].score * 1e9);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return rank_key[size_t(x)] > rank_key[size_t(y)]; });
  const double cos_half_nms = std::cos(0.5 * o.nms_angle_rad);
  for (int id : order) {
    if (int(plan.grasps.size()) >= o.max_grasps) break;
    const Pose& ps = poses[id];
    const Eigen::Quaterniond q(ps.R_WG);
    bool dup = false;
    for (const GraspCandidate& kept : plan.grasps) {
      if ((kept.X_WG.translation() - ps.p_WG).norm() > o.nms_distance_m) continue;
      // The same grasp turned by pi about z_G (pads swapped; only the camera
      // housing moves) counts as a duplicate too.
      const Eigen::Quaterniond q_flip = q * Eigen::Quaterniond(0.0, 0.0, 0.0, 1.0);
      if (std::abs(kept.X_WG.rotation().dot(q)) >= cos_half_nms ||
          std::abs(kept.X_WG.rotation().dot(q_flip)) >= cos_half_nms) {
        dup = true;
        break;
      }
    }
    if (dup) continue;
    index.radius(ps.p_WG, r_bound, nb, false);
    bool hit = false;
    for (int j : nb) {
      const Eigen::Vector3d p_G = ps.R_WG.transpose() * (P.col(j) - ps.p_WG);
      for (const GripperBox& bx : boxes)
        if (bx.contains(p_G)) {
          hit = true;
          break;
        }
      if (hit) break;
    }
    if (hit) {
      ++st.collisions;
      continue;
    }
    ++st.accepted;
    GraspCandidate gc;
    gc.X_WG = DualQuaternion::from_position_quaternion(ps.p_WG, q.normalized());
    gc.opening_m = ps.opening;
    gc.score = ps.score;
    gc.contact_a_W = ps.contact_a;
    gc.contact_b_W = ps.contact_b;
    plan.grasps.push_back(gc);
  }
  if (plan.grasps.empty()) {
    std::ostringstream msg;
    msg << "no collision-free grasp: " << st.pairs << " antipodal pairs, " << st.poses << " poses";
    if (use_cone) msg << " within the approach cone (" << st.outside_cone << " outside)";
    if (use_table) msg << ", " << st.below_table << " reaching below the table";
    msg << ", " << st.pad_rejected << " rejected at the pads (" << st.pad_missing << " missing contact, "
        << st.pad_plate << " finger plate touching first, " << st.pad_opening << " opening, " << st.pad_cone
        << " friction cone, " << st.pad_region << " outside the region), " << st.collisions
        << " colliding with the cloud";
    plan.message = msg.str();
  }
  return plan;
}

std::vector<GraspCandidate> plan_grasps(const Eigen::Matrix3Xd& points_W,
                                        const Eigen::Matrix3Xd& normals_W,
                                        const GraspPlannerOptions& options) {
  return plan_grasps_report(points_W, normals_W, options).grasps;
}

}  // namespace gift
