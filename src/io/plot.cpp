#include "plot.hpp"

#include "output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace luding::io {

namespace fs = std::filesystem;

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

Prefix si_prefix(double largest) {
  static constexpr Prefix kPrefixes[] = {{"p", 1e-12}, {"n", 1e-9}, {"µ", 1e-6}, {"m", 1e-3},
                                         {"", 1.0},    {"k", 1e3},  {"M", 1e6},  {"G", 1e9}};
  if (!(largest > 0.0) || !std::isfinite(largest)) return kPrefixes[4];
  Prefix best = kPrefixes[0];
  for (const Prefix& p : kPrefixes)
    if (largest >= p.factor) best = p;  // the largest prefix with a value of at least 1
  return best;
}

namespace {
bool supported(const std::string& file) {
  const std::string ext = fs::path(file).extension().string();
  return ext == ".svg" || ext == ".png";
}

std::string terminal(const std::string& file, std::size_t panels) {
  const std::string ext = fs::path(file).extension().string();
  const std::string size = std::to_string(900) + "," + std::to_string(560 * panels);
  if (ext == ".svg") return "set terminal svg size " + size + " dynamic enhanced font 'Helvetica,13'";
  if (ext == ".png") return "set terminal pngcairo size " + size + " enhanced font 'Helvetica,11'";
  throw std::runtime_error("--plot: file must end in .svg or .png, got " + file);
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += c;
  }
  out += '\'';
  return out;
}

// Largest |value| of one column over every series (0 when there is none).
double largest(const Plot& p, std::size_t column) {
  double m = 0.0;
  for (const auto& s : p.series)
    for (const auto& row : s.rows)
      if (row.size() > column && std::isfinite(row[column])) m = std::max(m, std::fabs(row[column]));
  return m;
}

// The axis label with its prefixed unit, and the factor that divides its columns.
std::pair<std::string, double> axis(const std::string& label, const std::string& unit, double max) {
  if (unit.empty()) return {label, 1.0};
  const Prefix pre = si_prefix(max);
  return {label + " [" + pre.symbol + unit + "]", pre.factor};
}

void write_panel(std::ofstream& gp, const Plot& p, const fs::path& dir, std::size_t index) {
  const auto [xlabel, fx] = axis(p.xlabel, p.xunit, largest(p, 0));
  const auto [ylabel, fy] = axis(p.ylabel, p.yunit, std::max(largest(p, 1), largest(p, 2)));
  gp << "set title " << quoted(p.title) << "\nset xlabel " << quoted(xlabel) << "\nset ylabel "
     << quoted(ylabel) << "\n" << (p.logx ? "set logscale x\n" : "unset logscale x\n")
     << (p.logy ? "set logscale y\n" : "unset logscale y\n");
  for (const auto& e : p.extra) gp << e << "\n";
  gp << "plot ";
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const fs::path data = dir / ("p" + std::to_string(index) + "_" + std::to_string(s) + ".dat");
    std::ofstream d(data);
    d.precision(17);
    for (const auto& row : p.series[s].rows) {
      for (std::size_t c = 0; c < row.size(); ++c) d << row[c] / (c == 0 ? fx : fy) << ' ';  // x y [yerr]
      d << '\n';
    }
    gp << (s ? ", " : "") << quoted(data.string()) << " with " << p.series[s].style << " title "
       << quoted(p.series[s].title) << " noenhanced";
  }
  gp << "\nunset label\nunset arrow\n";
}
}  // namespace

void check_plot_file(const std::string& file) {
  if (!supported(file)) throw std::invalid_argument("--plot: file must end in .svg or .png, got " + file);
}

void render(const std::vector<Plot>& panels, const std::string& file, const std::string& title) {
  const std::string term = terminal(file, panels.size());
  if (!gnuplot_available()) throw std::runtime_error("--plot needs gnuplot (apt-get install gnuplot-nox)");
  const fs::path dir = fs::temp_directory_path() / ("ludingcal-plot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path target(file);
  const fs::path tmp(temp_sibling(file));
  {
    std::ofstream gp(dir / "plot.gp");
    gp << term << "\nset output " << quoted(tmp.string()) << "\nset grid\nset key outside right top\n";
    const bool multiplot = panels.size() > 1 || !title.empty();
    if (multiplot) gp << "set multiplot layout " << panels.size() << ",1" << (title.empty() ? "" : " title " + quoted(title) + " noenhanced") << "\n";
    for (std::size_t i = 0; i < panels.size(); ++i) write_panel(gp, panels[i], dir, i);
    if (multiplot) gp << "unset multiplot\n";
    gp << "unset output\n";
  }
  const std::string cmd = "gnuplot " + quoted((dir / "plot.gp").string()) + " 2>" + quoted((dir / "err.txt").string());
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  if (rc != 0 || !fs::exists(tmp)) {
    std::ifstream err(dir / "err.txt");
    std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    fs::remove(tmp, ec);
    fs::remove_all(dir, ec);
    throw std::runtime_error("gnuplot failed: " + msg);
  }
  fs::rename(tmp, target, ec);
  fs::remove_all(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + file + ": " + ec.message());
}

}  // namespace luding::io
