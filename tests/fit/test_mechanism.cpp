// Where the fitted law loses the energy of an impact (fit/mechanism.hpp): the work integrals of
// the exact trajectory against the energy balance, and the "mechanism" warning of docs/fit.md.
#include <catch2/catch.hpp>
#include <cmath>

#include "fit/mechanism.hpp"
#include "model/damping.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
// A 1 mm glass bead (R = 0.5 mm, 2500 kg/m³) on a wall: m* = m, R* = R.
model::Pair bead() {
  model::Pair p;
  p.r_eff = 5e-4;
  p.m_eff = 2500.0 * 4.0 / 3.0 * M_PI * std::pow(5e-4, 3);
  return p;
}

model::LawParams law(double phi_f, double kc, double f0, double e) {
  model::LawParams l;
  l.k1 = 2.906e5;
  l.kp = 7.46e5;
  l.kc = kc;
  l.phi_f = phi_f;
  l.f0 = f0;
  l.a12 = 2.0 * bead().r_eff;
  l.gamma_n = model::gamma_from_restitution(e, bead().m_eff, l.k1);
  return l;
}
}  // namespace

TEST_CASE("mechanism: the dashpot on the free dent, adhesion and the energy lost", "[fit][mechanism]") {
  const fit::LossSplit s = fit::loss_split(law(1e-4, 0.0, -2e-5, 0.88), bead(), {}, 0.05);
  INFO("e " << s.restitution << " lost " << s.lost << " free " << s.dashpot_free << " adhesion " << s.adhesion
            << " pull " << s.peak_pull << " dent " << s.dent);
  CHECK(s.restitution > 0.0);
  CHECK_THAT(s.impact, WithinRel(0.5 * bead().m_eff * 0.05 * 0.05, 1e-12));
  CHECK(s.dashpot_free > 0.0);
  CHECK(s.dashpot_free < s.lost);  // a part of what is lost
  CHECK(s.peak_pull < 0.0);        // a pull: the dashpot force γ δ' with δ' < 0
  CHECK(s.dent > 0.0);
}

TEST_CASE("mechanism: the energy split closes the balance, the warning names the dashpot on the free branch",
          "[fit][mechanism]") {
  // The continuum glass-bead fit of docs/fit.md: k1 = k_H/10, phi_f on its floor, kc = 0.
  const fit::LossSplit s = fit::loss_split(law(1e-4, 0.0, -2e-5, 0.88), bead(), {}, 0.05);
  // impact − rebound = plastic + viscous (model.md §7); the dashpot on free is a part of viscous.
  CHECK_THAT(s.plastic + s.viscous, WithinRel(s.lost, 1e-6));
  CHECK(s.dashpot_free <= s.viscous);
  CHECK(s.dashpot_free > 10.0 * s.adhesion);  // f0 = −20 µN pulls far less than the dashpot
  const std::string w = fit::mechanism_warning(s);
  CHECK_THAT(w, Contains("comes from the dashpot pulling on the free branch, not from adhesion"));
  CHECK_THAT(w, Contains("nm dent"));
  // Undamped: no dashpot, no such warning.
  CHECK(fit::mechanism_warning(fit::loss_split(law(1e-4, 0.0, -2e-5, 1.0), bead(), {}, 0.05)).empty());
  // Strong adhesion (kc = 10 k1, f0 = −2 mN) out-pulls the dashpot: no warning.
  const fit::LossSplit a = fit::loss_split(law(1e-4, 2.906e6, -2e-3, 0.88), bead(), {}, 0.05);
  INFO("adhesion " << a.adhesion << " free " << a.dashpot_free << " e " << a.restitution);
  CHECK(fit::mechanism_warning(a).empty());
}
