// ZoomOut refinement (Melzi et al. 2019): alternate a point map from the
// current C with a larger C from that point map, growing k.
//
//   k = k0;  repeat:  p = point_map_dst_to_src(C_k)              (n2 queries)
//                     k += step (capped at k_final)
//                     C_k = Φ2[:, :k]ᵀ M2 Φ1[p, :k]
//   until k = k_final; the returned point map is the one of the final C.
// Sampling: none by default (every vertex of both meshes, exact nearest
// neighbours), so the result does not depend on a random draw.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/spectral/eigenbasis.h"

namespace gift {

struct ZoomOutOptions {
  int k_final = 200;  // final size (paper: 85 -> 200)
  int step = 5;       // eigenpairs added per iteration (both sides)
  int threads = 0;    // for the nearest-neighbour queries (0 = all cores)
};

struct ZoomOutResult {
  Eigen::MatrixXd C;            // k_final x k_final (or smaller if C0 is larger on one side)
  std::vector<int> dst_to_src;  // n2, point map of the final C
  int iterations = 0;
};

// C0: k2 x k1 (e.g. from fit_functional_map). Throws InputError if the bases
// have fewer than k_final eigenpairs or C0 does not fit them.
ZoomOutResult zoomout(const Eigen::MatrixXd& C0, const LaplaceBasis& src, const LaplaceBasis& dst,
                      const ZoomOutOptions& options = {});

}  // namespace gift
