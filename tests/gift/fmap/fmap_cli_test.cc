// The `gift fmap` and `gift transfer` commands (contract of issue 3).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/mesh/mesh_io.h"
#include "tests/gift/fmap/test_shapes.h"
#include "tests/support/run_command.h"

namespace gift {
namespace {

using gift::testing::run_gift;

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/fmapcli_" + name; }

std::vector<double> read_numbers(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

TEST(FmapCommand, WritesMapStatsAndPly) {
  const TriangleMesh src = testing::deformed(make_icosphere(3));
  std::vector<int> perm;
  const TriangleMesh dst = testing::moved_and_shuffled(src, &perm);
  write_mesh(src, tmp("src.off"));
  write_mesh(dst, tmp("dst.ply"));
  const auto r = run_gift("fmap " + tmp("src.off") + " " + tmp("dst.ply") + " --k 20 --zoomout 40 --map " +
                          tmp("map.txt") + " --json " + tmp("stats.json") + " --ply " + tmp("out.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> map = read_numbers(tmp("map.txt"));
  ASSERT_EQ(int(map.size()), dst.num_vertices());
  int exact = 0;
  for (int i = 0; i < dst.num_vertices(); ++i) exact += int(map[i]) == perm[i];
  EXPECT_GT(exact, 0.9 * dst.num_vertices());
  std::ifstream js(tmp("stats.json"));
  const nlohmann::json j = nlohmann::json::parse(js);
  for (const char* key : {"vertices_src", "vertices_dst", "basis_s", "descriptors_s", "fit_s", "zoomout_s",
                          "total_s", "score"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["vertices_dst"].get<int>(), dst.num_vertices());
  EXPECT_EQ(read_mesh(tmp("out.ply")).num_vertices(), dst.num_vertices());
}

TEST(TransferCommand, CarriesAFunctionAndRejectsBadFiles) {
  const TriangleMesh src = testing::deformed(make_icosphere(3));
  std::vector<int> perm;
  const TriangleMesh dst = testing::moved_and_shuffled(src, &perm);
  write_mesh(src, tmp("t_src.obj"));
  write_mesh(dst, tmp("t_dst.obj"));
  {
    std::ofstream f(tmp("f.txt"));
    for (int i = 0; i < src.num_vertices(); ++i) f << src.V(i, 0) << '\n';  // f = x on SRC
  }
  const std::string base = "transfer " + tmp("t_src.obj") + " " + tmp("t_dst.obj") + " --k 20 --zoomout 40";
  for (const char* via : {"fmap", "map"}) {
    const auto r = run_gift(base + " --function " + tmp("f.txt") + " --out " + tmp("g.txt") + " --via " + via);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<double> g = read_numbers(tmp("g.txt"));
    ASSERT_EQ(int(g.size()), dst.num_vertices());
    double err = 0, norm = 0;
    for (int i = 0; i < dst.num_vertices(); ++i) {
      err += std::pow(g[i] - src.V(perm[i], 0), 2);
      norm += std::pow(src.V(perm[i], 0), 2);
    }
    EXPECT_LT(std::sqrt(err / norm), 0.1) << via;
  }
  {
    std::ofstream f(tmp("short.txt"));
    f << "1\n2\n";
  }
  auto r = run_gift(base + " --function " + tmp("short.txt") + " --out " + tmp("g.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("short.txt"), std::string::npos);
  {
    std::ofstream f(tmp("nan.txt"));
    for (int i = 0; i < src.num_vertices(); ++i) f << (i == 7 ? "nan" : "1") << '\n';
  }
  r = run_gift(base + " --function " + tmp("nan.txt") + " --out " + tmp("g.txt"));
  EXPECT_EQ(r.exit_code, 2);
  r = run_gift("fmap " + tmp("missing.off") + " " + tmp("t_dst.obj"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.off"), std::string::npos);
}

TEST(FmapCommand, TooSmallMeshIsBadInput) {
  write_mesh(make_icosphere(1), tmp("small.off"));  // 42 vertices < 85
  write_mesh(testing::deformed(make_icosphere(3)), tmp("big.off"));
  const auto r = run_gift("fmap " + tmp("small.off") + " " + tmp("big.off"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("small.off"), std::string::npos);
  EXPECT_NE(r.err.find("too small"), std::string::npos);
}

}  // namespace
}  // namespace gift
