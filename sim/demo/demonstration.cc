#include "sim/demo/demonstration.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"

namespace sim {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace

void write_demonstration(std::ostream& out, const Demonstration& demo) {
  out << "# gift demonstration\n";
  out << "# scene: " << demo.scene << '\n';
  out << "# rate_hz: " << demo.rate_hz << '\n';
  out << "# source: " << demo.source << '\n';
  char buf[96];
  for (const GripperEvent& e : demo.events) {
    std::snprintf(buf, sizeof buf, "# gripper: %.4f %s\n", e.t_s, to_string(e.action));
    out << buf;
  }
  for (size_t i = 0; i < demo.poses.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.4f ", demo.poses[i].t_s);
    out << buf << gift::format_pose(demo.poses[i].X_WG);
    if (i < demo.gripper_width_m.size()) {
      std::snprintf(buf, sizeof buf, "  # width_m %.5f held %d", demo.gripper_width_m[i],
                    i < demo.object_held.size() ? int(demo.object_held[i]) : 0);
      out << buf;
      if (i < demo.contact_force_W.size()) {
        const Eigen::Vector3d& f = demo.contact_force_W[i];
        std::snprintf(buf, sizeof buf, " f_W %.3f %.3f %.3f", f.x(), f.y(), f.z());
        out << buf;
      }
    }
    out << '\n';
  }
}

void write_demonstration(const std::string& path, const Demonstration& demo) {
  std::ofstream out(path);
  if (!out) throw gift::InputError("demonstration '" + path + "'", "cannot be written", "check the folder");
  write_demonstration(out, demo);
  out.flush();
  if (!out) throw gift::InputError("demonstration '" + path + "'", "write failed");
}

Demonstration read_demonstration(std::istream& in, const std::string& source_name) {
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  Demonstration demo;
  demo.scene.clear();
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    const std::string where = source_name + " line " + std::to_string(line_number);
    const auto hash = line.find('#');
    if (hash == std::string::npos) continue;
    const std::string before = trim(line.substr(0, hash));
    const std::string comment = trim(line.substr(hash + 1));
    if (!before.empty()) {
      // A pose line's trailing "width_m W held H".
      std::istringstream c(comment);
      std::string k1, k2;
      double w = 0.0;
      int h = 0;
      if (c >> k1 >> w >> k2 >> h && k1 == "width_m" && k2 == "held") {
        demo.gripper_width_m.push_back(w);
        demo.object_held.push_back(char(h != 0));
        std::string k3;
        Eigen::Vector3d f;
        if (c >> k3 >> f.x() >> f.y() >> f.z() && k3 == "f_W") demo.contact_force_W.push_back(f);
      }
      continue;
    }
    const auto colon = comment.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = trim(comment.substr(0, colon));
    const std::string value = trim(comment.substr(colon + 1));
    if (key == "scene") {
      demo.scene = value;
    } else if (key == "rate_hz") {
      demo.rate_hz = gift::parse_numbers(value, where).at(0);
    } else if (key == "source") {
      demo.source = value;
    } else if (key == "gripper") {
      std::istringstream v(value);
      GripperEvent e;
      std::string action;
      if (!(v >> e.t_s >> action) || (action != "open" && action != "close")) {
        throw gift::InputError(where, "expected \"# gripper: T open|close\"");
      }
      e.action = action == "open" ? GripperAction::kOpen : GripperAction::kClose;
      demo.events.push_back(e);
    }
  }
  if (demo.scene.empty()) {
    throw gift::InputError(source_name, "has no \"# scene: PATH\" line",
                           "record it with `gift sim teach`");
  }
  std::istringstream again(text);
  demo.poses = gift::read_pose_trajectory(again, source_name);
  if (!demo.gripper_width_m.empty() && demo.gripper_width_m.size() != demo.poses.size()) {
    throw gift::InputError(source_name, "has gripper widths on some pose lines only");
  }
  if (!demo.contact_force_W.empty() && demo.contact_force_W.size() != demo.poses.size()) {
    throw gift::InputError(source_name, "has contact forces (f_W) on some pose lines only");
  }
  return demo;
}

Demonstration read_demonstration(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw gift::InputError("demonstration '" + path + "'", "cannot be opened", "check the path");
  return read_demonstration(in, "demonstration '" + path + "'");
}

}  // namespace sim
