// The switching table (model/switching.hpp): each guard's function vanishes where its branch
// really ends according to the force law, and commits the right history.
#include <catch2/catch.hpp>

#include "model/law.hpp"
#include "model/switching.hpp"
#include "section5.hpp"

using namespace luding::model;
using Catch::Matchers::WithinAbs;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)

namespace {
bool armed(const Guards& gs, Switch s, int dir, Branch next) {
  for (int i = 0; i < gs.count; ++i)
    if (gs.list[i].kind == s && gs.list[i].direction == dir && gs.list[i].next == next) return true;
  return false;
}
}  // namespace

TEST_CASE("switching functions vanish where the law changes branch", "[switching]") {
  const LawParams p = table();
  const History h{0.02};
  const Line l = unloading_line(p, h.delta_max);
  const double dmin = delta_min(p, l);
  CHECK_THAT(switch_value(p, h, Switch::adhesion, dmin, 0, 0), WithinAbs(0, 1e-18));
  CHECK(hysteretic_force(p, h, dmin * (1 + 1e-9)).branch == Branch::unloading);
  CHECK(hysteretic_force(p, h, dmin * (1 - 1e-9)).branch == Branch::adhesive);
  CHECK(switch_value(p, h, Switch::reload, 0.02, 0, 0) == 0.0);
  CHECK(switch_value(p, h, Switch::plastic_limit, delta_star(p), 0, 0) == 0.0);
  CHECK(switch_value(p, h, Switch::turning, 0.01, -3.0, 0) == -3.0);
}

TEST_CASE("guard table of every branch", "[switching]") {
  LawParams p = table();
  const History h{0.02};
  CHECK(armed(guards(p, h, Branch::loading), Switch::turning, -1, Branch::unloading));
  CHECK(armed(guards(p, h, Branch::loading), Switch::plastic_limit, +1, Branch::plastic_limit));
  CHECK(armed(guards(p, h, Branch::unloading), Switch::reload, +1, Branch::loading));
  CHECK(armed(guards(p, h, Branch::unloading), Switch::adhesion, -1, Branch::adhesive));
  CHECK(armed(guards(p, History{0.04}, Branch::unloading), Switch::reload, +1, Branch::plastic_limit));
  CHECK(armed(guards(p, h, Branch::adhesive), Switch::turning, +1, Branch::unloading));
  CHECK(armed(guards(p, h, Branch::adhesive), Switch::contact, -1, Branch::separated));
  p.f0 = -0.1;
  p.delta_c = 0.01;
  CHECK(armed(guards(p, h, Branch::adhesive), Switch::contact, -1, Branch::non_contact));
  CHECK(armed(guards(p, h, Branch::separated), Switch::range, +1, Branch::non_contact));
  p.conv.above_plastic_limit = AbovePlasticLimit::k1_unbounded;
  CHECK_FALSE(armed(guards(p, h, Branch::loading), Switch::plastic_limit, +1, Branch::plastic_limit));
  p.kc = 0;
  CHECK(armed(guards(p, h, Branch::unloading), Switch::adhesion, -1, Branch::free));
}

TEST_CASE("branch forces reproduce the law", "[switching]") {
  const LawParams p = table();
  const History h{0.02};
  const Line l = unloading_line(p, 0.02);
  for (double d : {0.016, 0.015, 0.012}) {
    const LinearForce f = branch_force(p, h, Branch::unloading, 0.0);
    CHECK_THAT(f.k * d + f.c, WithinAbs(hysteretic_force(p, h, d).force, 1e-14));
  }
  const LinearForce a = branch_force(p, h, Branch::adhesive, 0.0);
  CHECK_THAT(a.k * 0.005 + a.c, WithinAbs(hysteretic_force(p, h, 0.005).force, 1e-14));
  const LinearForce k = branch_force(p, h, Branch::plastic_limit, 0.0);
  CHECK_THAT(k.k * 0.04 + k.c, WithinAbs(7.5, 1e-13));
  (void)l;
}

TEST_CASE("commit: adhesive turn resets onto the line, contact clears", "[switching]") {
  const LawParams p = table();
  const History h{0.02};
  const Guard turn{Switch::turning, +1, Branch::unloading};
  const History n = commit(p, h, Branch::adhesive, turn, 0.005);
  const Line l = unloading_line(p, n.delta_max);
  CHECK_THAT(l.k2 * (0.005 - l.delta0), WithinAbs(-0.5, 1e-13));
  CHECK(commit(p, h, Branch::adhesive, Guard{Switch::contact, -1, Branch::separated}, 0).delta_max == 0);
  const History top = commit(p, History{0.01}, Branch::loading, Guard{Switch::turning, -1, Branch::unloading}, 0.015);
  CHECK(top.delta_max == 0.015);
}

#include "model/trap.hpp"

TEST_CASE("trap: undamped orbit inside the line, escape when it reaches an end", "[trap]") {
  const LawParams p = table();
  const History h{0.02};
  const Line l = unloading_line(p, 0.02);
  // At rest at δ0 on the line: trapped with a zero orbit.
  Trap t = trap_on_line(p, h, Branch::unloading, l.delta0, 0.0, 1.0, 0.0, 1e-12);
  CHECK(t.trapped);
  CHECK_THAT(t.high - t.low, WithinAbs(0.0, 1e-15));
  // Starting at the peak with δ' = 0: the lower turning point 2δ0 − δmax lies above δmin here?
  const double lower = 2 * l.delta0 - 0.02;
  t = trap_on_line(p, h, Branch::unloading, 0.02, 0.0, 1.0, 0.0, 1e-12);
  CHECK(t.trapped == (lower >= delta_min(p, l)));
  // Enough speed to reach the loading line: free.
  CHECK_FALSE(trap_on_line(p, h, Branch::unloading, l.delta0, 1.0, 1.0, 0.0, 1e-12).trapped);
  // Damped: rest at the line's equilibrium.
  t = trap_on_line(p, h, Branch::unloading, l.delta0, 1e-4, 1.0, 0.3, 1e-12);
  CHECK(t.trapped);
  CHECK_THAT(t.rest, WithinAbs(l.delta0, 1e-15));
}

#include "model/trap_energy.hpp"

TEST_CASE("trap_with_energy: energy outside the normal motion widens the bound", "[trap]") {
  // At rest at the line's equilibrium δ0 (f0 = 0) with energy `other` elsewhere: the bound is
  // δ0 ± √(2 other/k2) (½ k2 A² = other), trapped while that stays inside (δmin, δmax).
  const LawParams p = table();
  const History h{0.02};
  const Line l = unloading_line(p, 0.02);
  const double room = std::fmin(0.02 - l.delta0, l.delta0 - delta_min(p, l));  // to the nearer end
  const double fits = 0.5 * l.k2 * (0.9 * room) * (0.9 * room), escapes = 0.5 * l.k2 * (1.1 * room) * (1.1 * room);
  Trap t = trap_with_energy(p, h, Branch::unloading, l.delta0, 0.0, fits, 1.0, 1e-12);
  REQUIRE(t.trapped);
  CHECK_THAT(t.high - l.delta0, WithinAbs(0.9 * room, 1e-15));
  CHECK(std::isnan(t.rest));  // a bound, never a rest point
  CHECK_FALSE(trap_with_energy(p, h, Branch::unloading, l.delta0, 0.0, escapes, 1.0, 1e-12).trapped);
  // other = 0 is trap_on_line undamped; a normal rate and the same energy elsewhere are alike.
  const double v = std::sqrt(2.0 * fits);  // m* = 1
  const Trap a = trap_with_energy(p, h, Branch::unloading, l.delta0, v, 0.0, 1.0, 1e-12);
  const Trap b = trap_on_line(p, h, Branch::unloading, l.delta0, v, 1.0, 0.0, 1e-12);
  CHECK(a.high == b.high);
  CHECK_THAT(a.high, WithinAbs(t.high, 1e-15));
  CHECK_THAT(energy_rate(0.0, fits, 1.0), WithinAbs(v, 1e-15));
}
