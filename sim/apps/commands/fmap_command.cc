// gift fmap SRC DST [--k 85] [--zoomout 200] [--map OUT] [--json STATS] [--ply OUT.ply]
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/fmap/map_pipeline.h"
#include "gift/mesh/mesh_io.h"
#include "gift/spectral/basis_io.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/apps/commands/fmap_cli.h"

namespace gift_cli {
namespace {

struct FmapArgs {
  std::string src, dst;
  std::string map_path, json_path, ply_path;
  FmapCliOptions map;
};

void run_fmap(const FmapArgs& a) {
  const gift::TriangleMesh src = gift::read_mesh(a.src);
  const gift::TriangleMesh dst = gift::read_mesh(a.dst);
  const gift::MapPipelineResult r = run_map_pipeline(src, dst, a.map);

  if (!a.map_path.empty()) {
    std::ofstream out(a.map_path);
    if (!out) throw gift::InputError("--map '" + a.map_path + "'", "cannot be written");
    for (int j : r.dst_to_src) out << j << '\n';
    if (!out) throw gift::InputError("--map '" + a.map_path + "'", "cannot be written");
  }
  if (!a.ply_path.empty()) write_map_ply(src, dst, r.dst_to_src, a.ply_path);
  const nlohmann::json stats = map_stats_json(src, dst, r);
  if (!a.json_path.empty()) {
    std::ofstream out(a.json_path);
    if (!out) throw gift::InputError("--json '" + a.json_path + "'", "cannot be written");
    out << stats.dump(2) << '\n';
  }
  std::printf("fmap %s (%d vertices) -> %s (%d vertices): k %d -> %d, score R(C) %.4f\n",
              a.src.c_str(), src.num_vertices(), a.dst.c_str(), dst.num_vertices(), a.map.k0,
              a.map.k_final, r.score);
  std::printf("  basis %.3f s  descriptors %.3f s  fit %.3f s  zoomout %.3f s  total %.3f s\n",
              r.timings.basis_s, r.timings.descriptors_s, r.timings.fit_s, r.timings.zoomout_s,
              r.timings.total_s);
}

}  // namespace

void add_fmap_command(CLI::App& root) {
  auto args = std::make_shared<FmapArgs>();
  CLI::App* cmd = root.add_subcommand(
      "fmap",
      "Functional map SRC -> DST (Laplace-Beltrami bases, WKS, fit at k, ZoomOut) and the\n"
      "point map DST -> SRC. Meshes are used as given: indices refer to the input files.");
  cmd->add_option("SRC", args->src, "source mesh (OBJ, PLY, OFF, STL)")->required();
  cmd->add_option("DST", args->dst, "destination mesh")->required();
  add_map_options(*cmd, args->map);
  cmd->add_option("--map", args->map_path,
                  "write the point map: one line per DST vertex, the 0-based matched SRC vertex");
  cmd->add_option("--json", args->json_path,
                  "write statistics (vertices, stage times in wall seconds, score R(C) at k)");
  cmd->add_option("--ply", args->ply_path,
                  "write DST coloured through the map with SRC's position colours (RGB = "
                  "normalised SRC x, y, z), to inspect the correspondence");
  cmd->callback([args] { run_fmap(*args); });
}

}  // namespace gift_cli
