#include "sim/scenario/table1.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "gift/core/error.h"
#include "gift/fmap/point_map.h"
#include "gift/fmap/transfer.h"
#include "gift/mesh/mesh_geometry.h"
#include "gift/objects/ground_truth.h"
#include "gift/objects/object_catalog.h"
#include "gift/objects/object_category.h"
#include "gift/objects/object_files.h"
#include "gift/spectral/eigenbasis.h"
#include "sim/viz/function_figure.h"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
double process_cpu_s() { return double(std::clock()) / CLOCKS_PER_SEC; }  // all threads

int basis_size(const gift::MapPipelineOptions& map) { return std::max(map.k0, map.k_final); }

std::vector<gift::GeneratedObject> load_category(const gift::CategoryInfo& info,
                                                 const Table1Options& options) {
  if (options.objects_dir.empty()) {
    gift::GenerateOptions generate;
    generate.seed = options.seed;
    return gift::generate_category(info.id, generate);
  }
  return gift::read_generated_category(options.objects_dir, info.name);
}

// The demo's primary function of a kind, or nullptr when it has none.
const gift::DemoFunction* find_primary(const std::vector<gift::DemoFunction>& functions,
                                       gift::FunctionKind kind) {
  for (const auto& f : functions) {
    if (f.primary && f.kind == kind) return &f;
  }
  return nullptr;
}

// A demo -> target map as Table I uses it (see table1.h, Map and Selection).
struct TargetMap {
  std::vector<int> dst_to_src;  // target vertex -> demo vertex
  Eigen::MatrixXd C;            // k_final x k_final (functional-map transfer)
  double score = 0, score_spectral = 0, selection = 0;
  gift::MapTimings timings;
  gift::LaplaceBasis src_basis, dst_basis;
};

// full = false: only what the selection score needs (descriptors: no ZoomOut).
TargetMap map_to_target(const gift::GeneratedObject& demo, const gift::LaplaceBasis& demo_basis,
                        const gift::GeneratedObject& target, gift::LaplaceBasis target_basis,
                        const Table1Options& options, bool full) {
  TargetMap m;
  if (options.init == MapInit::kDescriptors) {
    gift::MapPipelineOptions o = options.map;
    if (!full) o.k_final = o.k0;  // R(C) is read at k0: no ZoomOut needed
    // Bases of max(k0, k_final) pairs also without ZoomOut: the descriptors use every pair.
    const int k = std::min(demo_basis.size(), basis_size(options.map));
    gift::MapPipelineResult r = gift::estimate_map_from_bases(demo_basis.truncated(k), std::move(target_basis), o,
                                                              &demo.mesh, &target.mesh);
    m.dst_to_src = std::move(r.dst_to_src);
    m.C = std::move(r.C);
    m.score = r.score;
    m.score_spectral = r.score_spectral;
    m.selection = r.score_spectral;
    m.timings = r.timings;
    m.src_basis = std::move(r.src_basis);
    m.dst_basis = std::move(r.dst_basis);
    return m;
  }
  const int k = basis_size(options.map);
  gift::check_basis_matches(demo_basis, demo.mesh.num_vertices(), demo.mesh.name);
  gift::check_basis_matches(target_basis, target.mesh.num_vertices(), target.mesh.name);
  if (demo_basis.size() < k || target_basis.size() < k)
    throw gift::InputError("bases of '" + demo.name + "' -> '" + target.name + "'",
                           "have fewer than the " + std::to_string(k) + " eigenpairs the map needs");
  const auto t0 = Clock::now();
  m.src_basis = demo_basis.truncated(k);
  m.dst_basis = std::move(target_basis);
  gift::AlignedMapOptions ao = options.aligned;
  ao.zoomout.k_final = options.map.k_final;
  ao.k_init = std::min(ao.k_init, options.map.k_final);
  m.dst_to_src = gift::aligned_point_map(demo.mesh, m.src_basis, target.mesh, m.dst_basis, ao).dst_to_src;
  m.timings.zoomout_s = seconds_since(t0);
  const int k0 = options.map.k0;
  const Eigen::MatrixXd C0 = gift::functional_map_from_point_map(m.dst_to_src, m.src_basis, m.dst_basis, k0, k0);
  m.score = gift::selection_score(C0, options.map.score);
  m.score_spectral =
      gift::selection_score_spectral(C0, m.src_basis.eigenvalues, m.dst_basis.eigenvalues, options.map.score);
  m.selection = m.score;  // the imitation's "aligned_score"
  if (full && options.transfer == TransferMethod::kFunctionalMap) {
    const int kf = options.map.k_final;
    m.C = gift::functional_map_from_point_map(m.dst_to_src, m.src_basis, m.dst_basis, kf, kf);
  }
  m.timings.total_s = seconds_since(t0);
  return m;
}

FunctionScore score_function(const gift::GeneratedObject& demo, const gift::GeneratedObject& test,
                             const Eigen::VectorXd& f_demo, const Eigen::VectorXd& g_test) {
  FunctionScore s;
  const Eigen::VectorXd gt = gift::carry_function(demo, test, f_demo);
  s.abs_error = (g_test - gt).cwiseAbs();
  s.transferred = g_test;
  s.truth = gt;
  s.mae = gift::mean_absolute_error(g_test, gt);
  int best = 0;
  s.mae_symmetric = gift::symmetric_mean_absolute_error(demo, test, f_demo, g_test, &best);
  const Eigen::Matrix3d S = gift::category_symmetries(demo.category)[best];
  s.abs_error_symmetric = (g_test - gift::carry_function(demo, test, f_demo, S)).cwiseAbs();
  return s;
}

// Mean of per-object MAEs and the standard deviation of the pooled errors.
Stat pooled(const std::vector<const FunctionScore*>& scores, bool symmetric) {
  Stat st;
  if (scores.empty()) return st;
  double sum = 0.0, sum_sq = 0.0;
  long count = 0;
  for (const FunctionScore* s : scores) {
    st.mae += symmetric ? s->mae_symmetric : s->mae;
    const Eigen::VectorXd& e = symmetric ? s->abs_error_symmetric : s->abs_error;
    sum += e.sum();
    sum_sq += e.squaredNorm();
    count += e.size();
  }
  st.mae /= scores.size();
  const double mean = sum / count;
  st.std = std::sqrt(std::max(0.0, sum_sq / count - mean * mean));
  return st;
}

// Creates the directory and checks that a file can be written in it, so a
// bad --images fails before minutes of maps.
void check_images_dir(const std::string& dir) {
  const std::string input = "--images '" + dir + "'";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw gift::InputError(input, "cannot be created as a directory", "give a writable directory");
  const std::filesystem::path probe = std::filesystem::path(dir) / ".table1_write_probe";
  {
    std::ofstream out(probe);
    out << "probe\n";
    if (!out) throw gift::InputError(input, "is not writable", "give a writable directory");
  }
  std::filesystem::remove(probe, ec);
}

// +1 (view from above) or -1 (from below): from below when f is seen more
// than twice as much from there, by sum_i a_i f_i max(0, n_i . e) over the
// two view directions (a side pad is seen about equally from both).
double view_side(const gift::TriangleMesh& mesh, const Eigen::VectorXd& f, const ViewOptions& view) {
  const Eigen::MatrixX3d n = gift::vertex_normals(mesh);
  const Eigen::VectorXd a = gift::lumped_vertex_areas(mesh);
  const double az = view.azimuth_deg * M_PI / 180.0, el = std::abs(view.elevation_deg) * M_PI / 180.0;
  double seen[2] = {0.0, 0.0};
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d e(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                            (side ? -1.0 : 1.0) * std::sin(el));
    for (int i = 0; i < mesh.num_vertices(); ++i) seen[side] += a[i] * f[i] * std::max(0.0, n.row(i).dot(e));
  }
  return seen[1] > 2.0 * seen[0] ? -1.0 : 1.0;  // below only when f is clearly on the underside
}

}  // namespace

void write_transfer_figure(const std::string& path, const std::string& skill,
                           const gift::GeneratedObject& demo, const gift::GeneratedObject& test,
                           const gift::DemoFunction& rif, const gift::DemoFunction* eif,
                           const TransferRecord& record, const Table1Options& options) {
  ViewOptions view;
  view.width_px = view.height_px = options.image_panel_px;
  std::vector<std::pair<const gift::DemoFunction*, const FunctionScore*>> rows = {{&rif, &record.rif}};
  if (eif && record.has_eif) rows.push_back({eif, &record.eif});
  // One figure per view side so that every row is seen from its side; rows
  // are rendered separately and stacked.
  std::vector<Image> parts;
  for (size_t k = 0; k < rows.size(); ++k) {
    const gift::DemoFunction& f = *rows[k].first;
    const FunctionScore& score = *rows[k].second;
    FigureOptions fo;
    fo.view = view;
    const double side = view_side(demo.mesh, f.values, view);
    fo.view.elevation_deg = side * std::abs(view.elevation_deg);
    if (k == 0) {
      fo.title = skill + " " + gift::category_info(demo.category).name + ": " + demo.name + " -> " + test.name + " (" +
                 test.shape + "); map " + (options.init == MapInit::kAligned ? "aligned" : "descriptors") + ", " +
                 (options.transfer == TransferMethod::kPointMap ? "point-map" : "functional-map") + " transfer";
    }
    char caption[200];
    std::snprintf(caption, sizeof caption, "%s: MAE %.3f (symmetry-aware %.3f), seen from %s", f.name.c_str(),
                  score.mae, score.mae_symmetric, side > 0 ? "above" : "below");
    FigureRow row;
    row.caption = caption;
    row.panels = {{&demo.mesh, f.values, "demo " + demo.name},
                  {&test.mesh, score.transferred, "transferred to " + test.name},
                  {&test.mesh, score.truth, "ground truth"}};
    parts.push_back(function_figure({row}, fo));
  }
  int height = 0;
  for (const Image& p : parts) height += p.height;
  Image out(parts.front().width, height, view.background);
  int y0 = 0;
  for (const Image& p : parts) {
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width && x < out.width; ++x) out.set(x, y0 + y, p.pixel(x, y));
    y0 += p.height;
  }
  write_png(out, path);
}

const std::vector<PaperRow>& paper_table1() {
  static const std::vector<PaperRow> rows = {
      {"D1", 0.175, 0.200, 0.201, 0.330, 0.188, 0.265, 4.16},
      {"D2", 0.159, 0.198, 0.170, 0.215, 0.165, 0.206, 7.89},
      {"D3", 0.127, 0.181, 0.061, 0.161, 0.094, 0.171, 5.84},
      {"D4", 0.145, 0.193, -1.0, -1.0, 0.145, 0.193, 11.89},
  };
  return rows;
}

TransferRecord evaluate_transfer(const gift::GeneratedObject& demo,
                                 const gift::LaplaceBasis& demo_basis,
                                 const gift::DemoFunction& rif, const gift::DemoFunction* eif,
                                 const gift::GeneratedObject& test, const Table1Options& options) {
  TransferRecord r;
  r.object = test.name;
  r.shape = test.shape;
  r.vertices = test.mesh.num_vertices();
  r.has_eif = eif != nullptr;

  const auto t0 = Clock::now();
  const double cpu0 = process_cpu_s();
  gift::LaplaceBasis test_basis =
      gift::compute_laplace_basis(test.mesh, basis_size(options.map), options.map.eigen);
  const double basis_s = seconds_since(t0);
  const TargetMap map = map_to_target(demo, demo_basis, test, std::move(test_basis), options, true);

  Eigen::MatrixXd f(demo.mesh.num_vertices(), r.has_eif ? 2 : 1);
  f.col(0) = rif.values;
  if (r.has_eif) f.col(1) = eif->values;
  Eigen::MatrixXd g;
  if (options.transfer == TransferMethod::kPointMap) {
    g = gift::transfer_by_point_map(map.dst_to_src, f);
  } else {
    // Band-limited reconstruction rings past [0, 1]; the functions live there.
    g = gift::transfer_by_functional_map(map.C, map.src_basis, map.dst_basis, f)
            .cwiseMax(0.0)
            .cwiseMin(1.0);
  }
  r.time_s = seconds_since(t0);
  r.time_cpu_s = process_cpu_s() - cpu0;
  r.timings = map.timings;
  r.timings.basis_s = basis_s;
  r.score = map.score;
  r.score_spectral = map.score_spectral;
  r.selection = map.selection;

  r.rif = score_function(demo, test, rif.values, g.col(0));
  if (r.has_eif) r.eif = score_function(demo, test, eif->values, g.col(1));
  return r;
}

void aggregate(SkillResult& skill) {
  std::vector<const FunctionScore*> rif, eif, both;
  double time = 0.0, cpu = 0.0;
  for (const TransferRecord& r : skill.objects) {
    rif.push_back(&r.rif);
    both.push_back(&r.rif);
    if (r.has_eif) {
      eif.push_back(&r.eif);
      both.push_back(&r.eif);
    }
    time += r.time_s;
    cpu += r.time_cpu_s;
  }
  skill.time_s_mean = skill.objects.empty() ? 0.0 : time / skill.objects.size();
  skill.time_cpu_s_mean = skill.objects.empty() ? 0.0 : cpu / skill.objects.size();
  for (bool symmetric : {false, true}) {
    Stat& s_rif = symmetric ? skill.rif_symmetric : skill.rif;
    Stat& s_eif = symmetric ? skill.eif_symmetric : skill.eif;
    Stat& s_total = symmetric ? skill.total_symmetric : skill.total;
    s_rif = pooled(rif, symmetric);
    s_eif = pooled(eif, symmetric);
    s_total = pooled(both, symmetric);
    // Total MAE: mean of the function MAEs (the paper's totals are exactly that).
    s_total.mae = eif.empty() ? s_rif.mae : 0.5 * (s_rif.mae + s_eif.mae);
  }
}

namespace {

// The transfers of one skill from objects[0] (the demo) to objects[1..]
// (already truncated to the test objects used); figures named with `tag`.
SkillResult run_skill(const std::string& skill_name, const gift::CategoryInfo& info,
                      const std::vector<gift::GeneratedObject>& objects, const Table1Options& options,
                      const std::string& tag, const std::function<void(const std::string&)>& say,
                      gift::LaplaceBasis* demo_basis_out) {
  const gift::GeneratedObject& demo = objects.front();
  const std::vector<gift::DemoFunction> functions = gift::demo_functions(demo, options.regions);
  const gift::DemoFunction* rif = find_primary(functions, gift::FunctionKind::kRif);
  const gift::DemoFunction* eif = find_primary(functions, gift::FunctionKind::kEif);
  if (!rif) throw gift::InputError("demo object '" + demo.name + "'", "has no primary RIF");

  SkillResult skill;
  skill.skill = skill_name;
  skill.category = info.name;
  skill.demo_object = demo.name;
  skill.rif_name = rif->name;
  skill.eif_name = eif ? eif->name : "";
  say(skill_name + tag + ": basis of demo " + demo.name);
  const auto t0 = Clock::now();
  gift::LaplaceBasis demo_basis =
      gift::compute_laplace_basis(demo.mesh, basis_size(options.map), options.map.eigen);
  skill.demo_basis_s = seconds_since(t0);

  const size_t n_test = objects.size() - 1;
  for (size_t i = 1; i <= n_test; ++i) {
    say(skill_name + tag + ": " + demo.name + " -> " + objects[i].name + " (" + std::to_string(i) + "/" +
        std::to_string(n_test) + ")");
    skill.objects.push_back(evaluate_transfer(demo, demo_basis, *rif, eif, objects[i], options));
    if (!options.images_dir.empty()) {
      TransferRecord& r = skill.objects.back();
      r.image = (std::filesystem::path(options.images_dir) / (skill_name + "_" + r.object + tag + ".png")).string();
      write_transfer_figure(r.image, skill_name, demo, objects[i], *rif, eif, r, options);
    }
  }
  aggregate(skill);
  if (demo_basis_out) *demo_basis_out = std::move(demo_basis);
  return skill;
}

// The scan figures of one object, into a record.
void fill_scan(TransferRecord& r, const ScannedObject& s, const gift::GeneratedObject& clean) {
  r.scanned = true;
  r.scan_s = s.scan_s;
  r.views_used = s.views_used;
  r.true_vertices = clean.mesh.num_vertices();
  r.recon_to_true_mean_m = s.recon_to_true_mean_m;
  r.recon_to_true_p95_m = s.recon_to_true_p95_m;
  r.true_to_recon_mean_m = s.true_to_recon_mean_m;
  r.true_to_recon_p95_m = s.true_to_recon_p95_m;
  r.moved_m = s.moved_m;
  r.scan_warnings = s.warnings;
}

std::string mm(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", 1000 * m);
  return b;
}

}  // namespace

Table1Result run_table1(const Table1Options& options, const Progress& progress) {
  auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  if (options.skills.empty()) throw gift::InputError("--skills", "names no skill", "e.g. D1,D3");
  const bool generated = options.meshes != MeshSource::kScanned;
  const bool scanned = options.meshes != MeshSource::kGenerated;
  Table1Result result;
  result.transfer_method =
      options.transfer == TransferMethod::kPointMap ? "point map" : "functional map";
  result.k0 = options.map.k0;
  result.k_final = options.map.k_final;
  result.init = options.init == MapInit::kAligned ? "aligned" : "descriptors";
  result.selection_score = options.init == MapInit::kAligned
                               ? "R(C) at k0 (index band) of the final point map's functional map"
                               : "spectral-band R(C) of the fitted map at k0";
  for (const std::string& s : options.skills) gift::category_by_skill(s);  // unknown skill: before any work
  if (!options.images_dir.empty()) check_images_dir(options.images_dir);

  // Distractor bases at k0, shared by all skills (selection only, generated meshes).
  std::vector<gift::GeneratedObject> distractors;
  std::vector<gift::LaplaceBasis> distractor_bases;
  if (options.selection && generated) {
    for (const gift::CategoryInfo& info : gift::all_categories()) {
      if (!info.skill.empty()) continue;
      for (auto& object : load_category(info, options)) distractors.push_back(std::move(object));
    }
    if (options.max_distractors > 0 && int(distractors.size()) > options.max_distractors) {
      distractors.resize(options.max_distractors);
    }
    for (size_t i = 0; i < distractors.size(); ++i) {
      say("basis of distractor " + distractors[i].name + " (" + std::to_string(i + 1) + "/" +
          std::to_string(distractors.size()) + ")");
      // As many eigenpairs as a test object's: the aligned map's ZoomOut needs
      // k_final, and the WKS descriptors of the paper's fit depend on the
      // basis size (a k0 basis here against the k_final bases of the test
      // objects gave the distractors other descriptors: 77.5 % instead of 79.2 %).
      distractor_bases.push_back(
          gift::compute_laplace_basis(distractors[i].mesh, basis_size(options.map), options.map.eigen));
    }
    result.selection_run = true;
  }

  for (const std::string& skill_name : options.skills) {
    const gift::CategoryInfo& info = gift::category_by_skill(skill_name);
    std::vector<gift::GeneratedObject> objects = load_category(info, options);
    if (objects.size() < 2 || !objects.front().demonstration) {
      throw gift::InputError("objects of category '" + info.name + "'",
                             "need a demonstration object and at least one test object",
                             "run `gift objects generate --out DIR`");
    }
    size_t n_test = objects.size() - 1;
    if (options.max_test_objects > 0) n_test = std::min<size_t>(n_test, options.max_test_objects);
    objects.resize(n_test + 1);

    if (generated) {
      gift::LaplaceBasis demo_basis;
      SkillResult skill = run_skill(skill_name, info, objects, options, "", say, &demo_basis);
      const gift::GeneratedObject& demo = objects.front();
      if (options.selection) {
        for (size_t d = 0; d < distractors.size(); ++d) {
          say(skill_name + ": selection, " + demo.name + " -> distractor " + distractors[d].name);
          const double distractor_score =
              map_to_target(demo, demo_basis, distractors[d], distractor_bases[d], options, false).selection;
          for (const TransferRecord& r : skill.objects) {
            ++result.selection.triples;
            ++skill.selection_triples;
            if (r.selection > distractor_score) {
              ++result.selection.correct;
              ++skill.selection_correct;
            } else {
              char line[256];
              std::snprintf(line, sizeof line, "%s: R(%s) = %.4f <= R(%s) = %.4f", skill_name.c_str(),
                            r.object.c_str(), r.selection, distractors[d].name.c_str(), distractor_score);
              result.selection.failures.push_back(line);
            }
          }
        }
      }
      result.skills.push_back(std::move(skill));
    }

    if (scanned) {
      // Scan the demo (unless scan_demo is off) and the test objects.
      std::vector<gift::GeneratedObject> scans;
      std::vector<ScannedObject> records;  // parallel to scans (demo: empty record if not scanned)
      std::vector<const gift::GeneratedObject*> clean;
      std::vector<std::string> failures;
      for (size_t i = 0; i < objects.size(); ++i) {
        if (i == 0 && !options.scan_demo) {
          scans.push_back(objects[0]);
          records.emplace_back();
          clean.push_back(&objects[0]);
          continue;
        }
        ScannedObjectOptions so = options.scan;
        so.robot.depth_noise.seed = options.scan.robot.depth_noise.seed + i;
        say(skill_name + " (scanned): scanning " + objects[i].name + (i == 0 ? " (demo)" : "") + " (" +
            std::to_string(i + 1) + "/" + std::to_string(objects.size()) + ")");
        ScannedObject s = scan_generated_object(objects[i], so);
        if (!s.ok) {
          std::string why = s.warnings.empty() ? "no mesh" : s.warnings.back();
          failures.push_back(objects[i].name + ": " + why);
          say(skill_name + " (scanned): " + objects[i].name + " failed: " + why);
          if (i == 0) break;  // no demo, no transfers
          continue;
        }
        char line[200];
        std::snprintf(line, sizeof line, "%s: %d vertices, %.1f s, recon->true %.2f mm mean, true->recon %.2f mm mean / %.2f mm p95",
                      objects[i].name.c_str(), s.object.mesh.num_vertices(), s.scan_s, 1000 * s.recon_to_true_mean_m,
                      1000 * s.true_to_recon_mean_m, 1000 * s.true_to_recon_p95_m);
        say(skill_name + " (scanned): " + line);
        scans.push_back(std::move(s.object));
        records.push_back(std::move(s));
        clean.push_back(&objects[i]);
      }
      SkillResult skill;
      const bool demo_ok = !scans.empty() && scans.front().demonstration;
      if (demo_ok && scans.size() >= 2) {
        skill = run_skill(skill_name, info, scans, options, "_scanned", say, nullptr);
        for (size_t i = 1; i < scans.size(); ++i) fill_scan(skill.objects[i - 1], records[i], *clean[i]);
      } else {
        skill.skill = skill_name;
        skill.category = info.name;
        skill.demo_object = objects.front().name;
      }
      skill.scanned = true;
      skill.demo_mesh = options.scan_demo ? "scanned" : "generated";
      if (options.scan_demo && demo_ok) {
        skill.demo_scan.object = objects.front().name;
        skill.demo_scan.vertices = scans.front().mesh.num_vertices();
        fill_scan(skill.demo_scan, records.front(), objects.front());
      }
      skill.scan_failures = failures;
      result.scanned.push_back(std::move(skill));
    }
  }
  return result;
}

std::string table1_markdown(const Table1Result& result) {
  std::map<std::string, const PaperRow*> paper;
  for (const PaperRow& row : paper_table1()) paper[row.skill] = &row;
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", v);
    return std::string(b);
  };
  auto paper_pair = [&](double mae, double std) {
    return mae < 0 ? std::string("- | -") : num(mae) + " | " + num(std);
  };
  std::ostringstream out;
  const auto tables = [&](const std::vector<SkillResult>& skills, const std::string& on) {
  for (bool symmetric : {false, true}) {
    out << (symmetric ? "\n### Table I" + on + ", symmetry-aware (best category symmetry per object and "
                        "function)\n\n"
                      : "### Table I" + on + ": function transfer, ours | paper\n\n");
    out << "| Skill | RIF MAE | RIF STD | EIF MAE | EIF STD | Total MAE | Total STD | Time (s) "
           "| Paper RIF MAE | STD | Paper EIF MAE | STD | Paper total MAE | STD | Paper time (s) "
           "|\n";
    out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SkillResult& s : skills) {
      if (s.objects.empty()) {
        out << "| " << s.skill << " | no object (scans failed) | | | | | | | | | | | | | |\n";
        continue;
      }
      const Stat& rif = symmetric ? s.rif_symmetric : s.rif;
      const Stat& eif = symmetric ? s.eif_symmetric : s.eif;
      const Stat& total = symmetric ? s.total_symmetric : s.total;
      out << "| " << s.skill << " | " << num(rif.mae) << " | " << num(rif.std) << " | "
          << (s.has_eif() ? num(eif.mae) + " | " + num(eif.std) : std::string("- | -")) << " | "
          << num(total.mae) << " | " << num(total.std) << " | " << num(s.time_s_mean) << " | ";
      const auto it = paper.find(s.skill);
      if (it != paper.end()) {
        const PaperRow& p = *it->second;
        out << paper_pair(p.rif_mae, p.rif_std) << " | " << paper_pair(p.eif_mae, p.eif_std)
            << " | " << paper_pair(p.total_mae, p.total_std) << " | " << num(p.time_s) << " |\n";
      } else {
        out << "- | - | - | - | - | - | - |\n";
      }
    }
  }
  out << "\n### Per object\n\n| Skill | Object | Shape | Vertices | RIF MAE | EIF MAE | "
         "Total MAE (sym.) | R(C) index / spectral | Time (s) | CPU (s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SkillResult& s : skills) {
    for (const TransferRecord& r : s.objects) {
      const double total = r.has_eif ? 0.5 * (r.rif.mae + r.eif.mae) : r.rif.mae;
      const double total_sym =
          r.has_eif ? 0.5 * (r.rif.mae_symmetric + r.eif.mae_symmetric) : r.rif.mae_symmetric;
      out << "| " << s.skill << " | " << r.object << " | " << r.shape << " | " << r.vertices
          << " | " << num(r.rif.mae) << " | " << (r.has_eif ? num(r.eif.mae) : "-") << " | "
          << num(total) << " (" << num(total_sym) << ") | " << num(r.score) << " / "
          << num(r.score_spectral) << " | "
          << num(r.time_s) << " | " << num(r.time_cpu_s) << " |\n";
    }
  }
  out << "\n";
  };
  if (!result.skills.empty()) tables(result.skills, "");
  if (!result.scanned.empty()) {
    if (!result.skills.empty()) out << "\n";
    out << "## On meshes reconstructed from wrist depth renders (scanned)\n\n"
        << "Each object alone on the table, scanned by `gift perceive`'s pipeline (default views, depth "
           "noise on); ground truth per reconstructed vertex from the nearest point of the true surface "
           "at the true MuJoCo pose. Demo mesh: "
        << result.scanned.front().demo_mesh << ".\n\n";
    tables(result.scanned, " (scanned meshes)");
    out << "### Scans\n\n| Skill | Object | Vertices (true) | Views | recon->true mean / p95 (mm) | "
           "true->recon mean / p95 (mm) | Moved (mm) | Scan (s) | Warnings |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const SkillResult& s : result.scanned) {
      std::vector<const TransferRecord*> rows;
      if (s.demo_scan.scanned) rows.push_back(&s.demo_scan);
      for (const TransferRecord& r : s.objects) rows.push_back(&r);
      for (const TransferRecord* r : rows) {
        std::string warnings;
        for (const std::string& w : r->scan_warnings) warnings += (warnings.empty() ? "" : "; ") + w;
        out << "| " << s.skill << " | " << r->object << (r == &s.demo_scan ? " (demo)" : "") << " | " << r->vertices
            << " (" << r->true_vertices << ") | " << r->views_used << " | " << mm(r->recon_to_true_mean_m) << " / "
            << mm(r->recon_to_true_p95_m) << " | " << mm(r->true_to_recon_mean_m) << " / "
            << mm(r->true_to_recon_p95_m) << " | " << mm(r->moved_m) << " | " << num(r->scan_s) << " | "
            << warnings << " |\n";
      }
      for (const std::string& f : s.scan_failures) out << "| " << s.skill << " | left out: " << f << " | | | | | | | |\n";
    }
    out << "\n";
  }
  if (!result.skills.empty() && !result.scanned.empty()) {
    out << "### Scanned - generated (total MAE target |difference| <= 0.03, issue 6)\n\n"
           "| Skill | RIF MAE gen. | scanned | diff | EIF MAE gen. | scanned | diff | Total MAE gen. | scanned | "
           "diff | Within 0.03 |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SkillResult& g : result.skills) {
      for (const SkillResult& c : result.scanned) {
        if (c.skill != g.skill) continue;
        if (c.objects.empty()) {
          out << "| " << g.skill << " | " << num(g.rif.mae) << " | - | - | | | | " << num(g.total.mae)
              << " | - | - | no scanned object |\n";
          continue;
        }
        const auto diff = [&](double a, double b) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%+.3f", b - a);
          return std::string(buf);
        };
        out << "| " << g.skill << " | " << num(g.rif.mae) << " | " << num(c.rif.mae) << " | "
            << diff(g.rif.mae, c.rif.mae) << " | "
            << (g.has_eif() ? num(g.eif.mae) + " | " + num(c.eif.mae) + " | " + diff(g.eif.mae, c.eif.mae)
                            : std::string("- | - | -"))
            << " | " << num(g.total.mae) << " | " << num(c.total.mae) << " | " << diff(g.total.mae, c.total.mae)
            << " | " << (std::abs(c.total.mae - g.total.mae) <= 0.03 ? "yes" : "no")
            << (c.objects.size() != g.objects.size()
                    ? " (" + std::to_string(c.objects.size()) + " of " + std::to_string(g.objects.size()) +
                          " objects scanned)"
                    : std::string())
            << " |\n";
      }
    }
    out << "\n";
  }
  if (result.selection_run && !result.skills.empty()) {
    char b[400];
    std::snprintf(b, sizeof b,
                  "Selection: %d of %d (demo, test object, distractor) triples rank the test "
                  "object above the distractor by %s (%.1f %%; target >= 95 %%).\n",
                  result.selection.correct, result.selection.triples, result.selection_score.c_str(),
                  100.0 * result.selection.fraction());
    out << b;
    for (const SkillResult& s : result.skills) {
      std::snprintf(b, sizeof b, "- %s: %d of %d\n", s.skill.c_str(), s.selection_correct, s.selection_triples);
      out << b;
    }
    if (!result.selection.failures.empty()) {
      out << "\nSelection failures (test object at or below a distractor):\n\n";
      for (const std::string& f : result.selection.failures) out << "- " << f << "\n";
      out << "\n";
    }
  }
  out << "Settings: map " << result.init
      << (result.init == "aligned" ? " (upright principal axes + ZoomOut, as the imitation)"
                                   : " (WKS descriptor fit at k0 + ZoomOut, the paper)")
      << ", transfer by " << result.transfer_method << ", k0 = " << result.k0
      << ", ZoomOut to " << result.k_final
      << "; time per object = its basis + the map + transfer (demo basis cached: ";
  const std::vector<SkillResult>& timed = result.skills.empty() ? result.scanned : result.skills;
  for (size_t i = 0; i < timed.size(); ++i) {
    out << (i ? ", " : "") << timed[i].skill << " " << num(timed[i].demo_basis_s)
        << " s";
  }
  out << ").\nMean time per object" << (result.skills.empty() ? " (scanned meshes, scan excluded)" : "")
      << ", wall / process CPU (all threads) s:";
  for (const SkillResult& s : timed)
    out << " " << s.skill << " " << num(s.time_s_mean) << " / " << num(s.time_cpu_s_mean) << ";";
  out << " wall time is inflated when the machine is loaded.\n";
  return out.str();
}

}  // namespace sim
