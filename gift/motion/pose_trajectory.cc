#include "gift/motion/pose_trajectory.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <ostream>

#include "gift/core/error.h"
#include "gift/core/pose_text.h"
#include "gift/core/text_lines.h"

namespace gift {

PoseTrajectory read_pose_trajectory(std::istream& in, const std::string& source_name) {
  PoseTrajectory trajectory;
  for_each_data_line(in, source_name, [&](const std::string& line, const std::string& where) {
    const std::vector<double> n = parse_numbers(line, where);
    if (n.size() != 8) {
      throw InputError(where, "expected 8 numbers \"t x y z qw qx qy qz\", got " +
                                  std::to_string(n.size()));
    }
    TimedPose p;
    p.t_s = n[0];
    p.X_WG = pose_from_numbers(std::vector<double>(n.begin() + 1, n.end()), where);
    if (!trajectory.empty() && !(p.t_s > trajectory.back().t_s)) {
      throw InputError(where, "time " + std::to_string(p.t_s) +
                                  " s does not increase (previous " +
                                  std::to_string(trajectory.back().t_s) + " s)",
                       "times must be strictly increasing");
    }
    trajectory.push_back(p);
  });
  if (trajectory.empty()) {
    throw InputError(source_name, "contains no pose",
                     "one pose a line as \"t x y z qw qx qy qz\"");
  }
  return trajectory;
}

PoseTrajectory read_pose_trajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("file '" + path + "'", "cannot be opened", "check the path");
  return read_pose_trajectory(in, "file '" + path + "'");
}

void write_pose_trajectory(std::ostream& out, const PoseTrajectory& trajectory) {
  char t_buf[64];
  for (const TimedPose& p : trajectory) {
    std::snprintf(t_buf, sizeof t_buf, "%.9g", p.t_s + 0.0);
    out << t_buf << ' ' << format_pose(p.X_WG) << '\n';
  }
}

void write_pose_trajectory(const std::string& path, const PoseTrajectory& trajectory) {
  std::ofstream out(path);
  if (!out) throw InputError("file '" + path + "'", "cannot be written", "check the folder");
  write_pose_trajectory(out, trajectory);
  out.flush();
  if (!out) throw InputError("file '" + path + "'", "write failed", "is the disk full?");
}

void check_pose_trajectory(const PoseTrajectory& trajectory, const std::string& name) {
  if (trajectory.empty()) throw InputError(name, "has no pose");
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const TimedPose& p = trajectory[i];
    const std::string where = name + " pose " + std::to_string(i);
    if (!std::isfinite(p.t_s)) throw InputError(where, "time is not finite");
    if (!p.X_WG.all_finite()) throw InputError(where, "pose is not finite");
    if (!p.X_WG.is_unit(1e-6)) {
      throw InputError(where, "pose is not a unit dual quaternion");
    }
    if (i > 0 && !(p.t_s > trajectory[i - 1].t_s)) {
      throw InputError(where, "time does not increase", "times must be strictly increasing");
    }
  }
}

}  // namespace gift
