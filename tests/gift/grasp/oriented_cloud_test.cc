// Oriented cloud files (text, PLY ascii/binary, PCD ascii/binary) and surface sampling.
#include "gift/grasp/oriented_cloud.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "gift/mesh/mesh_generators.h"
#include "tests/support/errors.h"

namespace gift {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/oriented_cloud_" + name; }

TEST(OrientedCloud, SamplesLieOnTheBoxWithOutwardNormals) {
  const OrientedCloud c = sample_oriented_cloud(make_box(0.04, 0.06, 0.08, 2), 2000, 4);
  ASSERT_EQ(c.points.cols(), 2000);
  const Eigen::Vector3d half(0.02, 0.03, 0.04);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = c.points.col(i), n = c.normals.col(i);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    // On the face the normal points out of.
    int k;
    n.cwiseAbs().maxCoeff(&k);
    EXPECT_NEAR(p[k], n[k] > 0 ? half[k] : -half[k], 1e-12);
    EXPECT_TRUE((p.cwiseAbs().array() <= half.array() + 1e-12).all());
  }
}

TEST(OrientedCloud, TextAndPlyRoundTrip) {
  const OrientedCloud c = sample_oriented_cloud(make_icosphere(2, 0.05), 300, 1);
  for (const std::string ext : {"xyz", "ply"}) {
    const std::string path = temp("rt." + ext);
    write_oriented_cloud(c, path);
    const OrientedCloud r = read_oriented_cloud(path);
    ASSERT_EQ(r.points.cols(), 300);
    EXPECT_LT((r.points - c.points).cwiseAbs().maxCoeff(), 1e-9) << ext;
    EXPECT_LT((r.normals - c.normals).cwiseAbs().maxCoeff(), 1e-8) << ext;
    std::remove(path.c_str());
  }
}

TEST(OrientedCloud, BinaryPlyAndPcd) {
  const float pts[2][7] = {{0.1f, 0.2f, 0.3f, 0.0f, 0.0f, 1.0f, 7.0f}, {-0.1f, 0.0f, 0.5f, 1.0f, 0.0f, 0.0f, 8.0f}};
  {
    std::ofstream f(temp("b.ply"), std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
         "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float curvature\n"
         "element face 0\nproperty list uchar int vertex_indices\nend_header\n";
    f.write(reinterpret_cast<const char*>(pts), sizeof pts);
  }
  {
    std::ofstream f(temp("b.pcd"), std::ios::binary);
    f << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z curvature\nSIZE 4 4 4 4 4 4 4\n"
         "TYPE F F F F F F F\nCOUNT 1 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
         "DATA binary\n";
    f.write(reinterpret_cast<const char*>(pts), sizeof pts);
  }
  {
    std::ofstream f(temp("a.pcd"));
    f << "VERSION 0.7\nFIELDS normal_x normal_y normal_z x y z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
         "COUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 1 0.1 0.2 0.3\n1 0 0 -0.1 0 0.5\n";
  }
  for (const std::string name : {"b.ply", "b.pcd", "a.pcd"}) {
    const OrientedCloud r = read_oriented_cloud(temp(name));
    ASSERT_EQ(r.points.cols(), 2) << name;
    EXPECT_NEAR(r.points(1, 0), 0.2, 1e-7) << name;
    EXPECT_NEAR(r.points(2, 1), 0.5, 1e-7) << name;
    EXPECT_NEAR(r.normals(0, 1), 1.0, 1e-7) << name;
    EXPECT_NEAR(r.normals(2, 0), 1.0, 1e-7) << name;
  }
}

TEST(OrientedCloud, MissingNormalsAndBadFilesAreNamed) {
  using testing::input_error_message;
  {
    std::ofstream f(temp("nonormals.xyz"));
    f << "# x y z\n0 0 0\n";
  }
  EXPECT_NE(input_error_message([] { read_oriented_cloud(temp("nonormals.xyz")); }).find("normals missing"),
            std::string::npos);
  {
    std::ofstream f(temp("nonormals.ply"));
    f << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
         "end_header\n0 0 0\n";
  }
  const std::string m = input_error_message([] { read_oriented_cloud(temp("nonormals.ply")); });
  EXPECT_NE(m.find("nonormals.ply"), std::string::npos);
  EXPECT_NE(m.find("normals missing"), std::string::npos);
  {
    std::ofstream f(temp("bad.txt"));
    f << "0 0 0 0 0 1\n0 0 x 0 0 1\n";
  }
  EXPECT_NE(input_error_message([] { read_oriented_cloud(temp("bad.txt")); }).find("line 2"), std::string::npos);
  EXPECT_NE(input_error_message([] { read_oriented_cloud("/nonexistent/cloud.ply"); }).find("cannot be read"),
            std::string::npos);
}

}  // namespace
}  // namespace gift
