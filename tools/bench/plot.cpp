// gnuplot data blocks and script of the work-precision program. Errors are clamped to 1e-17 on
// the log axes (an error of exactly 0 means: agrees to the last bit).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "report.hpp"

namespace luding::bench {

namespace {

constexpr double kFloor = 1e-17;
double floor_err(double e) { return std::max(e, kFloor); }

std::ofstream open(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

std::vector<std::string> methods_of(const std::vector<Point>& points) {
  std::vector<std::string> m;
  for (const Point& p : points)
    if (std::find(m.begin(), m.end(), p.run.method) == m.end()) m.push_back(p.run.method);
  return m;
}

// A fixed colour and point type per method, so the curves stay distinct and match across plots.
std::string style(const std::string& m) {
  if (m == "exact") return "with points pt 3 ps 2.5 lc rgb 'black'";
  if (m == "verlet") return "with linespoints lw 3 pt 7 lc rgb 'black'";
  static const char* names[] = {"rk2",   "rk4",    "rkf45",  "rkck",   "rk8pd", "msadams",
                                "msbdf", "rk4imp", "rk2imp", "rk1imp", "bsimp"};
  static const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#0047ab", "#66a61e",
                                  "#e6ab02", "#a6761d", "#999999", "#17becf", "#dc143c"};
  for (int i = 0; i < 11; ++i)
    if (m == names[i])
      return std::string("with linespoints pt ") + std::to_string(i + 1) + " lw " + (m == "rk8pd" ? "2.5" : "1.2") +
             " lc rgb '" + colours[i] + "'";
  return "with linespoints";
}

// gnuplot work_precision.gp → SVG; gnuplot -e "fmt='png'" work_precision.gp → PNG (pngcairo).
const char* kHeader =
    "if (!exists('fmt')) fmt = 'svg'\n"
    "term(w, h, fs) = sprintf(\"set terminal %s size %d,%d %s enhanced font 'Helvetica,%d' background rgb 'white'\", "
    "fmt eq 'png' ? 'pngcairo' : 'svg', w, h, fmt eq 'png' ? '' : 'dynamic', fs)\n"
    "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\n";

// Aggregated plot: one block per method (complete points only), then the script lines.
void summary_plot(const std::string& dir, const Summary& s, std::ofstream& gp) {
  std::ofstream f = open(dir + "/work_precision.dat");
  f << "# param time_mean[s] err_max err_e_max   (blocks: one per method, head-on cases)\n";
  std::vector<std::string> methods;
  for (const Aggregate& a : s.aggregates)
    if (std::find(methods.begin(), methods.end(), a.method) == methods.end()) methods.push_back(a.method);
  int head_on = 0;
  for (const Aggregate& a : s.aggregates) head_on = std::max(head_on, a.cases);
  gp << "eval term(1100, 750, 12)\nset output 'work_precision.'.fmt\nset key outside right\n"
        "set title 'Work-precision over "
     << head_on
     << " head-on cases (exact: vs closed forms; "
        "errors of 0 drawn at 1e-17)'\n"
        "set xlabel '"
     << (s.cpu_metric ? "CPU" : "wall")
     << " time per collision [s], mean over the cases'\n"
        "set ylabel 'max relative error in e_n, t_c, {/Symbol d}_{max} over the cases'\nplot ";
  for (std::size_t i = 0; i < methods.size(); ++i) {
    f << "# " << methods[i] << "\n";
    int n = 0;
    for (const Aggregate& a : s.aggregates)
      if (a.method == methods[i] && a.complete && a.failures == 0)
        f << a.param << " " << a.time_mean << " " << floor_err(a.err_max) << " " << floor_err(a.err_e_max) << "\n", ++n;
    f << (n ? "" : "nan nan nan nan\n") << "\n\n";
    gp << (i ? ", \\\n  " : "") << "'work_precision.dat' index " << i << " using 2:3 " << style(methods[i])
       << " title '" << methods[i] << "'";
  }
  gp << "\n";
}

void cases_plot(const std::string& dir, const std::vector<CaseResult>& cases, bool cpu, std::ofstream& gp) {
  std::ofstream f = open(dir + "/work_precision_cases.dat");
  f << "# param time[s] err err_e   (blocks: case x method)\n";
  gp << "eval term(1400, 1800, 10)\nset output 'work_precision_cases.'.fmt\n"
        "set multiplot layout 4,2\nset key inside top right font ',8'\n"
        "set xlabel 'time per collision [s]'\nset ylabel 'relative error (max of e_n, t_c, {/Symbol d}_{max})'\n";
  int block = 0;
  for (const CaseResult& cr : cases) {
    gp << "set title '" << cr.c.name << " (reference: " << cr.ref_method << ")' noenhanced\nplot ";
    const std::vector<std::string> methods = methods_of(cr.points);
    for (std::size_t i = 0; i < methods.size(); ++i, ++block) {
      f << "# " << cr.c.name << " " << methods[i] << "\n";
      for (const Point& p : cr.points) {
        if (p.run.method != methods[i] || !p.ok()) continue;
        const Errors& e = p.run.method == "exact" && cr.closed ? cr.exact_vs_closed : p.err;
        f << p.run.param << " " << p.time.cost(cpu) << " " << floor_err(e.combined) << " " << floor_err(e.e) << "\n";
      }
      f << "\n\n";
      gp << (i ? ", \\\n  " : "") << "'work_precision_cases.dat' index " << block << " using 2:3 " << style(methods[i])
         << " title '" << methods[i] << "'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

void grid_plot(const std::string& dir, const std::vector<GridPoint>& grid, bool cpu, std::ofstream& gp) {
  if (grid.empty()) return;
  std::ofstream f = open(dir + "/cost_grid.dat");
  f << "# v0[m/s] time[s] err stuck   (blocks: method x kp/k1)\n";
  std::vector<std::string> methods;
  std::vector<double> ratios;
  for (const GridPoint& g : grid) {
    if (std::find(methods.begin(), methods.end(), g.method) == methods.end()) methods.push_back(g.method);
    if (std::find(ratios.begin(), ratios.end(), g.kp_ratio) == ratios.end()) ratios.push_back(g.kp_ratio);
  }
  gp << "eval term(1500, 560, 11)\nset output 'cost_grid.'.fmt\n"
        "set multiplot layout 1,"
     << methods.size()
     << "\nset key below font ',9' maxrows 3\n"
        "set xlabel 'impact velocity v_0 [m/s]'\nset ylabel 'time per collision [s]'\n";
  int block = 0;
  for (const std::string& m : methods) {
    gp << "set title 'cost grid: " << m << " (adhesive case, kc/k1 = 0.5)'\nplot ";
    for (std::size_t i = 0; i < ratios.size(); ++i, ++block) {
      f << "# " << m << " kp/k1 = " << ratios[i] << "\n";
      for (const GridPoint& g : grid)
        if (g.method == m && g.kp_ratio == ratios[i] && g.point.ok())
          f << g.v0 << " " << g.point.time.cost(cpu) << " " << floor_err(g.point.err.combined) << " " << g.stuck
            << "\n";
      f << "\n\n";
      gp << (i ? ", \\\n  " : "") << "'cost_grid.dat' index " << block
         << " using 1:2 with linespoints title 'kp/k1 = " << ratios[i] << "'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

}  // namespace

void write_plot_files(const std::string& dir, const std::vector<CaseResult>& cases, const std::vector<GridPoint>& grid,
                      const Summary& s) {
  std::ofstream gp = open(dir + "/work_precision.gp");
  gp << "# Generated by bench_work_precision; run from this directory: gnuplot work_precision.gp\n" << kHeader;
  summary_plot(dir, s, gp);
  cases_plot(dir, cases, s.cpu_metric, gp);
  grid_plot(dir, grid, s.cpu_metric, gp);
}

}  // namespace luding::bench
