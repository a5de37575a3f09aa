#include "sim/apps/commands/fmap_cli.h"

#include <algorithm>
#include <chrono>
#include <fstream>

#include "gift/core/error.h"
#include "gift/mesh/mesh_io.h"
#include "gift/spectral/basis_io.h"
#include "sim/apps/cli_util.h"

namespace gift_cli {

void add_map_options(CLI::App& cmd, FmapCliOptions& o) {
  cmd.add_option("--k", o.k0, "eigenfunctions of the fitted map (paper: 85)")->capture_default_str();
  cmd.add_option("--zoomout", o.k_final, "ZoomOut target size (paper: 200; <= --k: no ZoomOut)")
      ->capture_default_str();
  cmd.add_option("--zoomout-step", o.step, "eigenfunctions added per ZoomOut iteration")
      ->capture_default_str();
  cmd.add_option("--orientation", o.w_orientation,
                 "weight of the orientation-preserving term (0 = off); resists left/right flips,\n"
                 "needs consistently oriented meshes")
      ->capture_default_str();
  cmd.add_option("--src-basis", o.src_basis,
                 "SRC basis cache file: loaded if it exists (checked against SRC), else computed "
                 "and written");
}

gift::MapPipelineOptions pipeline_options(const FmapCliOptions& o) {
  gift::MapPipelineOptions p;
  p.k0 = o.k0;
  p.k_final = o.k_final;
  p.zoomout.step = o.step;
  p.fit.w_orientation = o.w_orientation;
  return p;
}

gift::MapPipelineResult run_map_pipeline(const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
                                         const FmapCliOptions& o) {
  const gift::MapPipelineOptions p = pipeline_options(o);
  if (o.src_basis.empty()) return gift::estimate_map(src, dst, p);
  const auto t0 = std::chrono::steady_clock::now();
  const int k = std::max(p.k0, p.k_final);
  gift::LaplaceBasis src_basis;
  if (std::ifstream(o.src_basis).good()) {
    src_basis = gift::load_laplace_basis(o.src_basis, src.num_vertices());
    if (src_basis.size() < k)
      throw gift::InputError("--src-basis '" + o.src_basis + "'",
                             "has " + std::to_string(src_basis.size()) + " eigenpairs, " +
                                 std::to_string(k) + " needed",
                             "delete it to recompute");
    src_basis = src_basis.truncated(k);
  } else {
    src_basis = gift::compute_laplace_basis(src, k, p.eigen);
    gift::save_laplace_basis(src_basis, o.src_basis);
    note("wrote SRC basis to " + o.src_basis);
  }
  gift::LaplaceBasis dst_basis = gift::compute_laplace_basis(dst, k, p.eigen);
  const double basis_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  gift::MapPipelineResult r =
      gift::estimate_map_from_bases(std::move(src_basis), std::move(dst_basis), p, &src, &dst);
  r.timings.basis_s = basis_s;
  r.timings.total_s += basis_s;
  return r;
}

nlohmann::json map_stats_json(const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
                              const gift::MapPipelineResult& r) {
  return {{"src", src.name},
          {"dst", dst.name},
          {"vertices_src", src.num_vertices()},
          {"vertices_dst", dst.num_vertices()},
          {"k", r.C_fit.rows()},
          {"k_final", r.C.rows()},
          {"basis_s", r.timings.basis_s},
          {"descriptors_s", r.timings.descriptors_s},
          {"fit_s", r.timings.fit_s},
          {"zoomout_s", r.timings.zoomout_s},
          {"total_s", r.timings.total_s},
          {"score", r.score},
          {"score_spectral", r.score_spectral},
          {"fit_iterations", r.fit_report.iterations},
          {"fit_relative_residual", r.fit_report.relative_residual},
          {"zoomout_iterations", r.zoomout_iterations}};
}

void write_map_ply(const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
                   const std::vector<int>& dst_to_src, const std::string& path) {
  const Eigen::RowVector3d lo = src.V.colwise().minCoeff();
  const Eigen::RowVector3d span = (src.V.colwise().maxCoeff() - lo).cwiseMax(1e-12);
  gift::VertexColors colors(dst.num_vertices(), 3);
  for (int i = 0; i < dst.num_vertices(); ++i) {
    const Eigen::RowVector3d t = (src.V.row(dst_to_src[i]) - lo).cwiseQuotient(span);
    for (int c = 0; c < 3; ++c) colors(i, c) = uint8_t(std::clamp(255.0 * t[c], 0.0, 255.0) + 0.5);
  }
  gift::MeshWriteOptions w;
  w.colors = &colors;
  gift::write_mesh(dst, path, w);
}

}  // namespace gift_cli
