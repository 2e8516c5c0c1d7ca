#include "collide.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/check.hpp"
#include "solver.hpp"

namespace luding::analytic {

namespace {
// Why collide() cannot solve the scene (nullptr when it can): no closed form, or what
// model::law_violation / scene_violation find. Static texts: this runs on every collision
// (engine dispatch and collide() itself), so no string is built unless the scene is rejected.
const char* unsupported(const model::LawParams& p, const model::Scene& s) {
  if (!s.head_on()) return "oblique impact";
  if (p.viscous.on && p.conv.stokes != model::StokesMode::impact) {
    return "viscous on with the local Stokes number (γ varies with |δ'|: no closed form)";
  }
  if (const char* why = model::law_violation(p)) return why;
  return model::scene_violation(s);
}
}  // namespace

bool supports(const model::LawParams& p, const model::Scene& s) { return unsupported(p, s) == nullptr; }

model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const ExactOptions& o,
                               ExactReport& report) {
  if (const char* why = unsupported(p, s)) {
    std::string text = why;
    if (!s.head_on()) text += " (angle_deg = " + std::to_string(s.angle_deg) + ")";
    throw std::invalid_argument("luding::analytic::collide: " + text);
  }
  detail::Solver solver(p, s, o);
  return solver.run(report);
}

model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const ExactOptions& o) {
  ExactReport report;
  return collide(p, s, o, report);
}

}  // namespace luding::analytic
