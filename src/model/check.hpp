#pragma once
// The one check of the law's parameters and of a collision scene, shared by every engine (the
// exact solver, the GSL loop, Verlet). io/ validates user input with named JSON keys first; this
// is the engines' own guard for callers that build LawParams themselves. Pure: returns what is
// wrong as a static text (nullptr when nothing is), builds no string, throws nothing.
#include "collision.hpp"
#include "params.hpp"

namespace luding::model {

// docs/model.md §2: finite k1 > 0, kp > k1, kc >= 0, phi_f > 0, a12 > 0, f0 <= 0, delta_c >= 0,
// gamma_n >= 0. The text names the first parameter that breaks its rule.
const char* law_violation(const LawParams& p);

// A collision needs a finite m* > 0 and a finite approach speed v0 > 0.
const char* scene_violation(const Scene& s);

}  // namespace luding::model
