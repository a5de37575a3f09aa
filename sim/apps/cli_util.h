// Shared plumbing of the `gift` command line: exit codes and error output.
//
// Exit codes: 0 success; 2 bad input (gift::InputError, a malformed command
// line); 1 any other failure. Errors go to stderr as "error: ...".
#pragma once

#include <string>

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

}  // namespace gift_cli
