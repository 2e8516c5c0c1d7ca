#include "collide.hpp"
#include "loop.hpp"
#include "rigid_body.hpp"

namespace luding::integrate {

model::CollisionResult collide_gsl(const model::LawParams& p, const model::Scene& s, const GslOptions& o,
                                   IntegrateReport& report) {
  detail::silence_gsl_errors();
  // rigid_body kinematics: the two-body engine (rigid_body.hpp; no capture rule, energy_left 0).
  if (s.kinematics == model::Kinematics::rigid_body) {
    report.energy_left = 0.0;
    return collide_rigid_body(p, s, o);
  }
  detail::EventLoop loop(p, s, o);
  model::CollisionResult r = loop.run();
  report.energy_left = loop.energy_left();
  return r;
}

model::CollisionResult collide_gsl(const model::LawParams& p, const model::Scene& s, const GslOptions& o) {
  IntegrateReport unused;
  return collide_gsl(p, s, o, unused);
}

}  // namespace luding::integrate
