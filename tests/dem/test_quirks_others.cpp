// MercuryDPM, Yade and Woo quirks of docs/dialects.md, one test each (model.md §5 table).
#include <catch2/catch.hpp>

#include "quirks.hpp"

using namespace luding::dem;
using luding::model::Branch;

TEST_CASE("mercurydpm: delta_max capped at delta*, kp line beyond (iii)", "[dem][quirk]") {
  const Params p = table(Code::mercurydpm);
  const double ds = delta_star(p), d = 1.6 * ds;
  const Force f = contact_force(p, State{}, d, 0.0);
  CHECK(f.next.delta_max == ds);
  CHECK(f.f_hys == Approx(p.kp * (d - p.phi_f * p.a12)).epsilon(1e-14));  // δ0* = φf a12
}

TEST_CASE("mercurydpm: Singh reset tested on the force before the dashpot", "[dem][quirk]") {
  Params p = table(Code::mercurydpm);
  p.gamma_n = 1e3;  // a dashpot that would push the total far above −kc δ
  State s;
  s = contact_force(p, s, 0.02, 0.0).next;
  const Force f = contact_force(p, s, 0.005, -1.0);
  const double k2 = p.k1 + (p.kp - p.k1) * 0.02 / delta_star(p);
  CHECK(f.branch == Branch::adhesive);
  CHECK(f.next.delta_max == Approx((k2 + p.kc) / (k2 - p.k1) * 0.005).epsilon(1e-15));
  CHECK(f.force == Approx(-p.kc * 0.005 - 1e3).epsilon(1e-15));
  CHECK_FALSE(contact_force(p, f.next, 0.0, 0.0).next.active);  // δ ≤ 0 erases δmax
}

TEST_CASE("yade: k2 lags one step behind DeltMax; delta0 capped at delta0*", "[dem][quirk]") {
  const Params p = table(Code::yade);
  State s;
  s = contact_force(p, s, 0.01, 0.0).next;  // first call: k2 from DeltMax = 0, i.e. k1
  CHECK(s.k2 == p.k1);
  CHECK(s.delta_null == 0.0);  // (1 − k1/k2) DeltMax with the lagged k2 = k1
  s = contact_force(p, s, 0.011, 0.0).next;
  CHECK(s.k2 == Approx(p.k1 + (p.kp - p.k1) * 0.01 / delta_star(p)).epsilon(1e-15));  // from 0.01, not 0.011
  State big;
  big = contact_force(p, big, 0.1, 0.0).next;
  big = contact_force(p, big, 0.2, 0.0).next;
  CHECK(big.delta_null == p.phi_f * p.a12);  // min(·, DeltPNull)
}

TEST_CASE("yade: adhesive reset only while delta decreases", "[dem][quirk]") {
  const Params p = table(Code::yade);
  State s;
  walk(p, s, 0, 0.02, 20);
  const Force down = contact_force(p, s, 0.005, 0.0);
  CHECK(down.branch == Branch::adhesive);
  CHECK(down.f_hys == Approx(-p.kc * 0.005).epsilon(1e-15));
  State up = s;
  up.delta_prev = 0.004;  // δ increased into the same point: no reset, force below −kc δ
  const Force f = contact_force(p, up, 0.005, 0.0);
  CHECK(f.f_hys < -p.kc * 0.005);
  CHECK(f.next.delta_max == s.delta_max);
}

TEST_CASE("yade: sphere-wall has delta* = 0: zero force on the first step, then an elastic kp spring", "[dem][quirk]") {
  Params p = table(Code::yade);
  p.a12 = 0.0;
  State s;
  const Force first = contact_force(p, s, 1e-3, 0.0);
  CHECK(first.force == 0.0);  // 0/0 = NaN in k2 and DeltNull: every comparison fails
  s = first.next;
  const Force load = contact_force(p, s, 2e-3, 0.0);
  CHECK(load.force == Approx(p.kp * 2e-3).epsilon(1e-15));
  const Force unload = contact_force(p, load.next, 1e-3, 0.0);
  CHECK(unload.force == Approx(p.kp * 1e-3).epsilon(1e-15));  // no plasticity, no adhesion
  State early = first.next;  // unloading on the second step: DeltNull stays NaN, force 0
  CHECK(contact_force(p, early, 0.5e-3, 0.0).force == 0.0);
}

TEST_CASE("woo: delta_max from the overlap at creation, delta0 uncapped (i), no reset", "[dem][quirk]") {
  const Params p = table(Code::woo);
  const double d = 1.6 * delta_star(p);
  const Force f = contact_force(p, State{}, d, 0.0);
  CHECK(f.next.delta_max == d);
  CHECK(f.f_hys == Approx(p.k1 * d).epsilon(1e-15));  // k1 line above δ*
  State s;
  walk(p, s, 0, 0.02, 1);
  const Force a = contact_force(p, s, 0.005, 0.0);
  CHECK(a.branch == Branch::adhesive);
  CHECK(a.next.delta_max == 0.02);
}
