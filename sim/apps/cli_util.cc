#include "sim/apps/cli_util.h"

#include <exception>
#include <iostream>

#include "gift/core/error.h"

namespace gift_cli {
namespace {

int g_exit_code = kExitOk;

}  // namespace

void set_exit_code(int code) { g_exit_code = code; }

void note(const std::string& message) { std::cerr << message << std::endl; }

int run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "; hint: run with --help" << std::endl;
    return kExitBadInput;
  } catch (const gift::InputError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return kExitFailure;
  }
  return g_exit_code;
}

}  // namespace gift_cli
