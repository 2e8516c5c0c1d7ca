#include "collide.hpp"
#include "loop.hpp"

namespace luding::integrate {

model::CollisionResult collide_gsl(const model::LawParams& p, const model::Scene& s, const GslOptions& o,
                                   IntegrateReport& report) {
  detail::silence_gsl_errors();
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
