#pragma once
// The one place where the module calls the library: parse a document, run the engine or the fit,
// build the result document — all with io/'s functions, the ones the CLI commands call (never
// cli/). Nothing here computes physics.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/curve.hpp"
#include "model/collision.hpp"

namespace luding::python {

// Keyword overrides of the solver, validated like --method / --rel-tol / --abs-tol.
struct SolverKeywords {
  std::optional<std::string> method;
  std::optional<double> rel_tol, abs_tol;
};

// Keyword overrides of TARGET.json's optimizer section (like fit --algorithm ...).
struct FitKeywords {
  SolverKeywords solver;
  std::optional<std::string> algorithm;
  std::optional<long> max_evaluations;
  std::optional<unsigned> seed;
};

// Called now and then from long runs on the calling thread; may throw to stop the run.
using Poll = std::function<void()>;

nlohmann::json curve(const nlohmann::json& c, int points, engine::Curve* out);
nlohmann::json collide(const nlohmann::json& c, const SolverKeywords& k, bool trajectory, model::CollisionResult* out);
nlohmann::json sweep(const nlohmann::json& c, const SolverKeywords& k, unsigned threads, bool events, const Poll& poll);
nlohmann::json fit(const nlohmann::json& target, const FitKeywords& k, const Poll& poll);
nlohmann::json synth(const nlohmann::json& spec, const std::optional<bool>& noise,
                     const std::optional<unsigned long long>& seed);
nlohmann::json params();

// restitution(case, velocities): the exact solver (or the case's method) per velocity, no JSON
// result, on `threads` threads (0: all cores). Stuck impacts give 0 (docs/python.md).
std::vector<double> restitution(const nlohmann::json& c, const std::vector<double>& velocities, const SolverKeywords& k,
                                unsigned threads);

// The DEM-code export (ludingcal export FILE --to CODE [--dt DT]).
std::string export_text(const nlohmann::json& result_or_case, const std::string& code, std::optional<double> dt);

// The version the CLI reports (ludingcal --version).
std::string version();

}  // namespace luding::python
