// printf-style formatting of up to four numbers into a std::string, for
// error and diagnostic messages ("plane %.1f mm behind ..."). At most 255
// characters (longer output is cut).
#pragma once

#include <cstdio>
#include <string>

namespace gift {

inline std::string format_numbers(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

}  // namespace gift
