#include "gsl_handles.hpp"

#include <gsl/gsl_errno.h>

#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "collide.hpp"

namespace luding::integrate {

namespace {
struct NamedStepper {
  const char* name;
  const gsl_odeiv2_step_type* const* type;  // GSL's types are globals: take their address
};
// In the order of Stepper.
const std::vector<NamedStepper>& table() {
  static const std::vector<NamedStepper> t = {
      {"rk2", &gsl_odeiv2_step_rk2},       {"rk4", &gsl_odeiv2_step_rk4},       {"rkf45", &gsl_odeiv2_step_rkf45},
      {"rkck", &gsl_odeiv2_step_rkck},     {"rk8pd", &gsl_odeiv2_step_rk8pd},   {"msadams", &gsl_odeiv2_step_msadams},
      {"msbdf", &gsl_odeiv2_step_msbdf},   {"rk4imp", &gsl_odeiv2_step_rk4imp}, {"rk2imp", &gsl_odeiv2_step_rk2imp},
      {"rk1imp", &gsl_odeiv2_step_rk1imp}, {"bsimp", &gsl_odeiv2_step_bsimp}};
  return t;
}
const NamedStepper& row(Stepper s) { return table().at(static_cast<std::size_t>(s)); }
}  // namespace

std::vector<std::string> gsl_steppers() {
  std::vector<std::string> names;
  for (const NamedStepper& s : table()) names.emplace_back(s.name);
  return names;
}

const char* stepper_name(Stepper s) { return row(s).name; }

std::optional<Stepper> stepper_by_name(std::string_view name) {
  for (std::size_t i = 0; i < table().size(); ++i)
    if (name == table()[i].name) return static_cast<Stepper>(i);
  return std::nullopt;
}

namespace detail {

const gsl_odeiv2_step_type* stepper_type(Stepper s) { return *row(s).type; }

Driver make_driver(const gsl_odeiv2_system* sys, const gsl_odeiv2_step_type* type, double h0, double abs_tol,
                   double rel_tol) {
  Driver d(gsl_odeiv2_driver_alloc_y_new(sys, type, h0, abs_tol, rel_tol));
  if (!d || !d->s || !d->c || !d->e) throw std::runtime_error("GSL: cannot allocate an odeiv2 driver");
  return d;
}

gsl_odeiv2_driver* pooled_driver(int slot, const gsl_odeiv2_system* sys, const gsl_odeiv2_step_type* type, double h0,
                                 double abs_tol, double rel_tol) {
  struct Entry {
    Driver d;
    const gsl_odeiv2_step_type* type = nullptr;
    size_t dim = 0;
    double abs_tol = 0.0, rel_tol = 0.0;
  };
  thread_local Entry pool[2];
  Entry& e = pool[slot];
  if (!e.d || e.type != type || e.dim != sys->dimension || e.abs_tol != abs_tol || e.rel_tol != rel_tol) {
    e.d.reset();
    e.d = make_driver(sys, type, h0, abs_tol, rel_tol);
    e.type = type;
    e.dim = sys->dimension;
    e.abs_tol = abs_tol;
    e.rel_tol = rel_tol;
    return e.d.get();
  }
  e.d->sys = sys;  // the driver only keeps the pointer; step, control and evolve take it per call
  int st = gsl_odeiv2_driver_reset(e.d.get());
  if (st == GSL_SUCCESS) st = gsl_odeiv2_driver_reset_hstart(e.d.get(), h0);
  if (st != GSL_SUCCESS) throw_gsl("odeiv2_driver_reset", st, "pooled driver");
  return e.d.get();
}

void silence_gsl_errors() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

void throw_gsl(const char* what, int status, const std::string& context) {
  throw std::runtime_error(std::string("GSL ") + what + ": " + gsl_strerror(status) + " (" + context + ")");
}

}  // namespace detail
}  // namespace luding::integrate
