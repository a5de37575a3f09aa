// `gift mesh check` and `gift mesh repair`: reports, exit codes, outputs.
#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gift/mesh/mesh_generators.h"
#include "gift/mesh/mesh_io.h"
#include "gift/mesh/mesh_validation.h"
#include "tests/support/run_command.h"

namespace gift {
namespace {

using testing::read_file;
using testing::run_gift;

std::string data(const std::string& name) { return std::string(GIFT_SOURCE_DIR) + "/tests/data/meshes/" + name; }
std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/gift_mesh_cmd_" + std::to_string(::getpid()) + "_" + name;
}

TEST(MeshCommand, CheckValidMeshExitsZeroAndWritesJson) {
  const std::string json = temp("tet.json");
  const auto r = run_gift("mesh check '" + data("tetrahedron.obj") + "' --json '" + json + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("valid for spectral use"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("NOT valid"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_EQ(j["faces"], 4);
  EXPECT_EQ(j["euler_characteristic"], 2);
  EXPECT_EQ(j["valid_for_spectral"], true);
  EXPECT_EQ(j["closed"], true);
}

TEST(MeshCommand, CheckInvalidMeshExitsTwoAndSaysWhy) {
  const std::string json = temp("fin.json");
  const auto r = run_gift("mesh check '" + data("tetrahedron_fin.obj") + "' --json '" + json + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("NOT valid for spectral use: 1 non-manifold edge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gift mesh repair"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(j["non_manifold_edges"], 1);
  EXPECT_EQ(j["valid_for_spectral"], false);
  EXPECT_EQ(j["problems"][0], "1 non-manifold edge");

  const auto b = run_gift("mesh check '" + data("bowtie.off") + "'");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.out.find("non_manifold_vertices: 1"), std::string::npos) << b.out;

  const auto q = run_gift("mesh check '" + data("square_quads.obj") + "'");
  EXPECT_EQ(q.exit_code, 0) << q.out;
  EXPECT_NE(q.out.find("faces: 8"), std::string::npos) << q.out;
  EXPECT_NE(q.out.find("1 boundary loop"), std::string::npos) << q.out;
}

TEST(MeshCommand, UnreadableFileIsAnErrorNamingIt) {
  const auto r = run_gift("mesh check /nonexistent/thing.ply");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/thing.ply"), std::string::npos) << r.err;
}

TEST(MeshCommand, RepairFixesNonManifoldAndBowTie) {
  for (const std::string name : {"tetrahedron_fin.obj", "bowtie.off"}) {
    const std::string out = temp("fixed_" + name + ".ply");
    const auto r = run_gift("mesh repair '" + data(name) + "' --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("repair: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("warning: kept the largest"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("valid for spectral use"), std::string::npos) << r.out;
    const MeshReport rep = validate_mesh(read_mesh(out));
    EXPECT_TRUE(rep.is_valid_for_spectral()) << format_report(rep);
  }
}

TEST(MeshCommand, RepairRemeshesToTargetAndNormalises) {
  const std::string in = temp("sphere.stl"), out = temp("sphere_600.obj"), json = temp("repair.json");
  write_mesh(make_icosphere(4, 0.2), in);  // 2562 vertices after merging STL corners
  const auto r = run_gift("mesh repair '" + in + "' --out '" + out + "' --vertices 600 --normalize-area --json '" +
                          json + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("remesh: remeshed to"), std::string::npos) << r.out;
  const TriangleMesh m = read_mesh(out);
  EXPECT_NEAR(m.num_vertices(), 600, 60);
  const MeshReport rep = validate_mesh(m);
  EXPECT_TRUE(rep.is_valid_for_spectral());
  EXPECT_TRUE(rep.is_closed());
  EXPECT_NEAR(rep.area, 1.0, 1e-9);
  const auto j = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(j["input"]["vertices"], 2562);
  EXPECT_EQ(j["output"]["vertices"], m.num_vertices());
  EXPECT_GE(j["remesh_s"].get<double>(), 0.0);
}

TEST(MeshCommand, RepairKeepingAllComponentsReportsInvalidResult) {
  const std::string out = temp("both.off");
  const auto r = run_gift("mesh repair '" + data("bowtie.off") + "' --out '" + out + "' --keep-all-components");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("2 components"), std::string::npos) << r.out;
}

TEST(MeshCommand, BadOptions) {
  const std::string in = data("tetrahedron.obj");
  EXPECT_EQ(run_gift("mesh repair '" + in + "' --out " + temp("x.obj") + " --vertices 5").exit_code, 2);
  EXPECT_EQ(run_gift("mesh repair '" + in + "' --out " + temp("x.xyz")).exit_code, 2);
  EXPECT_EQ(run_gift("mesh repair '" + in + "'").exit_code, 2);  // --out required
  const auto h = run_gift("mesh check --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("Exit 0 when valid, 2 when not"), std::string::npos) << h.out;
}

}  // namespace
}  // namespace gift
