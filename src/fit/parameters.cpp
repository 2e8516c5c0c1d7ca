#include "parameters.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace luding::fit {

const char* param_symbol(Param p) {
  switch (p) {
    case Param::k1: return "k1";
    case Param::kp: return "kp";
    case Param::kc: return "kc";
    case Param::phi_f: return "phi_f";
    case Param::f0: return "f0";
    case Param::e: return "e";
    case Param::gamma_n: return "gamma_n";
  }
  return "k1";
}

std::optional<Param> param_from_symbol(std::string_view s) {
  for (Param p : {Param::k1, Param::kp, Param::kc, Param::phi_f, Param::f0, Param::e, Param::gamma_n})
    if (s == param_symbol(p)) return p;
  return std::nullopt;
}

double get(const model::LawParams& law, Param p) {
  switch (p) {
    case Param::k1: return law.k1;
    case Param::kp: return law.kp;
    case Param::kc: return law.kc;
    case Param::phi_f: return law.phi_f;
    case Param::f0: return law.f0;
    case Param::e: return NAN;  // needs m* (fit/damping.hpp)
    case Param::gamma_n: return law.gamma_n;
  }
  return NAN;
}

void set(model::LawParams& law, Param p, double value) {
  switch (p) {
    case Param::k1: law.k1 = value; break;
    case Param::kp: law.kp = value; break;
    case Param::kc: law.kc = value; break;
    case Param::phi_f: law.phi_f = value; break;
    case Param::f0: law.f0 = value; break;
    case Param::e: break;  // applied through γ_n by the Evaluator (eq. 10)
    case Param::gamma_n: law.gamma_n = value; break;
  }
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

void validate_bounds(const FreeParameter& f) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "free." << param_symbol(f.param) << ": ";
  if (!(std::isfinite(f.lo) && std::isfinite(f.hi) && f.lo < f.hi)) {
    msg << "bounds must be finite with lo < hi, got [" << f.lo << ", " << f.hi << "]";
    throw std::invalid_argument(msg.str());
  }
  const bool positive = f.param == Param::k1 || f.param == Param::kp || f.param == Param::phi_f;
  if (positive && !(f.lo > 0.0)) msg << "lower bound must be > 0, got " << f.lo;
  else if ((f.param == Param::kc || f.param == Param::gamma_n) && f.lo < 0.0) msg << "lower bound must be >= 0, got " << f.lo;
  else if (f.param == Param::e && !(f.lo > 0.0 && f.hi <= 1.0))
    msg << "bounds must lie in (0, 1] (a coefficient of restitution), got [" << f.lo << ", " << f.hi << "]";
  else if (f.param == Param::f0 && f.hi > 0.0) msg << "upper bound must be <= 0, got " << f.hi;
  else if (!std::isnan(f.start) && !(f.start >= f.lo && f.start <= f.hi))
    msg << "start " << f.start << " is outside the bounds [" << f.lo << ", " << f.hi << "]";
  else if (f.scale == Scale::log && !(f.lo > 0.0)) msg << "log scale needs lo > 0, got " << f.lo;
  else if (f.scale == Scale::shifted_log && !(f.lo >= 0.0 && f.hi > 0.0))
    msg << "shifted_log scale needs 0 <= lo < hi, got [" << f.lo << ", " << f.hi << "]";
  else return;
  throw std::invalid_argument(msg.str());
}

Coordinate::Coordinate(const FreeParameter& f)
    : param_(f.param), scale_(f.scale.value_or(default_scale(f.lo, f.hi))), lo_(f.lo), hi_(f.hi) {
  validate_bounds(f);
  if (scale_ == Scale::shifted_log) shift_ = shift_fraction * hi_;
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
