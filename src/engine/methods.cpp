#include "collide.hpp"

namespace luding::engine {

const std::vector<std::string>& known_methods() {
  // GSL odeiv2 steppers (integrate/), the exact piecewise solver (analytic/), the DEM baseline.
  static const std::vector<std::string> m = {"auto",  "exact",   "verlet", "rk2",    "rk4",
                                             "rkf45", "rkck",    "rk8pd",  "msadams", "msbdf",
                                             "rk4imp", "rk2imp", "rk1imp", "bsimp"};
  return m;
}

}  // namespace luding::engine
