#pragma once
// Closed forms of docs/model.md §4 (head-on, no damping unless named, f0 = 0 and cdf = 1 unless
// named), for verification of every engine. SI units; m = m* [kg], v0 = approach speed [m/s].
// ω1 = √(k1/m*), v* = δ* ω1 (the impact speed that just reaches δ*).
#include "model/params.hpp"

namespace luding::analytic::closed {

double omega1(const model::LawParams& p, double m);
double v_star(const model::LawParams& p, double m);

// Loading (§4 first item): δmax = v0/ω1, f_max = v0 √(m* k1), time to δmax (π/2)/ω1.
double delta_max(const model::LawParams& p, double m, double v0);
double time_to_peak(const model::LawParams& p, double m);
// eq. (3) after the impact (v0 ≤ v*): k2 = k1 + (kp − k1) v0/v*.
double k2_after(const model::LawParams& p, double m, double v0);

// kc = 0, v0 ≤ v*: e = √(k1/k2).
double e_kc0(const model::LawParams& p, double m, double v0);
// kc = 0, v0 ≤ v*: contact time (π/2)(1/ω1 + 1/ω2) + δ0/(e v0).
double contact_time_kc0(const model::LawParams& p, double m, double v0);
// kc ≥ 0, v0 ≤ v*: e² = k1/k2 − kc (k2 − k1)²/(k1 k2 (k2 + kc)) (≤ 0: the pair sticks).
double e2_below(const model::LawParams& p, double m, double v0);
// Sticking onset (k2/k1 = 2 + k1/kc): v_s1 = v* k1 (k1 + kc)/(kc (kp − k1)).
double v_s1(const model::LawParams& p, double m);
// The §4 bracket (1 − k1/kp) + kc (kp − k1)²/(k1 kp (kp + kc)).
double above_bracket(const model::LawParams& p);
// v0 > v*: kp_line e² = 1 − (v*/v0)² [bracket];
// k1_unbounded e² = k1/kp − kc (kp − k1)²/(k1 kp (kp + kc)).
double e2_above(const model::LawParams& p, double m, double v0);
// kp_line: a contact that sticks at δ* rebounds again above v_r2 = v* √[bracket].
double v_r2(const model::LawParams& p, double m);
// e² for any v0 (undamped, f0 = 0): e2_below up to v*, e2_above beyond.
double e2_undamped(const model::LawParams& p, double m, double v0);

// Loop work W(δmax) = ½ k1 δmax² (1 − k1/k2) + kc (k2 − k1)² δmax²/(2 k2 (k2 + kc)) (δmax ≤ δ*).
double loop_work(const model::LawParams& p, double delta_max);
// With f0 ≤ 0 and the non-contact zone δc: δmax = [|f0| + √(f0² + k1 (m* v0² + |f0| δc))]/k1.
double delta_max_f0(const model::LawParams& p, double m, double v0);
// e_far² = 1 − 2 W(δmax)/(m* v0²); capture iff W ≥ ½ m* v0².
double e2_far(const model::LawParams& p, double m, double v0);
bool captured_f0(const model::LawParams& p, double m, double v0);

// Damped elastic limit (k2 → k1): e = exp(−η π/ω1d), η = γn/(2m*), ω1d = √(ω1² − η²).
double e_damped_elastic(const model::LawParams& p, double m);

// Oblique impact of a body that slides throughout the contact (Coulomb, kc = f0 = 0, γ_t = 0;
// Maw, Barber & Fawcett 1976; Kharaz et al. 2001 eq. for the sliding regime): the tangential impulse is
// μ times the normal one, m* (1 + e_n) v_n, so with m*/m_t = 1 + m* Σ R²/I (`mass_ratio`) and impact
// angle θ from the normal, e_t = −1 + mass_ratio μ (1 + e_n) cot θ, and the rebound angle of the
// centres atan[(tan θ − μ (1 + e_n))/e_n]. Valid while the contact point never sticks:
// mass_ratio μ (1 + e_n) cot θ < 2 (a bound, e_t < 1; the sliding regime proper is narrower).
double e_t_sliding(double mass_ratio, double mu, double e_n, double angle_deg);
double rebound_angle_sliding_deg(double mu, double e_n, double angle_deg);

}  // namespace luding::analytic::closed
