#pragma once
// The pieces of the replay's loop (engine/replay.cpp, internal): the work tally, the events, the
// code's line a capture rests or orbits on, and the out-of-line step loop.
#include <algorithm>
#include <cmath>

#include "dem/runner.hpp"
#include "model/collision.hpp"
#include "model/ledger.hpp"

namespace luding::engine::detail {

using dem::Code;
using model::Branch;
using model::EventKind;

// Potential of the conservative force besides f_hys (f_cons = dU/dδ): f0 in contact
// (liggghts-luding, aspherix) and Aspherix's ramp f0 (1 + δ/δc) on −δc < δ ≤ 0; dem::with_law
// gives the other codes f0 = δc = 0.
inline double f0_potential(const dem::Params& p, double d) {
  if (p.f0 == 0.0) return 0.0;
  const bool ramp = p.delta_c > 0.0;
  if (d > 0.0) return (ramp ? 0.5 * p.f0 * p.delta_c : 0.0) + p.f0 * d;
  if (!ramp || d <= -p.delta_c) return 0.0;
  return 0.5 * p.f0 * (d + p.delta_c) * (d + p.delta_c) / p.delta_c;
}

// What a replay needs besides the step: constants of the run (the hot loop keeps its state in
// locals, so that the code's Runner stays in registers: a member Runner cost +75 % instructions).
struct Run0 {
  const dem::ReplaySetup& s;
  double m, level, q;
  long limit;
  // Singh's reset with a fixed k2 (MercuryDPM, LIGGGHTS luding, Yade, Aspherix fixed_k2) moves
  // the line under a pair that reaches −kc δ: a loop through it can give energy back (with
  // k1 ≪ kp a pair that turned back inwards left later with e up to 16 in the fit of
  // cases/fit-dem-liggghts.json). For these codes a turn is a capture only when on_line proves
  // the oscillation stays off the reset; a pair still chattering through it after max_periods
  // contact periods is stuck (the one time limit kept; that capture has no rest point,
  // "rest_overlap" is null), which is what these codes do for ever in practice.
  bool singh;
  // Steps between two capture tests of a Singh code's pair that does not turn (5 contact periods
  // on k1: an overdamped pair creeps to rest on its line from one side and never turns).
  long check_every = 0;
};

// The trapezoidal work over the routine calls: ∫ f_hys dδ and ∫ (F − f_hys) dδ. It is the
// scheme's own kinetic-energy change (VV up to dt² (F_end² − F_0²)/8m*; leapfrog up to its ends).
struct Tally {
  double d = 0.0, f = 0.0, fh = 0.0;  // the last routine call accounted
  double hys = 0.0, total = 0.0, half_last = 0.0;
  void add(double d1, double f1, double fh1) {
    const double dd = 0.5 * (d1 - d);
    half_last = dd;
    hys += dd * (fh1 + fh);
    total += dd * (f1 + f);
    d = d1, f = f1, fh = fh1;
  }
};

// The work up to overlap d. Leapfrog kicks with F_n over (δ_{n−1}, δ_{n+1}) / 2 each side: Yade
// has given the last call's force the half after it (its kick precedes the drift), Woo not yet
// the half before it (its kick follows the call); VV is the trapezoid itself. Less f0's potential.
template <Code C>
model::Work work(const Run0& k, const Tally& t, double d, double u0_start) {
  double half = 0.0;
  if constexpr (dem::integrator(C) == dem::Integrator::leapfrog_force_first) half = 0.5 * (d - t.d);
  if constexpr (dem::integrator(C) == dem::Integrator::leapfrog_kick_first) half = -t.half_last;
  const double hys = t.hys + half * t.fh, total = t.total + half * t.f;
  return {hys, total - hys - (f0_potential(k.s.law, d) - u0_start), 0.0};
}

inline model::Event event_of(Branch from, Branch to, double t, double overlap, double force) {
  const bool was = model::in_contact(from), is = model::in_contact(to);
  EventKind k = EventKind::branch_change;
  if (!was && is) k = EventKind::contact_start;
  else if (was && !is) k = EventKind::separation;
  else if (from == Branch::loading && to == Branch::unloading) k = EventKind::peak;
  else if (from == Branch::separated && to == Branch::non_contact) k = EventKind::enter_range;
  else if (from == Branch::non_contact && to == Branch::separated) k = EventKind::leave_range;
  return {t, k, to, overlap, force};
}

// The code's line after the turn (f_hys = k2 (δ − δ0), dem::line_stiffness / plastic_overlap).
struct CodeLine {
  double k2, d0, eq;  // δeq = δ0 − f0/k2: F = 0 on the line
  inline CodeLine(const dem::Params& p, const dem::State& st)
      : k2(dem::line_stiffness(p, st)), d0(dem::plastic_overlap(p, st)), eq(d0 - p.f0 / k2) {}
  double stored(double x) const { return 0.5 * k2 * (x - d0) * (x - d0); }
};

// After a turn with Singh's reset: captured only if the oscillation about δeq cannot reach the
// line's bottom (−kc δ, where the reset starts; δ0 when kc = 0) — model::trap_on_line on the
// code's own line; the top (reloading) is dissipative. The reach is the discrete oscillator's
// invariant A² = (δ − δeq)² + δ'²/(ω² (1 − ω² dt²/4)), which velocity Verlet conserves on a line
// (a dashpot only shrinks it), widened by 1 % for the leapfrog codes' mid-step velocities and the
// round-off: δeq − A > bottom, without a root (no call in the loop). ω dt > √2 (the discrete orbit
// far from the oscillator's) is never a capture. (The 1 % bound was checked against the full
// 100-period replay on seeded setups of every code: tests/engine/test_replay.cpp.)
inline bool on_line(const Run0& k, const dem::State& st, double d, double rate) {
  if (!st.active) return false;
  const CodeLine l(k.s.law, st);
  const double w2 = l.k2 / k.m, shrink = 1.0 - 0.25 * w2 * k.s.dt * k.s.dt;
  if (!(shrink > 0.5)) return false;
  const double a2 = (d - l.eq) * (d - l.eq) + rate * rate / (w2 * shrink);
  const double bottom = k.s.law.kc > 0.0 ? l.k2 * l.d0 / (l.k2 + k.s.law.kc) : l.d0;
  const double amp = 1.01 * std::sqrt(a2) + 1e-9 * d;
  return l.eq - amp > bottom;
}

enum class End { exit, turn, dent, limit };

// The state of a replay's step loop between two things to look at.
struct Loop {
  Tally t;
  double max_d = 0.0, max_f = 0.0, contact_time = 0.0;  // the replay's maxima start at 0
  double prev_rate = 0.0, d = 0.0, rate = 0.0;
  long steps = 0, touched = -1, deadline = 0, check = 0;
  Branch b = Branch::separated;
};

// Steps until something is to be looked at: a branch change, or after the first contact an
// exit, a turn, a step in the dent, the time limit. Out of line, with the loop's state, the
// Runner and the constants in locals: the step's doubles stay in registers (the caller's calls
// would spill them). Through the references each step stored the Runner's state and the code's
// Force went through the stack (store-to-load stalls): 2.45e5 liggghts-luding collisions per CPU
// s against 4.4e5 with the local copy scalarized (engine/CMakeLists.txt, docs/dialects.md).
template <Code C>
[[gnu::noinline]] void advance(dem::Runner<C>& runner, Loop& io, const Run0& k0) {
  dem::Runner<C> r = runner;
  Loop L = io;
  const struct {
    double dt, level;
    long limit, check_every;
    bool singh;
  } k{k0.s.dt, k0.level, k0.limit, k0.check_every, k0.singh};
  const double dt = k.dt;
  while (true) {
    r.step();
    ++L.steps;
    if (r.active()) L.contact_time += dt;
    L.d = r.overlap(), L.rate = r.rate();
    L.max_d = std::max(L.max_d, L.d);
    L.max_f = std::max(L.max_f, r.force());
    L.t.add(r.evaluated_at(), r.force(), r.f_hys());
    if (L.touched < 0 && L.d > 0.0) L.touched = L.steps, L.deadline = L.steps + k.limit, L.check = L.steps + k.check_every;
    if (r.branch() != L.b) break;
    if (L.touched >= 0 && ((L.d <= k.level && L.rate < 0.0) || (L.prev_rate < 0.0 && L.rate > 0.0) ||
                           (L.b == Branch::free && L.rate < 0.0) || L.steps > L.deadline ||
                           (k.singh && L.steps >= L.check)))
      break;
    L.prev_rate = L.rate;
  }
  io = L;
  runner = r;
}

}  // namespace luding::engine::detail
