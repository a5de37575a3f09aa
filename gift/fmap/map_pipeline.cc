#include "gift/fmap/map_pipeline.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <exception>
#include <string>
#include <thread>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"

namespace gift {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
// CPU time of the whole process (every thread), seconds.
double process_cpu_s() { return double(std::clock()) / CLOCKS_PER_SEC; }

int basis_size(const MapPipelineOptions& o) { return std::max(o.k0, o.k_final); }

void check_options(const MapPipelineOptions& o) {
  if (o.k0 < 2) throw InputError("--k", "must be at least 2", "the paper uses 85");
}

MapPipelineResult run_from_bases(MapPipelineResult r, const MapPipelineOptions& o,
                                 const TriangleMesh* src, const TriangleMesh* dst,
                                 Clock::time_point t_start, double cpu_start) {
  const int k = basis_size(o);
  if (r.src_basis.size() < k || r.dst_basis.size() < k)
    throw InputError("bases of meshes '" + r.src_basis.name + "' -> '" + r.dst_basis.name + "'",
                     "have " + std::to_string(r.src_basis.size()) + " and " +
                         std::to_string(r.dst_basis.size()) + " eigenpairs, " +
                         std::to_string(k) + " needed",
                     "recompute the bases with more eigenpairs");
  auto t0 = Clock::now();
  double c0 = process_cpu_s();
  if (o.descriptor_step < 1) throw InputError("descriptor_step", "must be at least 1");
  // Only the kept WKS columns 0, step, 2 step, ... are computed.
  WksOptions wks = o.wks;
  wks.energy_step = o.wks.energy_step * o.descriptor_step;
  const Eigen::MatrixXd d_src = wave_kernel_signature(r.src_basis, wks);
  const Eigen::MatrixXd d_dst = wave_kernel_signature(r.dst_basis, wks);
  r.timings.descriptors_s = seconds_since(t0);
  r.timings.descriptors_cpu_s = process_cpu_s() - c0;

  t0 = Clock::now();
  c0 = process_cpu_s();
  r.C_fit = fit_functional_map(r.src_basis, r.dst_basis, d_src, d_dst, o.k0, o.k0, o.fit,
                               &r.fit_report, src, dst);
  r.score = selection_score(r.C_fit, o.score);
  r.score_spectral = selection_score_spectral(r.C_fit, r.src_basis.eigenvalues,
                                              r.dst_basis.eigenvalues, o.score);
  r.timings.fit_s = seconds_since(t0);
  r.timings.fit_cpu_s = process_cpu_s() - c0;

  t0 = Clock::now();
  c0 = process_cpu_s();
  if (o.k_final > o.k0) {
    ZoomOutOptions zo = o.zoomout;
    zo.k_final = o.k_final;
    if (!src || !dst)
      throw InputError("ZoomOut", "needs the meshes (vertex graphs)", "pass both meshes");
    ZoomOutResult z = zoomout(r.C_fit, r.src_basis, r.dst_basis, *src, *dst, zo);
    r.C = std::move(z.C);
    r.dst_to_src = std::move(z.dst_to_src);
    r.zoomout_iterations = z.iterations;
  } else {
    r.C = r.C_fit;
    r.dst_to_src = point_map_dst_to_src(r.C, r.src_basis, r.dst_basis, o.zoomout.threads);
  }
  r.timings.zoomout_s = seconds_since(t0);
  r.timings.zoomout_cpu_s = process_cpu_s() - c0;
  r.timings.total_s = seconds_since(t_start);
  r.timings.total_cpu_s = process_cpu_s() - cpu_start;
  return r;
}

}  // namespace

MapPipelineResult estimate_map(const TriangleMesh& src, const TriangleMesh& dst,
                               const MapPipelineOptions& o) {
  check_options(o);
  const auto t_start = Clock::now();
  const double cpu_start = process_cpu_s();
  const int k = basis_size(o);
  MapPipelineResult r;
  if (o.parallel_bases) {
    // One basis per thread; each solves its spectrum slices on one thread.
    EigenbasisOptions eigen = o.eigen;
    if (eigen.threads == 0) eigen.threads = 1;
    std::exception_ptr err;
    std::thread worker([&] {
      try {
        r.dst_basis = compute_laplace_basis(dst, k, eigen);
      } catch (...) {
        err = std::current_exception();
      }
    });
    try {
      r.src_basis = compute_laplace_basis(src, k, eigen);
    } catch (...) {
      worker.join();
      throw;
    }
    worker.join();
    if (err) std::rethrow_exception(err);
  } else {
    r.src_basis = compute_laplace_basis(src, k, o.eigen);
    r.dst_basis = compute_laplace_basis(dst, k, o.eigen);
  }
  r.timings.basis_s = seconds_since(t_start);
  r.timings.basis_cpu_s = process_cpu_s() - cpu_start;
  return run_from_bases(std::move(r), o, &src, &dst, t_start, cpu_start);
}

MapPipelineResult estimate_map_from_bases(LaplaceBasis src_basis, LaplaceBasis dst_basis,
                                          const MapPipelineOptions& o, const TriangleMesh* src,
                                          const TriangleMesh* dst) {
  check_options(o);
  const auto t_start = Clock::now();
  const double cpu_start = process_cpu_s();
  if (src) check_basis_matches(src_basis, src->num_vertices(), src->name);
  if (dst) check_basis_matches(dst_basis, dst->num_vertices(), dst->name);
  MapPipelineResult r;
  r.src_basis = std::move(src_basis);
  r.dst_basis = std::move(dst_basis);
  return run_from_bases(std::move(r), o, src, dst, t_start, cpu_start);
}

}  // namespace gift
