// Issue 9's done-when check: `gift imitate` of one D4 trial (oracle
// perception: physics only, no OSMesa) through --backend
// tcp://127.0.0.1:PORT of a `gift sim serve --scenarios --objects` process
// gives the in-process result: the same verdict, figures, selection,
// goals and final robot state (bit-identical JSON except wall times).
// Also: a plain `gift sim serve SCENE` refuses scored trials with a reason,
// `gift run --jobs 2` with an endpoint and `gift demo record --backend`
// to nobody are refused. Not `fast`
// (processes, two imitations of ~10 s each). And `gift bench backend`, small.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/remote/server_process.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/sim/remote/remote_test_support.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using gift::testing::read_file;
using gift::testing::run_gift;
using nlohmann::json;

const std::string kSource = GIFT_SOURCE_DIR;
const std::string kScenario = testing::scenario_path("d4_button.yaml");

using testing::objects_dir;  // tests/sim/scenario/scenario_test_support.h

std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "/gift_backend_trial_" + std::to_string(::getpid()) + "_" + name;
}

std::string keys_dir() { return sim::testing::test_keys_dir("backend_trial"); }

std::string d4_skill() {
  static const std::string path = [] {
    const std::string p = tmp("d4.json");
    const auto r = run_gift("demo record " + kScenario + " --out " + p + " --objects " + objects_dir() +
                            " --perception oracle");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return path;
}

// Everything but the wall-clock figures and the backend name.
json comparable(json j) {
  j.erase("stage_s");
  j["details"].erase("backend");
  j["details"].erase("profile");  // CPU and scan timings
  for (json& m : j["details"]["matches"]) m.erase("map_s");
  return j;
}

TEST(BackendTrial, RemoteImitationMatchesInProcess) {
  ASSERT_TRUE(fs::exists(objects_dir() + "/objects.txt")) << "build gift_objects first";
  const std::string skill = d4_skill();
  const std::string args = "imitate " + skill + " " + kScenario + " --object button_boxes_02 --seed 4 --objects " +
                           objects_dir() + " --perception oracle --json ";
  const auto local = run_gift(args + tmp("local.json"));
  ASSERT_EQ(local.exit_code, 0) << local.out << local.err;  // the trial succeeds in process

  ServerProcess server(GIFT_BIN, {kSource + "/scenes/table.xml", "--scenarios", kSource + "/scenarios", "--objects",
                                  objects_dir(), "--bind", "tcp://127.0.0.1:*", "--keys", keys_dir()});
  const auto remote = run_gift(args + tmp("remote.json") + " --backend " + server.endpoint() + " --keys " + keys_dir());
  ASSERT_EQ(remote.exit_code, 0) << remote.out << remote.err;

  const json a = json::parse(read_file(tmp("local.json")));
  const json b = json::parse(read_file(tmp("remote.json")));
  EXPECT_EQ(a["details"]["backend"], "sim");
  EXPECT_EQ(b["details"]["backend"], server.endpoint());
  EXPECT_TRUE(b["success"].get<bool>());
  EXPECT_EQ(b["selected_object"], a["selected_object"]);
  EXPECT_EQ(b["figures"], a["figures"]);                            // the judge's physics, to the bit
  EXPECT_EQ(b["details"]["final_state"], a["details"]["final_state"]);  // where the arm ended
  EXPECT_EQ(b["details"]["goal_X_WG"], a["details"]["goal_X_WG"]);
  EXPECT_EQ(b["imitation_time_sim_s"], a["imitation_time_sim_s"]);
  EXPECT_EQ(comparable(b), comparable(a));  // and everything else
  ASSERT_TRUE(a["details"]["final_state"].contains("q"));
}

TEST(BackendTrial, PlainServerRefusesScoredTrials) {
  const std::string skill = d4_skill();
  ServerProcess server(GIFT_BIN, {kSource + "/scenes/table.xml", "--bind", "tcp://127.0.0.1:*", "--keys", keys_dir()});
  const auto r = run_gift("imitate " + skill + " " + kScenario + " --object button_boxes_02 --seed 4 --objects " +
                          objects_dir() + " --perception oracle --backend " + server.endpoint() + " --keys " +
                          keys_dir());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // a failed trial with the reason, not a hang
  EXPECT_NE(r.out.find("refused the trial"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--scenarios"), std::string::npos) << r.out;
  EXPECT_TRUE(server.running());
}

TEST(BackendTrial, RunRefusesParallelJobsOnOneEndpoint) {
  const auto r = run_gift("run " + kScenario + " --jobs 2 --backend tcp://127.0.0.1:1 --out " + tmp("run"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
  const auto bad = run_gift("imitate " + d4_skill() + " " + kScenario + " --object button_boxes_02 --backend sim2");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  // A demonstration through an endpoint nobody serves: a clear error naming it, nothing written.
  const auto demo = run_gift("demo record " + kScenario + " --out " + tmp("never/d4.json") +
                             " --backend tcp://127.0.0.1:1 --keys " + keys_dir());
  EXPECT_EQ(demo.exit_code, 2) << demo.err;
  EXPECT_NE(demo.err.find("tcp://127.0.0.1:1"), std::string::npos) << demo.err;
  EXPECT_FALSE(fs::exists(tmp("never")));
  const auto bogus = run_gift("demo record " + kScenario + " --out " + tmp("never/d4.json") + " --backend sim2");
  EXPECT_EQ(bogus.exit_code, 2) << bogus.err;
  EXPECT_NE(bogus.err.find("neither sim nor"), std::string::npos) << bogus.err;
}

// `gift bench backend` end to end, small: it prints the imitation overhead
// and its JSON says the remote imitation gave the in-process verdict.
TEST(BenchBackendCli, ImitationOverheadWithTheSameResult) {
  const std::string out = tmp("bench.json");
  const auto r = run_gift("bench backend --requests 20 --repeats 1 --faults 0 --imitations 1 --objects " +
                          objects_dir() + " --json " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("imitation_s"), std::string::npos) << r.out;
  const json j = json::parse(read_file(out));
  EXPECT_GT(j["state_rtt_ms"]["median"].get<double>(), 0.0);
  EXPECT_TRUE(j["imitation_s"]["same_result"].get<bool>());
  EXPECT_GT(j["imitation_s"]["remote"].get<double>(), 0.0);
  EXPECT_EQ(j["imitation_s"]["runs"], 1);
}


}  // namespace
}  // namespace sim
