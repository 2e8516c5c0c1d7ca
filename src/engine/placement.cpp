#include "placement.hpp"

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace luding::engine {

#ifdef __linux__
Placement::Placement() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return;
  for (int c = 0; c < CPU_SETSIZE && count_ < int(sizeof cpus_ / sizeof cpus_[0]); ++c)
    if (CPU_ISSET(c, &allowed)) cpus_[count_++] = c;
  here_ = sched_getcpu();
  usable_ = count_ > 1 && here_ >= 0;
}

void Placement::start_elsewhere(std::thread& helper, unsigned index, std::atomic<bool>& placed) const {
  if (usable_) {
    int at = 0;
    while (at < count_ && cpus_[at] != here_) ++at;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpus_[(at + 1 + int(index)) % count_], &one);
    pthread_setaffinity_np(helper.native_handle(), sizeof one, &one);  // a failure only loses the hint
  }
  placed.store(true, std::memory_order_release);
}

void Placement::settle(const std::atomic<bool>& placed) const {
  while (!placed.load(std::memory_order_acquire)) std::this_thread::yield();
  if (!usable_) return;
  cpu_set_t all;
  CPU_ZERO(&all);
  for (int i = 0; i < count_; ++i) CPU_SET(cpus_[i], &all);
  pthread_setaffinity_np(pthread_self(), sizeof all, &all);
}
#else
Placement::Placement() = default;
void Placement::start_elsewhere(std::thread&, unsigned, std::atomic<bool>& placed) const { placed = true; }
void Placement::settle(const std::atomic<bool>& placed) const {
  while (!placed.load()) std::this_thread::yield();
}
#endif

}  // namespace luding::engine
