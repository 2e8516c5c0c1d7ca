#pragma once
// The tangential parameters a fit may free (fit core: model/ only): μ, k_t/k1 and γ_t/γ_n, rows
// mu, kt_k1, gt_gn of the parameter table, held by LawParams::tangential (model/params.hpp).
#include "fit/parameters.hpp"
#include "model/collision.hpp"

namespace luding::fit {

// The LawParams::tangential field of a tangential row; nullptr for any other row.
inline double* tangential_field(model::LawParams& law, Param p) {
  if (p == Param::mu) return &law.tangential.mu;
  if (p == Param::kt_k1) return &law.tangential.kt_ratio;
  if (p == Param::gt_gn) return &law.tangential.gt_ratio;
  return nullptr;
}
inline bool is_tangential(Param p) { return p == Param::mu || p == Param::kt_k1 || p == Param::gt_gn; }

// The scene's absolute tangential law from the ratios at this k1 and γ_n (eq. 12):
// μ, k_t = (k_t/k1) k1, γ_t = (γ_t/γ_n) γ_n. The inertia (m_t, levers) stays the scene's.
inline model::Tangential tangential_of(const model::LawParams& p, const model::Tangential& inertia) {
  model::Tangential t = inertia;
  t.mu = p.tangential.mu;
  t.k_t = p.tangential.kt_ratio * p.k1;
  t.gamma_t = p.tangential.gt_ratio * p.gamma_n;
  return t;
}

}  // namespace luding::fit
