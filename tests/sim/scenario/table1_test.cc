#include "sim/scenario/table1.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/objects/object_catalog.h"
#include "gift/spectral/eigenbasis.h"
#include "sim/viz/image.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

Table1Options small_options() {
  Table1Options o;
  o.map.k0 = 30;
  o.map.k_final = 50;
  return o;
}

// The demo onto itself: the map must be (nearly) the identity, so the
// transferred functions equal the ground truth, with either map init.
void expect_self_transfer_exact(MapInit init) {
  const gift::GeneratedObject demo = gift::generate_demo_object(gift::ObjectCategory::kBottles);
  Table1Options options = small_options();
  options.init = init;
  const gift::LaplaceBasis basis = gift::compute_laplace_basis(demo.mesh, 50);
  const auto functions = gift::demo_functions(demo, options.regions);
  const gift::DemoFunction* rif = nullptr;
  const gift::DemoFunction* eif = nullptr;
  for (const auto& f : functions) {
    if (f.primary && f.kind == gift::FunctionKind::kRif) rif = &f;
    if (f.primary && f.kind == gift::FunctionKind::kEif) eif = &f;
  }
  ASSERT_TRUE(rif && eif);
  const TransferRecord r = evaluate_transfer(demo, basis, *rif, eif, demo, options);
  EXPECT_LT(r.rif.mae, 0.01);
  EXPECT_LT(r.eif.mae, 0.01);
  EXPECT_LE(r.rif.mae_symmetric, r.rif.mae + 1e-12);
  EXPECT_EQ(r.vertices, demo.mesh.num_vertices());
  EXPECT_GT(r.time_s, 0.0);
  EXPECT_EQ(r.rif.transferred.size(), demo.mesh.num_vertices());
  EXPECT_LT((r.rif.transferred - r.rif.truth).cwiseAbs().mean(), 0.01);
  // The identity map is the most diagonal one there is.
  EXPECT_GT(r.selection, init == MapInit::kAligned ? 0.9 : 0.5);
}

TEST(Table1, SelfTransferIsExactAligned) { expect_self_transfer_exact(MapInit::kAligned); }
TEST(Table1, SelfTransferIsExactDescriptors) { expect_self_transfer_exact(MapInit::kDescriptors); }

TEST(Table1, ImagesAreWrittenPerTransfer) {
  Table1Options o = small_options();
  o.skills = {"D4"};
  o.max_test_objects = 1;
  o.selection = false;
  o.images_dir = ::testing::TempDir() + "/table1_images";
  o.image_panel_px = 96;
  const Table1Result result = run_table1(o);
  ASSERT_EQ(result.skills.size(), 1u);
  ASSERT_EQ(result.skills[0].objects.size(), 1u);
  const TransferRecord& r = result.skills[0].objects[0];
  EXPECT_EQ(r.image, o.images_dir + "/D4_" + r.object + ".png");
  const Image im = read_png(r.image);
  EXPECT_EQ(im.width, 3 * 96 + 80);  // demo, transferred, ground truth + colour bar
  EXPECT_EQ(im.height, 36 + 26 + 96 + 24);  // title + one row (D4 has no EIF)
  // The button RIF is hot (viridis' green to yellow, t >~ 0.6) on the demo
  // panel's button and cold (purple to blue) on the rest of the box.
  int hot = 0, cold = 0;
  for (int y = 36 + 26; y < 36 + 26 + 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const Rgb c = im.pixel(x, y);
      hot += c[1] > 140 && c[1] > c[2] + 20;
      cold += c[2] > c[1] && c[0] < 120;
    }
  EXPECT_GT(hot, 5);
  EXPECT_GT(cold, 200);
  std::filesystem::remove_all(o.images_dir);
}

TEST(Table1, UnwritableImagesDirFailsBeforeAnyMap) {
  const std::string file = ::testing::TempDir() + "/table1_not_a_dir";
  { std::ofstream(file) << "x"; }
  Table1Options o = small_options();
  o.skills = {"D4"};
  o.images_dir = file + "/images";  // under a regular file: cannot be created, even as root
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_table1(o);
    FAIL() << "no error";
  } catch (const gift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--images '" + o.images_dir + "'"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  const auto r = gift::testing::run_gift("table1 --skills D4 --images " + o.images_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--images"), std::string::npos) << r.err;
  std::remove(file.c_str());
}

FunctionScore score_of(std::vector<double> errors) {
  FunctionScore s;
  s.abs_error = Eigen::Map<Eigen::VectorXd>(errors.data(), errors.size());
  s.abs_error_symmetric = s.abs_error / 2.0;
  s.mae = s.abs_error.mean();
  s.mae_symmetric = s.mae / 2.0;
  return s;
}

TEST(Table1, AggregatesAsThePaper) {
  SkillResult skill;
  skill.eif_name = "eif_table";
  TransferRecord a, b;
  a.rif = score_of({0.0, 1.0});  // MAE 0.5
  b.rif = score_of({0.0, 0.0});  // MAE 0
  a.eif = score_of({1.0, 1.0});
  b.eif = score_of({0.0, 0.0});
  a.has_eif = b.has_eif = true;
  a.time_s = 1.0;
  b.time_s = 3.0;
  skill.objects = {a, b};
  aggregate(skill);
  EXPECT_DOUBLE_EQ(skill.rif.mae, 0.25);                 // mean of per-object MAEs
  EXPECT_NEAR(skill.rif.std, std::sqrt(3.0) / 4.0, 1e-12);  // pooled {0,1,0,0}
  EXPECT_DOUBLE_EQ(skill.eif.mae, 0.5);
  EXPECT_DOUBLE_EQ(skill.eif.std, 0.5);
  EXPECT_DOUBLE_EQ(skill.total.mae, 0.375);              // mean of RIF and EIF MAE
  EXPECT_NEAR(skill.total.std, std::sqrt(15.0) / 8.0, 1e-12);  // pooled 8 errors, mean 3/8
  EXPECT_DOUBLE_EQ(skill.rif_symmetric.mae, 0.125);
  EXPECT_DOUBLE_EQ(skill.time_s_mean, 2.0);
}

TEST(Table1, UnknownSkillIsBadInput) {
  Table1Options o = small_options();
  o.skills = {"D9"};
  o.selection = false;
  EXPECT_THROW(run_table1(o), gift::InputError);
}

TEST(Table1, CommandWritesTheJsonContract) {
  const std::string json = ::testing::TempDir() + "/table1_smoke.json";
  const auto r = gift::testing::run_gift(
      "table1 --skills D4 --max-objects 1 --max-distractors 1 --k 30 --zoomout 40 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| D4 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.145"), std::string::npos);  // the paper's figure beside ours
  EXPECT_NE(r.out.find("Selection: "), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(gift::testing::read_file(json));
  ASSERT_TRUE(j.contains("D4"));
  for (const char* key : {"rif_mae", "rif_std", "total_mae", "total_std", "time_s"}) {
    EXPECT_TRUE(j["D4"][key].is_number()) << key;
  }
  EXPECT_TRUE(j["D4"]["eif_mae"].is_null());
  EXPECT_TRUE(j["D4"]["eif_std"].is_null());
  EXPECT_EQ(j["D4"]["objects"], 1);
  EXPECT_GE(j["D4"]["rif_mae"].get<double>(), 0.0);
  EXPECT_LE(j["D4"]["rif_mae"].get<double>(), 1.0);
  std::remove(json.c_str());
}

TEST(Table1, CommandRejectsBadInit) {
  const auto r = gift::testing::run_gift("table1 --skills D4 --init magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--init 'magic'"), std::string::npos) << r.err;
}

TEST(Table1, CommandRejectsBadTransfer) {
  const auto r = gift::testing::run_gift("table1 --skills D4 --transfer magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--transfer 'magic'"), std::string::npos) << r.err;
}

// Scanned meshes (OSMesa renders, seconds per object): one skill, one test
// object. The generated table is the same as without scans; the scanned one
// is computed on reconstructed meshes that differ from the clean ones.
TEST(Table1, ScannedMeshesBesideGenerated) {
  Table1Options o = small_options();
  o.skills = {"D3"};
  o.max_test_objects = 1;
  o.selection = false;
  o.scan.robot.camera_options.width = 320;  // a quicker scan than gift perceive's 640 x 480
  o.scan.robot.camera_options.height = 240;
  const Table1Result generated_only = run_table1(o);
  o.meshes = MeshSource::kBoth;
  std::vector<std::string> progress;
  const Table1Result both = run_table1(o, [&](const std::string& m) { progress.push_back(m); });
  ASSERT_EQ(both.skills.size(), 1u);
  ASSERT_EQ(both.scanned.size(), 1u);
  ASSERT_TRUE(generated_only.scanned.empty());
  // The generated run is untouched by the option.
  EXPECT_DOUBLE_EQ(both.skills[0].rif.mae, generated_only.skills[0].rif.mae);
  EXPECT_DOUBLE_EQ(both.skills[0].eif.mae, generated_only.skills[0].eif.mae);
  const SkillResult& s = both.scanned[0];
  ASSERT_EQ(s.objects.size(), 1u) << (s.scan_failures.empty() ? "" : s.scan_failures[0]);
  EXPECT_TRUE(s.scanned);
  EXPECT_EQ(s.demo_mesh, "scanned");
  EXPECT_TRUE(s.demo_scan.scanned);
  const TransferRecord& r = s.objects[0];
  EXPECT_EQ(r.object, both.skills[0].objects[0].object);
  EXPECT_TRUE(r.scanned);
  EXPECT_GE(r.views_used, 3);
  EXPECT_NE(r.vertices, r.true_vertices);  // the remeshed reconstruction, not the clean mesh
  EXPECT_LT(r.recon_to_true_mean_m, 0.003);
  EXPECT_LT(r.true_to_recon_mean_m, 0.004);
  EXPECT_LT(r.moved_m, 0.002);  // held during the scan
  EXPECT_EQ(r.rif.truth.size(), r.vertices);
  EXPECT_GE(r.rif.truth.minCoeff(), 0.0);
  EXPECT_LE(r.rif.truth.maxCoeff(), 1.0);
  EXPECT_GT(r.rif.truth.sum(), 1.0);  // the ground-truth region exists on the scan
  EXPECT_GT(r.eif.truth.sum(), 1.0);
  // A sanity bound only (the 0.03 is measured by the command on all objects).
  EXPECT_LT(std::abs(s.total.mae - both.skills[0].total.mae), 0.15);
  bool scanning_said = false;
  for (const std::string& m : progress) scanning_said |= m.find("scanning") != std::string::npos;
  EXPECT_TRUE(scanning_said);
  const std::string md = table1_markdown(both);
  EXPECT_NE(md.find("(scanned meshes)"), std::string::npos);
  EXPECT_NE(md.find("### Scanned - generated"), std::string::npos);
  EXPECT_NE(md.find("(demo)"), std::string::npos);
}

TEST(Table1, CommandReportsScannedBesideGenerated) {
  const std::string json = ::testing::TempDir() + "/table1_scanned.json";
  const auto r = gift::testing::run_gift(
      "table1 --skills D4 --max-objects 1 --no-selection --k 30 --zoomout 40 --meshes both --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("scanning"), std::string::npos) << r.err;  // progress on stderr
  const nlohmann::json j = nlohmann::json::parse(gift::testing::read_file(json));
  ASSERT_TRUE(j.contains("D4"));
  ASSERT_TRUE(j.contains("scanned"));
  ASSERT_TRUE(j["scanned"].contains("D4"));
  for (const auto& [key, value] : j["D4"].items()) EXPECT_TRUE(j["scanned"]["D4"].contains(key)) << key;
  EXPECT_TRUE(j["scanned"]["D4"]["total_mae"].is_number());
  EXPECT_TRUE(j["scanned"]["D4"]["eif_mae"].is_null());
  EXPECT_FALSE(j["D4"].contains("demo_mesh"));  // the existing keys keep their meaning
  const double diff = j["scanned_minus_generated"]["D4"]["total_mae"].get<double>();
  EXPECT_NEAR(diff, j["scanned"]["D4"]["total_mae"].get<double>() - j["D4"]["total_mae"].get<double>(), 1e-12);
  std::remove(json.c_str());
}

TEST(Table1, CommandRejectsBadMeshes) {
  const auto r = gift::testing::run_gift("table1 --skills D4 --meshes photos");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--meshes 'photos'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sim
