#include "dialect.hpp"

#include "routines.hpp"

namespace luding::dem {

const std::vector<std::string>& code_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const CodeTraits& t : kCodes) n.push_back(t.name);
    return n;
  }();
  return names;
}

const CodeTraits* code_by_name(const std::string& name) {
  for (const CodeTraits& t : kCodes)
    if (name == t.name) return &t;
  return nullptr;
}

namespace {
template <Code C>
struct Call {
  static Force run(const Params& p, const State& s, double delta, double delta_dot) {
    return routine<C>(p, s, delta, delta_dot);
  }
};
}  // namespace

Force contact_force(const Params& p, const State& s, double delta, double delta_dot) {
  return dispatch<Call>(p.code, p, s, delta, delta_dot);
}

double plastic_overlap(const Params& p, const State& s) {
  if (!s.active) return 0.0;
  const double ds = delta_star(p), h = s.delta_max;
  const double ramp = h >= ds ? p.kp : p.k1 + (p.kp - p.k1) * h / ds;
  switch (p.code) {
    case Code::yade: return s.delta_null;  // LudingPM.cpp: f = k2 (δ − DeltNull)
    case Code::mercurydpm: {  // uncapped ramp (a reset may put δmax above δ*), δ0 = (k2 − k1)/k2 δmax
      const double k2 = p.k1 + (p.kp - p.k1) * h / ds;
      return (k2 - p.k1) / k2 * h;
    }
    case Code::liggghts_luding:
    case Code::liggghts_hysteresis:
    case Code::aspherix:  // kp (δ − δ*) + k1 δ* above δ*, else k2 (δ − h) + k1 h
      return h >= ds ? ds - p.k1 * ds / p.kp : h - p.k1 * h / ramp;
    default:  // 3.0.4 and Woo: (1 − k1/k2) δmax
      return (1.0 - p.k1 / ramp) * h;
  }
}

double line_stiffness(const Params& p, const State& s) {
  if (!s.active) return p.k1;
  if (p.code == Code::yade) return s.k2 > 0.0 ? s.k2 : p.k1;  // LudingPM.cpp: f = k2 (δ − DeltNull)
  const double ds = delta_star(p), h = s.delta_max;
  const double ramp = p.k1 + (p.kp - p.k1) * h / ds;
  if (p.code == Code::mercurydpm) return ramp;  // uncapped, as in plastic_overlap
  return h >= ds ? p.kp : ramp;
}

}  // namespace luding::dem
