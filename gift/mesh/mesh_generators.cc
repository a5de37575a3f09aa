#include "gift/mesh/mesh_generators.h"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "gift/core/error.h"

namespace gift {
namespace {

using Vec3 = Eigen::Vector3d;

TriangleMesh to_mesh(const std::vector<Vec3>& verts, const std::vector<std::array<int, 3>>& faces,
                     std::string name) {
  TriangleMesh m;
  m.V.resize(Eigen::Index(verts.size()), 3);
  for (size_t i = 0; i < verts.size(); ++i) m.V.row(Eigen::Index(i)) = verts[i].transpose();
  m.F.resize(Eigen::Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    m.F.row(Eigen::Index(i)) << faces[i][0], faces[i][1], faces[i][2];
  m.name = std::move(name);
  return m;
}

void require(bool ok, const std::string& what, const std::string& problem) {
  if (!ok) throw InputError(what, problem);
}

// Surface of revolution about z. profile: (r, z) from the top pole (r = 0)
// down to the bottom pole (r = 0); interior points have r > 0. Walking the
// profile top to bottom with rings ordered by increasing angle gives faces
// counter-clockwise seen from outside.
TriangleMesh revolve(const std::vector<std::pair<double, double>>& profile, int slices,
                     std::string name) {
  const int n_rings = int(profile.size()) - 2;
  std::vector<Vec3> verts;
  verts.emplace_back(0.0, 0.0, profile.front().second);  // top pole: index 0
  for (int k = 1; k <= n_rings; ++k) {
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * M_PI * j / slices;
      const double r = profile[size_t(k)].first;
      verts.emplace_back(r * std::cos(phi), r * std::sin(phi), profile[size_t(k)].second);
    }
  }
  const int bottom = int(verts.size());
  verts.emplace_back(0.0, 0.0, profile.back().second);
  auto ring = [&](int k, int j) { return 1 + (k - 1) * slices + (j % slices); };

  std::vector<std::array<int, 3>> faces;
  for (int j = 0; j < slices; ++j) faces.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int k = 1; k < n_rings; ++k) {
    for (int j = 0; j < slices; ++j) {
      const int a0 = ring(k, j), a1 = ring(k, j + 1), b0 = ring(k + 1, j), b1 = ring(k + 1, j + 1);
      faces.push_back({a0, b0, b1});
      faces.push_back({a0, b1, a1});
    }
  }
  for (int j = 0; j < slices; ++j) faces.push_back({ring(n_rings, j), bottom, ring(n_rings, j + 1)});
  return to_mesh(verts, faces, std::move(name));
}

}  // namespace

TriangleMesh make_icosphere(int subdivisions, double radius) {
  require(subdivisions >= 0 && subdivisions <= 9, "icosphere subdivisions",
          "must be in [0, 9], got " + std::to_string(subdivisions));
  require(radius > 0.0 && std::isfinite(radius), "icosphere radius", "must be positive");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> verts = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                             {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                             {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& v : verts) v.normalize();
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // Orient outward (convex and centred: the normal must point away from 0).
  for (auto& f : faces) {
    const Vec3 n = (verts[size_t(f[1])] - verts[size_t(f[0])]).cross(verts[size_t(f[2])] - verts[size_t(f[0])]);
    if (n.dot(verts[size_t(f[0])]) < 0) std::swap(f[1], f[2]);
  }
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;  // edge (lo, hi) -> new vertex
    auto mid = [&](int a, int b) {
      const std::pair<int, int> key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      verts.push_back((verts[size_t(a)] + verts[size_t(b)]).normalized());
      const int id = int(verts.size()) - 1;
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces.swap(next);
  }
  for (Vec3& v : verts) v *= radius;
  return to_mesh(verts, faces, "icosphere(" + std::to_string(subdivisions) + ")");
}

TriangleMesh make_uv_sphere(int stacks, int slices, double radius) {
  require(stacks >= 2, "uv sphere stacks", "must be >= 2");
  require(slices >= 3, "uv sphere slices", "must be >= 3");
  require(radius > 0.0 && std::isfinite(radius), "uv sphere radius", "must be positive");
  std::vector<std::pair<double, double>> profile;
  for (int k = 0; k <= stacks; ++k) {
    const double theta = M_PI * k / stacks;  // polar angle from +z
    profile.emplace_back(k == 0 || k == stacks ? 0.0 : radius * std::sin(theta),
                         radius * std::cos(theta));
  }
  return revolve(profile, slices, "uv_sphere");
}

TriangleMesh make_grid_square(int n, double side) {
  require(n >= 1, "grid square n", "must be >= 1");
  require(side > 0.0 && std::isfinite(side), "grid square side", "must be positive");
  std::vector<Vec3> verts;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) verts.emplace_back(side * i / n, side * j / n, 0.0);
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  std::vector<std::array<int, 3>> faces;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int v00 = id(i, j), v10 = id(i + 1, j), v11 = id(i + 1, j + 1), v01 = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        faces.push_back({v00, v10, v11});
        faces.push_back({v00, v11, v01});
      } else {
        faces.push_back({v00, v10, v01});
        faces.push_back({v10, v11, v01});
      }
    }
  }
  return to_mesh(verts, faces, "grid_square(" + std::to_string(n) + ")");
}

TriangleMesh make_box(double sx, double sy, double sz, int n) {
  require(sx > 0 && sy > 0 && sz > 0 && std::isfinite(sx + sy + sz), "box extents",
          "must be positive");
  require(n >= 1, "box subdivisions", "must be >= 1");
  const Vec3 half(sx / 2, sy / 2, sz / 2);
  // Grid coordinate k in [0, n] along axis a, computed the same way on every
  // face so that shared edges give bit-identical vertices.
  auto coord = [&](int a, int k) { return -half[a] + 2.0 * half[a] * k / n; };
  std::vector<Vec3> verts;
  std::map<std::array<int, 3>, int> index;  // integer grid key -> vertex
  std::vector<std::array<int, 3>> faces;
  // (normal axis d, sign, u axis, v axis) with u x v = sign * e_d.
  const int spec[6][4] = {{0, +1, 1, 2}, {0, -1, 2, 1}, {1, +1, 2, 0},
                          {1, -1, 0, 2}, {2, +1, 0, 1}, {2, -1, 1, 0}};
  for (const auto& s : spec) {
    const int d = s[0], sign = s[1], u = s[2], v = s[3];
    auto vid = [&](int i, int j) {
      std::array<int, 3> key{};
      key[size_t(d)] = sign > 0 ? n : 0;
      key[size_t(u)] = i;
      key[size_t(v)] = j;
      auto it = index.find(key);
      if (it != index.end()) return it->second;
      verts.emplace_back(coord(0, key[0]), coord(1, key[1]), coord(2, key[2]));
      const int id = int(verts.size()) - 1;
      index.emplace(key, id);
      return id;
    };
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int v00 = vid(i, j), v10 = vid(i + 1, j), v11 = vid(i + 1, j + 1), v01 = vid(i, j + 1);
        faces.push_back({v00, v10, v11});
        faces.push_back({v00, v11, v01});
      }
    }
  }
  return to_mesh(verts, faces, "box");
}

TriangleMesh make_cylinder(double radius, double height, int slices, int stacks, int rings) {
  require(radius > 0 && height > 0 && std::isfinite(radius + height), "cylinder size",
          "radius and height must be positive");
  require(slices >= 3 && stacks >= 1 && rings >= 1, "cylinder resolution",
          "need slices >= 3, stacks >= 1, rings >= 1");
  const double top = height / 2, bot = -height / 2;
  std::vector<std::pair<double, double>> profile;
  for (int k = 0; k <= rings; ++k) profile.emplace_back(radius * k / rings, top);  // top cap
  for (int k = 1; k <= stacks; ++k) profile.emplace_back(radius, top - height * k / stacks);
  for (int k = rings - 1; k >= 0; --k) profile.emplace_back(radius * k / rings, bot);  // bottom cap
  return revolve(profile, slices, "cylinder");
}

TriangleMesh make_capsule(double radius, double height, int slices, int stacks, int hemi_stacks) {
  require(radius > 0 && height >= 0 && std::isfinite(radius + height), "capsule size",
          "radius must be positive, height >= 0");
  require(slices >= 3 && stacks >= 1 && hemi_stacks >= 1, "capsule resolution",
          "need slices >= 3, stacks >= 1, hemi_stacks >= 1");
  const double top = height / 2, bot = -height / 2;
  std::vector<std::pair<double, double>> profile;
  for (int k = 0; k <= hemi_stacks; ++k) {  // top hemisphere, pole to equator
    const double th = 0.5 * M_PI * k / hemi_stacks;
    profile.emplace_back(k == 0 ? 0.0 : radius * std::sin(th), top + radius * std::cos(th));
  }
  if (height > 0)
    for (int k = 1; k <= stacks; ++k) profile.emplace_back(radius, top - height * k / stacks);
  for (int k = 1; k <= hemi_stacks; ++k) {  // bottom hemisphere, equator to pole
    const double th = 0.5 * M_PI * (1.0 + double(k) / hemi_stacks);
    profile.emplace_back(k == hemi_stacks ? 0.0 : radius * std::sin(th), bot + radius * std::cos(th));
  }
  return revolve(profile, slices, "capsule");
}

}  // namespace gift
