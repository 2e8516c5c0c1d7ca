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

std::vector<Frame> frames(const std::string& dump) {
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
      in >> id >> out.back().x1 >> out.back().v1 >> id >> out.back().x2 >> out.back().v2;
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
