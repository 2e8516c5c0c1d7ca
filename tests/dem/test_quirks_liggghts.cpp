// Every LIGGGHTS / Aspherix quirk of docs/dialects.md, one test each, on the model.md §5 table.
#include <catch2/catch.hpp>

#include "quirks.hpp"

using namespace luding::dem;
using luding::model::Branch;

TEST_CASE("liggghts-luding: history stored uncapped, kp line above delta* (iii)", "[dem][quirk]") {
  const Params p = table(Code::liggghts_luding);
  const double ds = delta_star(p), d = 1.6 * ds;
  const Force f = contact_force(p, State{}, d, 0.0);
  CHECK(f.next.delta_max == d);  // normal_model_luding.h:148-153, no min(δ*, ·)
  CHECK(f.f_hys == Approx(p.kp * (d - ds) + p.k1 * ds).epsilon(1e-15));
  CHECK(f.f_hys > p.k1 * d);  // not the k1 line: behaviour (iii)
  CHECK(f.branch == Branch::plastic_limit);
}

TEST_CASE("liggghts-luding: Singh fixed-k2 reset, f0 only in contact, limitForce", "[dem][quirk]") {
  Params p = table(Code::liggghts_luding);
  State s;
  walk(p, s, 0, 0.02, 1);
  const double k2 = p.k1 + (p.kp - p.k1) * 0.02 / delta_star(p);
  const Force f = contact_force(p, s, 0.005, 0.0);  // below the adhesive branch in one step
  CHECK(f.branch == Branch::adhesive);
  CHECK(f.next.delta_max == Approx((k2 + p.kc) / (k2 - p.k1) * 0.005).epsilon(1e-15));
  p.f0 = -0.3;  // switched on abruptly at δ = 0+: no ramp
  CHECK(contact_force(p, State{}, 1e-12, 0.0).force == Approx(p.k1 * 1e-12 - 0.3).epsilon(1e-12));
  CHECK(contact_force(p, State{}, -1e-12, 0.0).force == 0.0);
  Params q = table(Code::liggghts_luding, 0.0);
  q.gamma_n = 10.0;
  q.conv.limit_force = true;  // code default: a pulling dashpot is clipped when kc = f0 = 0
  CHECK(contact_force(q, State{}, 1e-3, -1.0).force == 0.0);
  q.conv.limit_force = false;
  CHECK(contact_force(q, State{}, 1e-3, -1.0).force == Approx(0.1 - 10.0).epsilon(1e-15));
  Params r = table(Code::liggghts_luding, 50.0);
  r.gamma_n = 10.0;
  r.conv.limit_force = true;  // kc > 0: limitForce does nothing
  CHECK(contact_force(r, State{}, 1e-3, -1.0).force < 0.0);
}

TEST_CASE("liggghts-hysteresis (>= 3.0.5): consistent quadratic reset, no f0, no limitForce", "[dem][quirk]") {
  Params p = table(Code::liggghts_hysteresis);
  p.f0 = -0.3;
  p.conv.limit_force = true;
  State s;
  walk(p, s, 0, 0.02, 1);
  const Force f = contact_force(p, s, 0.005, 0.0);
  // model.md §5: the line through (0.005, −kc 0.005) has δmax = 0.0116855865354369.
  CHECK(f.next.delta_max == Approx(0.0116855865354369).epsilon(1e-13));
  CHECK(f.force == Approx(-0.5).epsilon(1e-15));  // no f0
}

TEST_CASE("liggghts-hysteresis-3.0.4: loading stays on k1 above delta* (i), no reset", "[dem][quirk]") {
  const Params p = table(Code::liggghts_hysteresis_304);
  const double d = 1.6 * delta_star(p);
  const Force f = contact_force(p, State{}, d, 0.0);
  CHECK(f.f_hys == Approx(p.k1 * d).epsilon(1e-15));
  CHECK(f.branch == Branch::loading);
  State s;
  walk(p, s, 0, 0.02, 1);
  const Force a = contact_force(p, s, 0.005, 0.0);
  CHECK(a.branch == Branch::adhesive);
  CHECK(a.next.delta_max == 0.02);  // no reset
}

TEST_CASE("aspherix: both readings of the reset differ on the model.md section 5 path", "[dem][quirk]") {
  Params p = table(Code::aspherix);
  p.conv.limit_force = false;
  double f_of[2];
  for (luding::model::AdhesiveReset r : {luding::model::AdhesiveReset::consistent, luding::model::AdhesiveReset::fixed_k2}) {
    p.conv.adhesive_reset = r;
    State s;
    walk(p, s, 0, 0.02, 200);
    walk(p, s, 0.02, 0.005, 150);
    f_of[r == luding::model::AdhesiveReset::consistent ? 0 : 1] = walk(p, s, 0.005, 0.01, 50).force;
  }
  CHECK(f_of[0] == Approx(0.747877538267963).epsilon(1e-12));  // model.md §5 table
  CHECK(std::fabs(f_of[1] - f_of[0]) > 1e-3);
}

TEST_CASE("aspherix: linear non-contact ramp f0 (1 + delta/delta_c), history cleared", "[dem][quirk]") {
  Params p = table(Code::aspherix);
  p.f0 = -0.2;
  p.delta_c = 0.01;
  State s;
  walk(p, s, 0, 0.02, 1);
  const Force r = contact_force(p, s, -0.0025, 0.0);
  CHECK(r.force == Approx(-0.2 * 0.75).epsilon(1e-15));
  CHECK(r.branch == Branch::non_contact);
  CHECK_FALSE(r.next.active);
  CHECK(contact_force(p, State{}, -0.01, 0.0).force == 0.0);
}
