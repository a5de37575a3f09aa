#include "gift/perception/surface_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "gift/core/error.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/perception/point_tree.h"

namespace gift {
namespace {

// Closest point of triangle abc to p (Ericson, Real-Time Collision
// Detection, 5.1.5: Voronoi regions of the vertices, edges, face).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

SurfaceSamples sample_surface(const TriangleMesh& mesh, int n, std::uint64_t seed, SampleNormals normals) {
  if (n < 1) throw InputError("surface sample count", "must be >= 1, got " + std::to_string(n));
  const Eigen::VectorXd area = mesh.num_faces() > 0 ? face_areas(mesh) : Eigen::VectorXd();
  if (area.size() == 0 || !(area.sum() > 0)) {
    throw InputError("mesh '" + mesh.name + "'", "has no face of positive area to sample",
                     "check the mesh with `gift mesh check`");
  }
  const Eigen::MatrixX3d N = face_normals(mesh);                   // nF x 3
  const bool smooth = normals == SampleNormals::kSmooth;
  const Eigen::MatrixX3d VN = smooth ? vertex_normals(mesh) : Eigen::MatrixX3d();  // nV x 3
  std::vector<double> cumulative(size_t(area.size()));
  std::partial_sum(area.data(), area.data() + area.size(), cumulative.begin());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SurfaceSamples out;
  out.points.resize(3, n);
  out.normals.resize(3, n);
  for (int i = 0; i < n; ++i) {
    const double r = unit(rng) * cumulative.back();
    const int f = int(std::min<std::ptrdiff_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(),
        std::ptrdiff_t(area.size()) - 1));
    // Uniform in the triangle: fold the unit square (u + v > 1 -> 1 - u, 1 - v).
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
    out.points.col(i) = a + u * (b - a) + v * (c - a);
    out.normals.col(i) = N.row(f).transpose();
    if (smooth) {
      // (1 - u - v) a + u b + v c, as the point; the face normal where the
      // vertex normals cancel (a degenerate fold).
      const Eigen::Vector3d m = (1.0 - u - v) * VN.row(mesh.F(f, 0)).transpose() +
                                u * VN.row(mesh.F(f, 1)).transpose() + v * VN.row(mesh.F(f, 2)).transpose();
      if (m.norm() > 1e-9) out.normals.col(i) = m.normalized();
    }
  }
  return out;
}

int samples_for_spacing(const TriangleMesh& mesh, double spacing_m) {
  if (!(spacing_m > 0)) throw InputError("sample spacing", "must be positive");
  const double a = total_area(mesh);
  return std::max(1, int(std::lround(a / (spacing_m * spacing_m))));
}

struct SurfaceDistance::Impl {
  TriangleMesh mesh;
  std::unique_ptr<PointTree> centroids;
  double max_circumradius = 0.0;  // largest centroid-to-corner distance (m)
};

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.num_faces() == 0) {
    throw InputError("mesh '" + mesh.name + "'", "has no faces to measure distances to");
  }
  impl_->mesh = mesh;
  Eigen::Matrix3Xd c(3, mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
    const Eigen::Vector3d d = mesh.V.row(mesh.F(f, 2)).transpose();
    c.col(f) = (a + b + d) / 3.0;
    impl_->max_circumradius = std::max(
        {impl_->max_circumradius, (a - c.col(f)).norm(), (b - c.col(f)).norm(), (d - c.col(f)).norm()});
  }
  impl_->centroids = std::make_unique<PointTree>(std::move(c));
}

SurfaceDistance::~SurfaceDistance() = default;
SurfaceDistance::SurfaceDistance(SurfaceDistance&&) noexcept = default;
SurfaceDistance& SurfaceDistance::operator=(SurfaceDistance&&) noexcept = default;

double SurfaceDistance::distance(const Eigen::Vector3d& p) const {
  const TriangleMesh& m = impl_->mesh;
  auto face_distance = [&](int f) {
    return (p - closest_on_triangle(p, m.V.row(m.F(f, 0)).transpose(), m.V.row(m.F(f, 1)).transpose(),
                                    m.V.row(m.F(f, 2)).transpose()))
        .norm();
  };
  std::vector<int> index;
  std::vector<double> d2;
  impl_->centroids->nearest(p, 4, index, d2);
  double best = std::numeric_limits<double>::infinity();
  for (int f : index) best = std::min(best, face_distance(f));
  // Any face closer than `best` has its centroid within best + circumradius.
  impl_->centroids->within(p, best + impl_->max_circumradius, index);
  for (int f : index) best = std::min(best, face_distance(f));
  return best;
}

Eigen::VectorXd SurfaceDistance::distances(const Eigen::Matrix3Xd& points) const {
  Eigen::VectorXd d(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) d[i] = distance(points.col(i));
  return d;
}

Eigen::VectorXd symmetric_surface_distances(const TriangleMesh& a, const TriangleMesh& b,
                                            int samples_per_mesh, std::uint64_t seed) {
  const SurfaceSamples sa = sample_surface(a, samples_per_mesh, seed);
  const SurfaceSamples sb = sample_surface(b, samples_per_mesh, seed + 1);
  Eigen::VectorXd out(2 * samples_per_mesh);
  out.head(samples_per_mesh) = SurfaceDistance(b).distances(sa.points);
  out.tail(samples_per_mesh) = SurfaceDistance(a).distances(sb.points);
  return out;
}

}  // namespace gift
