// Screened Poisson surface reconstruction (pcl::Poisson, Kazhdan & Hoppe
// 2013) from oriented points, as a TriangleMesh. PCL only inside the .cc.
#pragma once

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

struct PoissonOptions {
  int depth = 7;                  // octree depth (cells of bbox / 2^depth at the finest)
  double point_weight = 4.0;      // screening: weight of the interpolation term (0 = plain Poisson)
  double samples_per_node = 2.0;  // minimum points per octree node (higher = smoother)
  double scale = 1.1;             // reconstruction cube / bounding cube of the points
  // Depth down to which the octree is complete (PCL's default 5). Below it
  // the tree refines only near the points. 5 builds 32^3 cells whatever the
  // cloud: ~0.2 s CPU of fixed cost per object (a 700-point cloud: 0.27 s at
  // 5, 0.055 s at 2); 3 keeps the far field coarse, which screened Poisson
  // does not need.
  int min_depth = 3;
};

// points, normals: 3 x n (normals unit, outward). The raw output: may have
// several components or a non-manifold spot; repair it (gift/mesh). Throws
// InputError if there are fewer than 10 points; returns an empty mesh if
// the reconstruction produced no triangle. Thread-safe: calls are
// serialised (PCL's Poisson has static state). Single-threaded: PCL's
// OpenMP solver sums in a varying order, and two runs with 2 threads gave
// different meshes of the same cloud (the sweep determinism bug, issue 8).
// lock_wait_s (if not null): seconds spent waiting for that serialisation.
TriangleMesh poisson_surface(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals,
                             const PoissonOptions& options = {}, double* lock_wait_s = nullptr);



// Convex hull of the points (pcl::ConvexHull, qhull): a closed fallback
// surface when a cloud is too incomplete for Poisson. Throws InputError if
// there are fewer than 4 points.
TriangleMesh convex_hull_surface(const Eigen::Matrix3Xd& points);

}  // namespace gift
