#pragma once
// The energy and capture ledger of one collision, shared by every engine (the exact solver, the
// GSL loop and the Verlet baseline): events, running maxima, the residual overlap, and how a run
// closes — an exit or a capture — with the energy balance
//   impact = rebound + plastic + viscous + friction + left            (docs/model.md §7)
// assembled in one place. Pure arithmetic: the engines compute the work integrals their own way
// (closed form per piece, or integrated components) and feed them here.
//
// Energies are fed in the ledger's unit (the exact solver: m* v0², its scaled energies; the GSL
// loop and Verlet: 1 J) and reported in J; overlaps and forces are SI.
#include <cmath>
#include <utility>

#include "collision.hpp"

namespace luding::model {

// Work integrals of a run up to its end (a capture: including the tail to rest, if any):
// ∫ f_hys dδ, ∫ (damping force) δ' dt (and the clip of limitForce), −∫ F_t u dt.
struct Work {
  double plastic = 0.0, viscous = 0.0, friction = 0.0;
};

// Mechanical energy a captured pair keeps at its end state (rest, or a point of its orbit).
struct Kept {
  double kinetic = 0.0;             // ½ m* δ'²
  double stored = 0.0;              // elastic energy on its line, (f_hys)²/(2 k2): not dissipated, so
                                    // taken out of `plastic`
  double potential = 0.0;           // of f0 and the non-contact force (model::conservative_potential)
  double tangential_kinetic = 0.0;  // ½ m_t u² (oblique)
  double tangential_spring = 0.0;   // ½ k_t ξ², taken out of `friction` (oblique)
  double total() const { return kinetic + stored + potential + tangential_kinetic + tangential_spring; }
};

// Where a captured pair ends: an undamped orbit [low, high] on its line, or rest (rest finite).
struct Ending {
  bool orbit = false;
  double low = NAN, high = NAN, rest = NAN;
};

class Ledger {
 public:
  // The maxima start below any value, so that the first observation sets them (a repulsive f0
  // can turn a pair back before contact: its largest overlap is then negative).
  Ledger(double energy_unit, const char* method) : unit_(energy_unit) {
    r_.solver.method = method;
    r_.max_overlap = r_.max_force = -INFINITY;
    r_.events.reserve(8);  // a typical collision has 3–6 events: no regrowth
  }
  void event(const Event& e) { r_.events.push_back(e); }
  long events() const { return static_cast<long>(r_.events.size()); }
  void observe(double overlap, double force) {
    if (overlap > r_.max_overlap) r_.max_overlap = overlap;
    if (force > r_.max_force) r_.max_force = force;
  }
  // δ0 of the line after the last compression peak.
  void residual(double delta0) { r_.residual_overlap = delta0; }
  const CollisionResult& result() const { return r_; }
  CollisionResult& result() { return r_; }

  // The pair left the interaction range: restitution |v_out|/|v_in|, exit speed [m/s], time in
  // contact [s]; impact and rebound kinetic energies and the work, in ledger units.
  void exit(double restitution, double exit_velocity, double contact_time, double impact, double rebound,
            const Work& w) {
    r_.restitution = restitution;
    r_.exit_velocity = exit_velocity;
    r_.contact_time = contact_time;
    r_.energy = {impact * unit_, rebound * unit_, w.plastic * unit_, w.viscous * unit_, w.friction * unit_, 0.0};
    closed_ = true;
  }
  // The pair is captured: what it keeps is `left`; the stored elastic and tangential spring
  // energies are not dissipated (out of plastic and friction).
  // A run closes once, so restitution, exit_velocity (0), contact_time, orbit_low/high and
  // rest_overlap (NaN) still hold their defaults, which are a capture's values.
  void capture(double impact, const Work& w, const Kept& k, const Ending& e) {
    const double left = k.total();
    r_.energy = {impact * unit_,
                 0.0,
                 (w.plastic - k.stored) * unit_,
                 w.viscous * unit_,
                 (w.friction - k.tangential_spring) * unit_,
                 left * unit_};
    r_.stuck = true;
    if (e.orbit) {
      r_.orbit = true;
      r_.orbit_low = e.low;
      r_.orbit_high = e.high;
    }
    r_.rest_overlap = e.rest;
    closed_ = true;
  }
  // The run has ended: exit() or capture() was called.
  bool closed() const { return closed_; }
  // Energy a captured pair keeps [J] (0 after an exit): model::Energy::left.
  double energy_left() const { return r_.energy.left; }
  CollisionResult take() { return std::move(r_); }

 private:
  double unit_;
  bool closed_ = false;
  CollisionResult r_;
};

}  // namespace luding::model
