#include "material.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fit/tangential.hpp"
#include "fit/text.hpp"
#include "model/stiffness.hpp"

namespace luding::fit {

namespace {

// Largest abscissa of the data of one abscissa kind (velocity, preload force), 0 if none.
double largest(const Problem& p, Abscissa abscissa) {
  double x = 0.0;
  for (const auto& r : p.residuals)
    if (r->datum().abscissa_kind == abscissa) x = std::max(x, r->datum().abscissa);
  return x;
}

double largest_pull_off(const Problem& p) {
  double f = 0.0;
  for (const auto& r : p.residuals)
    if (r->datum().target == Quantity::pull_off) f = std::max(f, std::fabs(r->datum().measured));
  return f;
}

[[noreturn]] void no_scale(Param q, const std::string& why) {
  throw std::invalid_argument(std::string("free.") + param_symbol(q) + ": no bounds given and " + why +
                              ": give \"bounds\": [lo, hi]");
}

// The default k1 box (kMinOverlapFraction … kMaxOverlapFraction of R*), or hertz_factor around k_H.
std::pair<double, double> k1_box(const Problem& p) {
  const double f = p.material.k1_hertz_factor, kh = hertz_k1(p);
  if (!std::isnan(f)) {
    if (!std::isfinite(kh))
      no_scale(Param::k1,
               "hertz_factor needs youngsModulus/poissonsRatio on the bodies, their densities and a velocity");
    return {kh / f, kh * f};
  }
  const double r = p.material.r_eff, v = largest(p, Abscissa::velocity), force = largest(p, Abscissa::preload_force);
  if (!(r > 0.0)) no_scale(Param::k1, "the radius is unknown");
  if (v > 0.0 && p.m_eff > 0.0) {  // δ = v √(m*/k1) ⇒ k1 = m* v² / δ²
    const double mv2 = p.m_eff * v * v;
    return {mv2 / std::pow(kMaxOverlapFraction * r, 2), mv2 / std::pow(kMinOverlapFraction * r, 2)};
  }
  if (force > 0.0) return {force / (kMaxOverlapFraction * r), force / (kMinOverlapFraction * r)};  // δ = F/k1
  no_scale(Param::k1, "there are no collision targets or preload forces to scale them");
}

}  // namespace

double hertz_k1(const Problem& p) {
  const Material& m = p.material;
  const double v = std::isfinite(m.hertz_velocity) ? m.hertz_velocity : largest(p, Abscissa::velocity);
  if (!(m.y_eff > 0.0 && m.r_eff > 0.0 && p.m_eff > 0.0 && v > 0.0)) return NAN;
  return model::k1_from_characteristic_velocity(m.y_eff, m.r_eff, p.m_eff, v);
}

HertzPrior::HertzPrior(double k_hertz, double factor)
    : Residual(Datum{Quantity::prior, 0, std::log(k_hertz), std::log(factor), Abscissa::hertz_k1, k_hertz}) {}

namespace {

// Defaults of the other parameters once the k1 box [k_lo, k_hi] is known (docs/fit.md "Bounds").
std::pair<double, double> default_box(const Problem& p, Param q, double k_lo, double k_hi) {
  if (q == Param::kp) return {1.01 * k_lo, 100.0 * k_hi};  // kp > k1, kp/k1 up to 100
  if (q == Param::kc) {  // kc/k1 up to 10, kc = 0 reachable; with pull-off data at most 100 times
                         // the kc that gives the largest |pull-off| at overlap F/k1 (eq. 5)
    double ratio = 0.0;
    for (const auto& r : p.residuals)
      if (r->datum().target == Quantity::pull_off && r->datum().abscissa_kind == Abscissa::preload_force)
        ratio = std::max(ratio, std::fabs(r->datum().measured) / r->datum().abscissa);
    return {0.0, ratio > 0.0 ? std::min(10.0 * k_hi, 100.0 * ratio * k_hi) : 10.0 * k_hi};
  }
  if (q == Param::phi_f) return {1e-4, 1.0};                   // model.md §2: 0 < φf ≤ 1
  if (q == Param::e) return {std::nextafter(0.05, 1.0), 1.0};  // table domain (0.05, 1]; e = 1: γ_n = 0
  if (q == Param::gamma_n) {                                   // up to critical damping at the stiffest k1
    if (!(p.m_eff > 0.0)) no_scale(q, "the effective mass is unknown");
    return {0.0, 2.0 * std::sqrt(p.m_eff * k_hi)};
  }
  // The tangential law (fit/tangential.hpp): μ of particles 0–1; k_t/k1 around 2/7 and 1; γ_t/γ_n to 2.
  if (q == Param::mu) return {0.0, 1.0};
  if (q == Param::kt_k1) return {0.05, 2.0};
  if (q == Param::gt_gn) return {0.0, 2.0};
  if (q == Param::f0) {
    const double f = largest_pull_off(p);
    if (!(f > 0.0)) no_scale(q, "there are no pull_off targets to scale them");
    return {-10.0 * f, 0.0};
  }
  return {k_lo, k_hi};
}

}  // namespace

Problem resolve_bounds(Problem p) {
  auto k1 = std::find_if(p.free.begin(), p.free.end(), [](const FreeParameter& f) { return f.param == Param::k1; });
  const bool hertz = !std::isnan(p.material.k1_hertz_factor);
  if (k1 != p.free.end() && (std::isnan(k1->lo) || hertz)) {
    std::tie(k1->lo, k1->hi) = k1_box(p);
    k1->origin = hertz ? BoundOrigin::hertz_factor : BoundOrigin::derived;
  }
  bool need = false;
  for (const auto& f : p.free) need |= f.param != Param::k1 && std::isnan(f.lo);
  if (need) {
    const auto [k_lo, k_hi] = k1 != p.free.end() ? std::pair{k1->lo, k1->hi} : std::pair{p.base.k1, p.base.k1};
    const bool stiffness = std::any_of(p.free.begin(), p.free.end(), [](const FreeParameter& f) {
      return std::isnan(f.lo) && !is_tangential(f.param);  // the tangential boxes are dimensionless
    });
    if (stiffness && !(k_lo > 0.0)) no_scale(Param::kp, "k1 gives no stiffness scale");
    for (auto& f : p.free)
      if (std::isnan(f.lo)) std::tie(f.lo, f.hi) = default_box(p, f.param, k_lo, k_hi), f.origin = BoundOrigin::derived;
  }
  if (!std::isnan(p.material.k1_hertz_prior)) {
    const double kh = hertz_k1(p);
    if (!std::isfinite(kh))
      throw std::invalid_argument(
          "free.k1.hertz_prior: needs youngsModulus/poissonsRatio on the bodies, their "
          "densities and a velocity (eq. 1)");
    p.residuals.push_back(std::make_shared<HertzPrior>(kh, p.material.k1_hertz_prior));
  }
  return p;
}

namespace {

// Overlap: the largest δ/R* over the collision data.
void overlap_warning(const Problem& p, const model::LawParams& law, std::vector<std::string>& w) {
  const double r = p.material.r_eff;
  if (!(r > 0.0)) return;
  double worst = 0.0, at = NAN;
  for (const auto& res : p.residuals) {
    const double d = res->peak_overlap(law) / r;
    if (d > worst) worst = d, at = res->datum().abscissa;
  }
  if (!(worst > kMaxPlausibleOverlap)) return;
  const double kh = hertz_k1(p);
  w.push_back("implausible overlap: the fitted law reaches max overlap/R* = " + num(worst) + " at v = " + num(at) +
              " m/s (DEM contact laws assume a few per cent at most); k1 = " + num(law.k1) + " N/m is too soft: " +
              (std::isfinite(kh) ? "bound it by the material, free.k1 = {\"hertz_factor\": 10} (Hertz k1 = " + num(kh) +
                                       " N/m, eq. 1), or add contact_time targets"
                                 : "give youngsModulus/poissonsRatio and free.k1 = {\"hertz_factor\": 10}, or add "
                                   "contact_time targets"));
}

}  // namespace

std::vector<std::string> sanity_warnings(const Problem& p, const model::LawParams& law, double dem_time_step) {
  std::vector<std::string> w;
  overlap_warning(p, law, w);
  if (dem_time_step < kMinDemTimeStep)
    w.push_back("tiny time step: the DEM time step t_c/50 = " + num(dem_time_step) + " s (below " +
                num(kMinDemTimeStep) + " s) makes the fitted kp = " + num(law.kp) +
                " N/m unusable in a DEM run; lower the upper bound of free.kp (or free.k1) or bound k1 with "
                "{\"hertz_factor\": 10}");
  const double kh = hertz_k1(p);
  // Inclusive: k1 exactly on a hertz_factor 10 bound is as far as the data can pull it (the
  // 1e-9 absorbs the rounding of k_H/10).
  if (std::isfinite(kh) && std::fabs(std::log(law.k1 / kh)) >= std::log(kHertzFar) * (1.0 - 1e-9))
    w.push_back(
        "far from Hertz: k1 = " + num(law.k1) + " N/m is " + num(law.k1 / kh) + " times the Hertz-equivalent " +
        num(kh) + " N/m of the given material (eq. 1 at v = " +
        num(std::isfinite(p.material.hertz_velocity) ? p.material.hertz_velocity : largest(p, Abscissa::velocity)) +
        " m/s); " +
        (std::isnan(p.material.k1_hertz_factor)
             ? std::string("check youngsModulus/poissonsRatio, or bound k1 with free.k1 = {\"hertz_factor\": 10}")
             : std::string("the data pull k1 that far from the material (free.k1.hertz_factor = ") +
                   num(p.material.k1_hertz_factor) +
                   "): check youngsModulus/poissonsRatio and the radius; the on-bound warning says what the "
                   "data ask for"));
  return w;
}

}  // namespace luding::fit
