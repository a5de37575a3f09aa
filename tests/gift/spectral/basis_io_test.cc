#include "gift/spectral/basis_io.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gift/core/error.h"
#include "gift/mesh/mesh_generators.h"
#include "tests/support/errors.h"

namespace gift {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(BasisIo, RoundTripIsExact) {
  TriangleMesh m = make_icosphere(2);
  m.name = "sphere.off";
  const LaplaceBasis b = compute_laplace_basis(m, 12);
  const std::string path = temp_path("basis_roundtrip.bin");
  save_laplace_basis(b, path);
  const LaplaceBasis c = load_laplace_basis(path, m.num_vertices());
  EXPECT_EQ(c.name, "sphere.off");
  EXPECT_EQ(c.area, b.area);
  EXPECT_EQ(c.eigenvalues, b.eigenvalues);
  EXPECT_EQ(c.eigenvectors, b.eigenvectors);
  EXPECT_EQ(c.mass, b.mass);
  std::remove(path.c_str());
}

TEST(BasisIo, RejectsWrongTruncatedCorruptAndMismatchedFiles) {
  const TriangleMesh m = make_icosphere(2);
  const LaplaceBasis b = compute_laplace_basis(m, 8);
  const std::string good = temp_path("basis_good.bin");
  save_laplace_basis(b, good);
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const std::string mismatch = testing::input_error_message([&] { load_laplace_basis(good, m.num_vertices() + 1); });
  EXPECT_NE(mismatch.find("basis_good.bin"), std::string::npos);
  EXPECT_NE(mismatch.find("vertices"), std::string::npos);

  const std::string wrong = temp_path("basis_wrong.bin");
  std::ofstream(wrong) << "OFF\n3 1 0\n";
  EXPECT_NE(testing::input_error_message([&] { load_laplace_basis(wrong); }).find("not a GIFT basis"), std::string::npos);

  const std::string cut = temp_path("basis_cut.bin");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(testing::input_error_message([&] { load_laplace_basis(cut); }).find("truncated"), std::string::npos);

  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  const std::string corrupt = temp_path("basis_corrupt.bin");
  std::ofstream(corrupt, std::ios::binary) << flipped;
  EXPECT_NE(testing::input_error_message([&] { load_laplace_basis(corrupt); }).find("corrupt"), std::string::npos);

  EXPECT_THROW(load_laplace_basis(temp_path("does_not_exist.bin")), InputError);
  EXPECT_THROW(save_laplace_basis(b, "/nonexistent-dir/x.bin"), InputError);
  for (const auto& p : {good, wrong, cut, corrupt}) std::remove(p.c_str());
}

}  // namespace
}  // namespace gift
