#include "parameters.hpp"

#include "tangential.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace luding::fit {

const std::vector<Param>& fittable() {
  static const std::vector<Param> all = [] {
    std::vector<Param> v;
    for (std::size_t i = 0; i < model::kParameterCount; ++i)
      if (model::kParameters[i].free == model::Free::yes) v.emplace_back(i);
    return v;
  }();
  return all;
}

const char* param_symbol(Param p) { return p.spec().symbol; }

std::optional<Param> param_from_symbol(std::string_view s) {
  for (Param p : fittable())
    if (s == p.spec().symbol || s == p.spec().name) return p;
  return std::nullopt;
}

// A parameter that is not a LawParams field has no value of its own in the law. The one such
// fittable row, e, sets γ_n by eq. (10) with m* and the fitted k1: Evaluator::assemble applies it
// (fit/damping.hpp), so here get gives NaN and set leaves the law alone.
// The tangential rows (μ, k_t/k1, γ_t/γ_n) live in law.tangential (fit/friction.hpp).
double get(const model::LawParams& law, Param p) {
  if (p == Param::e) return NAN;
  if (double* t = tangential_field(const_cast<model::LawParams&>(law), p)) return *t;
  if (!p.spec().field) throw std::logic_error(std::string("fit: cannot read ") + param_symbol(p) + " from the law");
  return law.*(p.spec().field);
}

void set(model::LawParams& law, Param p, double value) {
  if (p == Param::e) return;
  if (double* t = tangential_field(law, p)) return void(*t = value);
  if (!p.spec().field) throw std::logic_error(std::string("fit: cannot set ") + param_symbol(p) + " in the law");
  law.*(p.spec().field) = value;
}

const char* scale_name(Scale s) {
  switch (s) {
    case Scale::linear: return "linear";
    case Scale::log: return "log";
    case Scale::shifted_log: return "shifted_log";
  }
  return "linear";
}

Scale default_scale(double lo, double hi) {
  if (lo > 0.0 && hi / lo >= 10.0) return Scale::log;
  if (lo == 0.0 && hi > 0.0) return Scale::shifted_log;
  return Scale::linear;
}

Scale default_scale(Param p, double lo, double hi) {
  return p.spec().scale == model::FitScale::linear ? Scale::linear : default_scale(lo, hi);
}

namespace {
// "lower bound must be > 0" / "upper bound must be <= 0" from the table's fit domain, or "".
std::string outside_domain(const FreeParameter& f) {
  const model::Domain& d = f.param.spec().fit_domain;
  std::ostringstream m;
  m.precision(17);
  if (!(d.lo_open ? f.lo > d.lo : f.lo >= d.lo))
    m << "lower bound must be " << (d.lo_open ? "> " : ">= ") << d.lo << ", got " << f.lo;
  else if (!(d.hi_open ? f.hi < d.hi : f.hi <= d.hi))
    m << "upper bound must be " << (d.hi_open ? "< " : "<= ") << d.hi << ", got " << f.hi;
  return m.str();
}
}  // namespace

void validate_bounds(const FreeParameter& f) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "free." << param_symbol(f.param) << ": ";
  if (!(std::isfinite(f.lo) && std::isfinite(f.hi) && f.lo < f.hi)) {
    msg << "bounds must be finite with lo < hi, got [" << f.lo << ", " << f.hi << "]";
    throw std::invalid_argument(msg.str());
  }
  const std::string domain = outside_domain(f);
  if (!domain.empty())
    msg << domain;
  else if (!std::isnan(f.start) && !(f.start >= f.lo && f.start <= f.hi))
    msg << "start " << f.start << " is outside the bounds [" << f.lo << ", " << f.hi << "]";
  else if (f.scale == Scale::log && !(f.lo > 0.0))
    msg << "log scale needs lo > 0, got " << f.lo;
  else if (f.scale == Scale::shifted_log && !(f.lo >= 0.0 && f.hi > 0.0))
    msg << "shifted_log scale needs 0 <= lo < hi, got [" << f.lo << ", " << f.hi << "]";
  else
    return;
  throw std::invalid_argument(msg.str());
}

Coordinate::Coordinate(const FreeParameter& f)
    : param_(f.param), scale_(f.scale.value_or(default_scale(f.param, f.lo, f.hi))), lo_(f.lo), hi_(f.hi) {
  validate_bounds(f);
  if (scale_ == Scale::shifted_log) shift_ = f.shift > 0.0 && f.shift < hi_ ? f.shift : shift_fraction * hi_;
  g_lo_ = g(lo_);
  g_hi_ = g(hi_);
}

double Coordinate::g(double x) const {
  switch (scale_) {
    case Scale::linear: return x;
    case Scale::log: return std::log(x);
    case Scale::shifted_log: return std::log(x + shift_);
  }
  return x;
}

double Coordinate::g_inverse(double y) const {
  switch (scale_) {
    case Scale::linear: return y;
    case Scale::log: return std::exp(y);
    case Scale::shifted_log: return std::exp(y) - shift_;
  }
  return y;
}

double Coordinate::to_unit(double x) const {
  return std::clamp((g(std::clamp(x, lo_, hi_)) - g_lo_) / (g_hi_ - g_lo_), 0.0, 1.0);
}

double Coordinate::to_physical(double u) const {
  if (!(u > 0.0)) return lo_;  // exact bounds: a parameter pinned at kc = 0 is exactly 0
  if (!(u < 1.0)) return hi_;
  return std::clamp(g_inverse(g_lo_ + u * (g_hi_ - g_lo_)), lo_, hi_);
}

double Coordinate::dx_du(double u) const {
  const double span = g_hi_ - g_lo_;
  switch (scale_) {
    case Scale::linear: return span;
    case Scale::log: return span * to_physical(u);
    case Scale::shifted_log: return span * (to_physical(u) + shift_);
  }
  return span;
}

double repair_kp(model::LawParams& law) {
  const double floor = law.k1 * (1.0 + 1e-6);
  if (law.kp >= floor) return 0.0;
  const double violation = std::log(floor / law.kp);
  law.kp = floor;
  return violation;
}

}  // namespace luding::fit
