// engine/placement.hpp: a helper starts on another CPU than its creator and, once settled, may
// run on every CPU of the process again (the kernel is asked; what it did is read back).
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>

#include "engine/placement.hpp"

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

using namespace luding;

#ifdef __linux__
TEST_CASE("a helper starts on the CPU after its creator's, then gets every CPU back", "[sweep]") {
  cpu_set_t process;
  CPU_ZERO(&process);
  REQUIRE(sched_getaffinity(0, sizeof process, &process) == 0);
  if (CPU_COUNT(&process) < 2) {
    WARN("one CPU allowed: nothing to spread");
    return;
  }
  const engine::Placement place;
  REQUIRE(place.origin() >= 0);
  std::atomic<bool> placed{false};
  int started_on = -1;
  cpu_set_t after;
  CPU_ZERO(&after);
  std::thread helper([&] {
    while (!placed.load()) std::this_thread::yield();
    started_on = sched_getcpu();  // still restricted to the one CPU it was sent to
    place.settle(placed);
    pthread_getaffinity_np(pthread_self(), sizeof after, &after);
  });
  place.start_elsewhere(helper, 0, placed);
  helper.join();
  CHECK(started_on >= 0);
  CHECK(started_on != place.origin());
  CHECK(CPU_EQUAL(&after, &process));
}
#endif

TEST_CASE("settle returns once placed is set, on any system", "[sweep]") {
  const engine::Placement place;
  std::atomic<bool> placed{false};
  bool ran = false;
  std::thread helper([&] {
    place.settle(placed);
    ran = true;
  });
  place.start_elsewhere(helper, 3, placed);  // any index: taken modulo the CPUs
  helper.join();
  CHECK(ran);
}
