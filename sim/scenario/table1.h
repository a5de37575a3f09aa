// The paper's Table I: accuracy of function transfer (RIF, EIF) from each
// skill's demonstration object to the category's test objects, scored
// against ground truth carried through canonical coordinates
// (gift/objects/ground_truth.h), never through the functional map.
//
// Per skill (D1 blocks, D2 markers, D3 bottles, D4 button boxes):
//   f   = the demo object's primary RIF / EIF (gift/objects/demo_regions.h)
//   g   = f carried to a test object through the estimated map
//         (point map DST -> SRC after ZoomOut, or g = Φ2 C Φ1⁺ f)
//   gt  = carry_function(demo, test, f)
//   e   = |g - gt| per vertex
// MAE = mean over test objects of the per-object vertex mean of e (as in
// the paper); STD = standard deviation of e pooled over all vertices of all
// test objects (the paper's STD exceeds its MAE, which only a per-vertex
// spread does). Total: MAE = mean of the RIF and EIF MAEs, STD pooled over
// both. The symmetry-aware variant replaces gt by the best of the
// category's symmetries per object and function (category_symmetries).
// Time per object: the test object's basis, the map (below) and the
// transfer, wall and process CPU (the demo basis is computed once and cached
// with the skill, as in the method; its time is reported apart). Figures
// are drawn outside the timed part.
//
// Map (Table1Options::init):
//   aligned (default): the map the bench's imitation uses (MatchOptions::init
//     "aligned", gift/pipeline/aligned_map.h): upright principal-axes initial
//     point map (both objects stand on the table: z_O is up), its functional
//     map at k_init, ZoomOut to k_final. Time = test basis + that map.
//   descriptors: the paper's WKS fit at k0 (map_pipeline.h) + ZoomOut, an
//     ablation. Time = test basis + descriptors + fit + ZoomOut.
//
// Selection: for every (demo, test object, distractor) triple, whether
// R(demo->test) > R(demo->distractor), R the diagonal-dominance score of a
// k0 x k0 functional map (gift/fmap/selection_score.h), read from the same
// map the transfer uses, as the imitation selects (ImitationOptions::select):
//   aligned: R(C) (index band) of the functional map of the final point map
//            at k0 (the imitation's "aligned_score");
//   descriptors: the spectral-band R of the fitted C at k0.
// Distractors: the cup, can and box categories.
//
// Meshes (Table1Options::meshes; issues 4 and 6):
//   generated (default): the clean generated meshes, as above;
//   scanned: every object used (the demo too, unless scan_demo = false) is
//     placed alone on the bench table, scanned through the simulated wrist
//     camera by the perception pipeline (the code of `gift perceive`: its
//     default views, depth noise on) and replaced by its reconstructed mesh
//     in the world frame, ground truth from the nearest point of the true
//     surface posed with the true MuJoCo pose (sim/scenario/scanned_object.h).
//     The demo functions are then computed on the scanned demo mesh (the
//     demo is a scan in the real pipeline too) and carried to each scanned
//     test object by carry_function, as on the clean meshes. Objects whose
//     scan fails are left out and listed (scan_failures). No selection
//     figure on the scanned meshes (the distractors are not scanned).
//   both: the two runs, reported side by side with the per-skill difference.
//
// Images (images_dir): one PNG per transfer, DIR/<skill>_<object>.png, one
// row per function: the demo function on the demo mesh, the transferred one
// and the ground truth on the test object, heat maps (viridis over [0, 1]),
// 3/4 view from above, or from below when the demo function lies on the
// underside (the table EIF); sim/viz/function_figure.h.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gift/fmap/map_pipeline.h"
#include "gift/objects/demo_regions.h"
#include "gift/objects/generated_object.h"
#include "gift/pipeline/aligned_map.h"
#include "sim/scenario/scanned_object.h"

namespace sim {

enum class TransferMethod { kPointMap, kFunctionalMap };
enum class MapInit { kAligned, kDescriptors };
enum class MeshSource { kGenerated, kScanned, kBoth };

struct Table1Options {
  std::vector<std::string> skills{"D1", "D2", "D3", "D4"};
  std::string objects_dir;      // empty: generate the objects in memory with `seed`
  std::uint64_t seed = 1;       // generator seed when objects_dir is empty
  int max_test_objects = 0;     // 0: every test object of the category
  TransferMethod transfer = TransferMethod::kPointMap;
  MapInit init = MapInit::kAligned;
  gift::MapPipelineOptions map;  // paper: k0 = 85, ZoomOut to 200
  gift::AlignedMapOptions aligned;  // init kAligned: k_init 20 (ZoomOut target from map.k_final)
  gift::RegionOptions regions;   // lambda_D, lambda_p
  bool selection = true;         // also score demo -> distractor maps
  int max_distractors = 0;       // 0: all distractor objects
  std::string images_dir;        // non-empty: a figure per transfer here (created if missing)
  int image_panel_px = 320;      // side of one mesh panel of a figure
  MeshSource meshes = MeshSource::kGenerated;  // see Meshes above
  bool scan_demo = true;         // scanned run: scan the demo too (false: its generated mesh)
  // Scene, views, camera and noise of the scanned run; the noise seed of the
  // i-th object scanned of a skill is scan.robot.depth_noise.seed + i.
  ScannedObjectOptions scan;
};

struct FunctionScore {
  double mae = 0.0;            // vertex mean of |g - gt|
  double mae_symmetric = 0.0;  // same against the best category symmetry
  Eigen::VectorXd abs_error;   // nV, |g - gt|
  Eigen::VectorXd abs_error_symmetric;
  Eigen::VectorXd transferred;  // nV, g
  Eigen::VectorXd truth;        // nV, gt (plain)
};

struct TransferRecord {  // one test object
  std::string object;
  std::string shape;
  int vertices = 0;
  FunctionScore rif;
  bool has_eif = false;
  FunctionScore eif;
  double time_s = 0.0;      // wall s: basis + the map (+ descriptors and fit) + transfer
  double time_cpu_s = 0.0;  // process CPU s of the same (all threads; less inflated by load)
  double score = 0.0;           // R(C) at k0, index band (aligned: of the final point map's C)
  double score_spectral = 0.0;  // R(C) at k0, spectral band
  double selection = 0.0;       // the one ranked against distractors (see the top)
  std::string image;            // the figure written, if any
  gift::MapTimings timings;
  // Scanned run only (scanned = true): the reconstruction of this object.
  bool scanned = false;
  double scan_s = 0.0;                   // wall s of its scan (scene, views, perception)
  int views_used = 0;
  int true_vertices = 0;                 // vertices of the clean mesh
  double recon_to_true_mean_m = 0.0, recon_to_true_p95_m = 0.0;  // bulges, noise
  double true_to_recon_mean_m = 0.0, true_to_recon_p95_m = 0.0;  // missing parts
  double moved_m = 0.0;                  // true pose vs placement after the scan
  std::vector<std::string> scan_warnings;
};

struct Stat {
  double mae = 0.0;
  double std = 0.0;
};

struct SkillResult {
  std::string skill;
  std::string category;
  std::string demo_object;
  std::string rif_name, eif_name;  // eif_name empty: no EIF (D4)
  double demo_basis_s = 0.0;
  std::vector<TransferRecord> objects;
  Stat rif, eif, total;                          // plain
  Stat rif_symmetric, eif_symmetric, total_symmetric;
  double time_s_mean = 0.0;
  double time_cpu_s_mean = 0.0;
  int selection_triples = 0;  // (this demo, a test object, a distractor) triples scored
  int selection_correct = 0;  // ... where the test object scored higher
  bool scanned = false;       // the run on the scanned meshes
  std::string demo_mesh = "generated";  // "generated" or "scanned"
  TransferRecord demo_scan;   // scanned demo: its scan figures (scanned = true)
  std::vector<std::string> scan_failures;  // "<object>: <why>" for objects left out
  bool has_eif() const { return !eif_name.empty(); }
};

struct SelectionResult {
  int triples = 0;
  int correct = 0;
  double fraction() const { return triples ? double(correct) / triples : 0.0; }
  std::vector<std::string> failures;  // "D1: R(test) = .. <= R(distractor) = .." lines, for the report
};

struct Table1Result {
  std::vector<SkillResult> skills;   // on the generated meshes (empty: meshes = scanned)
  std::vector<SkillResult> scanned;  // on the scanned meshes (empty: meshes = generated)
  SelectionResult selection;
  bool selection_run = false;
  std::string transfer_method;  // "point map" or "functional map"
  std::string init;             // "aligned" or "descriptors"
  std::string selection_score;  // what `selection` is
  int k0 = 0, k_final = 0;
};

using Progress = std::function<void(const std::string&)>;

// The whole table. Throws gift::InputError for an unknown skill, a missing
// objects dir, objects that cannot carry the bases, or an images dir that
// cannot be created or written (checked before any map is computed).
Table1Result run_table1(const Table1Options& options, const Progress& progress = {});

// One demo -> test transfer, scored (what run_table1 does per object).
// demo_basis must be the demo's basis with at least max(k0, k_final) pairs.
TransferRecord evaluate_transfer(const gift::GeneratedObject& demo,
                                 const gift::LaplaceBasis& demo_basis,
                                 const gift::DemoFunction& rif, const gift::DemoFunction* eif,
                                 const gift::GeneratedObject& test, const Table1Options& options);

// The figure of one scored transfer (see Images above), written to path.
// Throws gift::InputError when the file cannot be written.
void write_transfer_figure(const std::string& path, const std::string& skill,
                           const gift::GeneratedObject& demo, const gift::GeneratedObject& test,
                           const gift::DemoFunction& rif, const gift::DemoFunction* eif,
                           const TransferRecord& record, const Table1Options& options);

// Aggregates (MAE, pooled STD) of a skill's records, filled into `skill`.
void aggregate(SkillResult& skill);

// The Markdown table in the paper's layout, ours beside the paper's figures,
// then the symmetry-aware table, the selection figure and the settings;
// with scanned meshes also their tables, the scan figures per object and the
// per-skill difference scanned - generated.
std::string table1_markdown(const Table1Result& result);

// The paper's Table I (total MAE per skill) for comparison.
struct PaperRow {
  const char* skill;
  double rif_mae, rif_std, eif_mae, eif_std, total_mae, total_std, time_s;  // eif < 0: none
};
const std::vector<PaperRow>& paper_table1();

}  // namespace sim
