// Options and outputs shared by `gift fmap`, `gift transfer` and
// `gift bench fmap` (sim/apps/commands/fmap_cli.cc).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gift/fmap/map_pipeline.h"
#include "gift/mesh/triangle_mesh.h"

namespace gift_cli {

struct FmapCliOptions {
  int k0 = 85;        // --k
  int k_final = 200;  // --zoomout (<= k: none)
  int step = 5;       // --zoomout-step
  double w_orientation = 0.1;  // --orientation
  std::string src_basis;       // --src-basis FILE: load if present, else compute and save
};

void add_map_options(CLI::App& cmd, FmapCliOptions& options);

gift::MapPipelineOptions pipeline_options(const FmapCliOptions& options);

// Runs the pipeline, using/creating the cached SRC basis when asked.
gift::MapPipelineResult run_map_pipeline(const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
                                         const FmapCliOptions& options);

nlohmann::json map_stats_json(const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
                              const gift::MapPipelineResult& r);

// DST coloured with the bounding-box-normalised position of the matched SRC vertex.
void write_map_ply(const gift::TriangleMesh& src, const gift::TriangleMesh& dst,
                   const std::vector<int>& dst_to_src, const std::string& path);

}  // namespace gift_cli
