// The real Yade 2023.02a binary (Debian `yade`, LudingMat) on two-sphere and sphere-wall
// collisions: each scene's material and engines are the ludingcal export pasted into one batch
// script (one Yade start for all scenes); the leapfrog replay must match Yade's mid-step
// velocities to 1e-12 at every printed step. Skipped (with a message) when `yade` is absent.
#include <catch2/catch.hpp>

#include "real_runs.hpp"
#include "scenes.hpp"
#include "engine/replay.hpp"

using namespace luding::dem;

namespace {
using real_runs::num;

// One scene: reset, the export (with its wall at z = 0 for a sphere-wall scene), the bodies, then `chunks` runs of `every` steps, each printed.
std::string block(const Scene& s, int id, long chunks, long every) {
  const ReplaySetup& p = s.setup;
  const double x2 = p.x1 + p.r1 + (p.m2 == 0.0 ? 0.0 : p.r2) + p.start_gap;
  const double share1 = p.m2 == 0.0 ? 1.0 : p.m2 / (p.m1 + p.m2);
  std::string b = "O.reset()\n" + export_text(s.in);
  if (p.m2 == 0.0) {  // the export's wall, the plane z = 0: the sphere falls onto it along -z (replay x = -z)
    b += "a = O.bodies.append(sphere((0,0," + num(x2 - p.x1) + "), " + num(p.r1) + ", material=mat))\nb = wallId\n";
    b += "O.bodies[a].state.vel = (0,0," + num(-p.v0) + ")\n";
  } else {
    b += "a = O.bodies.append(sphere((" + num(p.x1) + ",0,0), " + num(p.r1) + ", material=mat))\n";
    b += "b = O.bodies.append(sphere((" + num(x2) + ",0,0), " + num(p.r2) + ", material=mat))\n";
    b += "O.bodies[a].state.vel = (" + num(p.v0 * share1) + ",0,0)\n";
    b += "O.bodies[b].state.vel = (" + num(-p.v0 * (1.0 - share1)) + ",0,0)\n";
  }
  const std::string v = p.m2 == 0.0 ? "repr(-O.bodies[a].state.vel[2]), repr(-O.bodies[b].state.vel[2])"
                                     : "repr(O.bodies[a].state.vel[0]), repr(O.bodies[b].state.vel[0])";
  b += "for i in range(" + std::to_string(chunks) + "):\n    O.run(" + std::to_string(every) +
       ", True)\n    print('V', " + std::to_string(id) + ", O.iter, " + v + ")\n";
  return b;
}
}  // namespace

TEST_CASE("real yade: LudingMat two-sphere and sphere-wall runs match the leapfrog replay", "[dem][real]") {
  REAL_RUNS_NEED_BINARY("yade");
  const Scene scenes[] = {
      make_scene("damped, adhesive, dt 6.4e-7", Code::yade, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 6.4e-7, 0),
      make_scene("coarse dt 4e-6, gap 1e-6", Code::yade, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 4e-6, 1e-6),
      make_scene("strong adhesion kc = k1, slow", Code::yade, 1e4, 5, 1.0, 0.05, 0, 0.9, 0.2, 1e-6, 0),
      make_scene("beyond delta*", Code::yade, 1e3, 2, 0.5, 0.01, 0, 0.9, 2.0, 1e-6, 0),
      make_scene("sphere-wall: delta* = 0", Code::yade, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 6.4e-7, 1e-7, false, true)};
  const long every = 10;
  std::vector<long> chunks;
  std::string script = "import math\n";
  for (std::size_t i = 0; i < std::size(scenes); ++i) {
    chunks.push_back(luding::engine::replay_result(scenes[i].setup).steps / every + 2);
    script += block(scenes[i], int(i), chunks.back(), every);
  }
  real_runs::Scratch dir("yade");
  REQUIRE(real_runs::run_script(dir, "scenes.py", script + "import sys\nsys.exit(0)\n", "yade -n -x scenes.py") == 0);
  const auto rows = real_runs::tagged(real_runs::read(dir.file("run.log")), "V ");
  for (std::size_t i = 0; i < std::size(scenes); ++i) {
    INFO(scenes[i].name);
    double worst = 0.0;
    long seen = 0;
    for (const auto& r : rows) {
      if (r.size() != 4 || long(r[0]) != long(i)) continue;
      const Kinematics k = replay_steps(scenes[i].setup, long(r[1]));
      worst = std::fmax(worst, std::fmax(std::fabs(k.v1 - r[2]), std::fabs(k.v2 - r[3])));
      ++seen;
    }
    INFO("largest velocity difference " << worst << " m/s over " << seen << " prints");
    CHECK(seen == chunks[i]);
    CHECK(worst <= 1e-12);
  }
}
