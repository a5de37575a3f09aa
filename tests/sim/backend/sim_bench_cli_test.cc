// `gift sim bench`: the figures it promises, printed and as JSON.
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"

namespace sim {
namespace {

TEST(SimBenchCli, PrintsAndWritesEveryFigure) {
  const std::string json = ::testing::TempDir() + "/sim_bench.json";
  const auto r = gift::testing::run_gift("sim bench --repeats 1 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(gift::testing::read_file(json));
  for (const char* key : {"rtf_free", "rtf_contact", "slip_mm", "track_err_mm", "track_err_deg",
                          "render_depth_ms", "deterministic"}) {
    EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  EXPECT_TRUE(j["deterministic"].get<bool>());
  // Accuracy figures do not depend on the machine's speed.
  EXPECT_LE(j["slip_mm"].get<double>(), 5.0);
  EXPECT_LE(j["track_err_mm"].get<double>(), 2.0);
  EXPECT_LE(j["track_err_deg"].get<double>(), 0.5);
  EXPECT_GT(j["rtf_free"].get<double>(), 0.0);
  std::remove(json.c_str());
}

}  // namespace
}  // namespace sim
