#pragma once
// Where the fitted law loses the energy of the slowest impact (docs/fit.md "Warnings"): the
// dashpot pulling while the bead leaves its dent on the force-free branch `free` (kc = 0),
// against the attraction of adhesion (kc, f0) and the plastic hysteresis — read from the exact
// trajectory, so a warning can say which mechanism makes the low-speed restitution.
#include <string>

#include "engine/collide.hpp"
#include "model/params.hpp"

namespace luding::fit {

struct LossSplit {
  double velocity = NAN, restitution = NAN;
  double impact = NAN, lost = NAN;      // ½ m* v0², impact − rebound [J]
  double dashpot_free = 0.0;            // ∫ γ δ'² dt on branch free [J]
  double adhesion = 0.0;                // work against the attractive f_hys + f0 while separating [J]
  double peak_pull = 0.0;               // most negative dashpot force on branch free [N]
  double dent = NAN;                    // δ0 after the compression [m]
  double plastic = NAN, viscous = NAN;  // the collision's energy balance [J] (model.md §7)
  double f0 = 0.0, kc = 0.0;
};

// The head-on collision at v0 with the trajectory recorded (32 samples per exact piece,
// trapezoidal integrals). Throws what engine::collide throws.
LossSplit loss_split(const model::LawParams& law, const model::Pair& pair, engine::SolverConfig solver, double v0);

// "mechanism: ..." when the dashpot on branch free takes at least 5 % of the lost energy and more
// than adhesion does; "" otherwise (or when the pair sticks).
std::string mechanism_warning(const LossSplit& s);

}  // namespace luding::fit
