#include "sim/scenario/object_rest.h"

#include <algorithm>
#include <cmath>

#include "gift/core/error.h"
#include "gift/objects/box_mesher.h"
#include "gift/objects/object_category.h"

namespace sim {

Eigen::Vector3d solid_centroid(const gift::GeneratedObject& o) {
  // Sum of signed tetrahedra (origin, face): volume-weighted centroids.
  const auto& V = o.mesh.V;
  const auto& F = o.mesh.F;
  double vol = 0.0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)).transpose(), b = V.row(F(f, 1)).transpose(),
                          d = V.row(F(f, 2)).transpose();
    const double v = a.dot(b.cross(d)) / 6.0;
    vol += v;
    c += v * (a + b + d) / 4.0;
  }
  return vol != 0.0 ? Eigen::Vector3d(c / vol) : Eigen::Vector3d::Zero();
}

namespace {

// Upper convex hull of the profile points (a = z_O, r = |xy|), a ascending.
std::vector<Eigen::Vector2d> upper_profile_hull(const gift::GeneratedObject& o) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < o.mesh.num_vertices(); ++i) p.emplace_back(o.mesh.V(i, 2), o.mesh.V.row(i).head<2>().norm());
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> h;
  for (const auto& q : p) {
    // keep right turns only (upper hull: clockwise from left to right)
    while (h.size() >= 2) {
      const Eigen::Vector2d u = h[h.size() - 1] - h[h.size() - 2], w = q - h[h.size() - 2];
      if (u.x() * w.y() - u.y() * w.x() >= 0) h.pop_back();
      else break;
    }
    h.push_back(q);
  }
  return h;
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double L2 = d.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(d) / L2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

}  // namespace

std::vector<CapsuleProxy> revolution_capsules(const gift::GeneratedObject& o, double spacing_m, double min_radius_m) {
  if (gift::category_info(o.category).parametrisation != gift::Parametrisation::kRevolution)
    throw gift::InputError("object '" + o.name + "'", "is not a body of revolution (no capsule proxies)");
  if (!(spacing_m > 0)) throw gift::InputError("spacing_m", "must be > 0", "e.g. 0.004");
  std::vector<Eigen::Vector2d> poly = upper_profile_hull(o);
  if (poly.size() < 2) return {};
  const double a0 = poly.front().x(), a1 = poly.back().x();
  poly.insert(poly.begin(), Eigen::Vector2d(a0, 0.0));
  poly.emplace_back(a1, 0.0);
  // Distance from the axis point (c, 0) to the sides (the profile without the end faces).
  const auto side_distance = [&](double c) {
    double d = 1e300;
    for (std::size_t i = 1; i + 2 < poly.size(); ++i)
      d = std::min(d, point_segment_distance(Eigen::Vector2d(c, 0.0), poly[i], poly[i + 1]));
    return d;
  };
  const auto radius_at = [&](double c) { return std::min({side_distance(c), c - a0, a1 - c}); };
  // The end spheres reach the end faces: centred where the side is as far
  // as the face (bisection from the middle).
  const auto end_centre = [&](double face, double inner) {
    double lo = inner, hi = face;  // at lo the side is nearer than the face, at hi farther
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (side_distance(mid) >= std::abs(face - mid) ? hi : lo) = mid;
    }
    return hi;
  };
  const double mid_a = 0.5 * (a0 + a1);
  const double c0 = end_centre(a0, mid_a), c1 = end_centre(a1, mid_a);
  const int n = std::max(2, int(std::ceil((c1 - c0) / spacing_m)) + 1);
  std::vector<double> a(static_cast<std::size_t>(n)), rho(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    a[std::size_t(k)] = c0 + (c1 - c0) * k / (n - 1);
    rho[std::size_t(k)] = radius_at(a[std::size_t(k)]);
  }
  std::vector<CapsuleProxy> out;
  for (int k = 0; k + 1 < n; ++k) {
    const double r = std::min(rho[std::size_t(k)], rho[std::size_t(k + 1)]);
    if (r < min_radius_m) continue;
    CapsuleProxy c;
    c.from_O = Eigen::Vector3d(0, 0, a[std::size_t(k)]);
    c.to_O = Eigen::Vector3d(0, 0, a[std::size_t(k + 1)]);
    c.radius_m = r;
    out.push_back(c);
  }
  // The end spheres themselves (from == to).
  for (const int k : {0, n - 1}) {
    if (rho[std::size_t(k)] < min_radius_m) continue;
    CapsuleProxy c;
    c.from_O = c.to_O = Eigen::Vector3d(0, 0, a[std::size_t(k)]);
    c.radius_m = rho[std::size_t(k)];
    out.push_back(c);
  }
  return out;
}

ObjectRest rest_pose_of(const gift::GeneratedObject& o, RestPose rest) {
  ObjectRest r;
  if (rest == RestPose::kLying) {
    if (gift::category_info(o.category).parametrisation != gift::Parametrisation::kRevolution)
      throw gift::InputError("object '" + o.name + "'", "cannot lie on its side (not a body of revolution)",
                             "use rest: upright");
    const std::vector<Eigen::Vector2d> h = upper_profile_hull(o);
    const double a_c = solid_centroid(o).z();
    double m = 0.0;
    for (std::size_t i = 0; i + 1 < h.size(); ++i)
      if (h[i].x() <= a_c && a_c <= h[i + 1].x() && h[i + 1].x() > h[i].x()) {
        m = (h[i + 1].y() - h[i].y()) / (h[i + 1].x() - h[i].x());
        break;
      }
    // Points (x_O = r(a), z_O = a) lie level when cos(theta) = m sin(theta).
    const double theta = std::atan2(1.0, m);
    r.q_rest = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  }
  const Eigen::Matrix3d R = r.q_rest.toRotationMatrix();
  double zmin = 1e300;
  for (int i = 0; i < o.mesh.num_vertices(); ++i)
    zmin = std::min(zmin, (R.row(2) * o.mesh.V.row(i).transpose())(0));
  r.z_rest_m = -zmin;
  return r;
}

ButtonGeometry button_geometry(const gift::GeneratedObject& o) {
  if (o.category != gift::ObjectCategory::kButtonBoxes || o.canon.cols() != 3)
    throw gift::InputError("object '" + o.name + "'", "is not a button box");
  ButtonGeometry b;
  b.top_z_O = -1e300;
  double face = -1e300;
  for (int i = 0; i < o.mesh.num_vertices(); ++i) {
    const double u = o.canon(i, 0), v = o.canon(i, 1), w = o.canon(i, 2);
    const double rho = std::hypot(u, v);
    const Eigen::Vector3d p = o.mesh.V.row(i).transpose();
    const bool top = w > 1.0 - 1e-9;
    if (top && rho <= gift::kButtonTopRadius) {
      b.top_z_O = std::max(b.top_z_O, p.z());
      b.radius_m = std::max(b.radius_m, p.head<2>().norm());
    }
    if (top && rho < gift::kButtonWallRadius) continue;  // the button and its wall
    if (top && std::max(std::abs(u), std::abs(v)) < 1.0 - gift::kBoxEdgeBand) face = std::max(face, p.z());
    b.hull_vertices_O.push_back(p);
  }
  b.top_face_z_O = face;
  if (!(b.radius_m > 0) || !(face > -1e299))
    throw gift::InputError("object '" + o.name + "'", "has no button on its top face");
  return b;
}

}  // namespace sim
