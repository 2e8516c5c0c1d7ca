#pragma once
// A fitting problem (docs/fit.md): the parameter vector ↔ LawParams map plus one residual
// functor per datum (Ceres / pagmo style). The objective is Σ ((model − measured)/σ)².
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fit/parameters.hpp"
#include "engine/pool.hpp"
#include "model/params.hpp"

namespace luding::fit {

// What a datum measures: its `targets` list in TARGET.json (docs/fit.md), or the Hertz prior on
// ln k1 (fit/material.cpp). The names are those keys: they appear only in results and messages.
enum class Quantity { restitution, contact_time, pull_off, restitution_tangential, rebound_angle, prior };
constexpr const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::restitution: return "restitution";
    case Quantity::contact_time: return "contact_time";
    case Quantity::pull_off: return "pull_off";
    case Quantity::restitution_tangential: return "restitution_tangential";
    case Quantity::rebound_angle: return "rebound_angle";
    case Quantity::prior: return "prior";
  }
  return "prior";
}

// What a datum is measured against; the name is its key in the datum and in results.
enum class Abscissa { velocity, preload_force, preload_overlap, angle_deg, hertz_k1 };
constexpr const char* abscissa_name(Abscissa a) {
  switch (a) {
    case Abscissa::velocity: return "velocity";
    case Abscissa::preload_force: return "preload_force";
    case Abscissa::preload_overlap: return "preload_overlap";
    case Abscissa::angle_deg: return "angle_deg";
    case Abscissa::hertz_k1: return "hertz_k1";
  }
  return "velocity";
}

struct Datum {
  Quantity target = Quantity::restitution;
  int index = 0;  // position in its target list
  double measured = 0.0;
  double sigma = 1.0;                           // > 0
  Abscissa abscissa_kind = Abscissa::velocity;  // reports and plots: abscissa_name
  double abscissa = NAN;
};

// One datum and how the model predicts it. model() may return NaN when the quantity does not
// exist for these parameters (the contact time of a pair that sticks).
class Residual {
 public:
  explicit Residual(Datum d) : datum_(std::move(d)) {}
  virtual ~Residual() = default;
  virtual double model(const model::LawParams& p) const = 0;
  // Which engine computes it ("" when no collision is involved).
  virtual std::string method(const model::LawParams&) const { return ""; }
  // The values model() can take for any parameters: data far outside are unreachable.
  virtual std::pair<double, double> attainable() const {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
  const Datum& datum() const { return datum_; }
  // Largest overlap the datum's scene reaches (NaN: no collision): for the sanity checks.
  virtual double peak_overlap(const model::LawParams&) const { return NAN; }
  // Nominal CPU seconds of one model() call, a cost model rather than a clock (deterministic):
  // 3 µs for a collision datum, 1 µs for any other (fit/optimizer.hpp default_budget).
  virtual double nominal_seconds() const { return datum().abscissa_kind == Abscissa::velocity ? 3e-6 : 1e-6; }
  // Which pair's law it is evaluated with in a joint fit of several pairs (Problem::joint); 0 otherwise.
  virtual std::size_t pair() const { return 0; }

 private:
  Datum datum_;
};

using ResidualPtr = std::shared_ptr<const Residual>;

// What the bodies say about k1 (eq. 1) and what overlaps are plausible; NaN when unknown.
struct Material {
  double r_eff = NAN;            // R* [m]
  double y_eff = NAN;            // Y* [Pa]
  double hertz_velocity = NAN;   // V of eq. (1) (NaN: the highest collision velocity of the data)
  double k1_hertz_factor = NAN;  // free.k1.hertz_factor: bounds [k_H/f, k_H f]
  double k1_hertz_prior = NAN;   // free.k1.hertz_prior: ln k1 ~ N(ln k_H, ln f)
};

// The work of a DEM replay datum (docs/fit.md "dt-aware fit", bounded work): a replay's steps per
// contact are at most (π/2 √(m*/k1) + π/2 √(m*/kp)) / dt; a fixed dt or dt = π √(m*/kp)/N.
struct ReplayWork {
  double dt = NAN;                // fixed dt [s] (NaN: dt follows kp)
  double steps_per_period = NAN;  // N of dt = π √(m*/kp)/N (NaN: dt fixed)
  double m_eff = NAN;             // m* [kg]; NaN: no replay
  double max_steps = 300;         // per contact: bounds that allow more are narrowed (fit.cpp)
  double steps(double k1, double kp) const;  // the bound above
};

// Several pairs fitted as one (fit/joint.hpp): the free values map onto one LawParams per pair,
// and each residual is evaluated with the law of its pair(). Absent: one law (a single pair).
class LawMap {
 public:
  virtual ~LawMap() = default;
  virtual std::size_t pairs() const = 0;
  // Every pair's law from the physical free values, kp repaired and derived forms set; returns the
  // summed violation (kp_le_k1: its kp ≤ k1 part alone).
  virtual double laws(const std::vector<double>& x, std::vector<model::LawParams>& out, double* kp_le_k1) const = 0;
};

struct Problem {
  model::LawParams base;            // every parameter that is not fitted
  std::vector<FreeParameter> free;  // fitted parameters, in this order
  std::vector<ResidualPtr> residuals;
  // A DEM replay fit (io/dem_fit.cpp): the same data predicted by the continuum law, searched
  // first (fit/multifidelity.hpp); empty otherwise.
  std::vector<ResidualPtr> continuum;
  // Recomputes quantities derived from fitted ones (γ_n from coefficientRestitution and k1,
  // eq. 10); called after the free values are set. Optional.
  std::function<void(model::LawParams&)> derive;
  double m_eff = NAN;        // m* of the collisions, if any: for v* in advice and the DEM time step
  Material material;         // bodies and Hertz settings: default bounds, prior, sanity (fit/material.hpp)
  unsigned threads = 1;      // residuals of one objective call on this many threads (0: one per core)
  bool f0_available = true;  // false: the forward model has no f0 (a DEM code without it): never advised
  ReplayWork replay_work;    // a DEM replay fit: its work per contact (set by io/dem_fit.cpp)
  double max_kp_ratio = INFINITY;  // kp/k1 above it is repaired to it and penalised, like kp ≤ k1
  std::shared_ptr<const LawMap> joint;  // several pairs (fit/joint.hpp); free may then repeat a symbol
  // Per free parameter: its name in warnings and messages ("" or missing: its symbol). A joint fit
  // names a pair's own parameter after its pair (`k1 of pair "A-wall"`, fit/joint.cpp).
  std::vector<std::string> names;
};

// Free parameter i's name in warnings: Problem::names[i], else its symbol.
std::string free_name(const Problem& p, std::size_t i);

// A residual threw: names the datum and the parameters (the original message follows).
class EvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Point {
  double objective = NAN;        // χ² + penalty (kp ≤ k1 is penalised, see problem.cpp)
  double chi2 = NAN;             // Σ weighted² at the repaired parameters
  double violation = 0.0;        // > 0: infeasible (kp ≤ k1)
  std::vector<double> model;     // model values (NaN: undefined)
  std::vector<double> weighted;  // (model − measured)/σ, missing_penalty when undefined
  std::string failure;           // a residual threw (tolerated failures only): its message
};

// Evaluates a problem in unit-cube coordinates u; counts objective calls and keeps the best
// feasible point seen, so an interrupted optimizer still leaves its best result.
class Evaluator {
 public:
  static constexpr double missing_penalty = 1e3;  // weighted residual of an undefined value

  explicit Evaluator(Problem p);  // throws std::invalid_argument for a malformed problem
  std::size_t size() const { return coords_.size(); }
  const Problem& problem() const { return problem_; }
  const std::vector<Coordinate>& coordinates() const { return coords_; }
  std::vector<double> start() const;  // unit coordinates
  std::vector<double> physical(const std::vector<double>& u) const;
  model::LawParams law(const std::vector<double>& u) const;           // derived, kp repaired (joint: pair 0's)
  std::vector<model::LawParams> laws(const std::vector<double>& u) const;  // one per pair (Problem::joint)
  Point evaluate(const std::vector<double>& u) const;                 // not counted
  double evaluate_law_violation(const std::vector<double>& u) const;  // kp ≤ k1 measure alone, 0 if ok

  // Counted; tracks the best (a tie replaces it only with accept_tie).
  double objective(const std::vector<double>& u, bool accept_tie = false);
  long evaluations() const { return evaluations_; }
  bool has_best() const { return !best_u_.empty(); }
  const std::vector<double>& best_u() const { return best_u_; }
  double best_objective() const { return best_f_; }
  void set_observer(std::function<void(long evaluations, double best)> f) { observer_ = std::move(f); }
  // Off (default): a residual's exception is an EvaluationError. On (the search, fit.cpp): the
  // point is infeasible (its datum undefined, penalised as a unit violation) and counted.
  void tolerate_failures(bool on) { tolerate_ = on; }
  long failures() const { return failures_; }  // counted evaluations with a failed datum
  const std::string& first_failure() const { return first_failure_; }

 private:
  Problem problem_;
  std::vector<Coordinate> coords_;
  long evaluations_ = 0;
  std::vector<double> best_u_;
  double best_f_ = std::numeric_limits<double>::infinity();
  std::function<void(long, double)> observer_;
  bool tolerate_ = false;
  long failures_ = 0;
  std::string first_failure_;
  std::shared_ptr<engine::WorkerPool> pool_;  // Problem::threads != 1: the residuals in parallel
  std::vector<double> models(const std::vector<model::LawParams>& laws, const std::vector<double>& u,
                             std::string& failure) const;
  // The violation (kp ≤ k1, kp/k1 above max_kp_ratio); kp_le_k1: the kp ≤ k1 part alone.
  double assemble(const std::vector<double>& u, model::LawParams& law, double* kp_le_k1 = nullptr) const;
  double assemble_all(const std::vector<double>& u, std::vector<model::LawParams>& laws, double* kp_le_k1 = nullptr) const;
};

}  // namespace luding::fit
