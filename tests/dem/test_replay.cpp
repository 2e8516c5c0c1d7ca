// Replay integrators (docs/dialects.md "Integrators"): the t = 0 rules, phase averaging, stuck.
#include <catch2/catch.hpp>

#include "scenes.hpp"
#include "engine/replay.hpp"

using namespace luding::dem;

TEST_CASE("replay t = 0: Woo's first step has no force, Yade's applies the dashpot at delta = 0", "[dem][replay]") {
  Scene woo = make_scene("woo", Code::woo, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 6.4e-7, 0);
  woo.setup.law.gamma_n = 0.05;
  const Kinematics w = replay_steps(woo.setup, 1);
  CHECK(w.v1 == 0.5);  // no force in step 1
  CHECK(w.x1 == woo.setup.x1 + 0.5 * woo.setup.dt);
  Scene yade = woo;
  yade.setup.law.code = Code::yade;
  const Kinematics y = replay_steps(yade.setup, 1);
  // δ = 0, f_hys = 0, F = G0 v0: v1 = 0.5 − G0 v0 dt/m
  CHECK(y.v1 == Approx(0.5 - 0.05 * 1.0 * yade.setup.dt / yade.setup.m1).epsilon(1e-15));
  Scene vv = woo;
  vv.setup.law.code = Code::mercurydpm;
  // δ = 0 at t = 0: no MercuryDPM interaction, so the first half kick is zero (x moves by v0/2 dt).
  CHECK(replay_steps(vv.setup, 1).x1 == vv.setup.x1 + 0.5 * vv.setup.dt);
}

TEST_CASE("replay: phase average brackets the given phase; coarse steps spread e", "[dem][replay]") {
  const Scene s = make_scene("coarse", Code::liggghts_luding, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 6e-6, 0);
  const PhaseSummary ps = luding::engine::replay_phases(s.setup, 16);
  CHECK(ps.min <= ps.mean);
  CHECK(ps.mean <= ps.max);
  CHECK(ps.first.restitution >= ps.min);
  CHECK(ps.max - ps.min > 1e-4);  // t_c/12: the start phase matters
  const PhaseSummary fine =
      luding::engine::replay_phases(make_scene("fine", Code::liggghts_luding, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 1e-8, 0).setup, 4);
  CHECK(fine.max - fine.min < 1e-2 * (ps.max - ps.min));  // dt 600 times smaller
}

TEST_CASE("replay: a pair inside the sticking window is stuck", "[dem][replay]") {
  // cases/collide-sticking.json: kc = 2 k1, undamped, v0 = 0.5 m/s inside the sticking window.
  // MercuryDPM (Singh's fixed-k2 reset): the undamped orbit touches the reset point every
  // period, so no line proves it captured: stuck by the one time limit kept for these codes
  // (engine/replay_loop.hpp, Run0::singh), 100 contact periods after the first contact.
  const Scene s = make_scene("stuck", Code::mercurydpm, 1e3, 5, 2.0, 0.05, 0, 1.0, 0.5, 1e-6, 0);
  const ReplayResult r = luding::engine::replay_result(s.setup);
  CHECK(r.stuck);
  CHECK(r.restitution == 0.0);
  CHECK(r.steps * s.setup.dt >= 100 * contact_period(s.setup, s.setup.law.k1));
  // LIGGGHTS hysteresis (the consistent reset only dissipates): captured where it turns back.
  Scene h = s;
  h.setup.law.code = Code::liggghts_hysteresis;
  const ReplayResult rh = luding::engine::replay_result(h.setup);
  CHECK(rh.stuck);
  CHECK(rh.steps * s.setup.dt < 5 * contact_period(s.setup, s.setup.law.k1));
}

TEST_CASE("replay: velocity Verlet is time-reversible on an undamped elastic bounce", "[dem][replay]") {
  // kc = 0, γ = 0 and v0 far below any plastic effect: the k1/k2 lines differ, so e < 1 only by
  // the dent; with φf → tiny δ* is tiny and the contact is on the kp line almost everywhere.
  Scene s = make_scene("elastic", Code::mercurydpm, 1e4, 1.0001, 0.0, 1e-6, 0, 1.0, 1.0, 1e-8, 0);
  const ReplayResult r = luding::engine::replay_result(s.setup);
  CHECK(r.restitution == Approx(1.0).margin(2e-3));
}
