// The energy and capture ledger every engine closes its run with (model/ledger.hpp): the balance
// impact = rebound + plastic + viscous + friction + left is assembled there, in the engine's
// unit, with the stored elastic and tangential spring energies kept, not dissipated. The numbers
// are powers of two, so every sum below is exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "model/ledger.hpp"

using namespace luding;

TEST_CASE("ledger: an exit reports the work in J and leaves nothing", "[ledger]") {
  model::Ledger l(4.0, "exact");  // unit: m* v0² = 4 J
  l.exit(0.5, 1.5, 0.25, 0.5, 0.125, {0.25, 0.0625, 0.0625});
  const model::CollisionResult& r = l.result();
  CHECK(r.restitution == 0.5);
  CHECK(r.exit_velocity == 1.5);
  CHECK(r.contact_time == 0.25);
  CHECK(!r.stuck);
  CHECK(r.energy.impact == 2.0);
  CHECK(r.energy.rebound == 0.5);
  CHECK(r.energy.plastic == 1.0);
  CHECK(r.energy.viscous == 0.25);
  CHECK(r.energy.friction == 0.25);
  CHECK(r.energy.left == 0.0);
  CHECK(l.energy_left() == 0.0);
  CHECK(r.energy.impact == r.energy.rebound + r.energy.plastic + r.energy.viscous + r.energy.friction);
}

TEST_CASE("ledger: a capture keeps its stored and spring energy out of the dissipation", "[ledger]") {
  model::Ledger l(1.0, "rk8pd");
  model::Kept k;
  k.kinetic = 0.125;
  k.stored = 0.25;
  k.potential = -0.5;  // a bound pair: the f0 well
  k.tangential_kinetic = 0.0625;
  k.tangential_spring = 0.0625;
  // The work as integrated counts the stored energy as hysteretic work and the spring as
  // friction: impact = W_p + W_v + W_f + ½ m* δ'² + potential + ½ m_t u²
  //                  = 0.75 + 0.5 + 0.25 + 0.125 − 0.5 + 0.0625 = 1.1875.
  l.capture(1.1875, {0.75, 0.5, 0.25}, k, {false, NAN, NAN, 0.001});
  const model::CollisionResult& r = l.result();
  CHECK(r.stuck);
  CHECK(r.restitution == 0.0);
  CHECK(r.exit_velocity == 0.0);
  CHECK(std::isnan(r.contact_time));
  CHECK(r.energy.plastic == 0.5);
  CHECK(r.energy.friction == 0.1875);
  CHECK(r.energy.left == 0.0);  // 0.125 + 0.25 − 0.5 + 0.0625 + 0.0625
  CHECK(r.energy.impact == 1.1875);
  CHECK(r.energy.impact == r.energy.rebound + r.energy.plastic + r.energy.viscous + r.energy.friction + r.energy.left);
  CHECK(!r.orbit);
  CHECK(std::isnan(r.orbit_low));
  CHECK(r.rest_overlap == 0.001);
}

TEST_CASE("ledger: an orbit reports its bounds, rest none", "[ledger]") {
  model::Ledger l(2.0, "exact");
  l.capture(0.5, {0.25, 0.0, 0.0}, {}, {true, 1e-6, 2e-6, NAN});
  const model::CollisionResult& r = l.result();
  CHECK(r.orbit);
  CHECK(r.orbit_low == 1e-6);
  CHECK(r.orbit_high == 2e-6);
  CHECK(std::isnan(r.rest_overlap));
  CHECK(r.energy.impact == 1.0);
  CHECK(r.energy.plastic == 0.5);
}

TEST_CASE("ledger: maxima start below any value, events and the residual are kept", "[ledger]") {
  model::Ledger l(1.0, "exact");
  l.observe(-1e-6, -2.0);  // a repulsive f0 turns the pair back before contact
  CHECK(l.result().max_overlap == -1e-6);
  CHECK(l.result().max_force == -2.0);
  l.observe(3e-6, 1.0);
  l.observe(2e-6, 4.0);
  CHECK(l.result().max_overlap == 3e-6);
  CHECK(l.result().max_force == 4.0);
  l.event({0.0, model::EventKind::contact_start, model::Branch::loading, 0.0, 0.0});
  l.event({1.0, model::EventKind::peak, model::Branch::unloading, 3e-6, 1.0});
  CHECK(l.events() == 2);
  l.residual(1e-6);
  const model::CollisionResult r = l.take();
  CHECK(r.residual_overlap == 1e-6);
  CHECK(r.events.size() == 2);
  CHECK(std::string(r.solver.method) == "exact");
}
