// The real LIGGGHTS-PUBLIC 3.8.0 binary (Debian `liggghts`) on oblique two-sphere and sphere-wall
// collisions: the ludingcal export (tangential history or tan_luding) pasted into a driver that
// starts the pair as the oblique replay does (dem/oblique_runner.hpp); e_n and e_t of the code's
// final velocities and spins, in the first-contact frame (model::frame_outcome), must match the
// replay's to 1e-9. Skipped (with a message) when `liggghts` is not on PATH.
#include <catch2/catch.hpp>

#include "dem/oblique_runner.hpp"
#include "engine/replay.hpp"
#include "engine/replay_oblique.hpp"
#include "real_runs.hpp"
#include "scenes.hpp"

using namespace luding::dem;
using luding::model::Vec2;

namespace {
using real_runs::num;

struct Oblique {
  Scene scene;
  ObliqueSetup o;
};

// make_scene's pair (R = 1 mm, ρ = 2500) at `angle` from the normal with normal speed v_n.
Oblique make_oblique(const std::string& name, double k1, double kp_k1, double kc_k1, double mu, double e, double vn,
                     double angle_deg, double dt, bool wall, TangentialModel model = TangentialModel::history,
                     double kt_ratio = 1.0, double gt_ratio = 1.0, double mud_ratio = 1.0,
                     Code code = Code::liggghts_luding) {
  Oblique b;
  b.scene = make_scene(name, code, k1, kp_k1, kc_k1, 0.05, 0.0, e, vn, dt, 2e-6, kc_k1 == 0.0, wall);
  b.scene.in.mu = mu;
  b.scene.in.oblique.model = model;
  b.scene.in.oblique.stiffness_ratio = kt_ratio;
  b.scene.in.oblique.viscosity_ratio = gt_ratio;
  b.scene.in.oblique.dynamic_ratio = mud_ratio;
  b.o.s = b.scene.setup;
  b.o.v_t = vn * std::tan(angle_deg * M_PI / 180.0);
  b.o.tan = resolve_tangential(code, b.scene.in.oblique, mu, b.o.s.law.k1, b.o.s.law.gamma_n);
  return b;
}

std::string atom_line(int id, const Body2& b) {
  return "set atom " + std::to_string(id) + " diameter " + num(2 * b.r) + " density 2500 vx " + num(b.v.x) +
         " vz " + num(b.v.z) + "\n";
}

// The driver: the export, both bodies (or the sphere and the export's wall moved to the plane
// x = x_w) at the replay's t = 0 state, `steps` steps, one dump of id vx vz omegay at the end.
std::string driver(const Oblique& b, long steps) {
  const ObliqueRunner<Code::liggghts_luding> start(b.o);
  std::string text = export_text(b.scene.in);
  if (b.scene.in.wall) text.replace(text.find("zplane 0.0"), 10, "xplane " + num(start.j().x.x));
  std::string atoms = "create_atoms 1 single " + num(start.i().x.x) + " 0 " + num(start.i().x.z) + " units box\n";
  if (!b.scene.in.wall)
    atoms += "create_atoms 1 single " + num(start.j().x.x) + " 0 " + num(start.j().x.z) + " units box\n";
  atoms += atom_line(1, start.i()) + (b.scene.in.wall ? "" : atom_line(2, start.j()));
  return "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
         "communicate single vel yes\nregion box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box\n"
         "create_box 1 box\nneighbor 0.0005 bin\n" +
         text + atoms + "fix integr all nve/sphere\ndump d all custom " + std::to_string(steps) +
         " out.dump id vx vz omegay\ndump_modify d format \"%d %.17g %.17g %.17g\" sort id\nrun " +
         std::to_string(steps) + "\n";
}

// The last frame's (vx, vz, ω_y) per atom.
std::vector<std::vector<double>> last_frame(const std::string& dump, int atoms) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(dump);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      rows.assign(atoms, std::vector<double>(3));
      for (int a = 0; a < atoms; ++a) {
        int id;
        in >> id >> rows[a][0] >> rows[a][1] >> rows[a][2];
      }
    }
  return rows;
}

luding::model::FrameOutcome check(const Oblique& b) {
  INFO(b.scene.name);
  const luding::model::CollisionResult rep = luding::engine::replay_oblique_vv(b.o);
  REQUIRE_FALSE(rep.stuck);
  const long steps = rep.solver.steps + 5;
  real_runs::Scratch dir("liggghts-oblique");
  REQUIRE(real_runs::run_script(dir, "in.oblique", driver(b, steps), "liggghts -in in.oblique -echo none -log none") ==
          0);
  const int atoms = b.scene.in.wall ? 1 : 2;
  const auto fr = last_frame(real_runs::read(dir.file("out.dump")), atoms);
  REQUIRE(fr.size() == std::size_t(atoms));
  const ObliqueRunner<Code::liggghts_luding> start(b.o);
  const luding::model::RelativeMotion in{start.i().v - start.j().v, 0.0};
  Vec2 g{fr[0][0], fr[0][1]};
  double lever = b.o.s.r1 * fr[0][2];
  if (atoms == 2) g = g - Vec2{fr[1][0], fr[1][1]}, lever += b.o.s.r2 * fr[1][2];
  const luding::model::FrameOutcome code = luding::model::frame_outcome(in, {g, lever}, {1.0, 0.0});
  INFO("LIGGGHTS e_n " << code.restitution << " e_t " << code.restitution_tangential << "; replay "
                       << rep.restitution << ", " << rep.restitution_tangential);
  INFO("differences " << std::fabs(code.restitution - rep.restitution) << ", "
                       << std::fabs(code.restitution_tangential - rep.restitution_tangential));
  CHECK(std::fabs(code.restitution - rep.restitution) <= 1e-9);
  CHECK(std::fabs(code.restitution_tangential - rep.restitution_tangential) <= 1e-9);
  CHECK(std::fabs(code.rebound_angle_deg - rep.rebound_angle_deg) <= 1e-7);
  WARN(b.scene.name << ": |e_n - LIGGGHTS| = " << std::fabs(code.restitution - rep.restitution)
                    << ", |e_t - LIGGGHTS| = " << std::fabs(code.restitution_tangential - rep.restitution_tangential));
  return code;
}
}  // namespace

TEST_CASE("real liggghts: oblique two-sphere runs (tangential history) match the replay", "[dem][real][oblique]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  // The figure (issue 22): mu = 0, kp/k1 = 5, e = 0.8, |v| = 1 m/s at 80 deg, k1 = 1000 N/m.
  const double v80 = std::cos(80.0 * M_PI / 180.0);
  const Oblique fig = make_oblique("mu 0, 80 deg, |v| 1", 1e3, 5, 0.0, 0.0, 0.8, v80, 80.0, 1e-6, false);
  const luding::model::FrameOutcome f = check(fig);
  // The claim: the first-contact e_n of the soft oblique pair is far below the head-on e
  // at the same normal speed (issue: 0.200 against 0.591 for a kc, phi_f, dt it does not state;
  // here kc = 0, phi_f = 0.05, dt = 1e-6 s, start gap 2 um: 0.1928 against 0.6309).
  const double head_on = luding::engine::replay(fig.o.s).restitution;
  INFO("head-on e at the same v_n: " << head_on);
  CHECK(f.restitution < 0.35 * head_on);
  check(make_oblique("mu 0.5, 45 deg, adhesive", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, false));
  check(make_oblique("mu 0.3, 80 deg, sliding", 1e3, 5, 0.0, 0.3, 0.8, v80, 80.0, 1e-6, false));
  check(make_oblique("hooke/hysteresis, 45 deg", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, false,
                     TangentialModel::history, 1.0, 1.0, 1.0, Code::liggghts_hysteresis));
}

TEST_CASE("real liggghts: oblique runs with tan_luding and against the wall match the replay", "[dem][real][oblique]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  const Oblique tl = make_oblique("tan_luding 45 deg adhesive", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, false,
                                  TangentialModel::tan_luding, 0.4, 0.5, 0.7);
  const luding::model::FrameOutcome code = check(tl);
  // The comparison can tell the models apart: the history replay of the same pair is far off.
  Oblique hist = tl;
  hist.o.tan = resolve_tangential(Code::liggghts_luding, {}, 0.5, tl.o.s.law.k1, tl.o.s.law.gamma_n);
  CHECK(std::fabs(luding::engine::replay_oblique_vv(hist.o).restitution_tangential - code.restitution_tangential) >
        1e-3);
  check(make_oblique("tan_luding 80 deg", 1e3, 5, 0.0, 0.3, 0.8, 0.2, 80.0, 1e-6, false, TangentialModel::tan_luding,
                     2.0 / 7.0, 1.0, 0.8));
  check(make_oblique("wall history 45 deg", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, true));
  check(make_oblique("wall tan_luding 80 deg", 1e3, 5, 0.5, 0.3, 0.8, 0.2, 80.0, 1e-6, true,
                     TangentialModel::tan_luding, 0.5, 0.5, 0.8));
}

namespace {
// b with the rolling model m and μ_r (its other rolling fields as b has them), `label` added to
// its name, the tangential parameters resolved again from them.
Oblique rolling(Oblique b, const std::string& label, RollingModel m, double mu_r) {
  b.scene.name += label;
  b.scene.in.oblique.rolling = m;
  b.scene.in.oblique.mu_r = mu_r;
  b.o.tan = resolve_tangential(Code::liggghts_luding, b.scene.in.oblique, b.scene.in.mu, b.o.s.law.k1,
                               b.o.s.law.gamma_n);
  return b;
}
Oblique with_rolling(Oblique b, RollingModel m, double mu_r) {
  return rolling(b, m == RollingModel::epsd2 ? ", rolling epsd2" : ", rolling cdt", m, mu_r);
}
}  // namespace

TEST_CASE("real liggghts: rolling_friction epsd2 and cdt match the replay", "[dem][real][oblique]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  for (const RollingModel m : {RollingModel::epsd2, RollingModel::cdt}) {
    const Oblique pair = make_oblique("pair 45 deg", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, false);
    const Oblique wall = make_oblique("wall 60 deg", 1e3, 5, 0.0, 0.4, 0.8, 0.3, 60.0, 1e-6, true);
    // Two equal spheres spin alike (ω_i − ω_j = 0): the pair checks that rolling stays silent.
    check(with_rolling(pair, m, 0.2));
    const luding::model::FrameOutcome a = check(with_rolling(wall, m, 0.3));
    // Against the wall the rolling torque acts: e_t moves off the value without it.
    const luding::model::CollisionResult none = luding::engine::replay_oblique_vv(wall.o);
    CHECK(std::fabs(a.restitution_tangential - none.restitution_tangential) > 1e-4);
  }
}

TEST_CASE("real liggghts: rolling_friction luding matches the replay", "[dem][real][oblique]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  // rolling_model_luding.h: kr = k1 k_R R*², dashpot γt c_R 2 sqrt(I_r kr), limit μ_r |Fn + kc δ − f0| R*.
  auto luding = [](Oblique b, double mu_r, double k_r, double c_r) {
    b.scene.in.oblique.roll_stiffness = k_r;
    b.scene.in.oblique.roll_visc = c_r;
    return rolling(b, ", rolling luding mu_r " + std::to_string(mu_r) + " k_R " + std::to_string(k_r),
                   RollingModel::luding, mu_r);
  };
  const Oblique pair = make_oblique("pair 45 deg", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, false);
  const Oblique wall = make_oblique("wall 60 deg", 1e3, 5, 0.5, 0.4, 0.8, 0.3, 60.0, 1e-6, true);
  // Two equal spheres spin alike (ω_i − ω_j = 0): the pair checks that rolling stays silent.
  check(luding(pair, 0.2, 0.5, 0.3));
  const luding::model::CollisionResult none = luding::engine::replay_oblique_vv(wall.o);
  // A spring that stays below the limit (with its dashpot) and one limited by μ_r.
  for (const auto& [mu_r, k_r] : {std::pair{1.0, 0.05}, std::pair{0.05, 1.0}}) {
    const luding::model::FrameOutcome a = check(luding(wall, mu_r, k_r, 0.3));
    CHECK(std::fabs(a.restitution_tangential - none.restitution_tangential) > 1e-4);
    // The dashpot acts while the spring holds (the soft spring) and not when μ_r limits it.
    const double dashpot = std::fabs(
        luding::engine::replay_oblique_vv(luding(wall, mu_r, k_r, 0.3).o).restitution_tangential -
        luding::engine::replay_oblique_vv(luding(wall, mu_r, k_r, 0.0).o).restitution_tangential);
    INFO("c_R 0.3 against 0: e_t moves by " << dashpot);
    WARN("rolling luding mu_r " << mu_r << " k_R " << k_r << ": e_t " << a.restitution_tangential << " (none "
                                << none.restitution_tangential << "), dashpot moves e_t by " << dashpot);
    if (k_r < 0.1) CHECK(dashpot > 1e-6);
  }
}

TEST_CASE("real liggghts: rolling_friction epsd matches the replay", "[dem][real][oblique]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  // rolling_model_epsd.h: kr = 2.25 kn μ_r² R*², limit μ_r |Fn| R*, dashpot c_R 2 sqrt(I_r kr).
  auto epsd = [](Oblique b, double mu_r, double c_r) {
    b.scene.in.oblique.roll_visc = c_r;
    return rolling(b, ", rolling epsd mu_r " + std::to_string(mu_r) + " c_R " + std::to_string(c_r),
                   RollingModel::epsd, mu_r);
  };
  const Oblique pair = make_oblique("pair 45 deg", 1e4, 5, 0.5, 0.5, 0.8, 1.0, 45.0, 6.4e-7, false);
  const Oblique wall = make_oblique("wall 60 deg", 1e3, 5, 0.5, 0.4, 0.8, 0.3, 60.0, 1e-6, true);
  check(epsd(pair, 0.2, 0.3));  // equal spheres: no relative spin, rolling silent
  const luding::model::CollisionResult none = luding::engine::replay_oblique_vv(wall.o);
  for (const double mu_r : {0.05, 0.3}) {
    const luding::model::FrameOutcome a = check(epsd(wall, mu_r, 0.3));
    const double dashpot = std::fabs(luding::engine::replay_oblique_vv(epsd(wall, mu_r, 0.3).o).restitution_tangential -
                                     luding::engine::replay_oblique_vv(epsd(wall, mu_r, 0.0).o).restitution_tangential);
    WARN("rolling epsd mu_r " << mu_r << ": e_t " << a.restitution_tangential << " (none "
                              << none.restitution_tangential << "), dashpot c_R 0.3 moves e_t by " << dashpot);
    CHECK(std::fabs(a.restitution_tangential - none.restitution_tangential) > 1e-4);
  }
}
