// The whole SRC -> DST functional-map pipeline, as `gift fmap` runs it:
// bases (both meshes, in parallel), WKS descriptors, fit at k0, selection
// score at k0, ZoomOut k0 -> k_final, point map DST -> SRC. Meshes are used
// as given (no remeshing), so indices refer to the input vertices.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gift/fmap/functional_map.h"
#include "gift/fmap/selection_score.h"
#include "gift/fmap/zoomout.h"
#include "gift/mesh/triangle_mesh.h"
#include "gift/spectral/descriptors.h"
#include "gift/spectral/eigenbasis.h"

namespace gift {

struct MapPipelineOptions {
  int k0 = 85;       // size of the fitted map (paper: 85)
  int k_final = 200; // ZoomOut target (paper: 200); <= k0: no ZoomOut
  EigenbasisOptions eigen;
  WksOptions wks;        // 100 energies, variance 7
  int descriptor_step = 5;  // keep WKS columns 0, step, 2 step, ... (pyFM: 100 -> 20)
  // Fit weights: descriptors 1, Laplacian 1e-2, descriptor commutativity 1e-1
  // (pyFM's), orientation 1e-1 (measured on FAUST 000 -> 024: it halves the
  // left/right flips; needs consistently oriented meshes).
  FitOptions fit{1.0, 1e-2, 1e-1, 1e-1};
  ZoomOutOptions zoomout;  // k_final is taken from above
  SelectionScoreOptions score;
  bool parallel_bases = true;  // compute the two bases on two threads
};

struct MapTimings {  // wall seconds
  double basis_s = 0, descriptors_s = 0, fit_s = 0, zoomout_s = 0, total_s = 0;
  // CPU seconds of the process (all threads) in the same stages: on a loaded
  // machine wall time is inflated, CPU time much less so.
  double basis_cpu_s = 0, descriptors_cpu_s = 0, fit_cpu_s = 0, zoomout_cpu_s = 0,
         total_cpu_s = 0;
};

struct MapPipelineResult {
  LaplaceBasis src_basis, dst_basis;  // max(k0, k_final) eigenpairs each
  Eigen::MatrixXd C_fit;              // k0 x k0
  Eigen::MatrixXd C;                  // final map (k_final x k_final, or C_fit without ZoomOut)
  std::vector<int> dst_to_src;        // n_dst, matched SRC vertex of each DST vertex
  double score = 0;                   // R(C_fit), at k0
  double score_spectral = 0;          // selection_score_spectral(C_fit), at k0
  FitReport fit_report;
  int zoomout_iterations = 0;
  MapTimings timings;
};

// Throws InputError naming the mesh for meshes that cannot carry the bases
// (too small for k, disconnected, NaN, ...), or bad options.
MapPipelineResult estimate_map(const TriangleMesh& src, const TriangleMesh& dst,
                               const MapPipelineOptions& options = {});

// Same with precomputed bases (e.g. the demo object's cached basis); checks
// that each basis matches its mesh. The meshes are needed for the
// orientation term only; they are checked against the bases when given.
MapPipelineResult estimate_map_from_bases(LaplaceBasis src_basis, LaplaceBasis dst_basis,
                                          const MapPipelineOptions& options = {},
                                          const TriangleMesh* src = nullptr,
                                          const TriangleMesh* dst = nullptr);

}  // namespace gift
