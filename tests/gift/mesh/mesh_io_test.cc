#include "gift/mesh/mesh_io.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/colormap.h"
#include "gift/mesh/mesh_generators.h"

namespace gift {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/gift_mesh_io_" + std::to_string(::getpid()) + "_" + name;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// An icosphere with vertices shuffled (so file order differs from any order
// a reader could derive from the faces) plus one vertex used by no face.
TriangleMesh shuffled_mesh_with_unreferenced_vertex() {
  const TriangleMesh s = make_icosphere(2, 0.37);
  std::vector<int> perm(size_t(s.num_vertices()));
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(7);
  std::shuffle(perm.begin(), perm.end(), rng);  // new index of old vertex v: perm[v]
  TriangleMesh m;
  m.V.resize(s.num_vertices() + 1, 3);
  for (int v = 0; v < s.num_vertices(); ++v) m.V.row(perm[size_t(v)]) = s.V.row(v);
  m.V.row(s.num_vertices()) << 5.0, -6.25, 1e-7;
  m.F = s.F;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) m.F(f, k) = perm[size_t(s.F(f, k))];
  // Move the unreferenced vertex to the front: every index shifts by one.
  TriangleMesh out = m;
  out.V.row(0) = m.V.row(m.num_vertices() - 1);
  out.V.bottomRows(m.num_vertices() - 1) = m.V.topRows(m.num_vertices() - 1);
  out.F.array() += 1;
  return out;
}

class IndexPreservingRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(IndexPreservingRoundTrip, KeepsVerticesFacesAndOrderExactly) {
  const TriangleMesh m = shuffled_mesh_with_unreferenced_vertex();
  const std::string ext = GetParam();
  MeshWriteOptions w;
  w.binary_ply = ext == "bin.ply";
  const std::string path = temp_path("rt." + ext);
  write_mesh(m, path, w);
  const TriangleMesh r = read_mesh(path);
  ASSERT_EQ(r.num_vertices(), m.num_vertices());
  ASSERT_EQ(r.num_faces(), m.num_faces());
  EXPECT_EQ(r.V, m.V);  // bit-exact: 17 digits or binary double
  EXPECT_EQ(r.F, m.F);
  EXPECT_EQ(r.name, path);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Formats, IndexPreservingRoundTrip,
                         ::testing::Values("obj", "ply", "bin.ply", "off", "OBJ"));

TEST(MeshIo, StlRoundTripMergesCornersAndKeepsFaces) {
  const TriangleMesh m = make_icosphere(2, 1.0);
  const std::string path = temp_path("rt.stl");
  write_mesh(m, path);
  const TriangleMesh r = read_mesh(path);
  ASSERT_EQ(r.num_vertices(), m.num_vertices()) << "STL corners must merge into shared vertices";
  ASSERT_EQ(r.num_faces(), m.num_faces());
  // Same faces, as positions (STL is float32).
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((r.V.row(r.F(f, k)) - m.V.row(m.F(f, k))).norm(), 1e-6);
  std::remove(path.c_str());
}

TEST(MeshIo, AsciiStlIsRead) {
  const std::string path = temp_path("ascii.stl");
  write_text(path,
             "solid t\n"
             "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n"
             " endloop\nendfacet\n"
             "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n"
             " endloop\nendfacet\nendsolid t\n");
  const TriangleMesh r = read_mesh(path);
  EXPECT_EQ(r.num_vertices(), 4);
  EXPECT_EQ(r.num_faces(), 2);
}

TEST(MeshIo, ObjQuadsAreFanTriangulatedUnlessDisabled) {
  const std::string path = temp_path("quad.obj");
  write_text(path,
             "# a unit square as one quad and a pentagon\n"
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 3 1 0\nv 2.5 2 0\nv 2 1 0\n"
             "vt 0 0\nvn 0 0 1\ng part\n"
             "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -5//1 -4//1 -3//1 -2//1 -1//1\n");
  const TriangleMesh r = read_mesh(path);
  ASSERT_EQ(r.num_faces(), 2 + 3);
  EXPECT_EQ(r.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(r.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(r.F.row(2), Eigen::RowVector3i(4, 5, 6));  // negative indices are relative
  MeshReadOptions strict;
  strict.triangulate = false;
  EXPECT_THROW(read_mesh(path, strict), InputError);
}

TEST(MeshIo, BigEndianPlyWithExtraPropertiesAndElements) {
  // Hand-made binary_big_endian PLY: float xyz + uchar confidence, an extra
  // element before the faces, int8 count + uint32 indices.
  std::string body;
  auto be = [&](const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) body.push_back(char(c[n - 1 - i]));  // host is little endian
  };
  const float pts[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.5f}};
  for (const auto& p : pts) {
    for (float x : p) be(&x, 4);
    body.push_back(char(200));
  }
  const std::int16_t junk = 42;
  be(&junk, 2);
  const std::uint32_t faces[2][3] = {{0, 2, 1}, {0, 1, 3}};
  for (const auto& f : faces) {
    body.push_back(char(3));
    for (std::uint32_t i : f) be(&i, 4);
  }
  const std::string path = temp_path("be.ply");
  write_text(path,
             "ply\nformat binary_big_endian 1.0\ncomment hand made\n"
             "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "property uchar confidence\nelement extra 1\nproperty short junk\n"
             "element face 2\nproperty list char uint vertex_indices\nend_header\n" + body);
  const TriangleMesh r = read_mesh(path);
  ASSERT_EQ(r.num_vertices(), 4);
  ASSERT_EQ(r.num_faces(), 2);
  EXPECT_EQ(r.V(3, 2), 1.5);
  EXPECT_EQ(r.F.row(1), Eigen::RowVector3i(0, 1, 3));
}

TEST(MeshIo, OffVariantsAndComments) {
  const std::string path = temp_path("c.off");
  write_text(path, "COFF 4 1 0\n# comment\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n\n1 1 0 0 0 255 255\n"
                   "0 1 0 1 1 1 1\n4 0 1 2 3 9 9 9\n");
  const TriangleMesh r = read_mesh(path);
  EXPECT_EQ(r.num_vertices(), 4);
  EXPECT_EQ(r.num_faces(), 2);
}

// Every error names the file.
void expect_error_naming(const std::string& path, const std::string& fragment) {
  try {
    read_mesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(MeshIo, ErrorsNameTheFile) {
  expect_error_naming(temp_path("missing.obj"), "does not exist");
  expect_error_naming(temp_path("missing.stl"), "does not exist");
  expect_error_naming(::testing::TempDir(), "not a regular file");

  const std::string nofaces = temp_path("nofaces.obj");
  write_text(nofaces, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_error_naming(nofaces, "no faces");

  const std::string cloud = temp_path("cloud.ply");
  write_text(cloud, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\n0 0 0\n");
  expect_error_naming(cloud, "no faces");

  const std::string nan = temp_path("nan.off");
  write_text(nan, "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  expect_error_naming(nan, "NaN");

  const std::string inf = temp_path("inf.obj");
  write_text(inf, "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_error_naming(inf, "NaN or infinite");

  const std::string range = temp_path("range.obj");
  write_text(range, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  expect_error_naming(range, "out of range");

  const std::string line = temp_path("line.obj");
  write_text(line, "v 0 0 0\nv 1 0 0\nf 1 2\n");
  expect_error_naming(line, "line 3");

  const std::string garbage = temp_path("garbage.ply");
  write_text(garbage, "this is not a mesh\n");
  expect_error_naming(garbage, "not a PLY");

  const std::string shortply = temp_path("short.ply");
  write_text(shortply, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "end_header\n0 0 0\n1 0 0\n");
  expect_error_naming(shortply, "ends early");

  const std::string badstl = temp_path("bad.stl");
  write_text(badstl, "solid x\nfacet oops\n");
  try {
    read_mesh(badstl);
    ADD_FAILURE() << "no error for a broken STL";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(badstl), std::string::npos);
  }

  MeshReadOptions lax;
  lax.allow_non_finite = true;
  EXPECT_TRUE(std::isnan(read_mesh(nan, lax).V(1, 0)));
}

TEST(MeshIo, ColoursAreWrittenAndDoNotDisturbGeometry) {
  const TriangleMesh m = make_icosphere(1, 1.0);
  const Eigen::VectorXd f = m.V.col(2);  // height
  const VertexColors c = colormap(f);
  for (const std::string ext : {"obj", "ply"}) {
    const std::string path = temp_path("col." + ext);
    MeshWriteOptions w;
    w.colors = &c;
    write_mesh(m, path, w);
    const TriangleMesh r = read_mesh(path);
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (ext == "ply") {
      EXPECT_NE(text.find("property uchar red"), std::string::npos);
    }
    const auto c0 = c.row(0);
    EXPECT_NE(text.find(ext == "ply" ? " " + std::to_string(int(c0[0])) + " " + std::to_string(int(c0[1])) +
                                           " " + std::to_string(int(c0[2])) + "\n"
                                     : "v "),
              std::string::npos);
    EXPECT_EQ(r.V, m.V);
    EXPECT_EQ(r.F, m.F);
  }
  VertexColors wrong(3, 3);
  MeshWriteOptions w;
  w.colors = &wrong;
  EXPECT_THROW(write_mesh(m, temp_path("bad.ply"), w), InputError);
  EXPECT_THROW(write_mesh(m, temp_path("x.unknown")), InputError);
  EXPECT_THROW(write_mesh(m, "/nonexistent-dir/x.obj"), InputError);
}

TEST(MeshIo, WriteMeshFunctionColoursByValue) {
  const TriangleMesh m = make_grid_square(2, 1.0);
  Eigen::VectorXd f = m.V.col(0);  // x: 0 at vertex 0, 1 at vertex 2
  const std::string path = temp_path("f.ply");
  write_mesh_function(m, f, path);
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> body;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) body.push_back(line);
    if (line == "end_header") header = false;
  }
  ASSERT_GE(body.size(), 3u);
  auto rgb = [](const Eigen::Matrix<std::uint8_t, 3, 1>& c) {
    return " " + std::to_string(int(c[0])) + " " + std::to_string(int(c[1])) + " " + std::to_string(int(c[2]));
  };
  EXPECT_NE(body[0].find(rgb(viridis(0.0))), std::string::npos) << body[0];
  EXPECT_NE(body[1].find(rgb(viridis(0.5))), std::string::npos) << body[1];
  EXPECT_NE(body[2].find(rgb(viridis(1.0))), std::string::npos) << body[2];
  EXPECT_EQ(read_mesh(path).V, m.V);
  EXPECT_THROW(write_mesh_function(m, Eigen::VectorXd::Zero(3), path), InputError);
  EXPECT_THROW(write_mesh_function(m, f, temp_path("f.stl")), InputError);  // no colours in STL
}

TEST(Colormap, EndsMonotoneLuminanceAndNan) {
  EXPECT_EQ(viridis(0.0), (Eigen::Matrix<std::uint8_t, 3, 1>(0x44, 0x01, 0x54)));
  EXPECT_EQ(viridis(1.0), (Eigen::Matrix<std::uint8_t, 3, 1>(0xfd, 0xe7, 0x25)));
  EXPECT_EQ(viridis(-3.0), viridis(0.0));
  EXPECT_EQ(viridis(NAN), (Eigen::Matrix<std::uint8_t, 3, 1>(128, 128, 128)));
  double prev = -1;
  for (int i = 0; i <= 100; ++i) {
    const auto c = viridis(i / 100.0);
    const double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GE(lum, prev - 1.0);  // rounding
    prev = lum;
  }
  Eigen::VectorXd f(4);
  f << 2, 4, NAN, 3;
  const VertexColors c = colormap(f);
  EXPECT_EQ(c.row(0).transpose(), viridis(0.0));
  EXPECT_EQ(c.row(1).transpose(), viridis(1.0));
  EXPECT_EQ(c.row(3).transpose(), viridis(0.5));
  EXPECT_EQ(c(2, 0), 128);
  ColormapOptions fixed;
  fixed.lo = 0;
  fixed.hi = 8;
  EXPECT_EQ(colormap(f, fixed).row(1).transpose(), viridis(0.5));
  EXPECT_EQ(colormap(Eigen::VectorXd::Constant(3, 1.0)).row(0).transpose(), viridis(0.5));
}

}  // namespace
}  // namespace gift
