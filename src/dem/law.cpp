#include "law.hpp"

namespace luding::dem {

namespace {
// The law's values (model::LawParams) over `in`'s, keeping what the code decides: its a12 and its
// switches (conv: limitForce, reset), which come from the `dem` section, not the continuum's.
template <class In>
In over(In in, const model::LawParams& p) {
  const double a12 = in.a12;
  const model::Conventions conv = in.conv;
  static_cast<model::LawParams&>(in) = p;
  in.a12 = a12;
  in.conv = conv;
  return in;
}
}  // namespace

Params with_law(Params code, const model::LawParams& p) {
  code = over(code, p);
  code.f0 = has_f0(code.code) ? p.f0 : 0.0;
  code.delta_c = has_delta_c(code.code) ? p.delta_c : 0.0;
  return code;
}

ExportInput with_law(ExportInput in, const model::LawParams& p) { return over(in, p); }

}  // namespace luding::dem
