// `gift perceive --backend tcp://127.0.0.1:PORT` against `gift sim serve
// scenes/clutter.xml --objects DIR`: the wrist-camera scan through depth
// frames over the wire, the truth from the served free bodies (sim.placed)
// on the client's copy of the scene; the figures JSON equals the in-process
// one except wall times, also with another noise seed on the server (the
// client's --noise/--seed are forwarded, sim.depth_noise). Renders with
// OSMesa (not `fast`), ~20 s.
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/remote/server_process.h"
#include "tests/sim/scenario/scenario_test_support.h"
#include "tests/support/run_command.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using gift::testing::read_file;
using gift::testing::run_gift;
using nlohmann::json;

const std::string kSource = GIFT_SOURCE_DIR;

using testing::objects_dir;  // tests/sim/scenario/scenario_test_support.h
std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "/gift_backend_perceive_" + std::to_string(::getpid()) + "_" + name;
}

json comparable(json j) {
  for (const char* k : {"render_s", "process_s", "process_cpu_s", "load_average_1min", "total_s", "step_s", "backend"})
    j.erase(k);
  return j;
}

TEST(BackendPerceive, CameraScanThroughTheServerMatchesInProcess) {
  ASSERT_TRUE(fs::exists(objects_dir() + "/objects.txt")) << "build gift_objects first";
  const std::string keys = tmp("keys");
  ASSERT_EQ(run_gift("sim keys --out " + keys).exit_code, 0);
  const std::string scene = kSource + "/scenes/clutter.xml";
  const std::string args = "perceive " + scene + " --objects " + objects_dir() + " --json ";
  const auto local = run_gift(args + tmp("local.json"));
  ASSERT_EQ(local.exit_code, 0) << local.err;
  // Another noise seed on the server: the client's --seed (default 1) must reach its camera (sim.depth_noise).
  ServerProcess server(GIFT_BIN, {scene, "--objects", objects_dir(), "--noise-seed", "7", "--bind", "tcp://127.0.0.1:*",
                                  "--keys", keys});
  const auto remote = run_gift(args + tmp("remote.json") + " --backend " + server.endpoint() + " --keys " + keys);
  ASSERT_EQ(remote.exit_code, 0) << remote.err;
  const json a = json::parse(read_file(tmp("local.json")));
  const json b = json::parse(read_file(tmp("remote.json")));
  EXPECT_EQ(b["backend"], server.endpoint());
  ASSERT_GE(a["objects_matched"].get<int>(), 3);  // a real scan, not an empty one
  EXPECT_EQ(b["objects_matched"], a["objects_matched"]);
  EXPECT_EQ(b["chamfer_mean_mm"], a["chamfer_mean_mm"]);
  EXPECT_EQ(b["objects_moved_mm"], a["objects_moved_mm"]);
  EXPECT_EQ(comparable(b), comparable(a));
  // Another scene on our side than on the server's: refused, not silently wrong.
  const auto other = run_gift("perceive " + kSource + "/scenes/table.xml --perception oracle --objects " + objects_dir() +
                              " --backend " + server.endpoint() + " --keys " + keys);
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.err.find("not the same scene"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace sim
