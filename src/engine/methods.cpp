#include "collide.hpp"

namespace luding::engine {

const std::vector<std::string>& known_methods() {
  // The exact piecewise solver (analytic/), the DEM baseline, then every GSL odeiv2 stepper
  // (integrate::gsl_steppers, the one list of their names).
  static const std::vector<std::string> m = [] {
    std::vector<std::string> all = {"auto", "exact", "verlet"};
    for (const std::string& s : integrate::gsl_steppers()) all.push_back(s);
    return all;
  }();
  return m;
}

std::string method_name(const Method& m) {
  switch (m.family) {
    case MethodFamily::automatic: return "auto";
    case MethodFamily::exact: return "exact";
    case MethodFamily::verlet: return "verlet";
    case MethodFamily::gsl: return integrate::stepper_name(m.stepper);
  }
  return "auto";
}

std::optional<Method> method_by_name(std::string_view name) {
  if (name == "auto") return Method{};
  if (name == "exact") return Method{MethodFamily::exact};
  if (name == "verlet") return Method{MethodFamily::verlet};
  if (const auto s = integrate::stepper_by_name(name)) return Method{MethodFamily::gsl, *s};
  return std::nullopt;
}

}  // namespace luding::engine
