#pragma once
// The run of each row of the command table (table.cpp); one file each (run_*.cpp).
#include <string>
#include <vector>

#include "app/command.hpp"
#include "io/error.hpp"
#include "io/text.hpp"

namespace luding::app {

// `curve --points`: dense points per vertex interval are in [0, kMaxCurveDensity]; the dense
// points are held in memory (48 bytes each), so points × vertex intervals is capped by
// kMaxCurvePoints.
inline constexpr int kMaxCurveDensity = 100000;
inline constexpr std::size_t kMaxCurvePoints = 2000000;

Reply run_curve(const Request& r);
Reply run_collide(const Request& r);
Reply run_sweep(const Request& r);
Reply run_fit(const Request& r);
Reply run_synth(const Request& r);
Reply run_check(const Request& r);
Reply run_params(const Request& r);
Reply run_export(const Request& r);
Reply run_verify(const Request& r);

std::string export_footer();                    // "Codes: ..." under `export --help`

// Runs f; an io::InputError gets " (in SOURCE)" after its reason when the request names a file.
template <class F>
auto in_source(const Request& r, F&& f) {
  try {
    return f();
  } catch (const io::InputError& e) {
    if (r.source.empty()) throw;
    throw io::InputError(e.path(), e.message() + " (in " + io::printable(r.source) + ")");
  }
}

// The case of a request with the command's needs; `solver`: then the overrides of the request's
// --method / --rel-tol / --abs-tol and the solver's limits (io::override_solver).
io::Case read_case(const Request& r, const io::Needs& needs, bool solver);

}  // namespace luding::app
