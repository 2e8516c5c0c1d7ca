// Work-precision benchmark of the collision engines (docs/benchmarks.md): every method on the
// fixed case set, errors against the exact solver, time per collision by a min-of-N loop.
//   bench_work_precision [--quick] [--out DIR] [--repeats N] [--batch SECONDS] [--no-grid]
//                        [--no-extended] [--budget SECONDS] [--wall]
// Costs are thread CPU time per collision (--wall: steady_clock wall time); both are recorded.
// Writes DIR/work_precision.json, DIR/work_precision*.dat and DIR/work_precision.gp (gnuplot).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "integrate/collide.hpp"
#include "report.hpp"
#include "results.hpp"

namespace lb = luding::bench;

namespace {

lb::RunPlan full_plan(bool quick, bool extended) {
  lb::RunPlan p;
  if (quick) {
    p.steppers = {"rk8pd", "rkf45"};
    p.tolerances = {1e-6, 1e-10};
    p.verlet_n = {50, 500};
    return p;
  }
  p.steppers = luding::integrate::gsl_steppers();
  for (double t = 1e-3; t > 0.5e-13; t /= 10) p.tolerances.push_back(t);
  p.verlet_n = {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000};
  if (extended) p.verlet_extended = {3e4, 1e5, 3e5, 1e6};
  return p;
}

// Reference of a case: the exact solver for head-on ones, the tightest rk8pd run for the oblique
// one (no closed form exists; its errors below ~1e-12 are not resolved).
lb::CaseResult reference(const lb::Case& c) {
  lb::CaseResult r{c, "exact", {}, lb::closed_form(c), {}, {}};
  if (c.head_on) {
    r.ref = luding::engine::collide(c.law, c.scene, lb::exact_config());
    if (r.closed) r.exact_vs_closed = lb::compare(r.ref, *r.closed);
  } else {
    r.ref_method = "rk8pd rel_tol 1e-14 abs_tol 1e-18";
    r.ref = luding::engine::collide(c.law, c.scene, lb::gsl_config("rk8pd", 1e-14, 1e-18));
  }
  return r;
}

// Runs are ordered from cheap to precise per method: once one point of a method is slower than
// the budget (also a failed one, e.g. on a time limit), the more precise ones are skipped. A quick
// failure does not stop the series: it is recorded and the next tolerance runs.
void run_case(lb::CaseResult& cr, const lb::RunPlan& plan, const lb::Options& o) {
  std::string slow_method;
  for (const lb::Run& run : lb::plan_runs(plan, cr.c.head_on)) {
    if (run.method == slow_method) {
      lb::Point skipped;
      skipped.run = run;
      skipped.failure = "skipped: a less precise point of this method exceeded the time budget";
      cr.points.push_back(skipped);
      continue;
    }
    lb::Point p = lb::measure(cr.c, run, cr.ref, o.timing);
    if (std::max(p.first_call_seconds, p.time.min) > o.budget_seconds) slow_method = run.method;
    std::fprintf(stderr, "  %-18s %-8s %-8.3g %10.3e s (cpu %10.3e s)  err %.2e%s%s\n", cr.c.name.c_str(),
                 run.method.c_str(), run.param, p.time.min, p.time.cpu_min, p.err.combined,
                 p.ok() ? "" : "  FAILED: ", p.failure.c_str());
    cr.points.push_back(p);
  }
}

lb::Options parse(int argc, char** argv) {
  lb::Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick")
      o.quick = true;
    else if (a == "--out")
      o.out_dir = next();
    else if (a == "--repeats")
      o.timing.repeats = std::atoi(next());
    else if (a == "--batch")
      o.timing.min_batch_seconds = std::atof(next());
    else if (a == "--budget")
      o.budget_seconds = std::atof(next());
    else if (a == "--no-grid")
      o.grid = false;
    else if (a == "--no-extended")
      o.extended = false;
    else if (a == "--wall")
      o.cpu_metric = false;
    else
      throw std::invalid_argument("unknown option " + a);
  }
  if (o.quick) o.timing = {0.002, 2, 0.1}, o.grid = false, o.budget_seconds = 0.05;
  if (o.timing.repeats < 1) throw std::invalid_argument("--repeats must be >= 1");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const lb::Options o = parse(argc, argv);
    const std::string load_before = lb::load_average();
    std::vector<lb::CaseResult> cases;
    const lb::RunPlan plan = full_plan(o.quick, o.extended);
    for (const lb::Case& c : lb::standard_cases()) {
      if (o.quick && c.name != "adhesive" && c.name != "oblique") continue;
      cases.push_back(reference(c));
      run_case(cases.back(), plan, o);
    }
    std::vector<lb::GridPoint> grid;
    if (o.grid) grid = lb::run_grid(o);
    const lb::Summary s = lb::summarize(cases, grid, o.cpu_metric);
    lb::write_report(o, cases, grid, s, load_before);
    lb::print_summary(s);
    // Smoke test (ctest bench/work_precision_quick): every point ran and exact matches the closed forms.
    int failed = 0;
    for (const lb::CaseResult& cr : cases)
      for (const lb::Point& p : cr.points) failed += !p.ok() && p.failure.rfind("skipped", 0) != 0;
    if (o.quick && (failed > 0 || !(s.exact_err_closed <= 1e-12))) {
      std::fprintf(stderr, "bench_work_precision --quick: %d failed points, exact vs closed forms %.2e\n", failed,
                   s.exact_err_closed);
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_work_precision: %s\n", e.what());
    return 1;
  }
}
