#pragma once
// TARGET.json (docs/fit.md "TARGET.json") → validated inputs of a fit: the embedded case (parsed
// by parse_case), the free parameters with bounds, the measured targets, the optimizer settings.
// Plain data; io/fit_problem.hpp builds the fit problem from it.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fit/parameters.hpp"
#include "io/case.hpp"

namespace luding::io {

struct FreeBound {
  fit::Param param = fit::Param::k1;  // k1, kp, kc, phi_f, f0, e, gamma_n, mu, kt_k1, gt_gn
  double lo = NAN, hi = NAN;         // NaN: derived by the fit from the bodies and data (docs/fit.md)
  double hertz_factor = NAN;         // k1 only: bounds [k_H/f, k_H f] around eq. (1)
  double hertz_prior = NAN;          // k1 only: Gaussian prior on ln k1 around eq. (1), sigma ln(f)
  double start = NAN;                // NaN: the case's value when inside, else the box centre
  std::optional<fit::Scale> scale;   // default: by the bounds
  std::string symbol() const { return fit::param_symbol(param); }  // its `free` key (messages, JSON)
};

struct RestitutionDatum {
  double velocity = NAN, value = NAN, sigma = NAN;
  double angle_deg = 0.0;  // > 0: oblique, moved to Target::oblique after the checks
  int index = -1;          // position in targets.restitution (-1: its position in Target::restitution)
};
// An oblique-impact datum (io/friction_targets.cpp, docs/fit.md "Friction calibration"): e_n
// (`restitution` with angle_deg), e_t or the rebound angle at impact angle θ from the normal;
// normal_speed = |v| cos θ for data given at an impact speed |v|.
struct ObliqueDatum {
  std::string quantity;  // "restitution", "restitution_tangential", "rebound_angle"
  int index = 0;         // position in its targets list
  std::string path;      // JSON path of the datum (messages)
  double normal_speed = NAN, angle_deg = NAN, value = NAN, sigma = NAN;
};
struct ContactTimeDatum {
  double velocity = NAN, value = NAN, sigma = NAN;
};
struct PullOffDatum {
  double preload_force = NAN, preload_overlap = NAN;  // exactly one is set
  double value = NAN, sigma = NAN;
};

// optimizer.max_evaluations, --max-evaluations and the Python keyword: objective evaluations over
// all stages.
inline constexpr long kMinEvaluations = 10;
inline constexpr long kMaxEvaluations = 100000000;

struct OptimizerSettings {
  std::string algorithm = "auto";
  long max_evaluations = 0;  // 0: the fit's default budget (scaled with free parameters and data)
  double max_seconds = 0.0;  // 0: no wall-time bound
  unsigned seed = 1;
  std::optional<int> starts;
  std::optional<double> global_fraction;
};

struct Target {
  std::string description;  // free text ("" if none): plot titles
  Case c;                   // case.*; free parameters hold a placeholder or NaN
  std::vector<FreeBound> free;
  std::vector<RestitutionDatum> restitution;
  std::vector<PullOffDatum> pull_off;
  std::vector<ContactTimeDatum> contact_time;
  std::vector<ObliqueDatum> oblique;  // friction calibration data
  OptimizerSettings optimizer;
  // How case.contact gave the parameters that stay fixed (they follow a fitted k1 when given as
  // ratios: docs/fit.md "Fixed parameters"). NaN: absolute, or not applicable.
  double kp_ratio = NAN, kc_ratio = NAN, restitution_coefficient = NAN;
  double y_eff = NAN;                    // Y* of the bodies (NaN: no youngsModulus)
  double characteristic_velocity = NAN;  // case.contact.characteristicVelocity (NaN: not given)
  nlohmann::json truth;                  // true parameters of synthetic data (null if absent)
  nlohmann::json synthetic;              // how `ludingcal synth` made the data (null if absent)
  std::vector<std::string> input_warnings;  // unit checks (io/target_checks.hpp), first in `warnings`
};

// Throws InputError naming the JSON path (exit 2).
Target parse_target(const nlohmann::json& j);

// io/friction_targets.cpp: targets.restitution_tangential and targets.rebound_angle into
// t.oblique; after the checks, the oblique `restitution` entries (angle_deg > 0) moved there too;
// free.mu_r refused (no rolling model); the tangential free parameters checked against the case.
void parse_oblique_targets(const nlohmann::json& targets, Target& t);
void move_oblique_restitution(Target& t);
void refuse_rolling(const nlohmann::json& free);
void check_tangential_free(const nlohmann::json& contact, const Target& t);
Target load_target(const std::string& file);

// The symbols a fit can free, in output order.
const std::vector<std::string>& fit_symbols();
// The case.contact keys that give a symbol (its manual name and symbol; for k1 also V, eq. 1).
std::vector<std::string> contact_keys_of(const std::string& symbol);

}  // namespace luding::io
