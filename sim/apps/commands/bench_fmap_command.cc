// gift bench fmap [--sizes 1000,3000,5000,10000] [--repeats 3] [--faust DIR] [--json OUT]
//
// For each size, a generated near-isometric pair: SRC is a latitude/longitude
// sphere, DST a differently triangulated one (other stack/slice counts, poles
// turned 90°), both deformed by the same smooth asymmetric radial field (DST
// gets a small extra bump field, so the pair is near- but not exactly
// isometric). Ground truth: the SRC vertex nearest in sphere direction.
// Prints the median wall time of each stage (and below it the median CPU time
// of the process, all threads, which a loaded machine inflates less), peak RSS, and the geodesic
// error of the map. --faust DIR: also the FAUST pair tr_reg_000 -> tr_reg_044
// (same connectivity, identity ground truth), if the files are there.
// Geodesic error = edge-graph Dijkstra distance on SRC / sqrt(SRC area).
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/fmap/map_evaluation.h"
#include "gift/fmap/map_pipeline.h"
#include "gift/fmap/point_map.h"
#include "gift/mesh/mesh_generators.h"
#include "gift/mesh/mesh_io.h"
#include "gift/spectral/laplacian.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/apps/commands/fmap_cli.h"

namespace gift_cli {
namespace {

struct BenchFmapArgs {
  std::vector<int> sizes{1000, 3000, 5000, 10000};
  int repeats = 3;
  std::string faust_dir;
  std::string faust_src = "tr_reg_000";
  std::string faust_dst = "tr_reg_044";
  std::string json_path;
  FmapCliOptions map;
};

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Radial field on unit directions u: an ellipsoid with smooth asymmetric bumps.
Eigen::Vector3d deform(const Eigen::Vector3d& u, double extra) {
  const double r = 1.0 + 0.12 * std::sin(3 * u.x() + 0.4) * std::cos(2 * u.y() + 0.3) +
                   0.08 * u.z() * u.z() + 0.06 * u.x() * u.y() * u.z() +
                   extra * std::sin(5 * u.y() + 1.0) * std::sin(4 * u.z());
  return r * Eigen::Vector3d(1.4 * u.x(), 1.0 * u.y(), 0.8 * u.z());
}

struct GeneratedPair {
  gift::TriangleMesh src, dst;
  std::vector<int> truth;  // DST -> SRC
};

GeneratedPair make_pair(int vertices) {
  // nV = (stacks - 1) * slices + 2 with slices = 2 stacks.
  const int s = std::max(4, int(std::lround(0.5 + std::sqrt(vertices / 2.0))));
  const int t = std::max(4, int(std::lround(s * 1.1)));
  GeneratedPair p;
  p.src = gift::make_uv_sphere(s, 2 * s);
  p.dst = gift::make_uv_sphere(t, int(std::lround(1.65 * t)));
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  Eigen::MatrixXd dir_src(p.src.num_vertices(), 3), dir_dst(p.dst.num_vertices(), 3);
  for (int i = 0; i < p.src.num_vertices(); ++i) {
    const Eigen::Vector3d u = p.src.V.row(i).transpose().normalized();
    dir_src.row(i) = u.transpose();
    p.src.V.row(i) = deform(u, 0.0).transpose();
  }
  for (int i = 0; i < p.dst.num_vertices(); ++i) {
    const Eigen::Vector3d u = (turn * p.dst.V.row(i).transpose()).normalized();
    dir_dst.row(i) = u.transpose();
    p.dst.V.row(i) = deform(u, 0.02).transpose();
  }
  p.truth = gift::nearest_rows(dir_src, dir_dst);
  p.src.name = "generated-src-" + std::to_string(p.src.num_vertices());
  p.dst.name = "generated-dst-" + std::to_string(p.dst.num_vertices());
  return p;
}

struct Row {
  std::string label;
  int n_src = 0, n_dst = 0;
  gift::MapTimings median;  // wall and CPU seconds, medians over the repeats
  double score = 0, err_mean = 0, err_median = 0, rss_mib = 0;
};

Row run_case(const std::string& label, const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
             const std::vector<int>& truth, const BenchFmapArgs& a) {
  std::vector<double> basis, desc, fit, zoom, total;
  std::vector<double> basis_cpu, desc_cpu, fit_cpu, zoom_cpu, total_cpu;
  gift::MapPipelineResult last;
  for (int r = 0; r < a.repeats; ++r) {
    last = gift::estimate_map(src, dst, pipeline_options(a.map));
    basis.push_back(last.timings.basis_s);
    desc.push_back(last.timings.descriptors_s);
    fit.push_back(last.timings.fit_s);
    zoom.push_back(last.timings.zoomout_s);
    total.push_back(last.timings.total_s);
    basis_cpu.push_back(last.timings.basis_cpu_s);
    desc_cpu.push_back(last.timings.descriptors_cpu_s);
    fit_cpu.push_back(last.timings.fit_cpu_s);
    zoom_cpu.push_back(last.timings.zoomout_cpu_s);
    total_cpu.push_back(last.timings.total_cpu_s);
  }
  Row row;
  row.label = label;
  row.n_src = src.num_vertices();
  row.n_dst = dst.num_vertices();
  row.median = {median(basis),     median(desc),     median(fit),     median(zoom),
                median(total),     median(basis_cpu), median(desc_cpu), median(fit_cpu),
                median(zoom_cpu),  median(total_cpu)};
  row.score = last.score;
  const Eigen::VectorXd err =
      gift::edge_geodesic_errors(src, last.dst_to_src, truth) / std::sqrt(gift::surface_area(src));
  const gift::ErrorSummary s = gift::summarise_errors(err);
  row.err_mean = s.mean;
  row.err_median = s.median;
  row.rss_mib = peak_rss_mib();
  return row;
}

void print_row(const Row& r) {
  std::printf("%-22s %6d %6d %8.3f %8.3f %8.3f %8.3f %8.3f %8.1f %8.4f %8.4f %7.3f\n", r.label.c_str(),
              r.n_src, r.n_dst, r.median.basis_s, r.median.descriptors_s, r.median.fit_s,
              r.median.zoomout_s, r.median.total_s, r.rss_mib, r.err_mean, r.err_median, r.score);
  std::printf("%-22s %13s %8.3f %8.3f %8.3f %8.3f %8.3f\n", "  (CPU s, all threads)", "",
              r.median.basis_cpu_s, r.median.descriptors_cpu_s, r.median.fit_cpu_s,
              r.median.zoomout_cpu_s, r.median.total_cpu_s);
  std::fflush(stdout);
}

std::string find_faust_file(const std::string& dir, const std::string& stem) {
  for (const char* ext : {".ply", ".off", ".obj"}) {
    const std::string path = dir + "/" + stem + ext;
    if (std::ifstream(path).good()) return path;
  }
  return "";
}

void run_bench_fmap(const BenchFmapArgs& a) {
  if (a.repeats < 1) throw gift::InputError("--repeats", "must be at least 1");
  std::printf("fmap benchmark: k %d -> ZoomOut %d (step %d), orientation %.2g, median of %d "
              "repeats, wall seconds\n",
              a.map.k0, a.map.k_final, a.map.step, a.map.w_orientation, a.repeats);
  std::printf("%-22s %6s %6s %8s %8s %8s %8s %8s %8s %8s %8s %7s\n", "pair", "n_src", "n_dst",
              "basis", "descr", "fit", "zoomout", "total", "rss_MiB", "err_mean", "err_med",
              "score");
  std::vector<Row> rows;
  for (int n : a.sizes) {
    if (n < 100) throw gift::InputError("--sizes", "sizes must be at least 100 vertices");
    const GeneratedPair p = make_pair(n);
    rows.push_back(run_case("generated-" + std::to_string(n), p.src, p.dst, p.truth, a));
    print_row(rows.back());
  }
  if (!a.faust_dir.empty()) {
    const std::string fs = find_faust_file(a.faust_dir, a.faust_src);
    const std::string fd = find_faust_file(a.faust_dir, a.faust_dst);
    if (fs.empty() || fd.empty()) {
      note("FAUST pair " + a.faust_src + " -> " + a.faust_dst + " not found in " + a.faust_dir +
           " (.ply/.off/.obj); skipped");
    } else {
      const gift::TriangleMesh src = gift::read_mesh(fs);
      const gift::TriangleMesh dst = gift::read_mesh(fd);
      if (src.num_vertices() != dst.num_vertices())
        throw gift::InputError("FAUST pair", "meshes differ in vertex count",
                               "use the registrations (tr_reg_*), 6890 vertices each");
      std::vector<int> identity(dst.num_vertices());
      std::iota(identity.begin(), identity.end(), 0);
      rows.push_back(run_case(a.faust_src + "->" + a.faust_dst, src, dst, identity, a));
      print_row(rows.back());
    }
  }
  std::printf("err: geodesic error / sqrt(SRC area), edge-graph Dijkstra (overestimates the\n"
              "surface distance by a few %%); score: R(C) at k (higher = more diagonal)\n");
  if (!a.json_path.empty()) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows)
      j.push_back({{"pair", r.label},
                   {"vertices_src", r.n_src},
                   {"vertices_dst", r.n_dst},
                   {"basis_s", r.median.basis_s},
                   {"descriptors_s", r.median.descriptors_s},
                   {"fit_s", r.median.fit_s},
                   {"zoomout_s", r.median.zoomout_s},
                   {"total_s", r.median.total_s},
                   {"basis_cpu_s", r.median.basis_cpu_s},
                   {"descriptors_cpu_s", r.median.descriptors_cpu_s},
                   {"fit_cpu_s", r.median.fit_cpu_s},
                   {"zoomout_cpu_s", r.median.zoomout_cpu_s},
                   {"total_cpu_s", r.median.total_cpu_s},
                   {"peak_rss_mib", r.rss_mib},
                   {"geodesic_error_mean", r.err_mean},
                   {"geodesic_error_median", r.err_median},
                   {"score", r.score}});
    std::ofstream out(a.json_path);
    if (!out) throw gift::InputError("--json '" + a.json_path + "'", "cannot be written");
    out << j.dump(2) << '\n';
  }
}

}  // namespace

void add_bench_fmap_command(CLI::App& bench) {
  auto args = std::make_shared<BenchFmapArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "fmap",
      "Stage times (median) of `gift fmap` on generated pairs of 1k..10k vertices, peak RSS,\n"
      "map error; optionally the FAUST pair tr_reg_000 -> tr_reg_044");
  cmd->add_option("--sizes", args->sizes, "vertex counts of the generated pairs")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "timed repetitions per pair")->capture_default_str();
  cmd->add_option("--faust", args->faust_dir,
                  "directory with FAUST registrations (tr_reg_000 and tr_reg_044 .ply/.off/.obj)");
  cmd->add_option("--faust-src", args->faust_src, "FAUST source stem")->capture_default_str();
  cmd->add_option("--faust-dst", args->faust_dst, "FAUST destination stem")->capture_default_str();
  cmd->add_option("--json", args->json_path, "also write the figures as JSON here");
  add_map_options(*cmd, args->map);
  cmd->callback([args] { run_bench_fmap(*args); });
}

}  // namespace gift_cli
