#include "report.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "json_writer.hpp"

namespace luding::bench {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "";
}

void errors(JsonWriter& j, const Errors& e) {
  j.field("err_e", e.e);
  j.field("err_tc", e.tc);
  j.field("err_dmax", e.dmax);
  j.field("err", e.combined);
  j.field("same_outcome", e.same_outcome);
}

void point(JsonWriter& j, const Point& p) {
  j.begin_object(true);
  j.field("method", p.run.method);
  j.field("param", p.run.param);
  if (p.run.method != "exact" && p.run.method != "verlet") j.field("abs_tol", p.run.config.abs_tol);
  if (p.run.extended) j.field("extended", true);
  if (!p.ok()) {
    j.field("failure", p.failure);
  } else {
    j.field("seconds", p.time.min);
    j.field("seconds_median", p.time.median);
    j.field("cpu_seconds", p.time.cpu_min);
    j.field("calls_per_batch", p.time.calls);
    j.field("batches", p.time.batches);
    errors(j, p.err);
    j.field("steps", p.steps);
    j.field("rhs_evaluations", p.rhs_evaluations);
    j.field("events", p.events);
  }
  j.end_object();
}

void case_result(JsonWriter& j, const CaseResult& cr) {
  j.begin_object();
  j.field("name", cr.c.name);
  j.field("description", cr.c.description);
  j.field("reference", cr.ref_method);
  j.key("reference_values");
  j.begin_object(true);
  j.field("restitution", cr.ref.restitution);
  j.field("stuck", cr.ref.stuck);
  j.field("contact_time", cr.ref.contact_time);
  j.field("max_overlap", cr.ref.max_overlap);
  j.field("events", static_cast<long>(cr.ref.events.size()));
  j.end_object();
  if (cr.closed) {
    j.key("exact_vs_closed_form");
    j.begin_object(true);
    errors(j, cr.exact_vs_closed);
    j.end_object();
  }
  j.key("points");
  j.begin_array();
  for (const Point& p : cr.points) point(j, p);
  j.end_array();
  j.end_object();
}

void summary(JsonWriter& j, const Summary& s) {
  j.begin_object();
  j.field("exact_err_vs_closed_forms", s.exact_err_closed);
  j.key("aggregates");
  j.begin_array();
  for (const Aggregate& a : s.aggregates) {
    j.begin_object(true);
    j.field("method", a.method), j.field("param", a.param), j.field("complete", a.complete);
    j.field("cases", static_cast<long>(a.cases)), j.field("failures", static_cast<long>(a.failures));
    j.field("time_mean", a.time_mean), j.field("time_max", a.time_max), j.field("err_max", a.err_max);
    j.field("err_e_max", a.err_e_max);
    if (a.err_oblique >= 0.0) j.field("err_oblique", a.err_oblique), j.field("time_oblique", a.time_oblique);
    j.end_object();
  }
  j.end_array();
  j.key("case_costs");
  j.begin_array();
  for (const CaseCosts& k : s.case_costs) {
    j.begin_object(true);
    j.field("case", k.case_name), j.field("exact", k.exact), j.field("rk8pd_1e-10", k.gsl);
    j.field("verlet_50", k.verlet50), j.field("rk8pd_err_e", k.gsl_err_e), j.field("rk8pd_err", k.gsl_err);
    j.field("verlet_50_err", k.verlet50_err);
    j.end_object();
  }
  j.end_array();
  j.key("equal_accuracy");
  j.begin_array();
  for (const EqualAccuracy& q : s.equal_accuracy) {
    j.begin_object(true);
    j.field("case", q.case_name), j.field("target", q.target), j.field("gsl_method", q.gsl_method);
    j.field("gsl_rel_tol", q.gsl_tol), j.field("gsl_seconds", q.gsl_time), j.field("verlet_n", q.verlet_n);
    j.field("verlet_seconds", q.verlet_time), j.field("verlet_extrapolated", q.verlet_extrapolated);
    j.field("ratio", q.ratio);
    j.end_object();
  }
  j.end_array();
  j.key("recommendations");
  j.begin_array();
  for (const Recommendation& r : s.recommendations) {
    j.begin_object(true);
    j.field("target", r.target), j.field("stepper", r.stepper), j.field("rel_tol", r.rel_tol);
    j.field("time_mean", r.time_mean);
    j.end_object();
  }
  j.end_array();
  j.field("grid_time_spread_exact", s.grid_spread_exact);
  j.field("grid_time_spread_rk8pd", s.grid_spread_gsl);
  j.field("grid_time_spread_verlet", s.grid_spread_verlet);
  j.end_object();
}

}  // namespace

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return in ? a + " " + b + " " + c : "";
}

void write_report(const Options& o, const std::vector<CaseResult>& cases, const std::vector<GridPoint>& grid,
                  const Summary& s, const std::string& load_before) {
  const std::string path = o.out_dir + "/work_precision.json";
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  JsonWriter j(out);
  j.begin_object();
  j.key("machine");
  j.begin_object();
  j.field("cpu", cpu_model());
  j.field("hardware_threads", static_cast<long>(std::thread::hardware_concurrency()));
  j.field("compiler", std::string("GCC/compatible ") + __VERSION__);
  j.field("load_before", load_before);
  j.field("load_after", load_average());
  j.end_object();
  j.key("timing");
  j.begin_object();
  j.field("clock", "std::chrono::steady_clock, min over batches after a warm-up batch");
  j.field("min_batch_seconds", o.timing.min_batch_seconds), j.field("repeats", o.timing.repeats);
  j.field("budget_seconds", o.budget_seconds), j.field("quick", o.quick);
  j.field("summary_metric", o.cpu_metric ? "cpu_seconds" : "seconds");
  j.end_object();
  j.key("cases");
  j.begin_array();
  for (const CaseResult& cr : cases) case_result(j, cr);
  j.end_array();
  j.key("grid");
  j.begin_array();
  for (const GridPoint& g : grid) {
    j.begin_object(true);
    j.field("v0", g.v0), j.field("kp_ratio", g.kp_ratio), j.field("stuck", g.stuck), j.field("exact_events", g.events);
    j.key("point");
    point(j, g.point);
    j.end_object();
  }
  j.end_array();
  j.key("summary");
  summary(j, s);
  j.end_object();
  if (!out) throw std::runtime_error("error writing " + path);
  write_plot_files(o.out_dir, cases, grid, s);
}

void print_summary(const Summary& s) {
  std::printf("costs: %s per collision\n", s.cpu_metric ? "thread CPU time" : "wall time");
  std::printf("%-8s %-9s %5s %12s %12s %10s %10s %10s\n", "method", "param", "cases", "t_mean[s]", "t_max[s]",
              "err_max", "err_e_max", "err_obl");
  for (const Aggregate& a : s.aggregates)
    std::printf("%-8s %-9.3g %5d %12.4e %12.4e %10.2e %10.2e %10.2e\n", a.method.c_str(), a.param, a.cases, a.time_mean,
                a.time_max, a.err_max, a.err_e_max, a.err_oblique);
  std::printf("\nexact vs closed forms: max combined error %.2e\n", s.exact_err_closed);
  std::printf("\nper case: exact, rk8pd 1e-10, verlet t_c/50 [s]; rk8pd/verlet, exact/verlet; rk8pd e_n error\n");
  for (const CaseCosts& k : s.case_costs)
    std::printf("  %-18s %10.3e %10.3e %10.3e | %6.2f %6.2f | %.1e\n", k.case_name.c_str(), k.exact, k.gsl, k.verlet50,
                k.gsl / k.verlet50, k.exact / k.verlet50, k.gsl_err_e);
  std::printf("\nequal accuracy 1e-8: case, cheapest GSL (tol, s), Verlet (N, s), ratio\n");
  for (const EqualAccuracy& q : s.equal_accuracy)
    std::printf("  %-18s %-8s %-8.0e %10.3e | N %9.3g %10.3e%s | %8.1f\n", q.case_name.c_str(), q.gsl_method.c_str(),
                q.gsl_tol, q.gsl_time, q.verlet_n, q.verlet_time, q.verlet_extrapolated ? " (extrap.)" : "", q.ratio);
  std::printf("\nrecommended (loosest tol with err <= target on all cases, cheapest stepper):\n");
  for (const Recommendation& r : s.recommendations) {
    std::printf("  target %.0e: %s at %.0e (%.3e s)   [", r.target, r.stepper.c_str(), r.rel_tol, r.time_mean);
    for (const auto& [m, tt] : r.per_stepper) std::printf(" %s %.0e %.2e;", m.c_str(), tt.first, tt.second);
    std::printf(" ]\n");
  }
  std::printf("\ngrid max/min time: exact %.2f, rk8pd %.2f, verlet %.2f\n", s.grid_spread_exact, s.grid_spread_gsl,
              s.grid_spread_verlet);
}

}  // namespace luding::bench
