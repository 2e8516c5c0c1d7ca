// verify's process runner and output reading (app/verify_process.cpp, io/verify_scripts.cpp): exit
// codes, the time limit kills the job's group, N at a time, a missing executable; e from a dump.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>

#include "app/verify_process.hpp"
#include "io/verify_scripts.hpp"

using namespace luding;

namespace {
app::Job sh(const std::string& command) {
  return app::Job{{"sh", "-c", command}, std::filesystem::temp_directory_path().string(), "ludingcal-verify-test.log"};
}
}  // namespace

TEST_CASE("run_jobs: exit codes, the time limit, a missing executable, 2 at a time", "[app][verify]") {
  CHECK(!app::find_executable("sh").empty());
  CHECK(app::find_executable("/nonexistent/liggghts").empty());
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<app::JobResult> r =
      app::run_jobs({sh("exit 3"), sh("sleep 5"), app::Job{{"/nonexistent/code"}, ".", "x.log"}}, 2, 0.3);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r[0].exit_code == 3);
  CHECK(!r[0].timed_out);
  CHECK(r[1].timed_out);
  CHECK(r[1].exit_code == -1);
  CHECK(r[1].seconds < 2.0);  // killed at 0.3 s, not after the 5 s sleep
  CHECK(wall < 2.0);
  CHECK(r[2].error.find("no executable") != std::string::npos);
  // Four 0.3 s jobs two at a time: two rounds (about 0.6 s), not one (0.3 s) nor four (1.2 s).
  const auto t1 = std::chrono::steady_clock::now();
  const auto q = app::run_jobs({sh("sleep 0.3"), sh("sleep 0.3"), sh("sleep 0.3"), sh("sleep 0.3")}, 2, 10.0);
  const double two = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  for (const auto& x : q) CHECK(x.exit_code == 0);
  CHECK(two > 0.55);
  CHECK(two < 1.1);
}

TEST_CASE("real_restitution: e from the LIGGGHTS dump's last frame, stuck pairs give 0", "[app][verify]") {
  io::Phase a, b;
  for (io::Phase* p : {&a, &b}) {
    p->setup.r1 = 1e-3;
    p->setup.m1 = 1e-5;
    p->setup.m2 = 0.0;  // a wall
    p->setup.v0 = 0.5;
  }
  const std::string dump =
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS\n0 1\n0 1\n0 1\nITEM: ATOMS id z vz\n"
      "1 0.0011 -0.5\n2 0.0011 -0.5\nITEM: TIMESTEP\n900\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS\n0 1\n0 1\n"
      "0 1\nITEM: ATOMS id z vz\n1 0.00105 0.3\n2 0.00099 0.01\n";
  const std::vector<double> e = io::real_restitution(io::RealCode::liggghts, dump, {a, b});
  CHECK(e[0] == Approx(0.6).epsilon(1e-15));  // apart and separating: vz / v0
  CHECK(e[1] == 0.0);                         // still overlapping the wall: stuck, as the replay
  CHECK_THROWS(io::real_restitution(io::RealCode::liggghts, dump, {a, b, a}));
  CHECK(io::real_restitution(io::RealCode::yade, "noise\nR 0 0.00105 0.3\nR 1 0.00099 0.01\n", {a, b}) == e);
}
