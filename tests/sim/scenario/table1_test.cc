#include "sim/scenario/table1.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/core/error.h"
#include "gift/objects/object_catalog.h"
#include "gift/spectral/eigenbasis.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

Table1Options small_options() {
  Table1Options o;
  o.map.k0 = 30;
  o.map.k_final = 50;
  return o;
}

TEST(Table1, SelfTransferIsExact) {
  // The demo onto itself: the map must be (nearly) the identity, so the
  // transferred functions equal the ground truth.
  const gift::GeneratedObject demo = gift::generate_demo_object(gift::ObjectCategory::kBottles);
  const Table1Options options = small_options();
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

TEST(Table1, CommandRejectsBadTransfer) {
  const auto r = gift::testing::run_gift("table1 --skills D4 --transfer magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--transfer 'magic'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sim
