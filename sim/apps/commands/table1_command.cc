// gift table1 [--json OUT] [--objects DIR] [--skills D1,D2,...] [--max-objects N]
//             [--init aligned|descriptors] [--images DIR]
//             [--meshes generated|scanned|both] [--clean-demo] [--scan-seed N] ...
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "sim/apps/cli_util.h"
#include "sim/apps/commands/commands.h"
#include "sim/scenario/table1.h"

namespace gift_cli {
namespace {

struct Table1Args {
  std::string json_path;
  std::string markdown_path;
  std::string objects_dir;
  std::string skills = "D1,D2,D3,D4";
  int max_objects = 0;
  std::uint64_t seed = 1;
  std::string transfer = "pointmap";
  std::string init = "aligned";
  std::string images_dir;
  int image_px = 320;
  int k0 = 85;
  int k_final = 200;
  bool no_selection = false;
  int max_distractors = 0;
  std::string meshes = "generated";
  bool clean_demo = false;
  std::uint64_t scan_seed = 1;
  int scan_views = 0;  // 0: the perception defaults (`gift perceive`)
  double scan_yaw_deg = 0.0;
};

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

nlohmann::json scan_json(const sim::TransferRecord& r) {
  return {{"scan_s", r.scan_s},
          {"views_used", r.views_used},
          {"true_vertices", r.true_vertices},
          {"recon_to_true_mean_mm", 1000 * r.recon_to_true_mean_m},
          {"recon_to_true_p95_mm", 1000 * r.recon_to_true_p95_m},
          {"true_to_recon_mean_mm", 1000 * r.true_to_recon_mean_m},
          {"true_to_recon_p95_mm", 1000 * r.true_to_recon_p95_m},
          {"moved_mm", 1000 * r.moved_m},
          {"warnings", r.scan_warnings}};
}

// {"D1": {...}, ...} of one run (generated or scanned meshes).
nlohmann::json skills_json(const std::vector<sim::SkillResult>& skills, const sim::Table1Result& result) {
  nlohmann::json j = nlohmann::json::object();
  auto or_null = [](bool has, double v) { return has ? nlohmann::json(v) : nlohmann::json(); };
  for (const sim::SkillResult& s : skills) {
    nlohmann::json objects = nlohmann::json::array();
    for (const sim::TransferRecord& r : s.objects) {
      objects.push_back({{"object", r.object},
                         {"shape", r.shape},
                         {"vertices", r.vertices},
                         {"rif_mae", r.rif.mae},
                         {"rif_mae_symmetric", r.rif.mae_symmetric},
                         {"eif_mae", or_null(r.has_eif, r.eif.mae)},
                         {"eif_mae_symmetric", or_null(r.has_eif, r.eif.mae_symmetric)},
                         {"score", r.score},
                         {"score_spectral", r.score_spectral},
                         {"selection", r.selection},
                         {"image", r.image.empty() ? nlohmann::json() : nlohmann::json(r.image)},
                         {"time_s", r.time_s},
                         {"time_cpu_s", r.time_cpu_s},
                         {"basis_s", r.timings.basis_s},
                         {"descriptors_s", r.timings.descriptors_s},
                         {"fit_s", r.timings.fit_s},
                         {"zoomout_s", r.timings.zoomout_s}});
      if (r.scanned) objects.back()["scan"] = scan_json(r);
    }
    j[s.skill] = {{"rif_mae", s.rif.mae},
                  {"rif_std", s.rif.std},
                  {"eif_mae", or_null(s.has_eif(), s.eif.mae)},
                  {"eif_std", or_null(s.has_eif(), s.eif.std)},
                  {"total_mae", s.total.mae},
                  {"total_std", s.total.std},
                  {"time_s", s.time_s_mean},
                  {"time_cpu_s", s.time_cpu_s_mean},
                  {"objects", int(s.objects.size())},
                  {"symmetric",
                   {{"rif_mae", s.rif_symmetric.mae},
                    {"rif_std", s.rif_symmetric.std},
                    {"eif_mae", or_null(s.has_eif(), s.eif_symmetric.mae)},
                    {"eif_std", or_null(s.has_eif(), s.eif_symmetric.std)},
                    {"total_mae", s.total_symmetric.mae},
                    {"total_std", s.total_symmetric.std}}},
                  {"category", s.category},
                  {"demo_object", s.demo_object},
                  {"rif", s.rif_name},
                  {"eif", s.has_eif() ? nlohmann::json(s.eif_name) : nlohmann::json()},
                  {"demo_basis_s", s.demo_basis_s},
                  {"selection_triples", s.selection_triples},
                  {"selection_correct", s.selection_correct},
                  {"transfer", result.transfer_method},
                  {"init", result.init},
                  {"selection_score", result.selection_score},
                  {"k0", result.k0},
                  {"k_final", result.k_final},
                  {"per_object", objects}};
    if (s.scanned) {
      j[s.skill]["demo_mesh"] = s.demo_mesh;
      j[s.skill]["demo_scan"] = s.demo_scan.scanned ? scan_json(s.demo_scan) : nlohmann::json();
      j[s.skill]["scan_failures"] = s.scan_failures;
      if (s.objects.empty()) {  // no transfer: no figures
        for (const char* k : {"rif_mae", "rif_std", "eif_mae", "eif_std", "total_mae", "total_std"})
          j[s.skill][k] = nullptr;
      }
    }
  }
  return j;
}

// The existing keys (D1..D4: the generated meshes), plus "scanned" (same
// fields per skill) and "scanned_minus_generated" (per skill, MAE differences).
nlohmann::json to_json(const sim::Table1Result& result) {
  nlohmann::json j = skills_json(result.skills, result);
  if (!result.scanned.empty()) {
    j["scanned"] = skills_json(result.scanned, result);
    nlohmann::json diff = nlohmann::json::object();
    for (const sim::SkillResult& g : result.skills)
      for (const sim::SkillResult& c : result.scanned) {
        if (c.skill != g.skill || c.objects.empty()) continue;
        diff[g.skill] = {{"rif_mae", c.rif.mae - g.rif.mae},
                         {"eif_mae", g.has_eif() ? nlohmann::json(c.eif.mae - g.eif.mae) : nlohmann::json()},
                         {"total_mae", c.total.mae - g.total.mae},
                         {"total_mae_symmetric", c.total_symmetric.mae - g.total_symmetric.mae},
                         {"within_0_03", std::abs(c.total.mae - g.total.mae) <= 0.03},
                         {"objects_generated", int(g.objects.size())},
                         {"objects_scanned", int(c.objects.size())}};
      }
    if (!result.skills.empty()) j["scanned_minus_generated"] = diff;
  }
  return j;
}

void run_table1_command(const Table1Args& args) {
  sim::Table1Options options;
  options.skills = split_commas(args.skills);
  options.objects_dir = args.objects_dir;
  options.seed = args.seed;
  options.max_test_objects = args.max_objects;
  options.selection = !args.no_selection;
  options.max_distractors = args.max_distractors;
  if (args.transfer == "pointmap") {
    options.transfer = sim::TransferMethod::kPointMap;
  } else if (args.transfer == "fmap") {
    options.transfer = sim::TransferMethod::kFunctionalMap;
  } else {
    throw gift::InputError("--transfer '" + args.transfer + "'", "unknown method",
                           "use pointmap or fmap");
  }
  if (args.init == "aligned") {
    options.init = sim::MapInit::kAligned;
  } else if (args.init == "descriptors") {
    options.init = sim::MapInit::kDescriptors;
  } else {
    throw gift::InputError("--init '" + args.init + "'", "unknown map init", "use aligned or descriptors");
  }
  options.images_dir = args.images_dir;
  if (args.image_px < 32 || args.image_px > 2048)
    throw gift::InputError("--image-size", "must be 32 .. 2048 pixels");
  options.image_panel_px = args.image_px;
  options.map.k0 = args.k0;
  options.map.k_final = args.k_final;
  if (args.meshes == "generated") {
    options.meshes = sim::MeshSource::kGenerated;
  } else if (args.meshes == "scanned") {
    options.meshes = sim::MeshSource::kScanned;
  } else if (args.meshes == "both") {
    options.meshes = sim::MeshSource::kBoth;
  } else {
    throw gift::InputError("--meshes '" + args.meshes + "'", "unknown mesh source", "use generated, scanned or both");
  }
  options.scan_demo = !args.clean_demo;
  options.scan.robot.depth_noise.seed = args.scan_seed;
  if (args.scan_views < 0 || args.scan_views > 16) throw gift::InputError("--scan-views", "must be 0 .. 16");
  if (!std::isfinite(args.scan_yaw_deg)) throw gift::InputError("--scan-yaw", "must be a finite angle (deg)");
  options.scan.yaw_rad = args.scan_yaw_deg * 3.14159265358979323846 / 180.0;
  if (args.scan_views > 0) {
    options.scan.scan.views.views = args.scan_views;
    options.scan.scan.views.azimuths_deg.clear();  // spread over the default arc, as `gift perceive --views N`
  }
  const sim::Table1Result result =
      sim::run_table1(options, [](const std::string& m) { note("table1: " + m); });
  const std::string markdown = sim::table1_markdown(result);
  std::cout << markdown;
  if (!args.markdown_path.empty()) {
    std::ofstream out(args.markdown_path);
    if (!out) throw gift::InputError("--markdown '" + args.markdown_path + "'", "cannot be written");
    out << markdown;
  }
  if (!args.json_path.empty()) {
    std::ofstream out(args.json_path);
    if (!out) throw gift::InputError("--json '" + args.json_path + "'", "cannot be written");
    out << to_json(result).dump(2) << '\n';
  }
}

}  // namespace

void add_table1_command(CLI::App& root) {
  auto args = std::make_shared<Table1Args>();
  CLI::App* cmd = root.add_subcommand(
      "table1",
      "The paper's Table I: transfer each skill's demo RIF/EIF to the category's test objects\n"
      "through the functional map (--init), score against the ground truth carried by canonical\n"
      "coordinates (plain and symmetry-aware MAE), time each transfer, and rank same-category\n"
      "objects above distractors by R(C). Prints Markdown next to the paper's figures.");
  cmd->add_option("--json", args->json_path,
                  "write {\"D1\": {rif_mae, rif_std, eif_mae, eif_std, total_mae, total_std, "
                  "time_s, objects, ...}, ...} here");
  cmd->add_option("--markdown", args->markdown_path, "also write the Markdown tables here");
  cmd->add_option("--objects", args->objects_dir,
                  "objects written by `gift objects generate --out DIR` (default: generate in "
                  "memory with --seed)");
  cmd->add_option("--skills", args->skills, "comma-separated skills")->capture_default_str();
  cmd->add_option("--max-objects", args->max_objects, "test objects per skill (0: all)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "generator seed without --objects")->capture_default_str();
  cmd->add_option("--transfer", args->transfer,
                  "pointmap (g = f at the matched vertex) or fmap (g = Phi2 C Phi1^+ f, clamped "
                  "to [0, 1])")
      ->capture_default_str();
  cmd->add_option("--init", args->init,
                  "aligned (the imitation's map: upright principal axes + ZoomOut; selection by R of "
                  "its functional map) or descriptors (the paper's WKS fit + ZoomOut; selection by "
                  "the spectral-band R of the fit)")
      ->capture_default_str();
  cmd->add_option("--images", args->images_dir,
                  "write a PNG per transfer here (DIR/<skill>_<object>.png): demo function, "
                  "transferred function and ground truth as heat maps");
  cmd->add_option("--image-size", args->image_px, "pixels per mesh panel of --images")->capture_default_str();
  cmd->add_option("--k", args->k0, "eigenfunctions of the fitted map (k0)")->capture_default_str();
  cmd->add_option("--zoomout", args->k_final, "ZoomOut target size")->capture_default_str();
  cmd->add_flag("--no-selection", args->no_selection, "skip the distractor ranking");
  cmd->add_option("--max-distractors", args->max_distractors,
                  "distractor objects for the ranking (0: all)")
      ->capture_default_str();
  cmd->add_option("--meshes", args->meshes,
                  "generated (the clean meshes), scanned (each object alone on the table, scanned by the "
                  "wrist camera with `gift perceive`'s pipeline, noise on; ground truth from the nearest "
                  "true surface point) or both (the two tables and their difference)")
      ->capture_default_str();
  cmd->add_flag("--clean-demo", args->clean_demo,
                "scanned meshes: keep the demo's generated mesh (default: the demo is scanned too)");
  cmd->add_option("--scan-seed", args->scan_seed,
                  "depth-noise seed of the scans (object i of a skill: seed + i)")
      ->capture_default_str();
  cmd->add_option("--scan-views", args->scan_views,
                  "scanned meshes: N views spread over the default arc (0: `gift perceive`'s default views)")
      ->capture_default_str();
  cmd->add_option("--scan-yaw", args->scan_yaw_deg,
                  "scanned meshes: each object placed turned this much about the vertical (deg)")
      ->capture_default_str();
  cmd->callback([args] { run_table1_command(*args); });
}

}  // namespace gift_cli
