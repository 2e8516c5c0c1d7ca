// Oblique replays of the velocity-Verlet codes (engine/replay_oblique.hpp): conservation laws
// of the two-body step, the frictionless wall (the head-on replay's normal motion), the sliding
// limit's closed form, and the tangential rules' differences.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>

#include "dem/damping.hpp"
#include "dem/oblique_runner.hpp"
#include "engine/replay.hpp"
#include "engine/replay_oblique.hpp"

using namespace luding;
using dem::Code;

namespace {
// Two 1 mm spheres (ρ = 2500) or a sphere and a wall; k1 [N/m], kp/k1, kc/k1, φf = 0.05.
dem::ObliqueSetup setup(Code code, double k1, double kc_k1, double mu, double vn, double angle_deg, bool wall,
                        double dt = 1e-6) {
  dem::ObliqueSetup o;
  const double r = 1e-3, m = 4.0 / 3.0 * M_PI * r * r * r * 2500.0;
  dem::ReplaySetup& s = o.s;
  s.m1 = m, s.m2 = wall ? 0.0 : m, s.r1 = r, s.r2 = wall ? 0.0 : r;
  s.v0 = vn, s.dt = dt, s.start_gap = 1e-6, s.x1 = -r;
  const double m_eff = wall ? m : 0.5 * m;
  s.law.code = code;
  s.law.k1 = k1, s.law.kp = 5 * k1, s.law.kc = kc_k1 * k1, s.law.phi_f = 0.05;
  s.law.a12 = wall ? 2 * r : r;
  s.law.conv.limit_force = kc_k1 == 0.0;
  s.law.gamma_n = dem::liggghts_gamma(0.8, m_eff, k1);
  o.v_t = vn * std::tan(angle_deg * M_PI / 180.0);
  o.tan = dem::resolve_tangential(code, {}, mu, k1, s.law.gamma_n);
  return o;
}
}  // namespace

namespace {
// Linear momentum (x, z) and angular momentum L_y = Σ m (z v_x − x v_z) + I ω before and after
// 3000 steps (the contact and the flight apart) of the code's runner.
template <Code C>
void check_momenta() {
  INFO(dem::code_name(C));
  const dem::ObliqueSetup o = setup(C, 1e3, 0.5, 0.5, 0.5, 60.0, false);
  dem::ObliqueRunner<C> r(o);
  auto momenta = [](const dem::Body2& i, const dem::Body2& j) {
    auto l = [](const dem::Body2& b) { return b.m * (b.x.z * b.v.x - b.x.x * b.v.z) + 0.4 * b.m * b.r * b.r * b.w; };
    return std::array<double, 3>{i.m * i.v.x + j.m * j.v.x, i.m * i.v.z + j.m * j.v.z, l(i) + l(j)};
  };
  const auto a = momenta(r.i(), r.j());
  for (int k = 0; k < 3000; ++k) r.step();
  const auto b = momenta(r.i(), r.j());
  const double p_scale = r.i().m * 1.0, l_scale = p_scale * 1e-3;  // m |v|, m |v| R
  CHECK(std::fabs(a[0] - b[0]) < 1e-14 * p_scale);
  CHECK(std::fabs(a[1] - b[1]) < 1e-14 * p_scale);
  CHECK(std::fabs(a[2] - b[2]) < 1e-12 * l_scale);
  CHECK(std::fabs(r.i().w) > 1.0);  // the contact spun the spheres [rad/s]
}
}  // namespace

TEST_CASE("oblique replay: the pair's momentum and angular momentum are conserved", "[engine][dem][oblique]") {
  check_momenta<Code::liggghts_luding>();
  check_momenta<Code::mercurydpm>();
  check_momenta<Code::aspherix>();
}

TEST_CASE("oblique replay: a frictionless wall moves the sphere as the head-on replay", "[engine][dem][oblique]") {
  dem::ObliqueSetup o = setup(Code::liggghts_luding, 1e4, 0.5, 0.0, 0.7, 50.0, true, 6.4e-7);
  o.s.law.touch_is_contact = true;
  const model::CollisionResult r = engine::replay_oblique_vv(o);
  const model::CollisionResult head = engine::replay(o.s);
  REQUIRE_FALSE(r.stuck);
  CHECK(r.restitution == Approx(head.restitution).epsilon(1e-12));
  CHECK(r.restitution_tangential == -1.0);  // no tangential force: u_t unchanged (e_t = −u_out/u_in)
  CHECK(r.normal_turn_deg == 0.0);         // a plane: the normal never turns
  CHECK(r.separation.restitution == r.restitution);
  CHECK(r.spin_out_i == 0.0);
  CHECK(r.max_overlap == Approx(head.max_overlap).epsilon(1e-12));
}

TEST_CASE("oblique replay: a sphere sliding on a wall throughout gives the closed form", "[engine][dem][oblique]") {
  // e_t = −1 + (1 + m R²/I) μ (1 + e_n) cot θ (issue 22 item 4) with I = 2/5 m R²: the levers
  // R − δ/2 of the codes make it exact only to O(δmax/R) ≈ 5e-3 here.
  for (const Code code : {Code::liggghts_luding, Code::mercurydpm, Code::aspherix}) {
    INFO(dem::code_name(code));
    const double mu = 0.05, theta = 80.0;
    const dem::ObliqueSetup o = setup(code, 1e4, 0.0, mu, 0.2, theta, true);
    const model::CollisionResult r = engine::replay_oblique_vv(o);
    REQUIRE_FALSE(r.stuck);
    const double cot = 1.0 / std::tan(theta * M_PI / 180.0);
    const double expected = -1.0 + 3.5 * mu * (1.0 + r.restitution) * cot;
    CHECK(r.restitution_tangential == Approx(expected).epsilon(1e-2));
    CHECK(r.restitution_tangential < -0.9);  // −1 would be frictionless
  }
}

TEST_CASE("oblique replay: the soft pair's normal turns and e_n drops (issue 22)", "[engine][dem][oblique]") {
  // μ = 0, kp/k1 = 5, e = 0.8, k1 = 1000 N/m, |v| = 1 m/s at 80°: the line of centres turns
  // during contact, so the first-contact e_n is far below the head-on one at the same v_n.
  const double vn = std::cos(80.0 * M_PI / 180.0);
  const dem::ObliqueSetup o = setup(Code::liggghts_luding, 1e3, 0.0, 0.0, vn, 80.0, false);
  const model::CollisionResult r = engine::replay_oblique_vv(o);
  const model::CollisionResult head = engine::replay(o.s);
  REQUIRE_FALSE(r.stuck);
  CHECK(std::fabs(r.normal_turn_deg) > 1.0);
  CHECK(r.restitution < 0.5 * head.restitution);
  CHECK(r.separation.restitution > r.restitution);  // the separation frame is the pair's own
}

TEST_CASE("oblique replay: tan_luding differs from history only through its limit and ratios",
          "[engine][dem][oblique]") {
  dem::ObliqueSetup h = setup(Code::liggghts_luding, 1e4, 0.5, 0.3, 0.5, 60.0, false, 6.4e-7);
  dem::ObliqueSetup t = h;
  t.tan.model = dem::TangentialModel::tan_luding;
  const model::CollisionResult rh = engine::replay_oblique_vv(h), rt = engine::replay_oblique_vv(t);
  // Adhesive: |F_n + kc δ| ≠ |F_n| moves the cone, so the two differ.
  CHECK(std::fabs(rh.restitution_tangential - rt.restitution_tangential) > 1e-6);
  // Without adhesion (kc = 0, f0 = 0) and with unit ratios, tan_luding's limit is history's.
  dem::ObliqueSetup h0 = setup(Code::liggghts_luding, 1e4, 0.0, 0.3, 0.5, 60.0, false, 6.4e-7), t0 = h0;
  t0.tan.model = dem::TangentialModel::tan_luding;
  const model::CollisionResult a = engine::replay_oblique_vv(h0), b = engine::replay_oblique_vv(t0);
  CHECK(a.restitution_tangential == b.restitution_tangential);
  CHECK(a.restitution == b.restitution);
}
