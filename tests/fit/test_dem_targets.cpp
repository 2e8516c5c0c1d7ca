// The dt-aware forward model (src/fit/dem_targets.hpp, docs/fit.md "dt-aware fit"): the code's
// quasi-static pull-off against the law's (engine::pull_off, model.md eq. 5) and the closed form
// of the 3.0.4 quirk; the replay restitution converging to the exact solver as dt → 0.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/law.hpp"
#include "engine/collide.hpp"
#include "fit/dem_targets.hpp"

using namespace luding;
using Catch::Matchers::WithinRel;

namespace {
const double kR = 0.001, kMass = 4.0 * M_PI / 3.0 * kR * kR * kR * 2500.0;  // two equal spheres

model::LawParams law(double phi) {
  model::LawParams p;
  p.k1 = 1000.0;
  p.kp = 5000.0;
  p.kc = 500.0;
  p.phi_f = phi;
  p.a12 = kR;  // 2R* = R for two equal spheres of radius R
  return p;
}

dem::Params code_params(dem::Code c, const model::LawParams& p) {
  dem::Params d;
  d.code = c;
  d.a12 = p.a12;
  return dem::with_law(d, p);
}
}  // namespace

TEST_CASE("dem pull-off: the codes' quasi-static routine gives the law's eq. (5) below delta*", "[fit][dem]") {
  const model::LawParams p = law(0.1);  // δ* = 1.25e-4 m
  engine::Preload load;
  load.force = 0.05;  // δp = 5e-5 m < δ*
  const double exact = engine::pull_off(p, load);
  for (dem::Code c : {dem::Code::mercurydpm, dem::Code::liggghts_luding, dem::Code::liggghts_hysteresis,
                      dem::Code::liggghts_hysteresis_304, dem::Code::aspherix, dem::Code::woo}) {
    INFO(dem::code_name(c));
    CHECK_THAT(fit::dem_pull_off(code_params(c, p), load), WithinRel(exact, 1e-12));
  }
  // Yade's k2 lags one call behind DeltMax: along the 400-call path the line is that of
  // δmax (1 − 1/400), a relative change of O(1/400) in the pull-off.
  CHECK_THAT(fit::dem_pull_off(code_params(dem::Code::yade, p), load), WithinRel(exact, 5e-3));
}

TEST_CASE("dem pull-off above delta*: LIGGGHTS follows the kp line, 3.0.4 loads on k1 (quirk i)", "[fit][dem]") {
  const model::LawParams p = law(0.01);  // δ* = 1.25e-5 m
  engine::Preload load;
  load.overlap = 5e-5;  // 4 δ*
  // ≥ 3.0.5 and MercuryDPM: the line kp (δ − δ0*), δ0* = (1 − k1/kp) δ*, as the law.
  CHECK_THAT(fit::dem_pull_off(code_params(dem::Code::liggghts_luding, p), load),
             WithinRel(engine::pull_off(p, load), 1e-12));
  CHECK_THAT(fit::dem_pull_off(code_params(dem::Code::mercurydpm, p), load),
             WithinRel(engine::pull_off(p, load), 1e-12));
  // 3.0.4: k2 = kp and δ0 = (1 − k1/kp) δp; the line meets −kc δ at kp δ0/(kp + kc).
  const double d0 = (1.0 - p.k1 / p.kp) * load.overlap;
  CHECK_THAT(fit::dem_pull_off(code_params(dem::Code::liggghts_hysteresis_304, p), load),
             WithinRel(-p.kc * p.kp * d0 / (p.kp + p.kc), 1e-12));
}

TEST_CASE("dem restitution target: the replay converges to the exact solver as dt -> 0", "[fit][dem]") {
  model::LawParams p = law(0.1);
  p.kc = 0.0;
  const double m_eff = 0.5 * kMass;
  p.gamma_n = 0.002;
  fit::DemForward f;
  f.setup.m1 = f.setup.m2 = kMass;
  f.setup.r1 = f.setup.r2 = kR;
  f.setup.x1 = -kR;
  f.setup.law.code = dem::Code::mercurydpm;
  f.setup.law.a12 = kR;
  f.phases = 4;
  model::Scene scene;
  scene.pair = {m_eff, 0.5 * kR};
  scene.approach_speed = 0.5;
  const double exact = engine::collide(p, scene, engine::SolverConfig{}).restitution;
  double prev = INFINITY;
  for (double n : {50.0, 500.0, 5000.0}) {
    f.steps_per_period = n;
    const fit::DemRestitutionTarget t(0, 0.5, exact, 0.01, f);
    const double err = std::fabs(t.model(p) - exact);
    INFO("steps per period " << n << ": |e_replay - e_exact| = " << err);
    CHECK(err < prev);
    prev = err;
  }
  CHECK(prev < 1e-4);
}
