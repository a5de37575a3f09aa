// Points on a mesh surface and exact point-to-surface distances: the
// ground-truth clouds of the oracle and the chamfer metric.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct SurfaceSamples {
  Eigen::Matrix3Xd points;   // 3 x n, on the surface
  Eigen::Matrix3Xd normals;  // 3 x n, unit face normals (outward for CCW faces)
};

// n points distributed uniformly by area (face chosen with probability
// proportional to its area, uniform barycentric point inside), from a
// std::mt19937_64(seed): the same call gives the same points. n >= 1.
// Throws InputError if the mesh has no face of positive area.
//
// normals: kFace gives each sample its triangle's normal; kSmooth the
// area-weighted vertex normals (gift::vertex_normals) interpolated with the
// sample's barycentric weights and normalised (Phong): on a tessellated
// curved surface the normal then turns continuously instead of in steps of
// the facets' angle, as the true surface's does (the grasp planner's
// antipodal test compares normals within a friction cone). Same points
// either way.
enum class SampleNormals { kFace, kSmooth };
SurfaceSamples sample_surface(const TriangleMesh& mesh, int n, std::uint64_t seed = 1,
                              SampleNormals normals = SampleNormals::kFace);

// The number of samples for about one per spacing_m^2 of area (>= 1).
int samples_for_spacing(const TriangleMesh& mesh, double spacing_m);

// Exact unsigned distance from points to the surface of a mesh (the
// nearest point of any triangle, not just of vertices). A kd-tree over the
// face centroids gives a first candidate; every face whose centroid lies
// within (best distance + largest circumradius) is then checked exactly.
class SurfaceDistance {
 public:
  // Throws InputError if the mesh has no faces.
  explicit SurfaceDistance(const TriangleMesh& mesh);
  ~SurfaceDistance();
  SurfaceDistance(SurfaceDistance&&) noexcept;
  SurfaceDistance& operator=(SurfaceDistance&&) noexcept;

  double distance(const Eigen::Vector3d& p) const;
  Eigen::VectorXd distances(const Eigen::Matrix3Xd& points) const;  // n

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Symmetric surface distance between two meshes: samples_per_mesh points
// on each, each one's distance to the other surface, both directions pooled
// (2 samples_per_mesh values, metres).
Eigen::VectorXd symmetric_surface_distances(const TriangleMesh& a, const TriangleMesh& b,
                                            int samples_per_mesh = 5000, std::uint64_t seed = 1);

}  // namespace gift
