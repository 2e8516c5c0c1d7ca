#pragma once
// Bookkeeping of the GSL loop and the Verlet baseline: the shared ledger of every engine
// (model/ledger.hpp: events, maxima, residual overlap, the closing energy balance) fed in SI
// units, plus what only these engines need — contact time from the contact events, the energy
// of a capture state along its branch, the oblique rebound.
#include "model/collision.hpp"
#include "model/history.hpp"
#include "model/ledger.hpp"
#include "model/params.hpp"
#include "model/switching.hpp"
#include "model/trap.hpp"

namespace luding::integrate::detail {

// Work integrals as integrated [J]: ∫ f_hys δ' dt, ∫ (damping force) δ' dt, −∫ F_t u dt.
using Work = model::Work;

// State at a capture decision (SI): an undamped orbit on a line (trap_on_line), or rest at
// `rest` — on a damped line, at the equilibrium an overdamped branch creeps to, or where the
// damping stops the drift through the force-free dent.
struct Capture {
  model::Branch branch = model::Branch::unloading;
  model::History h;
  double delta = 0.0, rate = 0.0, force = 0.0;
  bool orbit = false;
  double low = NAN, high = NAN;  // orbit bounds
  double rest = NAN;
  bool through_adhesion = false;    // reset `none`: the orbit runs through the adhesive branch
  double tangential_kinetic = 0.0;  // ½ m_t u² still in the pair
  double tangential_spring = 0.0;   // ½ k_t ξ² stored (taken out of `friction`)
};

class Recorder {
 public:
  Recorder(const model::LawParams& p, const model::Scene& s, bool trajectory, const char* method);
  void event(double t, model::EventKind k, model::Branch b, double overlap, double force);
  void sample(double t, double overlap, double rate, double force, model::Branch b);
  // An oblique run's sample: its tangential part too.
  void sample(double t, double overlap, double rate, double force, model::Branch b,
              const model::TangentialSample& tangential);
  void observe(double overlap, double force);  // running maxima
  void peak(const model::History& after);      // residual overlap: δ0 of the line after a peak
  // Left the interaction range at exit_speed; u_out: tangential contact-point velocity (oblique).
  void finish_exit(double t, double exit_speed, double u_out, const Work& w);
  void finish_stuck(double t, const Capture& c, const Work& w);
  // Energy a captured pair keeps [J] (0 after an exit), also model::Energy::left:
  // impact = rebound + plastic + viscous + friction + left.
  double energy_left() const { return ledger_.energy_left(); }
  model::CollisionResult& result() { return ledger_.result(); }
  bool closed() const { return ledger_.closed(); }  // finish_exit or finish_stuck was called

 private:
  // The oblique outcome in the first-contact frame (model::frame_outcome): rebound angle, separation.
  void fixed_normal_frame(model::CollisionResult& r, double v0, double exit_speed, double u_in, double impulse) const;
  const model::LawParams& p_;
  const model::Scene& s_;
  bool trajectory_;
  double contact_since_ = NAN, contact_time_ = 0.0;
  model::Ledger ledger_;  // SI: energies in J
};

// Relative width admitted by trap_on_line / trap_through_adhesion for grazing orbits:
// model::kTrapRelTol, the exact solver's. Orbits that graze by construction (δ' = 0 is snapped at
// turning points) need round-off only; undamped motions that approach a grazing limit cycle
// geometrically (strong f0) are known to round-off too, because every event state of an undamped
// branch is put back on the branch's energy (EventLoop::project_energy). Without that projection
// they were only known to the integration accuracy and needed 10 rel_tol (docs/integrator.md §4).
constexpr double kTrapRelTol = model::kTrapRelTol;

// Amplitude below which a damped motion has died out (converged_rest): that is a statement about
// the integrated state, known to the integration accuracy: kTrapRelTol or 10 rel_tol.
inline double rest_tolerance(double rel_tol) { return rel_tol * 10.0 > kTrapRelTol ? rel_tol * 10.0 : kTrapRelTol; }

// An over- or critically damped branch (m* δ'' + γ δ' + k (δ − δeq) = 0, γ² ≥ 4 m* k) whose
// rate has no zero ahead creeps monotonically to δeq; if no armed level (model::guards) lies
// strictly between, the pair comes to rest there without any further event: returns δeq, else NaN.
double creep_rest(const model::LawParams& p, const model::History& h, model::Branch b, double m, double gamma,
                  double delta, double rate);

// A damped branch (k > 0) whose motion has died out to its equilibrium δeq within rel_tol |δeq|
// (amplitude √((δ − δeq)² + m* δ'²/k)) is at rest there, even if the next turning point is still
// far (a barely under-damped creep, e.g. γ(|δ'|) → 2 √(m* k1) with δeq on the dent's edge):
// returns δeq, else NaN.
double converged_rest(const model::LawParams& p, const model::History& h, model::Branch b, double m, double gamma,
                      double delta, double rate, double rel_tol);

// Reset `none` captures through the adhesive branch: model::trap_through_adhesion (trap.hpp),
// shared with the exact solver.

// Distance the force-free dent (kc = 0, f0 = 0) lets a pair coast at `speed` before the damping
// stops it: m* ∫0^speed dv / γ(v) (γ constant: m* speed/γ; ∞ when undamped).
double dent_stopping_distance(const model::LawParams& p, const model::Pair& pair, double speed, double gamma_const);

}  // namespace luding::integrate::detail
