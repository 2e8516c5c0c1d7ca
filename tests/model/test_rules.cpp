// The rules model/ owns besides the guard table (switching.hpp, check.hpp, energy.hpp): which
// event a guard reports, the level of a level switch, the non-contact and clipping tests, the
// parameter check and the conservative potential. Every engine calls these; nothing re-derives them.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "model/check.hpp"
#include "model/energy.hpp"
#include "model/law.hpp"
#include "model/switching.hpp"
#include "section5.hpp"

using namespace luding::model;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)

namespace {
const Branch kBranches[] = {Branch::loading,     Branch::unloading, Branch::adhesive, Branch::plastic_limit,
                            Branch::non_contact, Branch::free,      Branch::separated};

// Every convention and force combination that changes the table: (kp_line | k1_unbounded) ×
// (consistent | none) × (kc > 0 | kc = 0 with or without limitForce) × (f0 range on | off).
std::vector<LawParams> variants() {
  std::vector<LawParams> out;
  for (auto a1 : {AbovePlasticLimit::kp_line, AbovePlasticLimit::k1_unbounded})
    for (auto a2 : {AdhesiveReset::consistent, AdhesiveReset::none})
      for (int force = 0; force < 4; ++force) {
        LawParams p = table();
        p.conv.above_plastic_limit = a1;
        p.conv.adhesive_reset = a2;
        if (force >= 1) p.kc = 0.0;
        if (force == 2) p.conv.limit_force = true;
        if (force == 3) {
          p.f0 = -0.1;
          p.delta_c = 0.01;
        }
        out.push_back(p);
      }
  return out;
}
}  // namespace

TEST_CASE("event_of agrees with the guard table on every branch", "[rules]") {
  int checked = 0;
  for (const LawParams& p : variants()) {
    for (const History h : {History{0.02}, History{0.04}}) {  // below and beyond δ* = 0.03125
      for (Branch from : kBranches) {
        const Guards gs = guards(p, h, from);
        for (int i = 0; i < gs.count; ++i) {
          const Guard& g = gs.list[i];
          const EventKind k = event_of(g, from);
          INFO(branch_name(from) << " --" << switch_name(g.kind) << "(" << g.direction << ")--> " << branch_name(g.next)
                                 << ": " << event_name(k));
          ++checked;
          switch (k) {  // what each reported kind claims about the transition
            case EventKind::contact_start: CHECK((!in_contact(from) && in_contact(g.next))); break;
            case EventKind::separation: CHECK((in_contact(from) && !in_contact(g.next))); break;
            case EventKind::enter_range: CHECK(g.next == Branch::non_contact); break;
            case EventKind::leave_range: CHECK(g.next == Branch::separated); break;
            case EventKind::peak:
              CHECK((g.kind == Switch::turning && g.direction < 0));
              CHECK((from == Branch::loading || from == Branch::plastic_limit));
              break;
            case EventKind::turning_point: CHECK((g.kind == Switch::turning && g.next == from)); break;
            case EventKind::branch_change: CHECK(g.next != from); break;
            default: FAIL("a guard reports " << event_name(k));
          }
        }
      }
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("event_of on the transitions of a head-on collision", "[rules]") {
  const Branch L = Branch::loading, U = Branch::unloading, A = Branch::adhesive, S = Branch::separated;
  CHECK(event_of({Switch::contact, +1, L}, S) == EventKind::contact_start);
  CHECK(event_of({Switch::turning, -1, U}, L) == EventKind::peak);
  CHECK(event_of({Switch::turning, -1, Branch::plastic_limit}, Branch::plastic_limit) == EventKind::peak);
  CHECK(event_of({Switch::turning, +1, U}, U) == EventKind::turning_point);
  CHECK(event_of({Switch::turning, -1, U}, U) == EventKind::turning_point);
  CHECK(event_of({Switch::adhesion, -1, A}, U) == EventKind::branch_change);
  CHECK(event_of({Switch::turning, +1, U}, A) == EventKind::branch_change);
  CHECK(event_of({Switch::contact, -1, S}, A) == EventKind::separation);
  CHECK(event_of({Switch::range, +1, Branch::non_contact}, S) == EventKind::enter_range);
  CHECK(event_of({Switch::range, -1, S}, Branch::non_contact) == EventKind::leave_range);
}

TEST_CASE("level of a level switch is the zero of its switching function", "[rules]") {
  LawParams p = table();
  p.f0 = -0.1;
  p.delta_c = 0.01;
  for (const History h : {History{0.02}, History{0.04}}) {
    for (Switch s : {Switch::reload, Switch::adhesion, Switch::plastic_limit, Switch::contact, Switch::range}) {
      INFO(switch_name(s) << " delta_max " << h.delta_max);
      REQUIRE(is_level(s));
      const double L = level(p, h, s);
      CHECK(switch_value(p, h, s, L, 0.0, 0.0) == 0.0);
      CHECK(switch_value(p, h, s, L + 1e-6, 0.0, 0.0) > 0.0);  // g = δ − L grows with δ
    }
  }
  const History h{0.02};
  CHECK(level(p, h, Switch::adhesion) == delta_min(p, unloading_line(p, 0.02)));
  CHECK(level(p, h, Switch::reload) == 0.02);
  CHECK(level(p, History{0.04}, Switch::reload) == delta_star(p));  // kp line: reload at δ*
  CHECK(level(p, h, Switch::range) == -0.01);
  CHECK_FALSE(std::signbit(level(p, h, Switch::contact)));  // +0: the exact solver's convention
  CHECK_FALSE(is_level(Switch::turning));
  CHECK_FALSE(is_level(Switch::force_zero));
}

TEST_CASE("level tolerance admits round-off only", "[rules]") {
  const double L = 1e-13;  // a δmin far below δ* = 1
  CHECK(level_tolerance(L, 1.0) > 0.0);
  CHECK(level_tolerance(L, 1.0) < 1e-13);        // a small level is not swallowed
  CHECK(1.0 + level_tolerance(1.0, 1.0) > 1.0);  // but one ulp of the overlap is inside
  CHECK(level_tolerance(1.0, 1.0) < 1e-13);
}

TEST_CASE("non-contact range, clipping and the outside branch", "[rules]") {
  LawParams p = table();
  CHECK_FALSE(has_non_contact(p));
  p.delta_c = 0.01;
  CHECK_FALSE(has_non_contact(p));  // no f0: eq. (8) vanishes
  p.f0 = -0.1;
  CHECK(has_non_contact(p));
  CHECK(branch_outside(p) == Branch::non_contact);
  CHECK(branch_outside(p, -0.005) == Branch::non_contact);
  CHECK(branch_outside(p, -0.01) == Branch::separated);  // δ = −δc is out of the range
  p.f0 = 0.0;
  CHECK(branch_outside(p, -0.005) == Branch::separated);
  CHECK_FALSE(clipping(p));  // kc > 0
  p.kc = 0.0;
  CHECK_FALSE(clipping(p));  // limitForce off
  p.conv.limit_force = true;
  CHECK(clipping(p));
  p.f0 = -0.1;
  CHECK_FALSE(clipping(p));  // f0 attracts: nothing to clip against
}

TEST_CASE("law_violation names the first broken parameter", "[rules]") {
  CHECK(law_violation(table()) == nullptr);
  struct Bad {
    double LawParams::*field;
    double value;
    const char* name;
  };
  const Bad bad[] = {{&LawParams::k1, 0.0, "k1"},
                     {&LawParams::k1, NAN, "k1"},
                     {&LawParams::kp, 100.0, "kp"},
                     {&LawParams::kp, INFINITY, "kp"},
                     {&LawParams::kc, -1.0, "kc"},
                     {&LawParams::phi_f, 0.0, "phi_f"},
                     {&LawParams::a12, -0.5, "a12"},
                     {&LawParams::f0, 0.1, "f0"},
                     {&LawParams::f0, -INFINITY, "f0"},
                     {&LawParams::delta_c, -1e-3, "delta_c"},
                     {&LawParams::gamma_n, -1.0, "gamma_n"},
                     {&LawParams::gamma_n, NAN, "gamma_n"}};
  for (const Bad& b : bad) {
    LawParams p = table();
    p.*b.field = b.value;
    const char* why = law_violation(p);
    INFO(b.name << " = " << b.value);
    REQUIRE(why != nullptr);
    CHECK(std::string(why).find(std::string(" ") + b.name + " ") != std::string::npos);
  }
  Scene s;
  CHECK(std::string(scene_violation(s)).find("m_eff") != std::string::npos);
  s.pair.m_eff = 1.0;
  CHECK(std::string(scene_violation(s)).find("approach_speed") != std::string::npos);
  s.approach_speed = 0.3;
  CHECK(scene_violation(s) == nullptr);
}

TEST_CASE("conservative potential is the work of f0 and of the eq. (8) ramp", "[rules]") {
  LawParams p = table();
  p.f0 = -0.2;
  CHECK(conservative_potential(p, 0.01) == -0.2 * 0.01);  // no range: f0 δ from δ = 0
  p.delta_c = 0.05;
  // From the start level −δc: ∫ f0 (1 + δ/δc) dδ over [−δc, 0] = f0 δc / 2 (a triangle), then f0 δ.
  const double ramp = 0.5 * (p.f0 * 0.0 + non_contact_force(p, 0.0)) * p.delta_c;
  CHECK(conservative_potential(p, 0.0) == Approx(ramp).epsilon(1e-15));
  CHECK(conservative_potential(p, 0.01) == Approx(ramp - 0.2 * 0.01).epsilon(1e-15));
}
