#include "replay.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "model/time_step.hpp"
#include "runner.hpp"

namespace luding::dem {

namespace {
constexpr double kMaxSteps = 1e9;  // hard bound on one replay (a step is a few ns)

template <Code C>
struct Steps {
  static Kinematics run(const ReplaySetup& s, long n) {
    Runner<C> r(s);
    for (long i = 0; i < n; ++i) r.step();
    return r.kinematics();
  }
};
}  // namespace

void check_setup(const ReplaySetup& s) {
  const bool ok = s.law.k1 > 0.0 && s.law.kp > s.law.k1 && s.m1 > 0.0 && s.m2 >= 0.0 && s.r1 > 0.0 && s.v0 > 0.0 &&
                  s.dt > 0.0 && std::isfinite(s.dt) && s.start_gap >= 0.0;
  if (!ok) throw std::invalid_argument("dem replay: needs k1 > 0, kp > k1, masses > 0, v0 > 0, dt > 0, start_gap >= 0");
  const double approach = s.start_gap / (s.v0 * s.dt);
  const double contact = s.max_periods * contact_period(s, s.law.k1) / s.dt;
  if (!(approach + contact < kMaxSteps)) {
    char n[32];
    std::snprintf(n, sizeof n, "%.3g", approach + contact);  // a short count (never 300 digits or -nan)
    throw std::invalid_argument(std::string("dem replay: ") + (n[0] == '-' && n[1] == 'n' ? n + 1 : n) +
                                " steps needed (start_gap/(v0 dt) + 100 t_c/dt) exceeds 1e9; raise dt");
  }
}

double effective_mass(const ReplaySetup& s) { return s.m2 == 0.0 ? s.m1 : s.m1 * s.m2 / (s.m1 + s.m2); }

double contact_period(const ReplaySetup& s, double k) { return model::contact_period(effective_mass(s), k); }

Kinematics replay_steps(const ReplaySetup& s, long n) {
  check_setup(s);
  return dispatch<Steps>(s.law.code, s, n);
}

}  // namespace luding::dem
