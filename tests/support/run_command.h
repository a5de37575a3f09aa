// Runs the `gift` program built with the tests (GIFT_BIN, set by CMake) and
// captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace gift::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// args is appended to the program path as shell text (quote it yourself).
inline CommandResult run_gift(const std::string& args) {
  const std::string program = GIFT_BIN;
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "/gift_cmd_" + std::to_string(::getpid()) + "_" +
                           std::to_string(counter++);
  const std::string command =
      "'" + program + "' " + args + " >" + base + ".out 2>" + base + ".err </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace gift::testing
