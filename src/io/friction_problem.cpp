#include "friction_problem.hpp"

#include <memory>

#include "dem.hpp"
#include "fit/friction.hpp"
#include "fit/text.hpp"
#include "model/parameter_table.hpp"

namespace luding::io {

namespace {
fit::Oblique quantity_of(const std::string& q) {
  if (q == "restitution_tangential") return fit::Oblique::restitution_tangential;
  if (q == "rebound_angle") return fit::Oblique::rebound_angle;
  return fit::Oblique::restitution;
}
}  // namespace

void add_oblique_residuals(const Target& t, fit::Problem& p) {
  model::Scene scene = t.c.scene;  // bodies, inertia, kinematics; speed and angle per datum
  scene.pair = t.c.pair;
  for (const ObliqueDatum& d : t.oblique) {
    auto make = [&](const engine::SolverConfig& s) {
      return std::make_shared<fit::ObliqueTarget>(quantity_of(d.quantity), d.index, d.normal_speed, d.angle_deg,
                                                  d.value, d.sigma, scene, s);
    };
    p.residuals.push_back(make(t.c.solver));  // the case's engine: a replay with case.dem (dt-aware)
    if (t.c.dem.on) p.continuum.push_back(make(continuum(t.c.solver)));
  }
}

void apply_tangential(Case& c, const model::LawParams& before) {
  c.scene.tangential = fit::tangential_of(c.law, c.scene.tangential);
  nlohmann::json& contact = c.resolved["contact"];
  contact[model::row("mu").name] = c.law.tangential.mu;
  const model::ParameterRow &kt = model::row("kt_k1"), &gt = model::row("gt_gn");
  if (contact.contains(kt.name) || c.law.tangential.kt_ratio != before.tangential.kt_ratio)
    contact[kt.name] = c.law.tangential.kt_ratio;
  if (contact.contains(gt.name) || c.law.tangential.gt_ratio != before.tangential.gt_ratio)
    contact[gt.name] = c.law.tangential.gt_ratio;
}

std::string tangential_export_warning(const Target& t, const model::LawParams& fitted) {
  const model::TangentialLaw& tl = fitted.tangential;
  const bool damped = fitted.gamma_n > 0.0;
  if (t.oblique.empty() || (tl.kt_ratio == 1.0 && (tl.gt_ratio == 1.0 || !damped))) return "";
  return "friction: k_t/k1 = " + fit::num(tl.kt_ratio, 4) + ", gamma_t/gamma_n = " + fit::num(tl.gt_ratio, 4) +
         ": `ludingcal export` writes LIGGGHTS `tangential history` (k_t = k1, gamma_t = gamma_n) and each other "
         "code's own tangential spring; for LIGGGHTS use `tangential tan_luding` with coeffFrictionStiffness " +
         fit::num(tl.kt_ratio, 6) + " and FrictionViscosity " + fit::num(tl.gt_ratio, 6) +
         " (docs/fit.md 'Friction calibration')";
}

}  // namespace luding::io
