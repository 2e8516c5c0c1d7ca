// Yade's oblique replay (dem/tangential_yade.hpp, engine/replay_oblique_leapfrog.cpp): against the
// real Yade 2023.02a binary (Debian `yade`; skipped with a message when absent) on two-sphere and
// sphere-wall oblique collisions, e_n and e_t in the first-contact frame to 1e-9 (issue 22), and
// its head-on limit against the head-on replay.
#include <catch2/catch.hpp>

#include "engine/replay.hpp"
#include "engine/replay_oblique_leapfrog.hpp"
#include "real_runs.hpp"
#include "scenes.hpp"

using namespace luding;
using namespace luding::dem;

namespace {
using real_runs::num;

struct Oblique {
  std::string name;
  Scene base;
  LeapfrogSetup o;
};

// A scene of tests/dem/scenes.hpp turned oblique: θ, μ = tan φ, ks = 2/7 k1 (the export's).
Oblique oblique(const std::string& name, Scene s, double angle, double mu) {
  Oblique b{name, s, {}};
  b.o.s = s.setup;
  b.o.angle_deg = angle;
  const double r = s.setup.r1, V = 4.0 / 3.0 * M_PI * r * r * r;
  b.o.inertia1 = b.o.inertia2 = 2.0 / 5.0 * V * r * r * s.in.density;  // yade.utils.sphere
  b.o.tan_phi = mu;
  b.o.k_t = 2.0 / 7.0 * s.in.k1;
  b.base.in.mu = mu;
  return b;
}

// The planar frame (x along the first normal, z tangential, spins about y) is Yade's for two
// spheres; against the export's wall z = 0 it is turned about y: X = z, Z = −x (wall at Z = 0).
std::string block(const Oblique& b, int id, long steps) {
  const Planar p0 = engine::oblique_steps(b.o, 0);
  const bool wall = b.o.s.m2 == 0.0;
  const double xw = p0.x2.x;
  auto pos = [&](Vec2 x) { return wall ? "(" + num(x.z) + ",0," + num(xw - x.x) + ")" : "(" + num(x.x) + ",0," + num(x.z) + ")"; };
  auto vel = [&](Vec2 v) { return wall ? "(" + num(v.z) + ",0," + num(-v.x) + ")" : "(" + num(v.x) + ",0," + num(v.z) + ")"; };
  std::string s = "O.reset()\n" + export_text(b.base.in);
  s += "a = O.bodies.append(sphere(" + pos(p0.x1) + ", " + num(b.o.s.r1) + ", material=mat))\n";
  s += wall ? "b = wallId\n" : "b = O.bodies.append(sphere(" + pos(p0.x2) + ", " + num(b.o.s.r2) + ", material=mat))\n";
  s += "O.bodies[a].state.vel = " + vel(p0.v1) + "\n";
  if (!wall) s += "O.bodies[b].state.vel = " + vel(p0.v2) + "\n";
  s += "O.run(" + std::to_string(steps) + ", True)\n";
  const std::string va = "O.bodies[a].state.vel", vb = "O.bodies[b].state.vel";
  const std::string x = wall ? "-" + va + "[2]" : va + "[0]", z = wall ? va + "[0]" : va + "[2]";
  const std::string x2 = wall ? "-" + vb + "[2]" : vb + "[0]", z2 = wall ? vb + "[0]" : vb + "[2]";
  s += "print('V', " + std::to_string(id) + ", O.iter, repr(" + x + "), repr(" + z + "), repr(O.bodies[a].state.angVel[1]), repr(" +
       x2 + "), repr(" + z2 + "), repr(O.bodies[b].state.angVel[1]))\n";
  return s;
}

// The first contact normal: Yade's first InteractionLoop pass at δ ≥ 0 (x̂ for a touching start).
Vec2 first_normal(const LeapfrogSetup& o) {
  const bool wall = o.s.m2 == 0.0;
  for (long k = 0;; ++k) {
    const Geometry g = geometry(engine::oblique_steps(o, k), o.s.r1, o.s.r2, wall);
    if (g.delta >= 0.0) return g.n;
  }
}

// The first-contact frame outcome of final velocities.
model::FrameOutcome outcome(const LeapfrogSetup& o, const Planar& in, const std::vector<double>& r) {
  const bool wall = o.s.m2 == 0.0;
  const model::RelativeMotion a{in.v1 - in.v2, o.s.r1 * in.w1 + (wall ? 0.0 : o.s.r2 * in.w2)};
  const model::RelativeMotion b{Vec2{r[2], r[3]} - (wall ? Vec2{} : Vec2{r[5], r[6]}),
                                o.s.r1 * r[4] + (wall ? 0.0 : o.s.r2 * r[7])};
  return model::frame_outcome(a, b, first_normal(o));
}

// Unequal spheres (r2 = r1/2): the mass shares, the levers r_i − δ/2 and Yade's a12 = 2 r1 r2/(r1 + r2).
Oblique unequal() {
  Scene s = make_scene("unequal", Code::yade, 1e3, 5, 0.2, 0.05, 0, 0.8, 1.0, 2e-6, 0);
  const double r2 = 0.5 * s.setup.r1, V2 = 4.0 / 3.0 * M_PI * r2 * r2 * r2;
  s.setup.r2 = r2;
  s.setup.m2 = V2 * s.in.density;  // yade.utils.sphere: V ρ
  s.setup.law.a12 = 2.0 * s.setup.r1 * r2 / (s.setup.r1 + r2);
  Oblique b = oblique("unequal spheres r2 = r1/2: mu = 0.4, 60 deg, v_n = 1", s, 60.0, 0.4);
  b.o.inertia2 = 2.0 / 5.0 * V2 * r2 * r2 * s.in.density;
  return b;
}

std::vector<Oblique> scenes() {
  // Issue 22's soft pair: k1 = 1000 N/m, kp/k1 = 5, e = 0.8, 1 mm spheres, |v| = 1 m/s.
  auto soft = [](double vn, double kc, bool wall = false) {
    return make_scene("soft", Code::yade, 1e3, 5, kc, 0.05, 0, 0.8, vn, 2e-6, 0, false, wall);
  };
  const double c80 = std::cos(80.0 * M_PI / 180.0), c45 = std::cos(45.0 * M_PI / 180.0);
  return {oblique("issue 22: mu = 0, 80 deg, |v| = 1", soft(c80, 0.0), 80.0, 0.0),
          oblique("mu = 0, 45 deg, v_n = 1", soft(1.0, 0.0), 45.0, 0.0),
          oblique("mu = 0.5, 45 deg, adhesive kc = k1/5, v_n = 1", soft(1.0, 0.2), 45.0, 0.5),
          oblique("mu = 0.2, 80 deg, stiff, slides then sticks", make_scene("stiff", Code::yade, 1e4, 5, 0.5, 0.05, 0,
                                                                             0.8, 0.5, 6.4e-7, 0), 80.0, 0.2),
          unequal(),
          oblique("start gap 3e-7 m (first normal off x): mu = 0.3, 30 deg, v_n = 1",
                  make_scene("gap", Code::yade, 1e3, 5, 0.2, 0.05, 0, 0.8, 1.0, 2e-6, 3e-7), 30.0, 0.3),
          oblique("sphere-wall: mu = 0.3, 45 deg", soft(c45, 0.0, true), 45.0, 0.3),
          oblique("sphere-wall: mu = 0, 80 deg", soft(c80, 0.0, true), 80.0, 0.0)};
}
}  // namespace

TEST_CASE("yade oblique: at 0 deg the oblique replay is the head-on replay", "[dem][oblique]") {
  for (double kc : {0.0, 0.5}) {
    for (bool wall : {false, true}) {
      const Oblique b = oblique("head-on", make_scene("h", Code::yade, 1e4, 5, kc, 0.05, 0, 0.8, 1.0, 6.4e-7, 0, false, wall),
                                0.0, 0.5);
      const model::CollisionResult o = engine::replay_oblique_leapfrog(b.o);
      const model::CollisionResult h = engine::replay(b.o.s);
      INFO("kc/k1 " << kc << (wall ? " wall" : " pair"));
      CHECK(o.restitution == Approx(h.restitution).epsilon(1e-12));
      CHECK(o.max_overlap == Approx(h.max_overlap).epsilon(1e-12));
      CHECK(o.contact_time == Approx(h.contact_time).epsilon(1e-12));
      CHECK(o.spin_out_i == 0.0);
      CHECK(std::isnan(o.restitution_tangential));  // u_in·t = 0
    }
  }
}

TEST_CASE("yade oblique: mu = 0 leaves no spin, the normal turns, e_n drops below head-on", "[dem][oblique]") {
  const Oblique b = scenes()[0];
  const model::CollisionResult o = engine::replay_oblique_leapfrog(b.o);
  const model::CollisionResult h = engine::replay(b.o.s);  // the same normal speed head-on
  INFO("e_n " << o.restitution << " head-on " << h.restitution << " turn " << o.normal_turn_deg);
  CHECK(std::fabs(o.spin_out_i) < 1e-9);  // tan φ = 0: the shear force is cut to 0 every step
  CHECK(std::fabs(o.normal_turn_deg) > 1.0);  // v_t t_c / 2R of a soft pair (issue 22)
  CHECK(o.restitution < 0.9 * h.restitution);
}

TEST_CASE("real yade: oblique two-sphere and sphere-wall runs match the replay's e_n, e_t to 1e-9", "[dem][real]") {
  REAL_RUNS_NEED_BINARY("yade");
  const std::vector<Oblique> all = scenes();
  std::string script = "import math\n";
  std::vector<model::CollisionResult> results;
  for (std::size_t i = 0; i < all.size(); ++i) {
    results.push_back(engine::replay_oblique_leapfrog(all[i].o));
    INFO(all[i].name);
    REQUIRE_FALSE(results.back().stuck);
    script += block(all[i], int(i), results.back().solver.steps + 2);
  }
  real_runs::Scratch dir("yade-oblique");
  REQUIRE(real_runs::run_script(dir, "oblique.py", script + "import sys\nsys.exit(0)\n", "yade -n -x oblique.py") == 0);
  const auto rows = real_runs::tagged(real_runs::read(dir.file("run.log")), "V ");
  REQUIRE(rows.size() == all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::vector<double>& r = rows[i];
    REQUIRE(r.size() == 8);
    INFO(all[i].name);
    const model::FrameOutcome yade = outcome(all[i].o, engine::oblique_steps(all[i].o, 0), r);
    const Planar mine = engine::oblique_steps(all[i].o, long(r[1]));
    INFO("Yade e_n " << yade.restitution << " e_t " << yade.restitution_tangential << "; replay e_n "
                     << results[i].restitution << " e_t " << results[i].restitution_tangential << "; spin "
                     << r[4] << " vs " << mine.w1);
    CHECK(std::fabs(yade.restitution - results[i].restitution) <= 1e-9);
    CHECK(std::fabs(yade.restitution_tangential - results[i].restitution_tangential) <= 1e-9);
    CHECK(std::fabs(r[4] - mine.w1) <= 1e-9 * std::fmax(1.0, std::fabs(r[4])));
    CHECK(std::fabs(r[7] - mine.w2) <= 1e-9 * std::fmax(1.0, std::fabs(r[7])));
  }
}

TEST_CASE("oblique replays: a steep fly-by separates (the distance grows), never counts as stuck", "[dem][oblique]") {
  for (Code code : {Code::yade, Code::woo}) {
    for (double angle : {85.0, 89.0}) {
      Oblique b = oblique("fly-by", make_scene("f", code, 1e3, 5, 0.2, 0.05, 0, 0.8, 0.01, 2e-6, 0), angle, 0.3);
      const model::CollisionResult r = engine::replay_oblique_leapfrog(b.o);
      INFO(code_name(code) << " " << angle << " deg: steps " << r.solver.steps << " e_n " << r.restitution);
      CHECK_FALSE(r.stuck);
      CHECK(r.solver.steps < 10000);
      CHECK(std::isfinite(r.restitution_tangential));
      CHECK(std::fabs(r.energy.impact - r.energy.rebound - r.energy.plastic - r.energy.viscous - r.energy.friction) <=
            1e-12 * r.energy.impact);
    }
  }
}

TEST_CASE("oblique replays: a pair that never overlaps is an error, not a hang", "[dem][oblique]") {
  // Woo's first contact pass is after the drift: at 89.99° and v_n = 0.01 m/s the touching
  // start has moved 1.1e-4 m sideways by then, and the pair never overlaps.
  Oblique b = oblique("miss", make_scene("m", Code::woo, 1e3, 5, 0.2, 0.05, 0, 0.8, 0.01, 2e-6, 0), 89.99, 0.3);
  CHECK_THROWS_WITH(engine::replay_oblique_leapfrog(b.o), Catch::Contains("passes by without a contact"));
}
