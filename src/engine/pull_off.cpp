#include "pull_off.hpp"

#include <stdexcept>

#include "model/law.hpp"

namespace luding::engine {

double preload_overlap(const model::LawParams& p, const Preload& load) {
  if (!std::isnan(load.overlap)) return load.overlap;
  const double f = load.force - p.f0;  // f_hys at the end of loading
  if (!(f > 0.0)) throw std::invalid_argument("preload_force must exceed pullOffForce f0");
  const double on_k1 = f / p.k1;
  const double ds = model::delta_star(p);
  if (on_k1 <= ds || p.conv.above_plastic_limit == model::AbovePlasticLimit::k1_unbounded) return on_k1;
  return model::unloading_line(p, ds).delta0 + f / p.kp;  // kp (δ − δ0*) = f beyond δ*
}

double pull_off(const model::LawParams& p, const Preload& load) {
  const double dmax = preload_overlap(p, load);
  const model::Line l = model::unloading_line(p, dmax);
  // On the way out f_hys + f0 is smallest at δmin (eq. 5); the non-contact ramp (eq. 8) and the
  // force-free dent (kc = 0) never go below f0.
  return p.f0 - p.kc * model::delta_min(p, l);
}

}  // namespace luding::engine
