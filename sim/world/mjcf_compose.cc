#include "sim/world/mjcf_compose.h"

#include <fstream>
#include <sstream>

#include "gift/core/error.h"

namespace sim {

std::string insert_into_mjcf(const std::string& xml, const std::string& elements,
                             const std::string& name) {
  const auto end = xml.rfind("</mujoco>");
  if (end == std::string::npos) {
    throw gift::InputError("MJCF '" + name + "'", "has no closing </mujoco>");
  }
  std::string out = xml;
  out.insert(end, elements + "\n");
  return out;
}

ModelPtr load_mjcf_file_with(const std::string& path, const std::string& elements) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("MJCF '" + path + "'", "cannot be opened", "check the path");
  std::stringstream text;
  text << in.rdbuf();
  return load_mjcf_string(insert_into_mjcf(text.str(), elements, path), path);
}

}  // namespace sim
