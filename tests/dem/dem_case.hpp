#pragma once
// The steps the `dem` case tests share (test_dem_case.cpp, test_dem_oblique_case.cpp,
// test_oblique_case.cpp, test_oblique_woo_rolling.cpp): a case read as `collide` reads it, the
// error it raises, a number of an export's text. Each test keeps its own case JSON.
#include <cmath>
#include <string>

#include "io/dem.hpp"
#include "io/error.hpp"

namespace luding::dem_case {

// A case with masses and an impact, its dem section checked (io::check_dem).
inline io::Case parsed(const nlohmann::json& j) {
  io::Case c = io::parse_case(j, io::Needs{.mass = true, .impact = true});
  io::check_dem(c);
  return c;
}

// "path: message" of the io::InputError that parsed(j) throws; "" when j is accepted.
inline std::string error_of(const nlohmann::json& j) {
  try {
    parsed(j);
  } catch (const io::InputError& e) {
    return e.path() + ": " + e.message();
  }
  return "";
}

// The number after `key` in an export's text (NaN: the key is not there).
inline double exported(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  return at == std::string::npos ? NAN : std::stod(text.substr(at + key.size()));
}

}  // namespace luding::dem_case
