#pragma once
// The contact period and the fixed step of the Verlet baseline and the DEM replays
// (docs/integrator.md §7, docs/dialects.md "Replay").
#include <cmath>

namespace luding::model {

// Half the period of the undamped oscillator m* δ'' = −k δ: t_c = π √(m*/k).
inline double contact_period(double m_eff, double k) { return M_PI * std::sqrt(m_eff / k); }

// MercuryDPM's computeTimeStep: t_c/50 on kp (HelperFunctionsUnitTest, tests/dem/test_mercury.cpp).
// The default N of the Verlet baseline, the fit's advice and the exports' time-step advice.
inline constexpr double kMercuryStepsPerPeriod = 50.0;

// The fixed step: `dt` when given (> 0), else t_c/N on the un/reloading stiffness kp, as
// MercuryDPM's computeTimeStep (N = kMercuryStepsPerPeriod there).
inline double fixed_step(double dt, double steps_per_period, double m_eff, double kp) {
  return dt > 0.0 ? dt : contact_period(m_eff, kp) / steps_per_period;
}

}  // namespace luding::model
