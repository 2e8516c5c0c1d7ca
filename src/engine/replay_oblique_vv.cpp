// Oblique replays of the velocity-Verlet codes (replay_oblique.hpp): the code's step
// (dem/oblique_runner.hpp) from the free approach to the exit, and the outcome in the
// first-contact and the separation frame (model::frame_outcome).
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/law.hpp"
#include "dem/oblique_runner.hpp"
#include "model/time_step.hpp"
#include "phase_runs.hpp"
#include "replay.hpp"
#include "replay_oblique.hpp"

namespace luding::engine {

namespace {
using dem::Code;
using model::Vec2;

template <Code C>
model::RelativeMotion motion(const dem::ObliqueRunner<C>& r) {
  const dem::Body2 &i = r.i(), &j = r.j();
  return {i.v - j.v, i.r * i.w + (r.wall() ? 0.0 : j.r * j.w)};
}

template <Code C>
double kinetic(const dem::ObliqueRunner<C>& r) {
  auto k = [](const dem::Body2& b) {
    return 0.5 * b.m * model::dot(b.v, b.v) + 0.5 * 0.4 * b.m * b.r * b.r * b.w * b.w;
  };
  return k(r.i()) + (r.wall() ? 0.0 : k(r.j()));
}

// The work tally of the head-on replay (replay_loop.hpp Tally): trapezoids of f_hys and F_n
// over the routine calls in δ.
struct Work {
  double d = 0.0, f = 0.0, fh = 0.0, hys = 0.0, total = 0.0;
  void add(double d1, double f1, double fh1) {
    if (std::isfinite(d)) hys += 0.5 * (d1 - d) * (fh1 + fh), total += 0.5 * (d1 - d) * (f1 + f);
    d = d1, f = f1, fh = fh1;
  }
};

// What the loop leaves for the outcome.
struct Trace {
  long steps = 0, touched = -1, in_contact = 0;
  Work w;
  bool stuck = false;
  Vec2 n_sep{1.0, 0.0};  // the normal of the last call in contact
};

// Steps from the free approach to the exit (apart, δ ≤ level, and separating), or to stuck:
// still together max_periods t_c after the first contact (an oblique pair may roll on; rotation
// couples the directions, so no capture test from the motion as head-on).
template <Code C>
Trace drive(dem::ObliqueRunner<C>& r, const dem::ReplaySetup& s, model::CollisionResult& out) {
  const double level = C == Code::aspherix && s.law.f0 != 0.0 ? -s.law.delta_c : 0.0;
  const long limit = static_cast<long>(std::ceil(s.max_periods * dem::contact_period(s, s.law.k1) / s.dt));
  Trace t;
  t.w.d = r.overlap(), t.w.f = r.force(), t.w.fh = r.f_hys();
  t.n_sep = r.normal();
  while (true) {
    r.step();
    ++t.steps;
    const double d = r.overlap();
    t.w.add(d, r.force(), r.f_hys());
    if (r.active()) {
      ++t.in_contact, t.n_sep = r.normal();
      out.max_overlap = std::fmax(out.max_overlap, d);
      out.max_force = std::fmax(out.max_force, r.force());
      if (t.touched < 0) {
        t.touched = t.steps;
        out.events.push_back({double(t.steps) * s.dt, model::EventKind::contact_start, model::Branch::loading, d,
                              r.force()});
      }
    }
    if (t.touched < 0) continue;
    if (d <= level && r.rate() < 0.0) return t;
    if (t.steps - t.touched > limit) return t.stuck = true, t;
  }
}

template <Code C>
model::CollisionResult run(const dem::ObliqueSetup& o) {
  const dem::ReplaySetup& s = o.s;
  dem::ObliqueRunner<C> r(o);
  const model::RelativeMotion in = motion(r);
  const double impact = kinetic(r);
  model::CollisionResult out;
  const Trace t = drive(r, s, out);
  const model::RelativeMotion end = motion(r);
  const Vec2 n0{1.0, 0.0};
  out.stuck = t.stuck;
  out.contact_time = t.stuck ? NAN : double(t.in_contact) * s.dt;
  out.residual_overlap = dem::plastic_overlap(s.law, r.peak());
  out.spin_out_i = r.i().w;
  out.spin_out_j = r.wall() ? 0.0 : r.j().w;
  const double te = double(t.steps) * s.dt;
  if (!t.stuck) {
    const model::FrameOutcome f0 = model::frame_outcome(in, end, n0);
    out.restitution = f0.restitution;
    out.restitution_tangential = f0.restitution_tangential;
    out.rebound_angle_deg = f0.rebound_angle_deg;
    out.separation = model::frame_outcome(in, end, t.n_sep);
    out.normal_turn_deg = model::turn_deg(n0, t.n_sep);
    out.exit_velocity = -model::dot(end.g, n0);
    out.events.push_back({te, model::EventKind::separation, model::Branch::separated, r.overlap(), 0.0});
  } else {
    out.events.push_back({te, model::EventKind::stuck, model::Branch::unloading, r.overlap(), r.force()});
  }
  // Energies [J]: the normal work as the head-on replay counts it; friction = the rest (the
  // tangential spring, its dashpot and sliding, rolling, and the scheme's own error).
  out.energy.impact = impact;
  out.energy.rebound = t.stuck ? 0.0 : kinetic(r);
  out.energy.left = t.stuck ? kinetic(r) : 0.0;
  out.energy.plastic = t.w.hys;
  out.energy.viscous = t.w.total - t.w.hys;
  out.energy.friction = impact - out.energy.rebound - out.energy.left - t.w.total;
  out.solver.steps = out.solver.rhs_evaluations = t.steps;
  out.solver.events = static_cast<long>(out.events.size());
  return out;
}

template <Code C>
struct Run {
  static model::CollisionResult run(const dem::ObliqueSetup& o) { return luding::engine::run<C>(o); }
};

// "dem:<code>" (the result keeps the pointer).
const char* method_name(Code c) {
  static const std::string names[] = {"dem:mercurydpm", "dem:liggghts-luding", "dem:liggghts-hysteresis",
                                      "dem:liggghts-hysteresis-3.0.4", "dem:aspherix", "dem:yade", "dem:woo"};
  return names[static_cast<int>(c)].c_str();
}
}  // namespace

model::CollisionResult replay_oblique_vv(const dem::ObliqueSetup& o) {
  dem::check_setup(o.s);
  const Code c = o.s.law.code;
  if (!dem::has_oblique_vv(c))
    throw std::invalid_argument(std::string("replay_oblique_vv: ") + dem::code_name(c) + " is not replayed oblique");
  if (!(std::isfinite(o.v_t) && o.tan.kt > 0.0 && o.tan.mu >= 0.0 && o.tan.gamma_t >= 0.0))
    throw std::invalid_argument("dem oblique replay: needs a finite v_t, k_t > 0, mu >= 0, gamma_t >= 0");
  model::CollisionResult r = dem::dispatch<Run>(c, o);
  r.solver.method = method_name(c);
  return r;
}

model::CollisionResult collide_dem_oblique_vv(const model::LawParams& p, const model::Scene& s, const DemConfig& c) {
  dem::ObliqueSetup o;
  o.s = dem_setup(p, s, c);
  o.v_t = s.tangential_speed();
  o.tan = dem::resolve_tangential(o.s.law.code, c.oblique, s.tangential.mu, o.s.law.k1, o.s.law.gamma_n);
  // tan_luding: k_t = coeffFrictionStiffness k1 and γ_t = FrictionViscosity γn are the scene's
  // (io/contact.cpp builds them from the same keys; the same products), so that a friction fit's
  // free kt_k1 / gt_gn reaches the replay.
  if (o.tan.model == dem::TangentialModel::tan_luding) o.tan.kt = s.tangential.k_t, o.tan.gamma_t = s.tangential.gamma_t;
  PhaseRuns runs = run_phases(o.s, c.phases, "dem oblique replay", [&o](double gap) {
    dem::ObliqueSetup ok = o;
    ok.s.start_gap = gap;
    return replay_oblique_vv(ok);
  });
  model::CollisionResult first = std::move(runs.first);
  if (c.phases > 1) {  // e_t and the angle: the mean of the phases that separated
    first.restitution = runs.mean_e_n();
    first.restitution_tangential = runs.apart() > 0 ? runs.e_t / runs.apart() : NAN;
    first.rebound_angle_deg = runs.apart() > 0 ? runs.angle / runs.apart() : NAN;
    first.exit_velocity = first.restitution * o.s.v0;
  }
  first.phases = runs.spread;
  return first;
}

}  // namespace luding::engine
