// Accuracy of a point map against a ground truth, in geodesic distance.
//
// Geodesic distances are approximated by shortest paths on the edge graph
// (Dijkstra, edge length = Euclidean length). That overestimates the true
// surface distance (paths zig-zag along edges, by a few per cent on regular
// meshes) and never underestimates it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"

namespace gift {

// For each i: the edge-graph distance on `mesh` between vertices predicted[i]
// and truth[i] (metres). Both of equal size, entries vertices of `mesh`.
// Unreachable pairs (disconnected mesh) get +inf.
Eigen::VectorXd edge_geodesic_errors(const TriangleMesh& mesh, const std::vector<int>& predicted,
                                     const std::vector<int>& truth);

struct ErrorSummary {
  double mean = 0, median = 0, max = 0;
  double exact_fraction = 0;  // share of entries with error 0 (exact vertex)
};
ErrorSummary summarise_errors(const Eigen::VectorXd& errors);

}  // namespace gift
