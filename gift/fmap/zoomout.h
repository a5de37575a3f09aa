// ZoomOut refinement (Melzi et al. 2019): alternate a point map from the
// current C with a larger C from that point map, growing k.
//
//   k = k0;  repeat:  p = point_map_dst_to_src(C_k)              (n2 queries)
//                     k += step (capped at k_final)
//                     C_k = Φ2[:, :k]ᵀ M2 Φ1[p, :k]
//   until k = k_final; the returned point map is the one of the final C.
// Sampling (ZoomOut paper, Sec. 5: iterate on farthest-point samples, then
// one full-resolution point map): with `samples` > 0 the iterations use S1,
// S2 = `samples` farthest-point samples of each mesh; p maps S2 -> S1 and C
// is the weighted least-squares map of the sampled point map,
//   C = (Φ2[S2]ᵀ W Φ2[S2])⁻¹ Φ2[S2]ᵀ W Φ1[p(S2)],   W = DST mass of each sample's
// Voronoi cell (3D nearest sample), which equals Φ2ᵀ M2 Π Φ1 when S2 is every
// vertex. Φ2[S2]ᵀ W Φ2[S2] is formed once at k_final; each iteration solves
// with its leading k2 x k2 block (LDLᵀ). Sample graphs for the descent: 8
// nearest samples in 3D. Only the
// final point map (returned) is computed for every DST vertex, against every
// SRC vertex, seeded by the match of the vertex's nearest DST sample. Cost per
// iteration O(s k²) instead of O(n k²). samples = 0 or >= n: every vertex.
// Nearest-neighbour search in the spectral embedding (dimension up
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
  int threads = 0;    // nearest-neighbour queries and the iteration's two large products
                      // (0 = all cores); the result does not depend on it
  bool exact_search = false;  // brute force instead of graph descent
  int coarse_samples = 1000;  // SRC samples seeding the first descent
  // Farthest-point samples per mesh for the iterations (0 = every vertex).
  // FAUST 000 -> 024 (6890 v), step 5: every vertex 2.4 s CPU, error mean
  // 0.158 / median 0.019; 2000 samples 0.9 s, 0.155 / 0.019.
  int samples = 2000;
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
