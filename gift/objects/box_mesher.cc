#include "gift/objects/box_mesher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/object_random.h"

namespace gift {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFlat = 1.0 - kBoxEdgeBand;

// Canonical u in [-1, 1] -> pre-rounding coordinate in [-a, a].
double pre_rounding(double u, double a, double r) {
  const double m = std::abs(u);
  const double x = m <= kFlat ? m * (a - r) / kFlat : (a - r) + r * (m - kFlat) / kBoxEdgeBand;
  return std::copysign(x, u);
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

void check_spec(const RoundedBoxSpec& s) {
  for (int k = 0; k < 3; ++k)
    if (!(s.size[k] > 0) || !(s.rounding[k] > 0) || !(s.rounding[k] <= 0.5 * s.size[k]))
      throw std::invalid_argument("mesh_rounded_box: need size > 0 and 0 < rounding <= size / 2");
  if (!(s.top_scale > 0.2 && s.top_scale <= 1.5))
    throw std::invalid_argument("mesh_rounded_box: top_scale out of (0.2, 1.5]");
  if (s.button_radius > 0) {
    const double room = std::min(0.5 * s.size.x() - s.rounding.x(), 0.5 * s.size.y() - s.rounding.y());
    if (s.button_radius + s.button_blend > 0.9 * room)
      throw std::invalid_argument("mesh_rounded_box: the button does not fit on the flat top");
  }
}

// Canonical nodes of one axis: the two edge bands and the flat middle, with
// counts for ~h spacing; interior flat nodes jittered by up to 1/4 spacing.
std::vector<double> axis_nodes(double a, double r, double h, ObjectRandom& rng) {
  const int n_round = std::max(1, int(std::lround(0.25 * kPi * r / h)));
  const int n_flat = std::max(2, int(std::lround(2 * (a - r) / h)));
  std::vector<double> u;
  for (int i = 0; i < n_round; ++i) u.push_back(-1.0 + kBoxEdgeBand * i / n_round);
  for (int i = 0; i <= n_flat; ++i) {
    double t = -kFlat + 2 * kFlat * i / n_flat;
    if (i > 0 && i < n_flat) t += rng.uniform(-0.25, 0.25) * 2 * kFlat / n_flat;
    u.push_back(t);
  }
  for (int i = n_round - 1; i >= 0; --i) u.push_back(1.0 - kBoxEdgeBand * i / n_round);
  return u;
}

}  // namespace

Eigen::Vector3d rounded_box_point(const RoundedBoxSpec& s, const Eigen::Vector3d& uvw) {
  const Eigen::Vector3d half = 0.5 * s.size;
  const Eigen::Vector3d& r = s.rounding;
  Eigen::Vector3d q = uvw;
  const bool top = uvw.z() >= 1.0 - 1e-12;
  const bool inner_top = top && std::max(std::abs(uvw.x()), std::abs(uvw.y())) < kFlat;
  double lift = 0.0;  // m, added to z on the top face

  if (inner_top && s.button_radius > 0) {
    // Warp the top so the canonical disc |(u,v)| <= kButtonTopRadius lands on
    // the physical button of radius R, the wall band on [R, R + blend].
    const double A = (half.x() - r.x()) / kFlat, B = (half.y() - r.y()) / kFlat;
    const double rho = std::hypot(uvw.x(), uvw.y());
    const double psi = std::atan2(uvw.y(), uvw.x());
    const double c = std::cos(psi), sn = std::sin(psi);
    const double R = s.button_radius, Rw = s.button_radius + s.button_blend;
    if (rho <= kButtonWallRadius) {
      const double rp = rho <= kButtonTopRadius
                            ? R * rho / kButtonTopRadius
                            : R + s.button_blend * (rho - kButtonTopRadius) /
                                      (kButtonWallRadius - kButtonTopRadius);
      q.x() = rp * c / A;
      q.y() = rp * sn / B;
    } else {
      const double rho_max = kFlat / std::max(std::abs(c), std::abs(sn));
      const double t = (rho - kButtonWallRadius) / (rho_max - kButtonWallRadius);
      const Eigen::Vector2d p1(Rw * c / A, Rw * sn / B);
      const Eigen::Vector2d pb = Eigen::Vector2d(uvw.x(), uvw.y()) * (rho_max / rho);
      const Eigen::Vector2d p = p1 + t * (pb - p1);
      q.x() = p.x();
      q.y() = p.y();
    }
    if (rho <= kButtonTopRadius)
      lift = s.button_height + s.button_dome * (1 - std::pow(rho / kButtonTopRadius, 2));
    else
      lift = s.button_height *
             (1 - smoothstep((rho - kButtonTopRadius) / (kButtonWallRadius - kButtonTopRadius)));
  }
  if (inner_top && s.top_bulge > 0) {
    const double bu = 1 - std::pow(uvw.x() / kFlat, 2), bv = 1 - std::pow(uvw.y() / kFlat, 2);
    lift += s.top_bulge * bu * bu * bv * bv;
  }

  Eigen::Vector3d x, inner, nd;
  for (int k = 0; k < 3; ++k) {
    x[k] = pre_rounding(q[k], half[k], r[k]);
    inner[k] = std::clamp(x[k], -(half[k] - r[k]), half[k] - r[k]);
    nd[k] = (x[k] - inner[k]) / r[k];
  }
  const double norm = nd.norm();
  Eigen::Vector3d p = inner + r.cwiseProduct(nd / norm);
  const double z_rel = p.z() + half.z();  // height above the bottom face
  double scale = 1.0 + (s.top_scale - 1.0) * z_rel / s.size.z();
  if (s.groove_depth > 0) {
    const double dz = (z_rel - s.groove_height * s.size.z()) / s.groove_sigma;
    scale *= 1.0 - s.groove_depth * std::exp(-0.5 * dz * dz);
  }
  p.x() *= scale;
  p.y() *= scale;
  p.z() = z_rel + lift;
  return p;
}

BoxMesh mesh_rounded_box(const RoundedBoxSpec& spec, const BoxMeshOptions& options) {
  check_spec(spec);
  if (options.target_vertices < 100)
    throw std::invalid_argument("mesh_rounded_box: target_vertices must be >= 100");
  const Eigen::Vector3d& e = spec.size;
  double area = 2 * (e.x() * e.y() + e.y() * e.z() + e.x() * e.z());
  area += 2 * kPi * spec.button_radius * spec.button_height;
  const double h = std::sqrt(area / options.target_vertices);

  ObjectRandom rng(options.seed, 0xb0c5);
  std::vector<double> nodes[3];
  for (int k = 0; k < 3; ++k) nodes[k] = axis_nodes(0.5 * e[k], spec.rounding[k], h, rng);
  const int N[3] = {int(nodes[0].size()) - 1, int(nodes[1].size()) - 1, int(nodes[2].size()) - 1};

  // Vertices: the lattice points on the boundary of [0,N0] x [0,N1] x [0,N2].
  std::vector<int> index(std::size_t((N[0] + 1) * (N[1] + 1) * (N[2] + 1)), -1);
  const auto lat = [&](int i, int j, int k) -> int& {
    return index[std::size_t((k * (N[1] + 1) + j) * (N[0] + 1) + i)];
  };
  std::vector<Eigen::Vector3d> canon;
  for (int k = 0; k <= N[2]; ++k)
    for (int j = 0; j <= N[1]; ++j)
      for (int i = 0; i <= N[0]; ++i) {
        if (i != 0 && i != N[0] && j != 0 && j != N[1] && k != 0 && k != N[2]) continue;
        lat(i, j, k) = int(canon.size());
        canon.emplace_back(nodes[0][std::size_t(i)], nodes[1][std::size_t(j)], nodes[2][std::size_t(k)]);
      }

  std::vector<Eigen::Vector3i> F;
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const int fixed = side == 0 ? 0 : N[axis];
      const double outward = side == 0 ? -1.0 : 1.0;
      for (int p = 0; p < N[b]; ++p)
        for (int q = 0; q < N[c]; ++q) {
          int corner[4];
          const int pp[4] = {p, p + 1, p + 1, p}, qq[4] = {q, q, q + 1, q + 1};
          for (int m = 0; m < 4; ++m) {
            int ijk[3];
            ijk[axis] = fixed;
            ijk[b] = pp[m];
            ijk[c] = qq[m];
            corner[m] = lat(ijk[0], ijk[1], ijk[2]);
          }
          Eigen::Vector3i t1, t2;
          if (rng.coin()) {
            t1 = {corner[0], corner[1], corner[2]};
            t2 = {corner[0], corner[2], corner[3]};
          } else {
            t1 = {corner[0], corner[1], corner[3]};
            t2 = {corner[1], corner[2], corner[3]};
          }
          for (Eigen::Vector3i t : {t1, t2}) {
            const Eigen::Vector3d n = (canon[std::size_t(t[1])] - canon[std::size_t(t[0])])
                                          .cross(canon[std::size_t(t[2])] - canon[std::size_t(t[0])]);
            if (n[axis] * outward < 0) std::swap(t[1], t[2]);
            F.push_back(t);
          }
        }
    }
  }

  BoxMesh out;
  out.mesh.V.resize(Eigen::Index(canon.size()), 3);
  out.canon.resize(Eigen::Index(canon.size()), 3);
  for (std::size_t i = 0; i < canon.size(); ++i) {
    out.canon.row(Eigen::Index(i)) = canon[i].transpose();
    out.mesh.V.row(Eigen::Index(i)) = rounded_box_point(spec, canon[i]).transpose();
  }
  out.mesh.F.resize(Eigen::Index(F.size()), 3);
  for (std::size_t f = 0; f < F.size(); ++f) out.mesh.F.row(Eigen::Index(f)) = F[f].transpose();
  if (!(signed_volume(out.mesh) > 0.0))
    throw std::logic_error("mesh_rounded_box: inward-facing result");
  return out;
}

}  // namespace gift
