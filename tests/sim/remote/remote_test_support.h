// Shared by the remote tests: one set of CURVE keys per test program.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace sim::testing {

// `gift sim keys --out TMP/gift_<prefix>_keys_<pid>`, made on the first call
// (the prefix of that call names it); server and client keys for
// `gift sim serve --keys` and `--backend ... --keys`.
inline std::string test_keys_dir(const std::string& prefix) {
  static const std::string dir = [&] {
    const std::string d = ::testing::TempDir() + "/gift_" + prefix + "_keys_" + std::to_string(::getpid());
    std::filesystem::remove_all(d);
    const auto r = gift::testing::run_gift("sim keys --out " + d);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

}  // namespace sim::testing
