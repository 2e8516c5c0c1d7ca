#include "parameters.hpp"

#include <sstream>

#include "error.hpp"

namespace luding::io {

bool Bound::contains(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Bound::describe() const {
  std::ostringstream s;
  s.precision(12);
  const bool has_lo = lo > -1e307, has_hi = hi < 1e307;
  if (has_lo && has_hi) {
    s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  } else if (has_lo) {
    s << "must be " << (lo_open ? "> " : ">= ") << lo;
  } else if (has_hi) {
    s << "must be " << (hi_open ? "< " : "<= ") << hi;
  } else {
    s << "must be finite";
  }
  return s.str();
}

double check_bound(const std::string& path, const Bound& b, double x) {
  if (b.contains(x)) return x;
  // Name the side that is violated (the far side of a range is a sanity limit, see the table).
  const bool low = b.lo_open ? !(x > b.lo) : !(x >= b.lo);
  const bool two_sided = b.lo > -1e307 && b.hi < 1e307 && b.lo_open && !b.hi_open && b.hi <= 1.0;
  Bound side = b;
  if (!two_sided) {
    if (low) side.hi = 1e308, side.hi_open = false;
    else side.lo = -1e308, side.lo_open = false;
  }
  std::ostringstream s;
  s.precision(15);
  s << side.describe() << ", got " << x;
  throw InputError(path, s.str());
}

namespace {
constexpr double kInf = 1e308;
Bound above(double lo, bool open = true) { return {lo, kInf, open, false}; }
}  // namespace

// Upper limits far beyond any physical contact keep every derived quantity (δ*, forces, energies)
// finite in double precision; they were found by fuzzing (tests/fuzz/regressions/case).
// Restrictions: the manual page (kp/k1 > 1, φf > 0, kc ≥ 0, f0 ≤ 0, Y ≥ 5e6 Pa in SI, viscous
// parameters > 0) and LIGGGHTS' 0.05 < e ≤ 1 (docs/model.md §2).
const std::vector<ParamSpec>& contact_parameters() {
  static const std::vector<ParamSpec> table = {
      {"elasticStiffness", "k1", "N/m", {0, 1e15, true, false}, "loading stiffness k1"},
      {"coefficientMaxElasticStiffness", "kp", "-", {1, 1e12, true, false},
       "kp/k1: largest un/reloading stiffness over k1 (symbol kp: absolute, N/m, > k1)"},
      {"coefficientAdhesionStiffness", "kc", "-", {0, 1e12, false, false},
       "kc/k1: adhesion stiffness over k1 (symbol kc: absolute, N/m); default 0"},
      {"coefficientPlasticityDepth", "phi_f", "-", {0, 10, true, false}, "plasticity depth φf"},
      {"pullOffForce", "f0", "N", {-1e12, 0, false, false}, "constant attractive force f0 (<= 0); default 0"},
      {"coefficientRestitution", "", "-", {0.05, 1.0, true, false},
       "sets the normal damping γ_n by eq. (10); default 1 (no damping)"},
      {"gamma_n", "", "N s/m", {0, 1e15, false, false}, "normal damping γ_n given directly (instead of e)"},
      {"coefficientFriction", "", "-", above(0, false), "Coulomb friction μ (oblique impacts); default 0"},
      {"coefficientRollingFriction", "", "-", above(0, false), "rolling friction μ_r; default 0"},
      {"characteristicVelocity", "", "m/s", {0, 1e6, true, false},
       "V: gives k1 from Y*, R*, m* by eq. (1) when elasticStiffness is absent"},
      {"FluidViscosity", "", "Pa s", {0, 1e6, true, false}, "μf of eq. (11), viscous on"},
      {"CriticalStokes", "", "-", {0, 1e12, true, false}, "St_c of eq. (11), viscous on"},
      {"MaximumRestitution", "", "-", {0.0, 1.0, true, false}, "e_max of eq. (11), viscous on"},
      {"contact_distance_factor", "", "-", {1, 10, false, false},
       "cdf: non-contact range δc = (cdf − 1)(R_i + R_j); default 1.01, 1 switches it off"},
  };
  return table;
}

const ParamSpec& parameter(const std::string& key) {
  for (const auto& p : contact_parameters())
    if (key == p.name || key == p.symbol) return p;
  throw std::out_of_range("no contact parameter " + key);
}

}  // namespace luding::io
