#pragma once
// Synthetic fitting problems from known parameters (closed-form forward model), with their true
// values and seeds stated (style.md: synthetic data state their truth and seed).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "closed_form.hpp"
#include "fit/problem.hpp"

namespace synthetic {

using luding::fit::FreeParameter;
using luding::fit::Param;
using luding::model::LawParams;

struct Example {
  std::string name;
  LawParams truth;
  std::vector<double> velocities;          // restitution targets
  std::vector<double> preloads;            // pull-off targets [N]
  std::vector<double> contact_velocities;  // contact-time targets (kc = 0 only)
  double sigma_e = 0.01;                   // restitution
  double sigma_f = 0.02;                   // relative, pull-off
  double sigma_t = 0.01;                   // relative, contact time
};

inline std::vector<double> log_spaced(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a * std::pow(b / a, i / double(n - 1)));
  return v;
}

// Sticking window: v* = 0.966 m/s, window [0.724, 1.009] m/s (model.md §4 closed forms).
inline Example sticking_window() {
  return {"sticking_window",
          closed_form::truth(1000, 5000, 500, 0.05),
          log_spaced(0.05, 3.0, 12),
          {0.005, 0.02, 0.05, 0.1},
          {}};
}
// Beyond δ*: v* = 0.486 m/s, most impacts pass δ* and follow the kp line; no sticking.
inline Example beyond_delta_star() {
  return {"beyond_delta_star",
          closed_form::truth(2000, 20000, 100, 0.02),
          log_spaced(0.05, 5.0, 12),
          {0.005, 0.02, 0.04, 0.1},
          {}};
}
// Moderate plasticity and adhesion, v* = 1.93 m/s, sticking from v = 1.45 m/s.
inline Example moderate() {
  return {"moderate", closed_form::truth(1000, 5000, 500, 0.1), log_spaced(0.02, 2.0, 12), {0.01, 0.03, 0.1, 0.3}, {}};
}

// free = the interface.md example bounds.
inline std::vector<FreeParameter> default_free() {
  auto f = [](Param p, double lo, double hi) {
    FreeParameter x;
    x.param = p;
    x.lo = lo;
    x.hi = hi;
    return x;
  };
  return {f(Param::k1, 100, 1e5), f(Param::kp, 1.01e2, 1e7), f(Param::kc, 0, 1e5), f(Param::phi_f, 1e-4, 0.5)};
}

// Box–Muller on mt19937_64: the same numbers with every standard library.
inline double gauss(std::mt19937_64& g) {
  const double u1 = (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// noise = false: exact values; true: value + σ N(0, 1) with the seed.
inline luding::fit::Problem problem(const Example& ex, bool noise, unsigned long seed = 1,
                                    std::vector<FreeParameter> free = default_free()) {
  using closed_form::Kind;
  std::mt19937_64 g(seed);
  luding::fit::Problem p;
  p.base = ex.truth;
  p.free = std::move(free);
  p.m_eff = closed_form::m_eff();
  for (const auto& f : p.free) luding::fit::set(p.base, f.param, NAN);  // start: centre of the box
  auto add = [&](Kind k, double x, double sigma, int i) {
    const double exact = closed_form::Residual(k, p.m_eff, x, 0, 1, i).model(ex.truth);
    const double s = k == Kind::restitution ? sigma : sigma * std::fabs(exact);
    const double n = gauss(g);  // drawn for every datum: the sequence does not depend on sticking
    // An impact that sticks is observed as sticking (e = 0), without noise.
    const bool stuck = k == Kind::restitution && exact == 0.0;
    const double value = exact + (noise && !stuck ? s * n : 0.0);
    p.residuals.push_back(std::make_shared<closed_form::Residual>(k, p.m_eff, x, value, s, i));
  };
  for (std::size_t i = 0; i < ex.velocities.size(); ++i) add(Kind::restitution, ex.velocities[i], ex.sigma_e, int(i));
  for (std::size_t i = 0; i < ex.preloads.size(); ++i) add(Kind::pull_off, ex.preloads[i], ex.sigma_f, int(i));
  for (std::size_t i = 0; i < ex.contact_velocities.size(); ++i)
    add(Kind::contact_time, ex.contact_velocities[i], ex.sigma_t, int(i));
  return p;
}

}  // namespace synthetic
