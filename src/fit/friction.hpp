#pragma once
// Friction calibration (docs/fit.md "Friction calibration"): oblique-impact data as residuals on
// engine::collide, whatever engine the case's solver and conventions.kinematics select (the
// fixed_normal GSL engine, a rigid_body engine, a DEM replay), and the tangential parameters a
// fit may free: μ, k_t/k1, γ_t/γ_n (model::TangentialLaw, rows mu, kt_k1, gt_gn of the table).
#include <string>

#include "engine/collide.hpp"
#include "fit/problem.hpp"
#include "fit/tangential.hpp"
#include "model/collision.hpp"

namespace luding::fit {

// What an oblique datum measures, in the first-contact frame (model::frame_outcome, issue 22):
// e_n = restitution, e_t = restitution_tangential, the centres' rebound angle from the normal.
enum class Oblique { restitution, restitution_tangential, rebound_angle };
Quantity quantity_of(Oblique q);  // its targets list (quantity_name: the key)

// One impact at impact angle θ from the normal with normal approach speed v_n (the case's scene
// otherwise: bodies, inertia, kinematics). e_n is 0 when the pair sticks (as head-on); e_t and the
// rebound angle do not exist then (NaN: the missing-value penalty).
class ObliqueTarget : public Residual {
 public:
  ObliqueTarget(Oblique q, int index, double normal_speed, double angle_deg, double value, double sigma,
                const model::Scene& scene, engine::SolverConfig solver);
  double model(const model::LawParams& p) const override;
  std::string method(const model::LawParams& p) const override;
  std::pair<double, double> attainable() const override;
  double peak_overlap(const model::LawParams& p) const override { return run(p).max_overlap; }
  double nominal_seconds() const override { return 3e-6; }  // a collision datum (fit/problem.hpp)
  model::CollisionResult run(const model::LawParams& p) const;

 private:
  Oblique quantity_;
  model::Scene scene_;
  engine::SolverConfig solver_;
};

}  // namespace luding::fit
