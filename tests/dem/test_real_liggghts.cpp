// The real LIGGGHTS-PUBLIC 3.8.0 binary (Debian `liggghts`) on two-sphere collisions: each
// scene's input is the ludingcal export pasted into a driver script; the replay must match the
// code's velocities to 1e-12 at every dumped step and its restitution after separation.
// Skipped (with a message) when `liggghts` is not on PATH.
#include <catch2/catch.hpp>

#include "real_runs.hpp"
#include "scenes.hpp"
#include "engine/replay.hpp"

using namespace luding::dem;

namespace {
using real_runs::num;

std::string driver(const Scene& s, long steps, long every) {
  const ReplaySetup& p = s.setup;
  const double x2 = p.x1 + p.r1 + p.r2 + p.start_gap;
  return "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
         "communicate single vel yes\nregion box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box\n"
         "create_box 1 box\nneighbor 0.0005 bin\n" +
         export_text(s.in) + "create_atoms 1 single " + num(p.x1) + " 0 0 units box\n" + "create_atoms 1 single " +
         num(x2) + " 0 0 units box\n" + "set atom 1 diameter " + num(2 * p.r1) + " density 2500 vx " + num(0.5 * p.v0) +
         "\nset atom 2 diameter " + num(2 * p.r2) + " density 2500 vx " + num(-0.5 * p.v0) +
         "\nfix integr all nve/sphere\ndump d all custom " + std::to_string(every) +
         " out.dump id x vx\ndump_modify d format \"%d %.17g %.17g\" sort id\nrun " + std::to_string(steps) + "\n";
}

struct Frame {
  long step;
  double x1, v1, x2, v2;
};

// The frames of a dump of `atoms` atoms: id x vx per atom (two), or id z vz (one: in x1, v1).
std::vector<Frame> frames(const std::string& dump, int atoms = 2) {
  std::vector<Frame> out;
  std::istringstream in(dump);
  std::string line;
  while (std::getline(in, line)) {
    if (line == "ITEM: TIMESTEP") {
      Frame f{};
      in >> f.step;
      out.push_back(f);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 && !out.empty()) {
      int id;
      in >> id >> out.back().x1 >> out.back().v1;
      if (atoms == 2) in >> id >> out.back().x2 >> out.back().v2;
    }
  }
  return out;
}

void check_scene(const Scene& s) {
  INFO(s.name);
  const ReplayResult whole = luding::engine::replay_result(s.setup);
  const long steps = whole.steps + 5;
  real_runs::Scratch dir("liggghts");
  REQUIRE(real_runs::run_script(dir, "in.scene", driver(s, steps, 10), "liggghts -in in.scene -echo none -log none") ==
          0);
  const std::vector<Frame> fr = frames(real_runs::read(dir.file("out.dump")));
  REQUIRE(fr.size() == std::size_t(steps / 10 + 1));
  double worst = 0.0;
  for (const Frame& f : fr) {
    const Kinematics k = replay_steps(s.setup, f.step);
    worst = std::fmax(worst, std::fmax(std::fabs(k.v1 - f.v1), std::fabs(k.v2 - f.v2)));
  }
  INFO("largest velocity difference " << worst << " m/s over " << fr.size() << " frames");
  CHECK(worst <= 1e-12);
  const Kinematics end = replay_steps(s.setup, steps);
  CHECK(end.v2 - end.v1 == Approx(whole.exit_velocity).epsilon(1e-12));
  CHECK(whole.restitution > 0.0);  // every scene separates
}
}  // namespace

TEST_CASE("real liggghts: model luding and hooke/hysteresis two-sphere runs match the replay", "[dem][real]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  const Scene scenes[] = {
      make_scene("luding damped, adhesive, dt 6.4e-7", Code::liggghts_luding, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 6.4e-7,
                 0),
      make_scene("luding coarse dt 4e-6, gap", Code::liggghts_luding, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 4e-6, 1e-6),
      make_scene("luding f0 = -1e-3 N", Code::liggghts_luding, 1e4, 5, 0.2, 0.05, -1e-3, 0.7, 0.5, 1e-6, 0),
      make_scene("luding limitForce on, kc = 0", Code::liggghts_luding, 1e4, 3, 0, 0.05, 0, 0.3, 1.0, 6.4e-7, 0, true),
      make_scene("luding beyond delta*", Code::liggghts_luding, 1e3, 2, 0.5, 0.01, 0, 0.9, 2.0, 1e-6, 0),
      make_scene("hooke/hysteresis, k1 via youngsModulus", Code::liggghts_hysteresis, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0,
                 6.4e-7, 0)};
  for (const Scene& s : scenes) check_scene(s);
}

namespace {
// A sphere falling along -z onto the export's wall, the plane z = 0 (replay x = -z); `mesh`: the
// export's commented STL alternative in place of the primitive, with a square of two facets.
std::string wall_driver(const Scene& s, long steps, bool mesh) {
  const ReplaySetup& p = s.setup;
  std::string text = export_text(s.in);
  if (mesh) {
    const std::size_t a = text.find("fix wall all wall/gran"), b = text.find('\n', a);
    text.erase(a, b + 1 - a);
    for (const char* line : {"# fix cad", "# fix wall"}) text.replace(text.find(line), 2, "");
  }
  return "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
         "communicate single vel yes\nregion box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box\n"
         "create_box 1 box\nneighbor 0.0005 bin\n" +
         text + "create_atoms 1 single 0 0 " + num(p.r1 + p.start_gap) + " units box\nset atom 1 diameter " +
         num(2 * p.r1) + " density 2500 vz " + num(-p.v0) +
         "\nfix integr all nve/sphere\ndump d all custom 10 out.dump id z vz\n"
         "dump_modify d format \"%d %.17g %.17g\"\nrun " +
         std::to_string(steps) + "\n";
}

const char* kSquare =
    "solid s\nfacet normal 0 0 1\nouter loop\nvertex -0.009 -0.009 0\nvertex 0.009 -0.009 0\nvertex 0.009 0.009 0\n"
    "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0.009 -0.009 0\nvertex 0.009 0.009 0\n"
    "vertex -0.009 0.009 0\nendloop\nendfacet\nendsolid s\n";
}  // namespace

TEST_CASE("real liggghts: the export's wall (primitive and mesh) matches the sphere-wall replay", "[dem][real]") {
  REAL_RUNS_NEED_BINARY("liggghts");
  // Gap 0: the sphere starts touching the wall, where LIGGGHTS' wall (unlike a sphere pair) is in
  // contact and applies its dashpot in the run setup (Params::touch_is_contact); without that rule
  // the replay's e was 2e-3 off (found by `ludingcal verify`).
  for (const double gap : {1e-7, 0.0})
  for (const bool mesh : {false, true}) {
    const Scene s = make_scene("luding sphere-wall", Code::liggghts_luding, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 6.4e-7,
                               gap, true, true);
    const ReplayResult whole = luding::engine::replay_result(s.setup);
    const long steps = whole.steps + 5;
    INFO((mesh ? "mesh/surface" : "primitive zplane") << ", start gap " << gap);
    real_runs::Scratch dir("liggghts-wall");
    real_runs::write(dir.file("wall.stl"), kSquare);
    REQUIRE(real_runs::run_script(dir, "in.wall", wall_driver(s, steps, mesh),
                                  "liggghts -in in.wall -echo none -log none") == 0);
    const std::vector<Frame> fr = frames(real_runs::read(dir.file("out.dump")), 1);
    REQUIRE(fr.size() == std::size_t(steps / 10 + 1));
    double worst = 0.0;
    for (const Frame& f : fr) worst = std::fmax(worst, std::fabs(replay_steps(s.setup, f.step).v1 + f.v1));
    INFO("largest velocity difference " << worst << " m/s over " << fr.size() << " frames");
    CHECK(worst <= 1e-12);
    CHECK(-fr.back().v1 / s.setup.v0 == Approx(-whole.restitution).epsilon(1e-12));
  }
}
