#include "common.hpp"

#include <unistd.h>
#include <iostream>

#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/output.hpp"
#include "io/plot.hpp"

namespace luding::cli {

namespace {
// Refused before anything is computed (exit 2), not after.
std::string plot_name_error(const std::string& s) {
  const auto ends = [&](const char* x) { return s.size() > 4 && s.compare(s.size() - 4, 4, x) == 0; };
  return ends(".svg") || ends(".png") ? "" : "must end in .svg or .png, got \"" + io::printable(s) + "\"";
}
}  // namespace

void add_output_options(CLI::App& app, OutputOptions& o, bool with_csv, bool with_plot) {
  app.add_option("-o,--output", o.output, "Write the result to FILE (atomically) instead of stdout")
      ->check(CLI::Validator([](std::string& s) { return s.empty() ? std::string("empty file name") : ""; }, "FILE"));
  if (with_plot)
    app.add_option("--plot", o.plot, "Also draw a plot into FILE.svg or FILE.png (needs gnuplot)")
        ->check(CLI::Validator([](std::string& s) { return plot_name_error(s); }, "FILE.svg|png"));
  if (with_csv) app.add_flag("--csv", o.csv, "Write CSV instead of JSON");
  app.add_flag("-q,--quiet", o.quiet, "No progress output on stderr");
}

void check_output_options(const OutputOptions& o) {
  if (o.plot.empty()) return;
  io::check_plot_file(o.plot);
  // One file for both would be overwritten by whichever comes second (links resolved).
  if (!o.output.empty() && io::same_file(o.output, o.plot))
    throw io::InputError("--plot", "\"" + io::printable(o.plot) + "\" is the file -o writes too (\"" +
                                       io::printable(o.output) + "\"); give two files");
}

void add_solver_options(CLI::App& app, SolverOverrides& o) {
  app.add_option("--method", o.method, "Solver: auto, exact, verlet or a GSL stepper (rk8pd, rkf45, msbdf, ...)");
  app.add_option("--rel-tol", o.rel_tol, "GSL relative tolerance (scaled variables)");
  app.add_option("--abs-tol", o.abs_tol, "GSL absolute tolerance (scaled variables)");
}

void apply(const SolverOverrides& o, io::Case& c) { io::override_solver(c, o.method, o.rel_tol, o.abs_tol); }

bool stderr_is_terminal() {
  static const bool tty = ::isatty(2);
  return tty;
}

std::string dump(const nlohmann::json& j) { return io::result_text(j); }  // no NaN / inf as null

io::Output open_output(const OutputOptions& o) {
  check_output_options(o);
  return o.output.empty() ? io::Output::standard_output() : io::Output(o.output);
}

void emit(const OutputOptions& o, const std::string& text) {
  io::Output out = open_output(o);
  out.write(text);
  out.commit();
}

int guarded(const std::function<void()>& body) {
  try {
    body();
    // Whatever a command printed through std::cout must have reached its destination.
    if (!std::cout.flush()) throw std::runtime_error("cannot write stdout");
    return 0;
  } catch (const io::InputError& e) {
    std::cerr << "ludingcal: error: " << io::printable_message(e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ludingcal: error: " << io::printable_message(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {  // with the reserve of main.cpp freed, this much still fits
    std::cerr << "ludingcal: failed: out of memory (a result or input too large for the memory available)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ludingcal: failed: " << io::printable_message(e.what()) << "\n";
    return 1;
  }
}

void progress(const OutputOptions& o, const std::string& what, std::size_t done, std::size_t total,
              std::size_t& shown) {
  if (o.quiet) return;
  if (stderr_is_terminal()) {
    std::cerr << "\r" << what << " " << done << "/" << total << (done == total ? "\n" : "") << std::flush;
  } else if (const std::size_t tenths = 10 * done / total; tenths > shown) {
    shown = tenths;
    std::cerr << what << " " << done << "/" << total << "\n";  // logs: one line per 10 %
  }
}

}  // namespace luding::cli
