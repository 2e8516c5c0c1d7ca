#pragma once
// Energies of the law that every engine's ledger needs (docs/model.md eq. 7, 8).
#include "params.hpp"
#include "switching.hpp"

namespace luding::model {

// Potential of the conservative forces ∫ (F_n − f_hys − γ δ') dδ, 0 at the start level of a
// collision (δ = −δc with the non-contact force, else δ = 0): f0 δ in contact, plus the work
// f0 δc/2 of the ramp f0 (1 + δ/δc) of eq. (8) from −δc to 0. Used in contact (δ ≥ 0) only.
inline double conservative_potential(const LawParams& p, double delta) {
  return p.f0 * delta + (has_non_contact(p) ? 0.5 * p.f0 * p.delta_c : 0.0);
}

}  // namespace luding::model
