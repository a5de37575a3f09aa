#include "gift/core/pose_text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "gift/core/error.h"

namespace gift {

std::vector<double> parse_numbers(const std::string& text, const std::string& input_name) {
  std::vector<double> numbers;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      throw InputError(input_name, "'" + token + "' is not a number");
    }
    if (errno == ERANGE && std::abs(value) > 1.0) {
      throw InputError(input_name, "'" + token + "' is out of range");
    }
    if (!std::isfinite(value)) {
      throw InputError(input_name, "'" + token + "' is not finite",
                       "poses and times must be finite numbers");
    }
    numbers.push_back(value);
  }
  return numbers;
}

DualQuaternion pose_from_numbers(const std::vector<double>& n, const std::string& input_name) {
  if (n.size() != 7) {
    throw InputError(input_name,
                     "expected 7 numbers \"x y z qw qx qy qz\", got " + std::to_string(n.size()));
  }
  const Eigen::Quaterniond q(n[3], n[4], n[5], n[6]);
  const double norm = q.norm();
  if (norm == 0.0) {
    throw InputError(input_name, "the quaternion (qw qx qy qz) is zero",
                     "give a unit quaternion, e.g. 1 0 0 0 for no rotation");
  }
  if (std::abs(norm - 1.0) > kUnitQuaternionTolerance) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the quaternion (qw qx qy qz) has norm %.9g, not 1 within %g", norm,
                  kUnitQuaternionTolerance);
    throw InputError(input_name, buf,
                     "normalise it yourself if that is the rotation you mean");
  }
  return DualQuaternion::from_position_quaternion(Eigen::Vector3d(n[0], n[1], n[2]),
                                                  q.normalized());
}

DualQuaternion parse_pose(const std::string& text, const std::string& input_name) {
  return pose_from_numbers(parse_numbers(text, input_name), input_name);
}

std::string format_pose(const DualQuaternion& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond& q = X.rotation();
  // "+ 0.0" turns -0 into 0, so printed poses do not show "-0".
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g", p.x() + 0.0,
                p.y() + 0.0, p.z() + 0.0, q.w() + 0.0, q.x() + 0.0, q.y() + 0.0,
                q.z() + 0.0);
  return buf;
}

}  // namespace gift
