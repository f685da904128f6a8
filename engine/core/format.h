#pragma once
// Numbers in messages: the shortest form that reads back to the same double
// (%.17g trimmed by trying fewer digits first), so "0.5" not "0.500000".
#include <cstdio>
#include <cstdlib>
#include <string>

namespace spatial {

inline std::string format_number(double v) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace spatial
