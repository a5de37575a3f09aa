#include "gift/objects/revolution_mesher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/object_random.h"

namespace gift {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRingSpacing = 0.87;  // ring spacing / edge length: ~equilateral strips

struct Pt {
  double r, z;
  bool sharp;
};

void check_profile(const RevolutionProfile& p, const std::vector<ProfilePart>& parts) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("mesh_revolution: " + what);
  };
  if (p.knots.size() < 3) fail("a profile needs at least 3 knots");
  if (p.edge_part.size() + 1 != p.knots.size()) fail("edge_part needs knots.size() - 1 entries");
  if (p.knots.front().r != 0.0 || p.knots.back().r != 0.0) fail("the profile must start and end on the axis");
  for (const ProfileKnot& k : p.knots)
    if (!(k.r >= 0.0) || !std::isfinite(k.z)) fail("knot radius must be >= 0 and z finite");
  if (p.edge_part.front() != 0 || p.edge_part.back() != int(parts.size()) - 1)
    fail("the first edge must be part 0 and the last the category's last part");
  for (std::size_t i = 1; i < p.edge_part.size(); ++i)
    if (p.edge_part[i] != p.edge_part[i - 1] && p.edge_part[i] != p.edge_part[i - 1] + 1)
      fail("edge parts must be non-decreasing without gaps");
}

}  // namespace

DenseProfile densify_profile(const RevolutionProfile& profile,
                             const std::vector<ProfilePart>& parts) {
  check_profile(profile, parts);
  std::vector<Pt> pts;
  for (std::size_t i = 0; i < profile.knots.size(); ++i) {
    const ProfileKnot& k = profile.knots[i];
    pts.push_back({k.r, k.z, k.sharp || i == 0 || i + 1 == profile.knots.size()});
  }

  // Chaikin corner cutting: every edge keeps its 1/4 .. 3/4 middle; sharp
  // knots stay where they are.
  for (int it = 0; it < profile.smoothing_iterations; ++it) {
    std::vector<Pt> np{pts.front()};
    const auto push = [&](const Pt& q) {
      if (q.r == np.back().r && q.z == np.back().z) return;
      np.push_back(q);
    };
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Pt& a = pts[i];
      const Pt& b = pts[i + 1];
      const Pt q = a.sharp ? a : Pt{0.75 * a.r + 0.25 * b.r, 0.75 * a.z + 0.25 * b.z, false};
      const Pt r = b.sharp ? b : Pt{0.25 * a.r + 0.75 * b.r, 0.25 * a.z + 0.75 * b.z, false};
      push(q);
      push(r);
    }
    pts = std::move(np);
  }

  DenseProfile d;
  const std::size_t n = pts.size();
  d.r.resize(n);
  d.z.resize(n);
  d.s.resize(n);
  d.arc.assign(n, 0.0);
  d.sharp.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.r[i] = pts[i].r;
    d.z[i] = pts[i].z;
    d.sharp[i] = pts[i].sharp;
    if (i > 0) d.arc[i] = d.arc[i - 1] + std::hypot(pts[i].r - pts[i - 1].r, pts[i].z - pts[i - 1].z);
  }
  // s: each part's fixed s-interval, proportional to arc length inside it.
  // A part ends where the smoothed profile passes closest to the knot
  // between two parts. (Tagging the smoothed edges with their parts put
  // the cut across a knot in the NEXT part, which moved the boundary back
  // by 1/4 of the preceding edge per pass: the wine
  // bottle's body, knots at z 4 and 185 mm, ended at z 100 mm after 4
  // passes, so "the middle of the body" was at z 50 mm).
  std::vector<double> bound{0.0};  // arc length at the start of each part run
  for (std::size_t k = 1; k < profile.edge_part.size(); ++k) {
    if (profile.edge_part[k] == profile.edge_part[k - 1]) continue;
    const ProfileKnot& K = profile.knots[k];
    double best = std::numeric_limits<double>::infinity(), at = bound.back();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (d.arc[i + 1] < bound.back()) continue;  // boundaries in profile order
      const double dr = d.r[i + 1] - d.r[i], dz = d.z[i + 1] - d.z[i], l2 = dr * dr + dz * dz;
      const double t = l2 > 0 ? std::clamp(((K.r - d.r[i]) * dr + (K.z - d.z[i]) * dz) / l2, 0.0, 1.0) : 0.0;
      const double dist = std::hypot(d.r[i] + t * dr - K.r, d.z[i] + t * dz - K.z);
      if (dist < best) best = dist, at = d.arc[i] + t * (d.arc[i + 1] - d.arc[i]);
    }
    bound.push_back(std::max(at, bound.back()));
  }
  bound.push_back(d.arc.back());
  // Part runs in order: run j is part edge_part.front() + j (check_profile:
  // non-decreasing without gaps).
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = 0;
    while (j + 2 < bound.size() && d.arc[i] > bound[j + 1]) ++j;
    const ProfilePart& p = parts[std::size_t(profile.edge_part.front()) + j];
    const double a0 = bound[j], a1 = bound[j + 1];
    d.s[i] = p.s_begin + (p.s_end - p.s_begin) * (a1 > a0 ? std::clamp((d.arc[i] - a0) / (a1 - a0), 0.0, 1.0) : 0.0);
  }
  d.s.front() = 0.0;
  d.s.back() = 1.0;
  return d;
}

RevolutionMesh mesh_revolution(const RevolutionProfile& profile,
                               const std::vector<ProfilePart>& parts,
                               const ProfileFlutes& flutes, const RevolutionMeshOptions& options) {
  if (options.target_vertices < 100)
    throw std::invalid_argument("mesh_revolution: target_vertices must be >= 100");
  const DenseProfile d = densify_profile(profile, parts);
  const std::size_t n = d.r.size();

  // Edge length h from the area (frustum sums): nV ~ A / (h * 0.87 h).
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) area += kPi * (d.r[i] + d.r[i + 1]) * (d.arc[i + 1] - d.arc[i]);
  const double h = std::sqrt(area / (kRingSpacing * options.target_vertices));

  // Ring arc positions: every sharp point, evenly spaced in between.
  std::vector<double> mandatory;
  for (std::size_t i = 0; i < n; ++i)
    if (d.sharp[i]) mandatory.push_back(d.arc[i]);
  std::vector<double> ring_arc{0.0};
  for (std::size_t m = 0; m + 1 < mandatory.size(); ++m) {
    const double a = mandatory[m], b = mandatory[m + 1];
    if (b - a < 1e-12) continue;
    const int k = std::max(1, int(std::lround((b - a) / (kRingSpacing * h))));
    for (int j = 1; j <= k; ++j) ring_arc.push_back(a + (b - a) * j / k);
  }

  const auto interp = [&](double arc, double& r, double& z, double& s) {
    std::size_t hi = std::size_t(std::lower_bound(d.arc.begin(), d.arc.end(), arc) - d.arc.begin());
    hi = std::min(std::max<std::size_t>(hi, 1), n - 1);
    const std::size_t lo = hi - 1;
    const double len = d.arc[hi] - d.arc[lo];
    const double t = len > 0 ? std::clamp((arc - d.arc[lo]) / len, 0.0, 1.0) : 0.0;
    r = d.r[lo] + t * (d.r[hi] - d.r[lo]);
    z = d.z[lo] + t * (d.z[hi] - d.z[lo]);
    s = d.s[lo] + t * (d.s[hi] - d.s[lo]);
  };

  ObjectRandom rng(options.seed, 0x5e11);
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector2d> C;
  std::vector<int> ring_start, ring_size;
  std::vector<double> ring_offset;
  for (std::size_t k = 0; k < ring_arc.size(); ++k) {
    double r, z, s;
    interp(ring_arc[k], r, z, s);
    const bool pole = (k == 0 || k + 1 == ring_arc.size());
    if (pole) {
      r = 0.0;
      s = (k == 0) ? 0.0 : 1.0;
    } else if (r < 1e-6) {
      throw std::invalid_argument("mesh_revolution: the profile touches the axis inside");
    }
    const int count = pole ? 1 : std::max(6, int(std::lround(2 * kPi * r / h)));
    const double offset = pole ? 0.0 : rng.uniform(0.0, 2 * kPi / count);
    double w = 0.0;
    if (flutes.count > 0 && flutes.part >= 0) {
      const ProfilePart& p = parts.at(std::size_t(flutes.part));
      if (s > p.s_begin && s < p.s_end) w = std::pow(std::sin(kPi * (s - p.s_begin) / (p.s_end - p.s_begin)), 2);
    }
    ring_start.push_back(int(V.size()));
    ring_size.push_back(count);
    ring_offset.push_back(offset);
    for (int j = 0; j < count; ++j) {
      const double phi = offset + 2 * kPi * j / count;
      const double rho = r * (1.0 + flutes.depth * w * std::cos(flutes.count * (phi - flutes.phase)));
      V.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
      C.emplace_back(s, std::fmod(phi, 2 * kPi));
    }
  }

  // Zip ring a (earlier along the profile) to ring b by angle: advancing on
  // a gives (a_i, a_i+1, b_k), on b gives (a_i, b_k+1, b_k); counter-clockwise
  // seen from outside for a profile running bottom -> top on the outside.
  std::vector<Eigen::Vector3i> F;
  for (std::size_t k = 0; k + 1 < ring_start.size(); ++k) {
    const int sa = ring_start[k], na = ring_size[k];
    const int sb = ring_start[k + 1], nb = ring_size[k + 1];
    if (na == 1) {
      for (int j = 0; j < nb; ++j) F.emplace_back(sa, sb + (j + 1) % nb, sb + j);
      continue;
    }
    if (nb == 1) {
      for (int i = 0; i < na; ++i) F.emplace_back(sa + i, sa + (i + 1) % na, sb);
      continue;
    }
    const double a0 = ring_offset[k];
    const double step_a = 2 * kPi / na, step_b = 2 * kPi / nb;
    // b index closest in angle to a_0, its angle unwrapped near a0.
    int j0 = 0;
    double best = 1e9, b0 = 0.0;
    for (int j = 0; j < nb; ++j) {
      double dphi = std::remainder(ring_offset[k + 1] + j * step_b - a0, 2 * kPi);
      if (std::abs(dphi) < best) {
        best = std::abs(dphi);
        j0 = j;
        b0 = a0 + dphi;
      }
    }
    int i = 0, m = 0;
    while (i < na || m < nb) {
      const bool advance_a = (m == nb) || (i < na && a0 + (i + 1) * step_a <= b0 + (m + 1) * step_b);
      const int ai = sa + i % na, bm = sb + (j0 + m) % nb;
      if (advance_a) {
        F.emplace_back(ai, sa + (i + 1) % na, bm);
        ++i;
      } else {
        F.emplace_back(ai, sb + (j0 + m + 1) % nb, bm);
        ++m;
      }
    }
  }

  RevolutionMesh out;
  out.mesh.V.resize(Eigen::Index(V.size()), 3);
  out.canon.resize(Eigen::Index(V.size()), 2);
  for (std::size_t i = 0; i < V.size(); ++i) {
    out.mesh.V.row(Eigen::Index(i)) = V[i].transpose();
    out.canon.row(Eigen::Index(i)) = C[i].transpose();
  }
  out.mesh.F.resize(Eigen::Index(F.size()), 3);
  for (std::size_t f = 0; f < F.size(); ++f) out.mesh.F.row(Eigen::Index(f)) = F[f].transpose();
  if (!(signed_volume(out.mesh) > 0.0))
    throw std::logic_error("mesh_revolution: inward-facing result (profile runs top -> bottom?)");
  return out;
}

}  // namespace gift
