#pragma once
// The exact piecewise-analytic collision solver (docs/exact-solver.md): on every branch of the
// law the head-on motion m* δ'' + γ δ' + k δ = b has a closed form; branch ends are located in
// closed form (undamped) or by bracketed root finding on it, with the switching table of
// model/switching.hpp deciding which crossings count and what history follows; capture is
// decided by model/trap.hpp (trap_on_line, trap_through_adhesion).
#include "model/collision.hpp"
#include "model/params.hpp"
#include "model/trap.hpp"

namespace luding::analytic {

struct ExactOptions {
  bool record_trajectory = false;  // fill CollisionResult::trajectory (samples per branch piece)
  int samples_per_piece = 32;
  double trap_rel_tol = model::kTrapRelTol;  // passed to model::trap_on_line, trap_through_adhesion
  long max_events = 1000000;                 // a real limit: exceeding it throws std::runtime_error naming it
};

// What the exact solver knows beyond model::CollisionResult.
struct ExactReport {
  // Stuck runs: the energy the captured pair keeps [J] — kinetic ½ m* δ'² + the elastic energy
  // stored on the un/reloading line, (f_hys)²/(2 k2) + the potential of f0 and the non-contact
  // force relative to the start level (negative: a bound pair). Then
  // impact = rebound + plastic + viscous + friction + energy_left. Zero for runs that exit.
  double energy_left = 0.0;
  long pieces = 0;  // monotone branch pieces traversed (= solver.steps)
};

// Head-on collision, constant damping (viscous off, or viscous on with stokes = impact: γ frozen
// at first touch via model::damping_at at the touch speed). Throws std::invalid_argument for
// scenes it cannot solve exactly (oblique, viscous with local Stokes number) or invalid input.
model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const ExactOptions& o = {});
model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const ExactOptions& o,
                               ExactReport& report);

// True when collide() can solve the scene.
bool supports(const model::LawParams& p, const model::Scene& s);

}  // namespace luding::analytic
