// gift transfer SRC DST --function F --out G [--ply OUT.ply] [--via fmap|map]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gift/core/error.h"
#include "gift/fmap/transfer.h"
#include "gift/mesh/colormap.h"
#include "gift/mesh/mesh_io.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/apps/commands/fmap_cli.h"

namespace gift_cli {
namespace {

struct TransferArgs {
  std::string src, dst, function_path, out_path, ply_path;
  std::string via = "fmap";
  FmapCliOptions map;
};

// One finite number per line ('#' comments and blank lines skipped).
Eigen::VectorXd read_function(const std::string& path, int expected, const std::string& mesh) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("--function '" + path + "'", "cannot be opened", "check the path");
  std::vector<double> values;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream s(line);
    double v;
    if (!(s >> v)) {
      std::string rest;
      if (std::istringstream(line) >> rest)
        throw gift::InputError("--function '" + path + "' line " + std::to_string(line_no),
                               "is not a number: '" + rest + "'", "one number per line");
      continue;
    }
    std::string extra;
    if (s >> extra)
      throw gift::InputError("--function '" + path + "' line " + std::to_string(line_no),
                             "has more than one value", "one number per line");
    if (!std::isfinite(v))
      throw gift::InputError("--function '" + path + "' line " + std::to_string(line_no),
                             "is not finite", "give finite values");
    values.push_back(v);
  }
  if (int(values.size()) != expected)
    throw gift::InputError("--function '" + path + "'",
                           "has " + std::to_string(values.size()) + " values, SRC mesh '" + mesh +
                               "' has " + std::to_string(expected) + " vertices",
                           "one value per SRC vertex, in file order");
  return Eigen::Map<Eigen::VectorXd>(values.data(), expected);
}

void run_transfer(const TransferArgs& a) {
  if (a.via != "fmap" && a.via != "map")
    throw gift::InputError("--via", "must be 'fmap' or 'map'", "fmap: g = Phi2 C Phi1^+ f");
  const gift::TriangleMesh src = gift::read_mesh(a.src);
  const gift::TriangleMesh dst = gift::read_mesh(a.dst);
  const Eigen::VectorXd f = read_function(a.function_path, src.num_vertices(), src.name);
  const gift::MapPipelineResult r = run_map_pipeline(src, dst, a.map);
  const Eigen::VectorXd g = a.via == "fmap"
                                ? Eigen::VectorXd(gift::transfer_by_functional_map(
                                      r.C, r.src_basis, r.dst_basis, f))
                                : Eigen::VectorXd(gift::transfer_by_point_map(r.dst_to_src, f));
  std::ofstream out(a.out_path);
  if (!out) throw gift::InputError("--out '" + a.out_path + "'", "cannot be written");
  out.precision(17);
  for (int i = 0; i < g.size(); ++i) out << g[i] << '\n';
  if (!out) throw gift::InputError("--out '" + a.out_path + "'", "cannot be written");
  if (!a.ply_path.empty()) {
    gift::ColormapOptions cm;
    cm.lo = f.minCoeff();  // same colour scale as the source function
    cm.hi = f.maxCoeff();
    const gift::VertexColors colors = gift::colormap(g, cm);
    gift::MeshWriteOptions w;
    w.colors = &colors;
    gift::write_mesh(dst, a.ply_path, w);
  }
  note("transfer " + a.src + " -> " + a.dst + " via " + a.via + ": " +
       std::to_string(dst.num_vertices()) + " values, map total " +
       std::to_string(r.timings.total_s) + " s");
}

}  // namespace

void add_transfer_command(CLI::App& root) {
  auto args = std::make_shared<TransferArgs>();
  CLI::App* cmd = root.add_subcommand(
      "transfer",
      "Carry a function from SRC to DST through their functional map (as `gift fmap`).\n"
      "F: one number per SRC vertex, a line each; G gets one per DST vertex.");
  cmd->add_option("SRC", args->src, "source mesh")->required();
  cmd->add_option("DST", args->dst, "destination mesh")->required();
  cmd->add_option("--function", args->function_path, "function on SRC (one value a line)")
      ->required();
  cmd->add_option("--out", args->out_path, "write the function on DST here")->required();
  cmd->add_option("--ply", args->ply_path,
                  "also write DST coloured by the transferred function (viridis, SRC's range)");
  cmd->add_option("--via", args->via,
                  "fmap: g = Phi2 C Phi1^+ f (smooth); map: g[i] = f[p(i)] (point map)")
      ->capture_default_str();
  add_map_options(*cmd, args->map);
  cmd->callback([args] { run_transfer(*args); });
}

}  // namespace gift_cli
