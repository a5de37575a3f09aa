// gift objects generate (sim/apps/commands/objects_command.cc).
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace {
namespace fs = std::filesystem;
using gift::testing::read_file;
using gift::testing::run_gift;

TEST(ObjectsCommand, SameSeedWritesIdenticalFiles) {
  const std::string a = ::testing::TempDir() + "/gift_objcmd_a", b = ::testing::TempDir() + "/gift_objcmd_b";
  fs::remove_all(a);
  fs::remove_all(b);
  const auto ra = run_gift("objects generate --out '" + a + "' --category markers --seed 3");
  const auto rb = run_gift("objects generate --out '" + b + "' --category markers --seed 3");
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_NE(ra.out.find("markers_demo"), std::string::npos);
  int files = 0;
  for (const auto& e : fs::directory_iterator(a + "/markers")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(read_file(e.path().string()), read_file(b + "/markers/" + name)) << name;
    ++files;
  }
  EXPECT_EQ(files, 7 * 4);  // obj, stl, canon.txt, xml per object
  EXPECT_EQ(read_file(a + "/objects.txt"), read_file(b + "/objects.txt"));

  const std::string c = ::testing::TempDir() + "/gift_objcmd_c";
  fs::remove_all(c);
  ASSERT_EQ(run_gift("objects generate --out '" + c + "' --category markers --seed 4").exit_code, 0);
  EXPECT_NE(read_file(a + "/markers/markers_demo.obj"), read_file(c + "/markers/markers_demo.obj"));
}

TEST(ObjectsCommand, RegionsWritesColouredGroundTruth) {
  const std::string a = ::testing::TempDir() + "/gift_objcmd_regions";
  fs::remove_all(a);
  const auto r = run_gift("objects generate --out '" + a + "' --category bottles --regions");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(a + "/bottles/bottles_demo.rif_body.ply"));
  EXPECT_TRUE(fs::exists(a + "/bottles/bottles_03.eif_table.ply"));
  EXPECT_NE(r.err.find("21 region files"), std::string::npos) << r.err;  // 7 objects x 3
}

TEST(ObjectsCommand, BadInputExitsTwo) {
  const std::string a = ::testing::TempDir() + "/gift_objcmd_bad";
  const auto r = run_gift("objects generate --out '" + a + "' --category teapots");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("teapots"), std::string::npos) << r.err;
  EXPECT_EQ(run_gift("objects generate --out '" + a + "' --min-vertices 10").exit_code, 2);
}

}  // namespace
