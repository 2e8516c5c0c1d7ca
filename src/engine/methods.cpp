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

}  // namespace luding::engine
