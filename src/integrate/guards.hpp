#pragma once
// The switching functions armed on the current branch — the model's (model/switching.hpp, the
// same the exact solver uses) and those of the tangential mode — and the earliest one that
// crosses in an accepted step.
#include <cmath>
#include <cstddef>
#include <optional>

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
  // Level guards (g = δ − level, model/switching.hpp) keep their level, constant on a branch
  // (committed history): g is then δ − level without the switching table's look-up per call.
  double level = NAN;
  int direction() const { return tangential ? tang.direction : normal.direction; }
};

// The armed guards of one branch, without heap allocation (re-armed at every event): at most
// one per switching function of the table, a silent turning point and the tangential guards.
inline constexpr int kMaxTangentialGuards = 2;
inline constexpr int kMaxArmed = model::kSwitchCount + 1 + kMaxTangentialGuards;
class ArmedList {
 public:
  void push_back(const Armed& a) { list_[count_++] = a; }
  std::size_t size() const { return static_cast<std::size_t>(count_); }
  Armed& operator[](std::size_t i) { return list_[i]; }
  const Armed& operator[](std::size_t i) const { return list_[i]; }
  const Armed* begin() const { return list_; }
  const Armed* end() const { return list_ + count_; }

 private:
  Armed list_[kMaxArmed];
  int count_ = 0;
};

struct GuardEnv {
  const model::LawParams* p = nullptr;
  const Scaling* sc = nullptr;
  const model::History* h = nullptr;
  const OdeContext* ctx = nullptr;
  double value(const Armed& a, const double* y) const;
  double value_xv(const model::Guard& g, double x, double v) const;  // normal guards: g(δ, δ')
  double value_xv(const Armed& a, double x, double v) const {
    if (a.level == a.level) return x * sc->D - a.level;
    if (a.normal.kind == model::Switch::turning) return v * sc->v0;  // g = δ'
    return value_xv(a.normal, x, v);
  }
};

ArmedList armed_guards(const GuardEnv& env, model::Branch b, const double* y);

struct Hit {
  int index = -1;             // into the armed list
  double s = 1.0;             // estimated crossing, fraction of the step
  double lo = 0.0, hi = 1.0;  // bracket (fractions of the step)
};

// Earliest crossing in the step from ya to yb. Normal guards are checked on the monotone pieces
// of δ (split at a turning point inside the step, located on the interpolant q), so a level
// crossed twice around a turning point is never missed; tangential guards at the step ends.
std::optional<Hit> first_crossing(const GuardEnv& env, const ArmedList& armed, const double* ya, const double* yb,
                                  const Quintic& q);

}  // namespace luding::integrate::detail
