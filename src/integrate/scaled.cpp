#include "scaled.hpp"

#include <cmath>

#include "model/damping.hpp"
#include "model/law.hpp"
#include "model/switching.hpp"

namespace luding::integrate::detail {

double LocalDamping::g(double v) const { return model::damping_at(*p, pair, std::fabs(v) * sc.v0) / sc.gamma_unit(); }

double BranchForce::damping_slope(double v) const {
  if (!local) return g;
  // Central difference of g(v) v; g is smooth in |v| (eq. 11) except at v = 0 where the
  // one-sided slopes agree (g → 2, its v-derivatives vanish: St_c/St → ∞).
  const double h = 1e-6 * (std::fabs(v) + 1e-3);
  return (damping(v + h) - damping(v - h)) / (2.0 * h);
}

double BranchForce::conservative(double x) const {
  if (contact) return f0;
  return k * x + c;  // eq. (8) on non_contact, 0 when separated
}

double BranchForce::force_rate(double x, double v) const {
  const double a = -force(x, v);  // x'' = −F in scaled units
  return k * v + damping_slope(v) * a;
}

BranchForce make_branch_force(const model::LawParams& p, const Scaling& sc, const model::History& h, model::Branch b,
                              double gamma_si, const LocalDamping* local) {
  BranchForce bf;
  bf.branch = b;
  const model::LinearForce lf = model::branch_force(p, h, b, gamma_si);
  bf.k = lf.k / sc.k1;
  bf.c = lf.c / sc.force_unit();
  bf.g = lf.gamma / sc.gamma_unit();
  // The switching table says where damping acts; with a local Stokes number its size varies.
  if (local && model::branch_force(p, h, b, 1.0).gamma != 0.0) bf.local = local;
  bf.contact = model::in_contact(b);
  bf.f0 = bf.contact ? p.f0 / sc.force_unit() : 0.0;
  bf.kc = p.kc / sc.k1;
  bf.hk = bf.contact ? bf.k : 0.0;  // f_hys = F − γ δ' − f0 in contact, 0 outside
  bf.hc = bf.contact ? bf.c - bf.f0 : 0.0;
  if (b == model::Branch::free && model::clipping(p)) {
    // limitForce dent: F_n is clipped to 0 but the law's f_hys is still the k2 line (≥ 0).
    const model::Line l = model::unloading_line(p, h.delta_max);
    bf.hk = l.k2 / sc.k1;
    bf.hc = -l.k2 * l.delta0 / sc.force_unit();
    bf.hclip = true;
  }
  return bf;
}

}  // namespace luding::integrate::detail
