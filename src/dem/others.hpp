#pragma once
// MercuryDPM, Yade and Woo normal force routines (docs/dialects.md "MercuryDPM", "Yade", "Woo").
#include <algorithm>
#include <cmath>

#include "branches.hpp"

namespace luding::dem::detail {

using model::Branch;

// MercuryDPM LinearPlasticViscoelasticInteraction.cc:124-172: δmax capped at δ* on update,
// k2 ramp, δ0 = (k2 − k1)/k2 δmax, f = k2 (δ − δ0); below −kc δ Singh's fixed-k2 reset, tested
// on f before the dashpot. δ ≤ 0: the interaction (and δmax) is erased.
inline Force mercury(const Params& p, const State& s, double delta, double delta_dot) {
  if (!(delta > 0.0)) return {};
  const double ds = delta_star(p);
  Force out;
  out.next.active = true;
  double dmax = s.active ? s.delta_max : 0.0;
  const bool peak = delta > dmax;
  if (peak) dmax = std::min(ds, delta);
  const double k2 = p.k1 + (p.kp - p.k1) * dmax / ds;
  const double delta0 = (k2 - p.k1) / k2 * dmax;
  double f = k2 * (delta - delta0);
  out.branch = line_branch(delta, dmax, ds, peak);
  if (f < -p.kc * delta) {
    dmax = (k2 + p.kc) / (k2 - p.k1) * delta;
    f = -p.kc * delta;
    out.branch = adhesive_branch(p);
  }
  out.next.delta_max = dmax;
  out.f_hys = f;
  out.force = f + p.gamma_n * delta_dot;  // f −= γ v_n
  return out;
}

// LudingPM.cpp:123-139: k2 from the previous step's DeltMax (one-step lag), capped at kp; the
// law lowers its own k1 to k2; a new maximum sets DeltNull = min((1 − k1/k2) DeltMax, DeltPNull).
// For a wall DeltPMax = 0: 0/0 is NaN on the first call, which makes the force 0 (IEEE, as Yade).
inline State yade_update(const Params& p, const State& s, double delta) {
  State n = s;
  const double dpmax = delta_star(p), dpnull = p.phi_f * p.a12;
  if (n.delta_max / dpmax >= 1.0)
    n.k2 = p.kp;
  else
    n.k2 = n.k1 + (p.kp - n.k1) * n.delta_max / dpmax;
  if (n.k2 > p.kp) n.k2 = p.kp;
  if (n.k1 > n.k2) n.k1 = n.k2;
  if (delta > n.delta_max) {
    n.delta_max = delta;
    n.delta_null = std::min((1.0 - n.k1 / n.k2) * n.delta_max, dpnull);
  }
  return n;
}

// LudingPM.cpp:113-162 (Law2_ScGeom_LudingPhys_Basic::go). δ < 0 erases the interaction.
inline Force yade(const Params& p, const State& s, double delta, double delta_dot) {
  if (delta < 0.0) return {};  // created at δ ≥ 0 (Ig2 / Cg2: distance ≤ r1 + r2)
  // A fresh interaction (k1 = p.k1) or the history, by value: a conditional reference to one
  // of two objects (`s.active ? s : fresh`) kept the replay's history in memory (slower loop).
  State from = s;
  if (!from.active) {
    from = State{};
    from.active = true;
    from.k1 = p.k1;
  }
  Force out;
  State n = yade_update(p, from, delta);
  const double t = n.k2 * (delta - n.delta_null), k1d = n.k1 * delta, kcd = -p.kc * delta;
  const bool peak = delta >= n.delta_max;
  double f = 0.0;  // every comparison false (NaN): the force stays 0
  out.branch = Branch::unloading;
  if (t >= k1d) {
    f = delta < delta_star(p) ? k1d : t;  // (iii) above DeltPMax
    out.branch = delta < delta_star(p) ? Branch::loading : Branch::plastic_limit;
  } else if (t > kcd && t < k1d) {
    f = t;
    out.branch = peak && delta > 0.0 ? Branch::loading : Branch::unloading;
  } else if (t <= kcd) {
    f = t;                             // while δ increases the force may stay below −kc δ
    if (delta - n.delta_prev < 0.0) {  // Singh's reset only while δ decreases, lagged k2
      f = kcd;
      out.branch = adhesive_branch(p);
      n.delta_max = delta * (n.k2 + p.kc) / (n.k2 - n.k1);
      n.delta_null = std::min((1.0 - n.k1 / n.k2) * n.delta_max, p.phi_f * p.a12);
    }
  }
  n.delta_prev = delta;
  out.next = n;
  out.f_hys = f;
  out.force = f + p.gamma_n * delta_dot;  // F_n = f + G0 n·(v1 − v2)
  return out;
}

// Woo Luding.cpp:141-190: δmax = max(δ, δmax) (initialised to the overlap at creation),
// k2 ramp, δ0 = (1 − k1/k2) δmax uncapped (i), clamp to [−ka δ, k1 δ], no reset.
inline Force woo(const Params& p, const State& s, double delta, double delta_dot) {
  if (delta < 0.0) return {};  // created at δ ≥ 0 (Ig2 / Cg2: distance ≤ r1 + r2)
  Force out;
  out.next.active = true;
  const double prev = s.active ? s.delta_max : std::max(delta, 0.0);
  const double dmax = std::max(delta, prev);
  const double ds = delta_star(p);
  const double k2 = dmax >= ds ? p.kp : p.k1 + (p.kp - p.k1) * dmax / ds;
  const double delta0 = (1 - p.k1 / k2) * dmax;
  const double k2dd0 = k2 * (delta - delta0);
  if (k2dd0 >= p.k1 * delta) {
    out.f_hys = p.k1 * delta;
    out.branch = Branch::loading;
  } else if (-p.kc * delta >= k2dd0) {
    out.f_hys = -p.kc * delta;
    out.branch = adhesive_branch(p);
  } else {
    out.f_hys = k2dd0;
    out.branch = Branch::unloading;
  }
  out.next.delta_max = dmax;
  out.force = out.f_hys + p.gamma_n * delta_dot;  // fn = fHys − viscN velN
  return out;
}

}  // namespace luding::dem::detail
