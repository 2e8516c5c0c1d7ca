#pragma once
// Free parameters of a fit (docs/fit.md "Coordinates"): which law parameter, its bounds, and the
// map onto the optimizer's unit cube u ∈ [0, 1]. Decades-wide bounds are fitted in log space,
// a bound at 0 (kc) in log(x + s), anything else linearly.
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include <vector>

#include "model/parameter_table.hpp"
#include "model/params.hpp"

namespace luding::fit {

// A parameter a fit may free: a row of the parameter table (model/parameter_table.hpp) marked
// Free::yes. The named constants are for code that treats one parameter specially; everything
// generic iterates fittable().
class Param {
 public:
  constexpr explicit Param(std::size_t row) : row_(row) {}
  constexpr std::size_t row() const { return row_; }
  constexpr explicit operator std::size_t() const { return row_; }  // as the former enum's value
  const model::ParameterRow& spec() const { return model::kParameters[row_]; }
  friend constexpr bool operator==(Param, Param) = default;
  static const Param k1, kp, kc, phi_f, f0, e, gamma_n, mu, kt_k1, gt_gn;

 private:
  std::size_t row_;
};
inline constexpr Param Param::k1{model::row_index("k1")};
inline constexpr Param Param::kp{model::row_index("kp")};
inline constexpr Param Param::kc{model::row_index("kc")};
inline constexpr Param Param::phi_f{model::row_index("phi_f")};
inline constexpr Param Param::f0{model::row_index("f0")};
inline constexpr Param Param::e{model::row_index("e")};
inline constexpr Param Param::gamma_n{model::row_index("gamma_n")};
inline constexpr Param Param::mu{model::row_index("mu")};
inline constexpr Param Param::kt_k1{model::row_index("kt_k1")};
inline constexpr Param Param::gt_gn{model::row_index("gt_gn")};

// The parameters marked Free::yes, in table order (the order of `free` in results).
const std::vector<Param>& fittable();
const char* param_symbol(Param p);  // the table's symbol: "k1", "kp", "kc", "phi_f", "f0"
// A fittable parameter by its symbol or its manual name (the name of the phi_f row → phi_f).
std::optional<Param> param_from_symbol(std::string_view s);
double get(const model::LawParams& law, Param p);
void set(model::LawParams& law, Param p, double value);

enum class Scale { linear, log, shifted_log };

// How a free parameter's bounds came about (fit/material.cpp): given by the user, derived from
// the bodies and the data, or hertz_factor around k_H (eq. 1). The on-bound advice depends on it
// (fit/advice.cpp); the name appears in its text.
enum class BoundOrigin { given, derived, hertz_factor };
constexpr const char* bound_origin_name(BoundOrigin o) {
  return o == BoundOrigin::given ? "given" : o == BoundOrigin::derived ? "derived" : "hertz_factor";
}
const char* scale_name(Scale s);

struct FreeParameter {
  Param param = Param::k1;
  double lo = NAN, hi = NAN;
  double start = NAN;          // NaN: the base value if inside the bounds, else the centre
  std::optional<Scale> scale;  // empty: default_scale()
  double shift = NAN;          // shifted_log's s (NaN: Coordinate::shift_fraction · hi)
  BoundOrigin origin = BoundOrigin::given;
};

// log when 0 < lo and hi/lo ≥ 10, shifted_log when lo = 0 and hi > 0, linear otherwise.
Scale default_scale(double lo, double hi);
// The table's FitScale of p: linear, or default_scale(lo, hi).
Scale default_scale(Param p, double lo, double hi);

// Throws std::invalid_argument ("free.kc: ...") when the bounds leave the parameter's fit domain
// (the table's fit_domain: k1, kp, φf > 0; kc ≥ 0; f0 ≤ 0) or lo ≥ hi.
void validate_bounds(const FreeParameter& f);

// u = (g(x) − g(lo)) / (g(hi) − g(lo)) with g = identity, log, or log(x + s), s = shift_fraction·hi.
class Coordinate {
 public:
  static constexpr double shift_fraction = 1e-3;

  explicit Coordinate(const FreeParameter& f);  // validates (see validate_bounds)
  double to_unit(double x) const;               // clamps to [0, 1]
  double to_physical(double u) const;           // clamps u to [0, 1]; exact at both bounds
  double dx_du(double u) const;                 // for the chain rule of the covariance
  Param param() const { return param_; }
  Scale scale() const { return scale_; }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  double g(double x) const;
  double g_inverse(double y) const;
  Param param_;
  Scale scale_;
  double lo_, hi_, shift_ = 0.0, g_lo_, g_hi_;
};

// kp > k1 is the one constraint between parameters (model.md §2). Returns the violation
// ln(k1 (1 + 1e-6) / kp) > 0 and moves kp onto the feasible side, or returns 0. (1e-6, not less:
// a line that close to k1 is still well conditioned for every engine.)
double repair_kp(model::LawParams& law);

}  // namespace luding::fit
