#pragma once
// The measured quantities of TARGET.json as residuals on the engine (interface.md "fit"):
// restitution and contact time of a head-on collision (engine::collide), quasi-static pull-off
// (engine::pull_off). The solver config is the case's; `auto` picks the exact solver where the
// scene allows it.
#include <functional>
#include <string>
#include <vector>

#include "engine/collide.hpp"
#include "engine/pull_off.hpp"
#include "fit/problem.hpp"
#include "model/collision.hpp"

namespace luding::fit {

// A head-on collision at the datum's velocity (the scene of every collision target).
class CollisionTarget : public Residual {
 public:
  std::string method(const model::LawParams& p) const override;
  double peak_overlap(const model::LawParams& p) const override { return run(p).max_overlap; }

 protected:
  CollisionTarget(Datum d, const model::Pair& pair, engine::SolverConfig solver);
  model::CollisionResult run(const model::LawParams& p) const;

 private:
  model::Scene scene_;
  engine::SolverConfig solver_;
};

// Restitution |v_out|/|v_in| (0 when the pair sticks).
class RestitutionTarget : public CollisionTarget {
 public:
  RestitutionTarget(int index, double velocity, double value, double sigma, const model::Pair& pair,
                    const engine::SolverConfig& solver);
  double model(const model::LawParams& p) const override { return run(p).restitution; }
  std::pair<double, double> attainable() const override { return {0.0, 1.0}; }
};

// Time with δ > 0 (NaN when the pair sticks: no contact time exists).
class ContactTimeTarget : public CollisionTarget {
 public:
  ContactTimeTarget(int index, double velocity, double value, double sigma, const model::Pair& pair,
                    const engine::SolverConfig& solver);
  double model(const model::LawParams& p) const override;
  std::pair<double, double> attainable() const override;
};

// Load to the preload, unload: the most negative total normal force (eq. 5 with f0).
class PullOffTarget : public Residual {
 public:
  PullOffTarget(int index, engine::Preload preload, double value, double sigma);
  double model(const model::LawParams& p) const override;
  std::pair<double, double> attainable() const override;

 private:
  engine::Preload preload_;
};

// How the case gave the parameters that are not fitted. A ratio to k1 (the manual's
// coefficientMaxElasticStiffness / coefficientAdhesionStiffness) follows the fitted k1; the
// damping from coefficientRestitution follows k1 through eq. (10). NaN: given absolutely.
struct FixedForms {
  double kp_ratio = NAN;
  double kc_ratio = NAN;
  double restitution = NAN;  // coefficientRestitution < 1 (NaN: γ_n given absolutely or 0)
};

// The Problem::derive hook for these forms (parameters in `fitted` are left as set).
std::function<void(model::LawParams&)> derive_fixed(const FixedForms& forms, const model::Pair& pair,
                                                    const std::vector<Param>& fitted);

}  // namespace luding::fit
