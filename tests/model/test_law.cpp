// The force law, docs/model.md eq. (2)–(8): the quasi-static table of model.md §5 (values from
// the closed forms there), continuity at every switch, both reset formulas, kc = 0.
#include <catch2/catch.hpp>

#include "model/law.hpp"
#include "section5.hpp"

using namespace luding::model;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)

namespace {
struct Row {
  double delta, force;
  Branch branch;
  bool at_switch = false;
};
}  // namespace

TEST_CASE("plastic limit overlap and its line, eq. (2)-(4)", "[law]") {
  const LawParams p = table();
  CHECK_THAT(delta_star(p), WithinRel(0.03125, 1e-15));
  const Line l = unloading_line(p, delta_star(p));
  CHECK_THAT(l.k2, WithinRel(500.0, 1e-15));
  CHECK_THAT(l.delta0, WithinRel(0.025, 1e-14));  // δ0* = φf a12
  CHECK_THAT(delta_min(p, l), WithinRel(1.0 / 48.0, 1e-14));
  const Line l2 = unloading_line(p, 0.02);
  CHECK_THAT(l2.k2, WithinRel(356.0, 1e-15));
  CHECK_THAT(l2.delta0, WithinRel(0.0143820224719101, 1e-13));
}

TEST_CASE("model.md section 5 table, kp_line + consistent", "[law]") {
  const LawParams p = table();
  // Path 0 → 0.02 → 0.005 → 0.04 → 0, evaluated at the table's overlaps in path order.
  const Row rows[] = {
      {0.01, 1.0, Branch::loading},
      {0.02, 2.0, Branch::loading},
      {0.016, 0.576, Branch::unloading},
      {0.0143820224719101, 0.0, Branch::unloading},
      {0.0112280701754387, -1.12280701754386, Branch::unloading, true},
      {0.005, -0.5, Branch::adhesive},
      {0.01, 0.747877538267963, Branch::unloading},
      {0.0116855865354369, 1.16855865354369, Branch::loading, true},
      {0.03, 3.0, Branch::loading},
      {0.035, 5.0, Branch::plastic_limit},
      {0.04, 7.5, Branch::plastic_limit},
      {0.03, 2.5, Branch::unloading},
      {0.025, 0.0, Branch::unloading},
      {0.0208333333333333, -2.08333333333333, Branch::unloading, true},
      {0.02, -2.0, Branch::adhesive},
      {0.01, -1.0, Branch::adhesive},
  };
  History h;
  for (const Row& r : rows) {
    const HysteresisResult res = hysteretic_force(p, h, r.delta);
    INFO("delta = " << r.delta);
    CHECK_THAT(res.force, WithinAbs(r.force, 1e-12));
    // At a switch the table's 15-digit δ may fall on either side: only the force is compared.
    if (!r.at_switch) CHECK(res.branch == r.branch);
    h = res.next;
    if (r.delta == 0.005) CHECK_THAT(h.delta_max, WithinRel(0.0116855865354369, 1e-13));
  }
  CHECK_THAT(h.delta_max, WithinRel(0.0184629120178363, 1e-13));
}

TEST_CASE("model.md section 5 beyond delta*, k1_unbounded", "[law]") {
  LawParams p = table();
  p.conv.above_plastic_limit = AbovePlasticLimit::k1_unbounded;
  History h;
  for (double d : {0.02, 0.005, 0.03, 0.035}) h = hysteretic_force(p, h, d).next;
  CHECK_THAT(hysteretic_force(p, h, 0.035).force, WithinAbs(3.5, 1e-12));
  const HysteresisResult r = hysteretic_force(p, h, 0.04);
  CHECK_THAT(r.force, WithinAbs(4.0, 1e-12));
  CHECK(r.branch == Branch::loading);
  // Unloading from 0.04 follows kp (δ − δ0) with δ0 = (1 − k1/kp) δmax.
  CHECK_THAT(hysteretic_force(p, r.next, 0.035).force, WithinAbs(500 * (0.035 - 0.8 * 0.04), 1e-12));
}

TEST_CASE("f_hys is continuous at every switch", "[law]") {
  for (auto conv : {AbovePlasticLimit::kp_line, AbovePlasticLimit::k1_unbounded}) {
    LawParams p = table();
    p.conv.above_plastic_limit = conv;
    for (double dmax : {0.01, 0.02, 0.03125, 0.04}) {
      History h;
      h = hysteretic_force(p, h, dmax).next;
      const Line l = unloading_line(p, h.delta_max);
      const double eps = 1e-9;
      // δmax (loading ↔ line), δ0, δmin (line ↔ adhesive), δ* (loading ↔ kp line).
      for (double x : {h.delta_max * (1 - 1e-12), l.delta0, delta_min(p, l)}) {
        const double below = hysteretic_force(p, h, x - eps).force;
        const double above = hysteretic_force(p, h, x + eps * 0).force;
        INFO("dmax = " << dmax << " x = " << x);
        CHECK_THAT(below, WithinAbs(above, 600 * eps));
      }
    }
    History h;
    const double ds = delta_star(p);
    const double lo = hysteretic_force(p, h, ds * (1 - 1e-12)).force;
    const double hi = hysteretic_force(p, hysteretic_force(p, h, ds * (1 - 1e-12)).next, ds * (1 + 1e-12)).force;
    CHECK_THAT(lo, WithinAbs(hi, 1e-9));
  }
}

TEST_CASE("consistent reset solves its defining equation", "[law]") {
  for (auto conv : {AbovePlasticLimit::kp_line, AbovePlasticLimit::k1_unbounded}) {
    LawParams p = table();
    p.conv.above_plastic_limit = conv;
    for (double d : {1e-6, 0.001, 0.01, 0.02, 0.03, 0.05}) {
      // kp_line: the adhesive branch exists only below δmin* = 1/48.
      if (conv == AbovePlasticLimit::kp_line && d > 1.0 / 48.0) continue;
      const double m = consistent_reset(p, d);
      const Line l = unloading_line(p, m);
      // Defining equation (eq. 6, A2): the new line passes through (δ, −kc δ).
      INFO("delta = " << d);
      CHECK_THAT(l.k2 * (d - l.delta0), WithinAbs(-p.kc * d, 1e-13 * (1 + p.kp * d)));
    }
  }
}

TEST_CASE("fixed_k2 reset solves its defining equation with the current k2", "[law]") {
  LawParams p = table();
  p.conv.adhesive_reset = AdhesiveReset::fixed_k2;
  const Line cur = unloading_line(p, 0.02);
  const double d = 0.005;
  const double m = fixed_k2_reset(p, cur, d);
  // (k2 − k1) m = (k2 + kc) δ: the current-slope line through (δ, −kc δ) meets k1 δ at m.
  CHECK_THAT((cur.k2 - p.k1) * m, WithinRel((cur.k2 + p.kc) * d, 1e-15));
  History h{0.02};
  CHECK_THAT(hysteretic_force(p, h, d).next.delta_max, WithinRel(m, 1e-15));
  // Iterating the per-step map converges to the consistent reset (numerics: it contracts).
  double x = 0.02;
  for (int i = 0; i < 200; ++i) x = fixed_k2_reset(p, unloading_line(p, x), d);
  CHECK_THAT(x, WithinRel(consistent_reset(p, d), 1e-12));
}

TEST_CASE("reset none keeps delta_max", "[law]") {
  LawParams p = table();
  p.conv.adhesive_reset = AdhesiveReset::none;
  const HysteresisResult r = hysteretic_force(p, History{0.02}, 0.005);
  CHECK(r.branch == Branch::adhesive);
  CHECK(r.next.delta_max == 0.02);
}

TEST_CASE("kc = 0: the force-free dent tracks delta on unloading", "[law]") {
  LawParams p = table();
  p.kc = 0;
  History h = hysteretic_force(p, History{}, 0.02).next;
  const double d0 = unloading_line(p, 0.02).delta0;
  const HysteresisResult r = hysteretic_force(p, h, 0.5 * d0);
  CHECK(r.force == 0.0);
  CHECK(r.branch == Branch::free);
  CHECK_THAT(unloading_line(p, r.next.delta_max).delta0, WithinRel(0.5 * d0, 1e-13));
}

TEST_CASE("open contact clears the history; non-contact force, eq. (8)", "[law]") {
  LawParams p = table();
  p.f0 = -0.3;
  p.delta_c = 0.01;
  const HysteresisResult r = hysteretic_force(p, History{0.02}, -1e-3);
  CHECK(r.next.delta_max == 0.0);
  CHECK(r.force == 0.0);
  CHECK_THAT(non_contact_force(p, 0.0), WithinAbs(-0.3, 1e-15));
  CHECK_THAT(non_contact_force(p, -0.005), WithinAbs(-0.15, 1e-15));
  CHECK(non_contact_force(p, -0.01) == 0.0);
  CHECK(non_contact_force(p, -0.02) == 0.0);
  // eq. (7) at δ → 0+ meets eq. (8) at δ = 0: f0.
  CHECK_THAT(total_normal_force(p, 0.0, 1e-300, 0.0, 0.0), WithinAbs(-0.3, 1e-15));
}

TEST_CASE("total force: damping acts at every positive overlap; limitForce", "[law]") {
  LawParams p = table();
  CHECK_THAT(total_normal_force(p, -0.5, 0.005, -2.0, 0.1), WithinAbs(-0.7, 1e-15));
  p.kc = 0;
  p.conv.limit_force = true;
  CHECK(total_normal_force(p, 0.1, 0.005, -2.0, 0.1) == 0.0);
  p.kc = 100;  // clipping only when kc = 0 and f0 = 0
  CHECK_THAT(total_normal_force(p, 0.1, 0.005, -2.0, 0.1), WithinAbs(-0.1, 1e-15));
}
