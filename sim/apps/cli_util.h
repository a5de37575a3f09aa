// Shared plumbing of the `gift` command line: exit codes and error output.
//
// Exit codes: 0 success; 2 bad input (gift::InputError, a malformed command
// line); 1 any other failure. Errors go to stderr as "error: ...".
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gift_cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Parses the command line and runs the chosen subcommand's callback,
// mapping exceptions to the exit codes above.
int run(CLI::App& app, int argc, char** argv);

// A command that finished but did not succeed (a measured failure, not an
// error) sets a non-zero exit code here.
void set_exit_code(int code);

// Progress and notes for people go to stderr, so stdout stays parseable.
void note(const std::string& message);

// The median of v (mean of the two middle values for an even count); NaN
// when v is empty. Benchmarks quote medians.
double median(std::vector<double> v);

// Wall-clock seconds since t0.
double seconds_since(std::chrono::steady_clock::time_point t0);

// This program's path (/proc/self/exe), for commands that start copies of
// themselves; "" when it cannot be read.
std::string self_program();

}  // namespace gift_cli
