#pragma once
// The one table of contact parameters (docs/model.md §2). Every other list is derived from it:
// CASE.json validation (io/contact.cpp), `ludingcal params` and docs/parameters.md, the keys a fit
// may free with their domains and scales (fit/parameters.cpp), the fit result's `parameters`,
// `manual` and `truth` blocks, and the truth `synth` writes. Adding a fittable parameter is one
// row here (plus, when it is not a LawParams field, how the fit sets it: fit/parameters.cpp).
#include <cmath>
#include <cstddef>
#include <string_view>

#include "params.hpp"

namespace luding::model {

inline constexpr double kNoLimit = 1e308;  // "unbounded" on one side of a domain

// An interval with open or closed ends; (−kNoLimit, kNoLimit) is "any finite number".
struct Domain {
  double lo = -kNoLimit, hi = kNoLimit;
  bool lo_open = false, hi_open = false;
  constexpr bool contains(double x) const { return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi); }
};

// How the manual name gives the value: as it is, or as a ratio to k1 (kp/k1, kc/k1); the symbol
// always gives the absolute value.
enum class Given { absolute, ratio_to_k1 };

// May the parameter be free in a fit? `later`: not yet (the fit cannot set it): one flag to flip.
enum class Free { no, yes, later };

// The fit coordinate (fit/parameters.hpp): by the bounds (log for decades, shifted log from 0,
// else linear) or always linear (a bounded dimensionless number such as e).
enum class FitScale { by_bounds, linear };

struct ParameterRow {
  const char* name;          // manual-page key of CASE.json contact{}
  const char* symbol;        // paper symbol: key of fit `free`, `parameters`, `truth`
  bool symbol_in_contact;    // contact{} also accepts the symbol (absolute value)
  const char* unit;          // of the manual-name value ("-": dimensionless)
  double LawParams::*field;  // the law's field (nullptr: not a LawParams field)
  Given given;
  Domain domain;    // of the manual-name value (validation)
  double fallback;  // value when absent; NaN: required
  Free free;
  Domain fit_domain;  // of the absolute value, for fit bounds
  FitScale scale;
  const char* doc;
};

inline constexpr double kRequired = NAN;
inline constexpr Domain kAnyFit{};

// Upper limits far beyond any physical contact keep every derived quantity (δ*, forces, energies)
// finite in double precision; they were found by fuzzing (tests/fuzz/regressions/case).
// Restrictions: the manual page (kp/k1 > 1, φf > 0, kc ≥ 0, f0 ≤ 0, viscous parameters > 0) and
// LIGGGHTS' 0.05 < e ≤ 1 (docs/model.md §2).
inline constexpr ParameterRow kParameters[] = {
    {"elasticStiffness",
     "k1",
     true,
     "N/m",
     &LawParams::k1,
     Given::absolute,
     {0, 1e15, true, false},
     kRequired,
     Free::yes,
     {0, kNoLimit, true, false},
     FitScale::by_bounds,
     "loading stiffness k1 (or from characteristicVelocity by eq. 1)"},
    {"coefficientMaxElasticStiffness",
     "kp",
     true,
     "-",
     &LawParams::kp,
     Given::ratio_to_k1,
     {1, 1e12, true, false},
     kRequired,
     Free::yes,
     {0, kNoLimit, true, false},
     FitScale::by_bounds,
     "kp/k1: largest un/reloading stiffness over k1 (symbol kp: absolute, N/m, > k1)"},
    {"coefficientAdhesionStiffness",
     "kc",
     true,
     "-",
     &LawParams::kc,
     Given::ratio_to_k1,
     {0, 1e12, false, false},
     0.0,
     Free::yes,
     {0, kNoLimit, false, false},
     FitScale::by_bounds,
     "kc/k1: adhesion stiffness over k1 (symbol kc: absolute, N/m); default 0"},
    {"coefficientPlasticityDepth",
     "phi_f",
     true,
     "-",
     &LawParams::phi_f,
     Given::absolute,
     {0, 10, true, false},
     kRequired,
     Free::yes,
     {0, 10, true, false},  // the fit's box stays inside the contact key's domain (a case with φf > 10 is refused)
     FitScale::by_bounds,
     "plasticity depth φf"},
    {"pullOffForce",
     "f0",
     true,
     "N",
     &LawParams::f0,
     Given::absolute,
     {-1e12, 0, false, false},
     0.0,
     Free::yes,
     {-kNoLimit, 0, false, false},
     FitScale::by_bounds,
     "constant attractive force f0 (<= 0); default 0"},
    {"coefficientRestitution",
     "e",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0.05, 1.0, true, false},
     1.0,
     Free::yes,
     {0.05, 1.0, true, false},
     FitScale::linear,
     "sets the normal damping γ_n by eq. (10); default 1 (no damping)"},
    {"gamma_n",
     "gamma_n",
     false,
     "N s/m",
     &LawParams::gamma_n,
     Given::absolute,
     {0, 1e15, false, false},
     0.0,
     Free::yes,
     {0, kNoLimit, false, false},
     FitScale::by_bounds,
     "normal damping γ_n given directly (instead of e)"},
    {"coefficientFriction",
     "mu",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0, kNoLimit, false, false},
     0.0,
     Free::yes,
     {0, kNoLimit, false, false},
     FitScale::by_bounds,
     "Coulomb friction μ (oblique impacts); default 0"},
    {"coeffFrictionStiffness",
     "kt_k1",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0, 1e6, true, false},
     1.0,
     Free::yes,
     {0, 1e6, true, false},
     FitScale::by_bounds,
     "k_t/k1: tangential stiffness over k1 (LIGGGHTS tan_luding); default 1, or 2/7 by conventions"},
    {"FrictionViscosity",
     "gt_gn",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0, 1e6, false, false},
     1.0,
     Free::yes,
     {0, 1e6, false, false},
     FitScale::by_bounds,
     "γ_t/γ_n: tangential damping over γ_n (LIGGGHTS tan_luding); default 1, 0 with tangential_damping off"},
    {"coefficientRollingFriction",
     "mu_r",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0, kNoLimit, false, false},
     0.0,
     Free::no,
     kAnyFit,
     FitScale::by_bounds,
     "rolling friction μ_r; default 0"},
    {"characteristicVelocity",
     "V",
     false,
     "m/s",
     nullptr,
     Given::absolute,
     {0, 1e6, true, false},
     kRequired,
     Free::no,
     kAnyFit,
     FitScale::by_bounds,
     "V: gives k1 from Y*, R*, m* by eq. (1) when elasticStiffness is absent"},
    {"FluidViscosity",
     "mu_f",
     false,
     "Pa s",
     nullptr,
     Given::absolute,
     {0, 1e6, true, false},
     kRequired,
     Free::no,
     kAnyFit,
     FitScale::by_bounds,
     "μf of eq. (11), viscous on"},
    {"CriticalStokes",
     "St_c",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0, 1e12, true, false},
     kRequired,
     Free::no,
     kAnyFit,
     FitScale::by_bounds,
     "St_c of eq. (11), viscous on"},
    {"MaximumRestitution",
     "e_max",
     false,
     "-",
     nullptr,
     Given::absolute,
     {0.0, 1.0, true, false},
     kRequired,
     Free::no,
     kAnyFit,
     FitScale::by_bounds,
     "e_max of eq. (11), viscous on"},
    {"contact_distance_factor",
     "cdf",
     false,
     "-",
     nullptr,
     Given::absolute,
     {1, 10, false, false},
     1.01,
     Free::no,
     kAnyFit,
     FitScale::by_bounds,
     "cdf: non-contact range δc = (cdf − 1)(R_i + R_j); default 1.01, 1 switches it off"},
};

inline constexpr std::size_t kParameterCount = sizeof(kParameters) / sizeof(kParameters[0]);

// The row of a symbol or manual name; kParameterCount when there is none.
constexpr std::size_t row_index(std::string_view key) {
  for (std::size_t i = 0; i < kParameterCount; ++i)
    if (key == kParameters[i].symbol || key == kParameters[i].name) return i;
  return kParameterCount;
}

// The row of a symbol known at compile time (a typo does not compile).
template <std::size_t N>
consteval const ParameterRow& row(const char (&symbol)[N]) {
  const std::size_t i = row_index(symbol);
  if (i == kParameterCount) throw "no such parameter";  // not constant: compile error
  return kParameters[i];
}

}  // namespace luding::model
