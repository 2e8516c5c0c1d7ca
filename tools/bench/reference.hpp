#pragma once
// What a benchmark result is compared with: the exact solver's result (for GSL and Verlet), and
// the closed forms of model.md §4 (for the exact solver itself), evaluated here independently of
// analytic/ in long double. Error metrics of docs/benchmarks.md "Errors".
#include <optional>

#include "cases.hpp"
#include "model/collision.hpp"

namespace luding::bench {

// The quantities a closed form gives for a case (NaN: no closed form for that quantity).
struct ClosedForm {
  bool stuck = false;
  double restitution = 0.0 / 0.0, contact_time = 0.0 / 0.0, max_overlap = 0.0 / 0.0;
  double orbit_low = 0.0 / 0.0, orbit_high = 0.0 / 0.0;  // undamped orbit on a k2 line
};

// Closed forms for the cases that have them (adhesive, sticking, beyond_delta_star, kc0,
// f0_range); nullopt for the others (damped, reloading, oblique).
std::optional<ClosedForm> closed_form(const Case& c);

// Relative errors. e: |e − e_ref|/e_ref; when the reference is stuck, 0 if the result is stuck too
// (else 1). tc: contact time, or when stuck the capture point (orbit bounds / rest overlap)
// relative to the reference max overlap. dmax: max overlap. A different outcome (stuck vs exit,
// orbit vs rest) counts as error 1. combined = max of the three.
struct Errors {
  double e = 0.0, tc = 0.0, dmax = 0.0, combined = 0.0;
  bool same_outcome = true;
};
Errors compare(const model::CollisionResult& r, const model::CollisionResult& ref);
Errors compare(const model::CollisionResult& r, const ClosedForm& ref);

}  // namespace luding::bench
