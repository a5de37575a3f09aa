// Carrying functions from SRC (mesh 1) to DST (mesh 2).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/spectral/eigenbasis.h"

namespace gift {

// Through the functional map: g = Φ2 C Φ1⁺ f with Φ1⁺ = Φ1ᵀ M1 (M-orthonormal
// basis), using the first C.cols() / C.rows() eigenvectors. f: n1 x p,
// returns n2 x p. Smooth (band-limited) result: sharp steps ring a little.
Eigen::MatrixXd transfer_by_functional_map(const Eigen::MatrixXd& C, const LaplaceBasis& src,
                                           const LaplaceBasis& dst, const Eigen::MatrixXd& f);

// Through a point map DST -> SRC: g[i] = f[p[i]]. f: n1 x p, returns n2 x p.
// Throws InputError if p has the wrong size or an index out of range.
Eigen::MatrixXd transfer_by_point_map(const std::vector<int>& dst_to_src, const Eigen::MatrixXd& f);

}  // namespace gift
