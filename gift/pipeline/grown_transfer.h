// A small region function transferred by the point map, grown until its
// pull-back has enough vertices.
//
// The point map (dst_to_src: each new vertex -> its demo vertex) is not
// onto: a region of a few demo vertices can be hit by no new vertex at all.
// D2's EIF is the marker's nib, 18 vertices of the camera-scanned demo mesh;
// on markers_04 seed 4 (its tip end half seen) no new vertex mapped into it,
// so the transferred EIF was empty and the imitation stopped. Growing the
// demo region by the smallest Euclidean neighbourhood (radius r on the demo
// mesh's vertices) whose pull-back has min_vertices keeps the region where
// the demo's was (its own vertices first, then the ones nearest to it) and
// takes from the new object the vertices the map puts nearest to it.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gift {

struct GrownTransfer {
  Eigen::VectorXd demo_values;  // the demo function dilated by radius_m (one per demo vertex)
  Eigen::VectorXd values;       // demo_values pulled back: values[i] = demo_values[dst_to_src[i]]
  double radius_m = 0.0;        // the neighbourhood used (0: the function as it was)
  int vertices = 0;             // new vertices with values >= delta
  int demo_vertices = 0;        // demo vertices with demo_values >= delta
};

// Dilation of f (demo vertices, 3 x n) by radius_m: the value at vertex k is
// the largest f[j] >= delta of the vertices j within radius_m of it, or f[k]
// when larger (vertices below delta do not spread).
Eigen::VectorXd dilated_region(const Eigen::Matrix3Xd& demo_vertices, const Eigen::VectorXd& f, double delta,
                               double radius_m);

// The pull-back of f dilated by the first of 0, radii_m... (ascending) with
// at least min_vertices new vertices >= delta; the largest radius's when none
// reaches it (vertices says how many). Throws InputError for f not one value
// per demo vertex, a dst_to_src index outside the demo vertices, or radii
// not finite, > 0 and ascending.
GrownTransfer grown_point_map_transfer(const Eigen::Matrix3Xd& demo_vertices, const Eigen::VectorXd& f,
                                       const std::vector<int>& dst_to_src, double delta, int min_vertices,
                                       const std::vector<double>& radii_m);

}  // namespace gift
