#include "oblique_leapfrog.hpp"

#include <stdexcept>
#include <string>

namespace luding::dem {

void check_oblique(const LeapfrogSetup& o) {
  check_setup(o.s);
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("dem oblique replay: ") + what);
  };
  need(o.s.law.code == Code::yade || o.s.law.code == Code::woo, "only yade and woo (leapfrog codes) here");
  need(o.angle_deg >= 0.0 && o.angle_deg < 90.0, "needs 0 <= angle_deg < 90");
  need(o.inertia1 > 0.0 && std::isfinite(o.inertia1) && (o.s.m2 == 0.0 || (o.inertia2 > 0.0 && std::isfinite(o.inertia2))),
       "needs finite inertias > 0");
  need(o.s.m2 == 0.0 || o.s.r2 > 0.0, "needs r2 > 0 for two spheres");
  need(o.tan_phi >= 0.0 && o.k_t >= 0.0 && o.visc_t >= 0.0 && o.dyn_div_stat >= 0.0 && o.k_r >= 0.0 &&
           o.stat_r >= 0.0 && o.visc_r >= 0.0,
       "tangential and rolling coefficients must be >= 0");
  need(std::isfinite(o.spin1) && std::isfinite(o.spin2), "spins must be finite");
}

}  // namespace luding::dem
