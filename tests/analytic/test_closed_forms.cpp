// The closed forms of model.md §4 (analytic/closed_forms.hpp) against each other and against
// the defining energy balances: each §4 statement is checked where two of them meet.
#include <catch2/catch.hpp>
#include <cmath>

#include "analytic/closed_forms.hpp"
#include "model/damping.hpp"
#include "section5.hpp"

using namespace luding;
using namespace luding::analytic::closed;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)

TEST_CASE("scales of section 4", "[closed_forms]") {
  const model::LawParams p = table();
  CHECK_THAT(omega1(p, 1.0), WithinRel(10.0, 1e-15));
  CHECK_THAT(v_star(p, 1.0), WithinRel(0.3125, 1e-15));           // δ* ω1
  CHECK_THAT(k2_after(p, 1.0, 0.3125), WithinRel(500.0, 1e-15));  // k2(v*) = kp, eq. (3)
  CHECK_THAT(time_to_peak(p, 1.0), WithinRel(M_PI / 20, 1e-15));
}

TEST_CASE("e^2 below v*: kc = 0 limit and the sticking onset", "[closed_forms]") {
  model::LawParams p = table();
  // At v_s1 the loop consumes the whole impact energy: e² = 0 (k2/k1 = 2 + k1/kc = 3).
  CHECK_THAT(e2_below(p, 1.0, v_s1(p, 1.0)), WithinAbs(0.0, 1e-15));
  CHECK_THAT(k2_after(p, 1.0, v_s1(p, 1.0)), WithinRel(300.0, 1e-15));
  CHECK(e2_below(p, 1.0, 0.99 * v_s1(p, 1.0)) > 0.0);
  CHECK(e2_below(p, 1.0, 1.01 * v_s1(p, 1.0)) < 0.0);
  p.kc = 0;
  for (double v : {0.01, 0.1, 0.3}) {
    CHECK_THAT(e2_below(p, 1.0, v), WithinRel(std::pow(e_kc0(p, 1.0, v), 2), 1e-15));
  }
}

TEST_CASE("e^2 above v*: continuity at v*, v_r2, k1_unbounded", "[closed_forms]") {
  model::LawParams p = table();
  const double vs = v_star(p, 1.0);
  CHECK_THAT(e2_above(p, 1.0, vs), WithinAbs(e2_below(p, 1.0, vs), 1e-15));
  CHECK_THAT(e2_above(p, 1.0, v_r2(p, 1.0)), WithinAbs(0.0, 1e-15));
  CHECK(e2_above(p, 1.0, 1e6) > 1.0 - 1e-12);  // → 1 as v0 → ∞ (the elastic core)
  p.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;
  CHECK_THAT(e2_above(p, 1.0, 10 * vs), WithinAbs(e2_below(p, 1.0, vs), 1e-15));
}

TEST_CASE("loop work W: the e^2 of a closed loop, and the capture test", "[closed_forms]") {
  model::LawParams p = table();
  // Without f0 and range, δmax = v0/ω1 and e_far² = 1 − 2W/(m* v0²) is e² below v*.
  for (double v : {0.05, 0.15, 0.3}) {
    CHECK_THAT(delta_max_f0(p, 1.0, v), WithinRel(delta_max(p, 1.0, v), 1e-15));
    CHECK_THAT(e2_far(p, 1.0, v), WithinAbs(e2_below(p, 1.0, v), 1e-15));
  }
  // δmax solves ½ k1 δmax² = ½ m* v0² + |f0| δc/2 + |f0| δmax (energy at the peak).
  p.f0 = -0.2;
  p.delta_c = 0.004;
  const double d = delta_max_f0(p, 1.0, 0.1);
  CHECK_THAT(0.5 * p.k1 * d * d, WithinRel(0.5 * 0.01 + 0.2 * 0.002 + 0.2 * d, 1e-15));
  CHECK(captured_f0(p, 1.0, 0.1) == (e2_far(p, 1.0, 0.1) <= 0.0));
}

TEST_CASE("damped elastic limit inverts eq. (10)", "[closed_forms]") {
  model::LawParams p = table();
  for (double e : {0.2, 0.6, 0.95}) {
    p.gamma_n = model::gamma_from_restitution(e, 2.0, p.k1);
    CHECK_THAT(e_damped_elastic(p, 2.0), WithinRel(e, 1e-14));
  }
}

TEST_CASE("contact time for kc = 0", "[closed_forms]") {
  model::LawParams p = table();
  p.kc = 0;
  // v0 → v*: k2 = kp, e = √(k1/kp), δ0 = δ0* = φf a12 (eq. 4).
  const double vs = v_star(p, 1.0), e = std::sqrt(0.2);
  CHECK_THAT(contact_time_kc0(p, 1.0, vs),
             WithinRel(M_PI / 2 * (0.1 + std::sqrt(1.0 / 500)) + 0.025 / (e * vs), 1e-14));
}
