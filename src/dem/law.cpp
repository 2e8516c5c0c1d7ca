#include "law.hpp"

namespace luding::dem {

namespace {
// The fields every DEM input takes unchanged.
template <class In>
void copy_common(In& in, const model::LawParams& p) {
  in.k1 = p.k1;
  in.kp = p.kp;
  in.kc = p.kc;
  in.phi_f = p.phi_f;
  in.gamma_n = p.gamma_n;
}
}  // namespace

Params with_law(Params code, const model::LawParams& p) {
  copy_common(code, p);
  code.f0 = has_f0(code.code) ? p.f0 : 0.0;
  code.delta_c = has_delta_c(code.code) ? p.delta_c : 0.0;
  return code;
}

ExportInput with_law(ExportInput in, const model::LawParams& p) {
  copy_common(in, p);
  in.f0 = p.f0;
  return in;
}

}  // namespace luding::dem
