#include "sim/demo/waypoints.h"

#include <fstream>
#include <sstream>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"
#include "gift/core/text_lines.h"

namespace sim {

const char* to_string(GripperAction a) {
  switch (a) {
    case GripperAction::kNone: return "none";
    case GripperAction::kOpen: return "open";
    case GripperAction::kClose: return "close";
  }
  return "none";
}

std::vector<Waypoint> read_waypoints(std::istream& in, const std::string& source_name) {
  std::vector<Waypoint> out;
  gift::for_each_data_line(in, source_name, [&](const std::string& line, const std::string& where) {
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    Waypoint wp;
    if (tokens.size() == 10) {
      if (tokens[8] != "gripper" || (tokens[9] != "open" && tokens[9] != "close")) {
        throw gift::InputError(where, "expected \"gripper open\" or \"gripper close\" after the pose, got \"" +
                                          tokens[8] + " " + tokens[9] + "\"");
      }
      wp.gripper = tokens[9] == "open" ? GripperAction::kOpen : GripperAction::kClose;
      tokens.resize(8);
    } else if (tokens.size() != 8) {
      throw gift::InputError(where, "expected \"t x y z qw qx qy qz [gripper open|close]\", got " +
                                        std::to_string(tokens.size()) + " words");
    }
    std::string numbers;
    for (const std::string& t : tokens) numbers += t + " ";
    const std::vector<double> n = gift::parse_numbers(numbers, where);
    wp.t_s = n[0];
    wp.X_WG = gift::pose_from_numbers(std::vector<double>(n.begin() + 1, n.end()), where);
    if (!(wp.t_s > 0.0)) {
      throw gift::InputError(where, "time must be > 0 s (the hand starts at the home TCP pose at t = 0)");
    }
    if (!out.empty() && !(wp.t_s > out.back().t_s)) {
      throw gift::InputError(where, "time does not increase", "times must be strictly increasing");
    }
    out.push_back(wp);
  });
  if (out.empty()) {
    throw gift::InputError(source_name, "contains no waypoint",
                           "one a line: t x y z qw qx qy qz [gripper open|close]");
  }
  return out;
}

std::vector<Waypoint> read_waypoints(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("waypoints '" + path + "'", "cannot be opened", "check the path");
  return read_waypoints(in, "waypoints '" + path + "'");
}

}  // namespace sim
