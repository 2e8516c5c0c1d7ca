#include "collide.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solver.hpp"

namespace luding::analytic {

namespace {
// Why collide() cannot solve the scene (nullptr when it can). Plain comparisons and static
// texts: this runs on every collision (engine dispatch and collide() itself), so no string is
// built unless the scene is rejected.
const char* unsupported(const model::LawParams& p, const model::Scene& s) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!s.head_on()) return "oblique impact";
  if (p.viscous.on && p.conv.stokes != model::StokesMode::impact) {
    return "viscous on with the local Stokes number (γ varies with |δ'|: no closed form)";
  }
  if (!positive(p.k1) || !(p.kp > p.k1) || !std::isfinite(p.kp)) return "needs 0 < k1 < kp";
  if (!(p.kc >= 0.0) || !std::isfinite(p.kc)) return "needs kc >= 0";
  if (!positive(p.phi_f) || !positive(p.a12)) return "needs phi_f > 0 and a12 > 0";
  if (!std::isfinite(p.f0) || !(p.delta_c >= 0.0) || !std::isfinite(p.delta_c)) {
    return "needs finite f0 and delta_c >= 0";
  }
  if (!(p.gamma_n >= 0.0) || !std::isfinite(p.gamma_n)) return "needs gamma_n >= 0";
  if (!positive(s.pair.m_eff)) return "needs m_eff > 0";
  if (!positive(s.approach_speed)) return "needs approach_speed > 0";
  return nullptr;
}
}  // namespace

bool supports(const model::LawParams& p, const model::Scene& s) { return unsupported(p, s) == nullptr; }

model::CollisionResult collide(const model::LawParams& p, const model::Scene& s,
                               const ExactOptions& o, ExactReport& report) {
  if (const char* why = unsupported(p, s)) {
    std::string text = why;
    if (!s.head_on()) text += " (angle_deg = " + std::to_string(s.angle_deg) + ")";
    throw std::invalid_argument("luding::analytic::collide: " + text);
  }
  detail::Solver solver(p, s, o);
  return solver.run(report);
}

model::CollisionResult collide(const model::LawParams& p, const model::Scene& s,
                               const ExactOptions& o) {
  ExactReport report;
  return collide(p, s, o, report);
}

}  // namespace luding::analytic
