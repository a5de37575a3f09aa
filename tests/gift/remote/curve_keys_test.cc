#include "gift/remote/curve_keys.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gift/core/error.h"

namespace gift::remote {
namespace {

TEST(CurveKeys, DirectoryRoundTripAndSecretModes) {
  const std::string dir = ::testing::TempDir() + "/gift_keys_test";
  std::filesystem::remove_all(dir);
  const auto written = make_key_directory(dir);
  EXPECT_EQ(written.size(), 5u);
  const CurveKeyPair server = read_key_file(dir + "/server.key", true);
  const CurveKeyPair client = read_key_file(dir + "/client.key", true);
  EXPECT_EQ(server.public_z85.size(), 40u);
  EXPECT_EQ(server.secret_z85.size(), 40u);
  EXPECT_NE(server.public_z85, client.public_z85);
  EXPECT_EQ(read_key_file(dir + "/server.pub", false).public_z85, server.public_z85);
  EXPECT_TRUE(read_key_file(dir + "/server.pub", false).secret_z85.empty());
  const auto authorized = read_authorized_keys(dir);
  ASSERT_EQ(authorized.size(), 1u);
  EXPECT_EQ(authorized[0], client.public_z85);
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/client.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  // Kept unless overwrite.
  EXPECT_TRUE(make_key_directory(dir).empty());
  EXPECT_EQ(read_key_file(dir + "/server.key", true).public_z85, server.public_z85);
  std::filesystem::remove_all(dir);
}

TEST(CurveKeys, BadFilesNameThemselves) {
  const std::string dir = ::testing::TempDir() + "/gift_keys_bad";
  std::filesystem::create_directories(dir);
  try {
    read_key_file(dir + "/missing.key", true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.key"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("gift sim keys"), std::string::npos);
  }
  {
    std::ofstream f(dir + "/short.key");
    f << "public abc\n";
  }
  EXPECT_THROW(read_key_file(dir + "/short.key", false), InputError);
  write_key_pair(dir, "x", generate_key_pair());
  EXPECT_THROW(read_key_file(dir + "/x.pub", true), InputError) << "a .pub has no secret";
  EXPECT_THROW(read_authorized_keys(dir), InputError) << "no authorized_clients/";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gift::remote
