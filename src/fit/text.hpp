#pragma once
// Numbers in the fit's warnings and advice: `digits` significant digits, as an ostream prints them.
#include <sstream>
#include <string>

namespace luding::fit {

inline std::string num(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace luding::fit
