// ZoomOut refinement (Melzi et al. 2019): alternate a point map from the
// current C with a larger C from that point map, growing k.
//
//   k = k0;  repeat:  p = point_map_dst_to_src(C_k)              (n2 queries)
//                     k += step (capped at k_final)
//                     C_k = Φ2[:, :k]ᵀ M2 Φ1[p, :k]
//   until k = k_final; the returned point map is the one of the final C.
// Every vertex of both meshes takes part in every iteration (no sampling of
// the map). Nearest-neighbour search in the spectral embedding (dimension up
// to k_final, where kd-trees are useless):
//   exact:   blocked brute force, O(n1 n2 k) per iteration;
//   descent (default): the first point map seeds each DST vertex with its
//            nearest among `coarse_samples` farthest-point samples of SRC
//            (brute force), then greedy descent on SRC's vertex graph; later
//            iterations start from the previous map (the vertex's and its
//            neighbours' matches), see nearest_rows_by_descent. Deterministic.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/mesh/triangle_mesh.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

struct ZoomOutOptions {
  int k_final = 200;  // final size (paper: 85 -> 200)
  int step = 5;       // eigenpairs added per iteration (both sides)
  int threads = 0;    // for the nearest-neighbour queries (0 = all cores)
  bool exact_search = false;  // brute force instead of graph descent
  int coarse_samples = 1000;  // SRC samples seeding the first descent
};

struct ZoomOutResult {
  Eigen::MatrixXd C;            // k_final x k_final (or smaller if C0 is larger on one side)
  std::vector<int> dst_to_src;  // n2, point map of the final C
  int iterations = 0;
};

// C0: k2 x k1 (e.g. from fit_functional_map). Throws InputError if the bases
// have fewer than k_final eigenpairs or C0 does not fit them.
// The meshes give the vertex graphs for the descent search.
ZoomOutResult zoomout(const Eigen::MatrixXd& C0, const LaplaceBasis& src, const LaplaceBasis& dst,
                      const TriangleMesh& src_mesh, const TriangleMesh& dst_mesh,
                      const ZoomOutOptions& options = {});

}  // namespace gift
