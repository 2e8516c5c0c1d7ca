#pragma once
// The GSL odeiv2 event loop (docs/integrator.md): integrate on one branch with its RHS fixed,
// test the armed switching functions after every accepted step, locate the earliest crossing by
// re-integration from the saved state, commit the history there, reset the stepper, continue.
#include <array>
#include <optional>
#include <vector>

#include "collide.hpp"
#include "gsl_handles.hpp"
#include "guards.hpp"
#include "outcome.hpp"
#include "state.hpp"

namespace luding::integrate::detail {

// A step spans at most this fraction of the branch's half period π/ω, so δ' vanishes at most
// once inside a step (zeros of δ' are π/ω_d ≥ π/ω apart) and no branch can hide inside it.
inline constexpr double kCapFraction = 0.25;

class EventLoop {
 public:
  EventLoop(const model::LawParams& p, const model::Scene& s, const GslOptions& o);
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;
  model::CollisionResult run();
  double energy_left() const { return rec_.energy_left(); }

 private:
  using State = std::array<double, kMaxDim>;
  // A state on the trajectory and its time (scaled).
  struct Point {
    double t = 0.0;
    State y{};
  };
  // The crossing of armed guard `index`, located on the integrated trajectory.
  struct Located {
    int index = -1;
    Point at;
  };
  void start();
  void configure(bool decide_tangential);
  bool entry_decides();     // capture decided at a branch entry
  bool passes_through();    // a level guard on its level at the entry fires at once
  void observe_to_turn();   // damped capture heading up: the peak still to come
  void check_chattering();  // refuses a re-contact sequence beyond the switch limit
  bool step();              // one accepted step; true when the branch ended
  Located locate_earliest(Hit hit, double ta, const State& ya, const Quintic& q);
  Point locate(const Hit& hit, double ta, const State& ya, double h);
  State integrate_to(double ta, const State& ya, double t);
  std::optional<Point> taylor_root(const Armed& a, double lo, double hi, double tol, const Point& near);
  void apply(const Armed& a, double t, State y);
  void apply_normal(const model::Guard& g, double t, State y);
  void apply_tangential(const TGuard& g, double t, State y);
  bool leaves_cone(const TGuard& g);
  void freeze_damping();
  // u and ξ across an accepted step, for the dense output of an oblique trajectory (cubic
  // Hermite from the ends; smooth inside a step, as modes switch at events only).
  struct TangentialStep {
    Cubic u, xi;
  };
  std::optional<TangentialStep> tangential_step(double h, const State& ya, const double* fa, const State& yb,
                                                const double* fb) const;
  void observe_step(double ta, const State& ya, const Quintic& q, double s_end, const State& yb,
                    const std::optional<TangentialStep>& tangential);
  void sample_now(double t);  // the trajectory sample of y_ at scaled t
  model::TangentialSample tangential_sample(double x, double v, double u, double xi) const;
  bool try_trap(double t);
  bool try_settle(double t);
  bool try_converged(double t);
  void settle_at(double t, double rest);
  void finish_exit(double t);
  void finish_stuck(double t, Capture c);
  void check(int status, const char* what);
  double gamma_si(double v) const { return ctx_.bf.g_at(v) * sc_.gamma_unit(); }
  double force_si(const State& y) const { return ctx_.bf.force(y[X], y[V]) * sc_.force_unit(); }
  void record_event(double t, model::EventKind k);
  void record_mode_change(TMode before, bool always = false);
  Work work() const;
  double plastic_at(const State& y) const;  // W_p at y in closed form (docs/integrator.md §6)
  double viscous_at(const State& y) const;  // W_v (closed form on the limitForce dent)
  void project_energy(bool turning, State& y) const;
  GuardEnv env() const { return {&p_, &sc_, &hist_, &ctx_}; }

  const model::LawParams& p_;
  const model::Scene& s_;
  GslOptions o_;
  Scaling sc_;
  LocalDamping local_;
  OdeContext ctx_;
  gsl_odeiv2_system sys_;
  gsl_odeiv2_driver* main_ = nullptr;  // thread's pooled drivers (gsl_handles.hpp)
  gsl_odeiv2_driver* refine_ = nullptr;
  bool one_step_ = false;  // explicit Runge–Kutta: re-integrate to an event in one step
  Recorder rec_;
  double t_ = 0.0, h_ = 1e-2, cap_ = 1.0, t_limit_ = 0.0;
  State y_{};
  double f_start_[kMaxDim] = {};  // ẏ at y_ when f_valid_ (the end of the last plain step)
  bool f_valid_ = false;
  model::Branch branch_ = model::Branch::separated;
  model::History hist_;
  double gamma_const_ = 0.0;  // γ where it is constant (viscous off, or frozen at first touch)
  bool touched_ = false;
  long steps_ = 0, events_ = 0;
  long recontacts_ = 0, events_at_contact_ = 0;  // chattering in the f0 well (check_chattering)
  double contact_energy_ = NAN;                  // ½ v² at the last re-contact (scaled)
  ArmedList armed_;
  // At the branch entry: x, v (with x: the energy an undamped branch conserves), W_p (not a
  // state component: plastic_at) and W_v.
  double x_entry_ = 0.0, v_entry_ = 0.0, wp_entry_ = 0.0, wv_entry_ = 0.0;
  // The step size GSL proposed last on each branch: a branch visited again (the ~10⁵ re-contacts
  // of a chattering capture) starts there instead of growing ×5 per step from the step of the
  // branch before (e.g. from the kp line, 1e3 times stiffer than the non-contact range).
  std::array<double, model::kBranchCount> h_branch_{};
};

}  // namespace luding::integrate::detail
