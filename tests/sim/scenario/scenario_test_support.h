// Shared by the scenario tests: where the generated objects and the shipped
// scenarios are.
#pragma once

#include <filesystem>
#include <string>

namespace sim::testing {

// <build>/objects (the gift_objects target): GIFT_BIN is <build>/bin/gift.
inline std::string objects_dir() {
  return (std::filesystem::path(GIFT_BIN).parent_path().parent_path() / "objects").string();
}
inline std::string scenario_path(const std::string& name) {
  return std::string(GIFT_SOURCE_DIR) + "/scenarios/" + name;
}

}  // namespace sim::testing
