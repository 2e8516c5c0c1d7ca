// The oblique replay of the leapfrog codes (replay_oblique.hpp): the code's contact
// (dem/tangential_yade.hpp, dem/tangential_woo.hpp) inside its leapfrog, with spins, until the
// contact dissolves and the pair separates; the outcome in the first-contact frame and at
// separation (model::frame_outcome). Separate from the head-on loop (replay.cpp), which stays as
// it is.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/tangential_woo.hpp"
#include "dem/tangential_yade.hpp"
#include "phase_runs.hpp"
#include "replay_oblique_leapfrog.hpp"

namespace luding::engine {

namespace {
using dem::Code;
using dem::Planar;
using model::Vec2;

// The pair's start: body 1 at (x1, 0) moving with its momentum share of the relative velocity
// g = v0 (1, tan θ), body 2 (a sphere) placed so that the line of centres is along x when the
// gap has closed (the first contact normal is x̂ for a touching start), or the wall x = x1 + r1 + gap.
Planar start(const dem::LeapfrogSetup& o) {
  const dem::ReplaySetup& s = o.s;
  const bool wall = s.m2 == 0.0;
  const double tan_t = std::tan(o.angle_deg * M_PI / 180.0);
  const Vec2 g{s.v0, s.v0 * tan_t};
  const double share1 = wall ? 1.0 : s.m2 / (s.m1 + s.m2);
  Planar p;
  p.v1 = share1 * g;
  p.v2 = wall ? Vec2{} : (-(1.0 - share1)) * g;
  p.x1 = {s.x1, 0.0};
  p.x2 = {s.x1 + s.r1 + (wall ? 0.0 : s.r2) + s.start_gap, wall ? 0.0 : s.start_gap * tan_t};
  p.w1 = o.spin1;
  p.w2 = wall ? 0.0 : o.spin2;
  return p;
}

// The contact's work, split as the ledger reports it (plastic: −∫ f_hys dδ; viscous: the rest of
// the normal force; friction: the tangential force and the torques). A kick with F_n changes
// the leapfrog's mid-step kinetic energy by exactly F_n · (v_{n−½} + v_{n+½}) dt/2, so the three
// sum to impact − rebound up to round-off.
struct Work {
  double plastic = 0.0, viscous = 0.0, friction = 0.0;
  void add(const dem::PairLoad& l, Vec2 d1, Vec2 d2, double a1, double a2) {
    const Vec2 rel = d1 - d2;
    const double normal = -l.fn * dot(l.n, rel), hys = -l.f_hys * dot(l.n, rel);
    plastic -= hys;
    viscous -= normal - hys;
    friction -= dot(l.f1, rel) - normal + l.t1 * a1 + l.t2 * a2;
  }
};

// One body's leapfrog (NewtonIntegrator / Leapfrog without damping, spherical rotation):
// v += dt F/m, x += dt v, ω += dt T/I.
struct Leapfrog {
  double dt, m1, m2, i1, i2;
  bool wall;
  void kick(Planar& p, const dem::PairLoad& l, Work& w) const {
    const Planar b = p;
    p.v1 = p.v1 + dt * Vec2{l.f1.x / m1, l.f1.z / m1};  // linAccel = F/m (NewtonIntegrator)
    p.w1 += dt * (l.t1 / i1);
    if (!wall) {
      p.v2 = p.v2 + dt * Vec2{-l.f1.x / m2, -l.f1.z / m2};
      p.w2 += dt * (l.t2 / i2);
    }
    const double h = 0.5 * dt;
    w.add(l, h * (b.v1 + p.v1), h * (b.v2 + p.v2), h * (b.w1 + p.w1), h * (b.w2 + p.w2));
  }
  void drift(Planar& p) const {
    p.x1 = p.x1 + dt * p.v1;
    if (!wall) p.x2 = p.x2 + dt * p.v2;
  }
};

// Yade: ForceResetter → InteractionLoop (x_n, v_{n−½}) → NewtonIntegrator. Woo: Leapfrog with the
// previous step's forces → ContactLoop (Scene.step = the steps done before this one).
template <Code C>
struct Stepper {
  using Contact = std::conditional_t<C == Code::yade, dem::YadeContact, dem::WooContact>;
  Contact c;
  Leapfrog lf;
  dem::PairLoad load{};
  Work work{};
  void step(Planar& p, long done) {
    if constexpr (C == Code::yade) {
      load = c.evaluate(p);
      lf.kick(p, load, work);
      lf.drift(p);
    } else {
      lf.kick(p, load, work);
      lf.drift(p);
      load = c.evaluate(p, done);
    }
  }
};

template <Code C>
Stepper<C> stepper(const dem::LeapfrogSetup& o) {
  const bool wall = o.s.m2 == 0.0;
  return {typename Stepper<C>::Contact(o, wall), {o.s.dt, o.s.m1, o.s.m2, o.inertia1, o.inertia2, wall}, {}, {}};
}

double kinetic(const dem::LeapfrogSetup& o, const Planar& p) {
  const double t = 0.5 * o.s.m1 * dot(p.v1, p.v1) + 0.5 * o.inertia1 * p.w1 * p.w1;
  return o.s.m2 == 0.0 ? t : t + 0.5 * o.s.m2 * dot(p.v2, p.v2) + 0.5 * o.inertia2 * p.w2 * p.w2;
}

model::RelativeMotion motion(const dem::LeapfrogSetup& o, const Planar& p) {
  return {p.v1 - p.v2, o.s.r1 * p.w1 + (o.s.m2 == 0.0 ? 0.0 : o.s.r2 * p.w2)};
}

// The separated pair's outcome: e_n, e_t, rebound angle in the first-contact frame n0 and at
// separation, the turn between them, the spins and the kinetic energy after.
void outcome(const dem::LeapfrogSetup& o, const model::RelativeMotion& in, const Planar& p, Vec2 n0, Vec2 n_sep,
             model::CollisionResult& out) {
  const model::RelativeMotion after = motion(o, p);
  const model::FrameOutcome first = model::frame_outcome(in, after, n0);
  out.restitution = first.restitution;
  out.restitution_tangential = first.restitution_tangential;
  out.rebound_angle_deg = first.rebound_angle_deg;
  out.exit_velocity = -dot(after.g, n0);
  out.separation = model::frame_outcome(in, after, n_sep);
  out.normal_turn_deg = model::turn_deg(n0, n_sep);
  out.phases.min = out.phases.max = out.restitution;
  out.spin_out_i = p.w1;
  out.spin_out_j = p.w2;
  out.energy.rebound = kinetic(o, p);
}

template <Code C>
model::CollisionResult run(const dem::LeapfrogSetup& o) {
  Stepper<C> st = stepper<C>(o);
  Planar p = start(o);
  const model::RelativeMotion in = motion(o, p);
  const double dt = o.s.dt;
  const long limit = static_cast<long>(std::ceil(o.s.max_periods * dem::contact_period(o.s, o.s.law.k1) / dt));
  model::CollisionResult out;
  out.solver.method = C == Code::yade ? "dem:yade" : "dem:woo";
  out.energy.impact = kinetic(o, p);
  out.contact_time = 0.0;  // CollisionResult's default is NaN (null)
  long steps = 0, touched = -1;
  Vec2 n_sep;
  while (true) {
    st.step(p, steps);
    ++steps;
    const bool on = st.c.active();
    if (on) {
      if (touched < 0) {
        touched = steps;
        out.events.push_back({double(steps) * dt, model::EventKind::contact_start, st.c.branch(), st.c.overlap(),
                              st.c.normal_force()});
      }
      out.contact_time += dt;
      out.max_overlap = std::max(out.max_overlap, st.c.overlap());
      out.max_force = std::max(out.max_force, st.c.normal_force());
      n_sep = st.c.normal();
    }
    // Apart and moving apart (the distance grows): no force acts again. After a contact the
    // velocities are final; before any, the pair passes by without touching (at a steep angle
    // Woo's first pass after the drift can miss the touching start).
    if (!on) {
      const dem::Geometry g = dem::geometry(p, o.s.r1, o.s.r2, o.s.m2 == 0.0);
      if (g.delta < 0.0 && dot(p.v1 - p.v2, g.n) < 0.0) {
        if (touched >= 0) break;
        throw std::runtime_error("dem oblique replay: the pair passes by without a contact (impact.angle_deg " +
                                 std::to_string(o.angle_deg) + ", no step found the bodies overlapping)");
      }
    }
    if (touched >= 0 && steps - touched > limit) {
      out.stuck = true;
      break;
    }
  }
  out.solver.steps = out.solver.rhs_evaluations = steps;
  out.contact_time = out.stuck ? NAN : out.contact_time;
  out.phases = {1, out.stuck ? 1 : 0, 0.0, 0.0};  // one phase (io refuses dem.phase average oblique)
  const model::EventKind last = out.stuck ? model::EventKind::stuck : model::EventKind::separation;
  out.events.push_back({double(steps) * dt, last, st.c.branch(), st.c.overlap(), st.c.normal_force()});
  out.solver.events = static_cast<long>(out.events.size());
  out.energy.plastic = st.work.plastic;
  out.energy.viscous = st.work.viscous;
  out.energy.friction = st.work.friction;
  if (out.stuck) {
    out.energy.left = kinetic(o, p);  // the kinetic part of what the pair keeps (not its spring's)
    return out;
  }
  outcome(o, in, p, st.c.first_normal(), n_sep, out);
  return out;
}

template <Code C>
Planar steps(const dem::LeapfrogSetup& o, long n) {
  Stepper<C> st = stepper<C>(o);
  Planar p = start(o);
  for (long i = 0; i < n; ++i) st.step(p, i);
  return p;
}
}  // namespace

dem::LeapfrogSetup leapfrog_setup(const dem::ReplaySetup& r, const model::Scene& s, const dem::ObliqueLaw& law) {
  auto inertia = [](const model::RigidBody& b, double m, double radius) {
    return std::isfinite(b.inertia) && b.inertia > 0.0 ? b.inertia : 0.4 * m * radius * radius;
  };
  dem::LeapfrogSetup o;
  o.s = r;
  o.angle_deg = s.angle_deg;
  o.inertia1 = inertia(s.body_i, r.m1, r.r1);
  o.inertia2 = r.m2 == 0.0 ? 0.0 : inertia(s.body_j, r.m2, r.r2);
  o.tan_phi = s.tangential.mu;
  o.k_t = s.tangential.k_t;
  o.visc_t = s.tangential.gamma_t;
  if (r.law.code == Code::woo) {
    o.stat_r = law.mu_r;
    o.k_r = r.law.kp * law.kr_div_kn * r.law.a12;
    o.visc_r = law.visc_r;
  }
  return o;
}

bool oblique_leapfrog_code(dem::Code c) { return c == Code::yade || c == Code::woo; }

model::CollisionResult replay_oblique_leapfrog(const dem::LeapfrogSetup& o) {
  dem::check_oblique(o);
  return o.s.law.code == Code::yade ? run<Code::yade>(o) : run<Code::woo>(o);
}

model::CollisionResult replay_oblique_phases(const dem::LeapfrogSetup& o, int phases) {
  PhaseRuns runs = run_phases(o.s, phases, "dem oblique replay", [&o](double gap) {
    dem::LeapfrogSetup ok = o;
    ok.s.start_gap = gap;
    return replay_oblique_leapfrog(ok);
  });
  model::CollisionResult first = std::move(runs.first);
  first.restitution = runs.mean_e_n();
  first.restitution_tangential = runs.apart() == 0 ? NAN : runs.e_t / runs.apart();
  first.exit_velocity = first.restitution * o.s.v0;
  first.phases = runs.spread;
  return first;
}

dem::Planar oblique_steps(const dem::LeapfrogSetup& o, long n) {
  dem::check_oblique(o);
  return o.s.law.code == Code::yade ? steps<Code::yade>(o, n) : steps<Code::woo>(o, n);
}

}  // namespace luding::engine
