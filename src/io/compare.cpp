#include "compare.hpp"

#include <cmath>

#include "json_read.hpp"

namespace luding::io {

std::vector<Mismatch> compare(const json& expected, const json& actual, const Tolerance& tol, const std::string& path) {
  std::vector<Mismatch> out;
  auto mismatch = [&](const std::string& p) { out.push_back({p, show(expected), show(actual)}); };
  if (expected.is_number() && actual.is_number()) {
    const double e = expected.get<double>(), a = actual.get<double>();
    if (!(std::fabs(a - e) <= std::max(tol.abs, tol.rel * std::fabs(e)))) mismatch(path);
  } else if (expected.is_object() && actual.is_object()) {
    for (auto it = expected.begin(); it != expected.end(); ++it) {
      const std::string p = join_path(path, it.key());
      if (!actual.contains(it.key())) {
        out.push_back({p, show(it.value()), "(missing)"});
        continue;
      }
      auto sub = compare(it.value(), actual.at(it.key()), tol, p);
      out.insert(out.end(), sub.begin(), sub.end());
    }
  } else if (expected.is_array() && actual.is_array()) {
    if (expected.size() != actual.size()) {
      out.push_back({path + " (length)", std::to_string(expected.size()), std::to_string(actual.size())});
      return out;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      auto sub = compare(expected[i], actual[i], tol, join_path(path, i));
      out.insert(out.end(), sub.begin(), sub.end());
    }
  } else if (expected != actual) {
    mismatch(path);
  }
  return out;
}

}  // namespace luding::io
