#pragma once
// RAII for the GSL odeiv2 handles and the table of steppers selectable by name.
#include <gsl/gsl_odeiv2.h>

#include <memory>
#include <string>

#include "collide.hpp"

namespace luding::integrate::detail {

struct DriverDeleter {
  void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); }
};
using Driver = std::unique_ptr<gsl_odeiv2_driver, DriverDeleter>;

// GSL's stepper type of a Stepper.
const gsl_odeiv2_step_type* stepper_type(Stepper s);

// A driver (stepper + y_new control + evolve, linked as msadams/msbdf require), never null.
Driver make_driver(const gsl_odeiv2_system* sys, const gsl_odeiv2_step_type* type, double h0, double abs_tol,
                   double rel_tol);

// A driver kept alive across collisions on this thread (slot 0: the main loop, 1: event
// re-integration), re-allocated only when the stepper, dimension or tolerances change: allocating
// two drivers per collision was ~5 % of its cost. Re-pointed at `sys` and reset on every call;
// valid until the next call with the same slot on this thread (one collision at a time).
gsl_odeiv2_driver* pooled_driver(int slot, const gsl_odeiv2_system* sys, const gsl_odeiv2_step_type* type, double h0,
                                 double abs_tol, double rel_tol);

// Turns GSL's abort-on-error handler off once per process: the engine checks every return code
// itself, and GSL stays inside integrate/ (no caller has to remember it).
void silence_gsl_errors();

// "GSL <function>: <gsl_strerror(status)>" with context, as a std::runtime_error.
[[noreturn]] void throw_gsl(const char* what, int status, const std::string& context);

}  // namespace luding::integrate::detail
