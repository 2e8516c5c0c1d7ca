#pragma once
// Recursive comparison of an expected JSON result with an actual one (reference regression):
// numbers within max(abs, rel·|expected|), everything else exactly.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace luding::io {

struct Tolerance {
  double rel = 1e-12;
  double abs = 0.0;
};

struct Mismatch {
  std::string path;
  std::string expected, actual;
};

// Every key of `expected` must be in `actual`; keys only in `actual` are ignored.
std::vector<Mismatch> compare(const nlohmann::json& expected, const nlohmann::json& actual, const Tolerance& tol,
                              const std::string& path = "");

}  // namespace luding::io
