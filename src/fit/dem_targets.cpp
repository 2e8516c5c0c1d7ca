#include "dem_targets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dem/law.hpp"
#include "engine/replay.hpp"
#include "model/time_step.hpp"

namespace luding::fit {

namespace {
Datum make_datum(Quantity target, int index, double value, double sigma, Abscissa x_name, double x) {
  return {target, index, value, sigma, x_name, x};
}

// The most negative force of the routine on [a, b] for history s (V-shaped there: the
// unloading line meets −kc δ once), by golden section.
double refine_minimum(const dem::Params& law, const dem::State& s, double a, double b) {
  auto f = [&](double d) { return dem::contact_force(law, s, d, 0.0).force; };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  double best = std::min({f(a), f(b), fc, fd});
  for (int i = 0; i < 80 && b - a > 1e-15 * std::fabs(b); ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
    best = std::min({best, fc, fd});
  }
  return best;
}
}  // namespace

dem::ReplaySetup dem_setup(const DemForward& f, const model::LawParams& p, double velocity) {
  dem::ReplaySetup s = f.setup;
  s.law = dem::with_law(f.setup.law, p);
  s.v0 = velocity;
  if (!std::isnan(f.steps_per_period)) s.dt = model::fixed_step(0.0, f.steps_per_period, dem::effective_mass(s), p.kp);
  return s;
}

DemRestitutionTarget::DemRestitutionTarget(int index, double velocity, double value, double sigma, DemForward forward)
    : Residual(make_datum(Quantity::restitution, index, value, sigma, Abscissa::velocity, velocity)),
      forward_(std::move(forward)) {}

dem::PhaseSummary DemRestitutionTarget::summary(const model::LawParams& p) const {
  return engine::replay_phases(dem_setup(forward_, p, datum().abscissa), forward_.phases);
}

std::string DemRestitutionTarget::method(const model::LawParams&) const {
  return std::string("dem:") + dem::code_name(forward_.setup.law.code);
}

double dem_pull_off(const dem::Params& law, const engine::Preload& preload, int path_steps) {
  // Loading: steps of δp/n (a force preload: of (F − f0)/k1, an upper bound of δp for every
  // code, since each loads on k1 δ or above it), stopping at the first call at or past F.
  const bool by_force = std::isnan(preload.overlap);
  const double reach = by_force ? (preload.force - law.f0) / law.k1 : preload.overlap;
  if (!(reach > 0.0)) throw std::invalid_argument("pull-off: the preload must exceed f0");
  const double h = reach / path_steps;
  dem::State s;
  double dp = 0.0;
  for (int k = 1; k <= path_steps; ++k) {
    const double d = k == path_steps ? reach : h * k;
    const dem::Force r = dem::contact_force(law, s, d, 0.0);
    if (by_force && r.force >= preload.force) {  // bisect the step for force = F on s
      double lo = d - h, hi = d;
      for (int i = 0; i < 80 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (dem::contact_force(law, s, mid, 0.0).force >= preload.force ? hi : lo) = mid;
      }
      dp = hi;
      s = dem::contact_force(law, s, hi, 0.0).next;
      break;
    }
    s = r.next;
    dp = d;
  }
  // Unloading to δ = 0: the smallest call, refined between its neighbours.
  double best = std::numeric_limits<double>::infinity(), lo = 0.0, hi = dp;
  dem::State at_best = s;
  double prev = dp;
  for (int k = 1; k <= path_steps; ++k) {
    const double d = dp * (1.0 - double(k) / path_steps);
    const dem::Force r = dem::contact_force(law, s, d, 0.0);
    if (r.force < best) {
      best = r.force;
      at_best = s;
      hi = prev;
      lo = std::max(0.0, d - dp / path_steps);
    }
    s = r.next;
    prev = d;
  }
  return std::min(best, refine_minimum(law, at_best, lo, hi));
}

DemPullOffTarget::DemPullOffTarget(int index, engine::Preload preload, double value, double sigma, dem::Params law)
    : Residual(std::isnan(preload.force)
                   ? make_datum(Quantity::pull_off, index, value, sigma, Abscissa::preload_overlap, preload.overlap)
                   : make_datum(Quantity::pull_off, index, value, sigma, Abscissa::preload_force, preload.force)),
      preload_(preload),
      law_(law) {}

double DemPullOffTarget::model(const model::LawParams& p) const {
  return dem_pull_off(dem::with_law(law_, p), preload_);
}

std::string DemPullOffTarget::method(const model::LawParams&) const {
  return std::string("dem:") + dem::code_name(law_.code) + " quasi-static";
}

std::pair<double, double> DemPullOffTarget::attainable() const {
  return {-std::numeric_limits<double>::infinity(), 0.0};
}

}  // namespace luding::fit
