#pragma once
// The switching functions armed on the current branch — the model's (model/switching.hpp, the
// same the exact solver uses) and those of the tangential mode — and the earliest one that
// crosses in an accepted step.
#include <optional>
#include <vector>

#include "hermite.hpp"
#include "model/switching.hpp"
#include "ode_system.hpp"

namespace luding::integrate::detail {

struct Armed {
  bool tangential = false;
  model::Guard normal;
  TGuard tang{TSwitch::stick_plus, +1};
  // A turning point that ends no branch (δ' ↑ 0 on the kp line, or below the line with reset
  // `none`): no event, but the capture checks run there.
  bool silent = false;
  bool kind_disabled = false;  // left out of a re-check (the crossing just located)
  int direction() const { return tangential ? tang.direction : normal.direction; }
};

struct GuardEnv {
  const model::LawParams* p = nullptr;
  const Scaling* sc = nullptr;
  const model::History* h = nullptr;
  const OdeContext* ctx = nullptr;
  double value(const Armed& a, const double* y) const;
  double value_xv(const model::Guard& g, double x, double v) const;  // normal guards: g(δ, δ')
};

std::vector<Armed> armed_guards(const GuardEnv& env, model::Branch b, const double* y);

struct Hit {
  int index = -1;       // into the armed list
  double s = 1.0;       // estimated crossing, fraction of the step
  double lo = 0.0, hi = 1.0;  // bracket (fractions of the step)
};

// Earliest crossing in the step from ya to yb. Normal guards are checked on the monotone pieces
// of δ (split at a turning point inside the step, located on the interpolant q), so a level
// crossed twice around a turning point is never missed; tangential guards at the step ends.
std::optional<Hit> first_crossing(const GuardEnv& env, const std::vector<Armed>& armed,
                                  const double* ya, const double* yb, const Quintic& q);

}  // namespace luding::integrate::detail
