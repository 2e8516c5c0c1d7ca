#pragma once
// The rigid_body engine's run (internal to integrate/): the state between the steps of one
// collision. rigid_body.cpp steps and locates events; rigid_body_events.cpp commits them and
// closes the result (docs/oblique.md §2).
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <cmath>
#include <vector>

#include "gsl_handles.hpp"
#include "model/scaling.hpp"
#include "model/trap.hpp"
#include "rigid_body.hpp"

namespace luding::integrate::detail::rigid {

inline constexpr double kCapFraction = 0.25;  // a step spans at most this part of the fastest half period
inline constexpr long kMaxEvents = 1000000;   // a chattering pair beyond this is refused, not run forever
inline constexpr double kMaxPeriods = 1e4;    // the time limit in periods of the k1 oscillator (run())
inline constexpr double kPhi0 = -M_PI / 2;    // n0 = (0, −1): body i above body j (or the wall)

struct Guard {
  bool normal = true;
  model::Guard g;                     // normal guard
  TSwitch tk = TSwitch::stick_plus;   // tangential guard
  int direction = 1;
};

class Run {
 public:
  Run(const model::LawParams& p, const model::Scene& s, const GslOptions& o);
  ~Run() { gsl_odeiv2_step_free(locate_); }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  model::CollisionResult run();

 private:
  void step(double t_limit, std::vector<double>& ga);  // sets entered_ when it applied a normal event
  static int gsl_rhs(double, const double y[], double f[], void* self) {
    auto* r = static_cast<Run*>(self);
    ++r->rhs_count_;
    rhs(r->m_, y, f);
    return GSL_SUCCESS;
  }
  // The implicit steppers (msbdf, rk*imp, bsimp) need ∂f/∂y: central differences on the branch's
  // right-hand side (f is smooth within a branch and mode; autonomous, so ∂f/∂t = 0).
  static int gsl_jacobian(double, const double y[], double* dfdy, double dfdt[], void* self);
  void configure(bool decide);
  void arm();
  double value(const Guard& g, const double* y) const;
  double delta_si(const double* y) const { return y[DEL] * sc_.D; }
  double force_si(const double* y) const { return normal_force(m_, y) * sc_.force_unit(); }
  bool crossed(const Guard& g, double a, double b) const {
    return g.direction > 0 ? (a < 0.0 && b >= 0.0) : (a > 0.0 && b <= 0.0);
  }
  double locate(const Guard& g, double ga, const double* ya, double h, double* out);
  void apply(const Guard& g);
  void mode_event() {
    if (mode_changed_) event(m_.mode == Mode::slip ? model::EventKind::slip : model::EventKind::stick);
  }
  void apply_simultaneous(const std::vector<Guard>& before, const std::vector<double>& ga, Guard first);
  void event(model::EventKind k);
  void sample();
  void finish();
  model::RelativeMotion motion(const double* y) const;
  double kinetic(const double* y) const;
  // Capture (docs/oblique.md "Capture"): the energy bound of model::trap_with_energy, where the
  // engine's tangential law is proven not to add energy (proof_holds_).
  double spring_energy(const double* y) const;
  bool try_capture(bool at_entry);
  void finish_stuck(const model::Trap& tr);

  const model::LawParams& p_;
  const model::Scene& s_;
  GslOptions o_;
  model::Scaling sc_;
  Model m_;
  gsl_odeiv2_system sys_;
  gsl_odeiv2_driver* drv_ = nullptr;
  gsl_odeiv2_step* locate_ = nullptr;  // rk8pd, one step from a saved state
  model::History hist_;
  model::Branch branch_ = model::Branch::separated;
  double gamma_si_ = 0.0, t_ = 0.0, h_ = 1e-2, cap_ = 1.0, contact_from_ = NAN;
  double y_[kDim] = {};
  std::vector<Guard> armed_;
  long rhs_count_ = 0, steps_ = 0;
  bool touched_ = false, done_ = false, mode_changed_ = false;
  bool entered_ = false;       // the last step applied a normal event (a line entry)
  bool proof_holds_ = false;  // E never grows under this tangential law (rigid_body_events.cpp)
  model::CollisionResult r_;
};

bool same(const Guard& a, const Guard& b);

}  // namespace luding::integrate::detail::rigid
