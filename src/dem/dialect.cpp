#include "dialect.hpp"

#include "routines.hpp"

namespace luding::dem {

const std::vector<std::string>& code_names() {
  static const std::vector<std::string> names{"mercurydpm", "liggghts-luding", "liggghts-hysteresis",
                                              "liggghts-hysteresis-3.0.4", "aspherix", "yade", "woo"};
  return names;
}

const char* code_name(Code c) { return code_names()[static_cast<std::size_t>(c)].c_str(); }

bool velocity_verlet(Code c) { return c != Code::yade && c != Code::woo; }

double delta_star(const Params& p) { return p.kp / (p.kp - p.k1) * p.phi_f * p.a12; }

Force contact_force(const Params& p, const State& s, double delta, double delta_dot) {
  switch (p.code) {
    case Code::mercurydpm: return detail::mercury(p, s, delta, delta_dot);
    case Code::liggghts_luding: return detail::liggghts_luding(p, s, delta, delta_dot);
    case Code::liggghts_hysteresis: return detail::liggghts_hysteresis(p, s, delta, delta_dot);
    case Code::liggghts_hysteresis_304: return detail::liggghts_304(p, s, delta, delta_dot);
    case Code::aspherix: return detail::aspherix(p, s, delta, delta_dot);
    case Code::yade: return detail::yade(p, s, delta, delta_dot);
    case Code::woo: return detail::woo(p, s, delta, delta_dot);
  }
  return {};
}

namespace detail {

model::Branch line_branch(double delta, double delta_max, double ds, bool peak) {
  if (delta_max >= ds && delta > ds) return model::Branch::plastic_limit;
  return peak ? model::Branch::loading : model::Branch::unloading;
}

model::Branch adhesive_branch(const Params& p) {
  return p.kc > 0.0 ? model::Branch::adhesive : model::Branch::free;
}

}  // namespace detail
}  // namespace luding::dem
