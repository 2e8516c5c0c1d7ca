#pragma once
// How every export writes a number (exports.cpp, exports_multi.cpp, exports_multi_types.cpp): the
// shortest of %.15g / %.17g that reads back to the same double, so a script carries the fitted
// value exactly and stays readable. exports_mix.cpp's %.10g is for messages, not for scripts.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace luding::dem::text {

inline std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.15g", x);
  if (std::strtod(b, nullptr) != x) std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

}  // namespace luding::dem::text
