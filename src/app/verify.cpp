// `ludingcal verify` (docs/verify.md): scenes from the fit result, the replay of every phase, the
// scripts around the export text, the real runs (verify_process.cpp) and the comparison.
#include "app/verify.hpp"
#include "app/command.hpp"
#include "engine/replay.hpp"

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "io/dem.hpp"
#include "io/error.hpp"
#include "io/export.hpp"
#include "io/pairs.hpp"
#include "io/json_read.hpp"
#include "model/time_step.hpp"
#include "app/verify_process.hpp"
#include "io/verify_scripts.hpp"

namespace luding::app {

using namespace io;

namespace fs = std::filesystem;

namespace {
// The scripts' directory: --keep DIR (created, kept) or a temporary one removed at scope exit.
struct Directory {
  fs::path path;
  bool remove = false;
  explicit Directory(const std::string& keep) {
    if (!keep.empty()) {
      std::error_code ec;
      fs::create_directories(keep, ec);
      if (!fs::is_directory(keep)) throw InputError("--keep", "cannot create the directory \"" + keep + "\"");
      path = fs::absolute(keep);
      return;
    }
    std::string t = (fs::temp_directory_path() / "ludingcal-verify-XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("verify: cannot create a temporary directory");
    path = t;
    remove = true;
  }
  ~Directory() {
    std::error_code ec;
    if (remove) fs::remove_all(path, ec);
  }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// One script: a velocity of the pair, its phases and their replays.
struct Point {
  double velocity = 0.0, data = NAN;
  std::vector<Phase> phases;
  std::vector<double> replay, real;
  long steps = 0;
  std::string script, log, output;  // output: the file the code writes its end state to ("": the log)
  std::string pair;                 // the pair's name
};

Case replay_case(const Case& c, const std::string& code, double dt) {
  Case d = c;
  const auto& names = dem::code_names();
  d.dem.on = true;
  d.dem.code = static_cast<dem::Code>(std::find(names.begin(), names.end(), code) - names.begin());
  d.dem.dt = dt;
  d.dem.steps_per_period = 0.0;
  check_dem(d);
  return d;
}

// The phases of one velocity, as dem::replay_phases forms their start gaps, each replayed.
Point make_point(const Case& d, double v, double data, int phases) {
  Point p{v, data, {}, {}, {}, 0, "", "", "", ""};
  for (int k = 0; k < phases; ++k) {
    dem::ReplaySetup s = replay_setup(d, v);
    s.start_gap = s.start_gap + (double(k) / phases) * s.v0 * s.dt;
    s.x1 = -s.r1 - 0.5 * s.start_gap;
    const dem::ReplayResult r = engine::replay_result(s);
    p.replay.push_back(r.restitution);
    p.steps = std::max(p.steps, r.steps);
    p.phases.push_back(Phase{s, d.bodies[0].density, d.bodies[1].wall ? 0.0 : d.bodies[1].density});
  }
  p.steps += 10;  // every separated pair flies apart for 10 more steps
  return p;
}

std::string executable_for(const VerifyOptions& o) {
  const std::string name = !o.executable.empty() ? o.executable : o.code == "yade" ? "yade" : "liggghts";
  const std::string exe = find_executable(name);
  if (exe.empty())
    throw InputError(o.executable.empty() ? "--code" : "--executable",
                     "\"" + name + "\" is not installed (not an executable file" +
                         (name.find('/') == std::string::npos ? " on PATH" : "") + "): apt-get install " +
                         (o.code == "yade" ? "yade" : "liggghts") + ", or give --executable PATH");
  return exe;
}

void check_options(const VerifyOptions& o) {
  const auto& c = verify_codes();
  if (std::find(c.begin(), c.end(), o.code) == c.end())
    throw InputError("--code", "must be one of liggghts-luding, liggghts-hysteresis, yade, got \"" + o.code + "\"");
  for (const auto& [key, v] : {std::pair<const char*, int>{"phases", o.phases}, {"jobs", o.parallel}}) {
    const Option& opt = *command("verify").option(key);  // the ranges of the command table
    if (v < opt.lo || v > opt.hi) throw InputError(opt.cli_name(), range_message(opt, std::to_string(v)));
  }
  if (!(o.time_limit > 0.0)) throw InputError("--time-limit", "must be > 0 [s]");
}

double relative(double real, double replay) {
  if (real == replay) return 0.0;
  return std::fabs(real - replay) / std::fabs(replay);  // inf when the replay sticks and the code does not
}

json band(const std::vector<double>& e) {
  double sum = 0.0;
  for (double x : e) sum += x;
  return {{"mean", sum / double(e.size())},
          {"min", *std::min_element(e.begin(), e.end())},
          {"max", *std::max_element(e.begin(), e.end())}};
}

// Runs the scripts; throws with the log's tail when a run failed or its output is unreadable.
// LIGGGHTS' Open MPI sometimes fails to start under load ("Local abort before MPI_INIT
// completed", measured once in ~50 verify runs at load 11): nothing of the script ran, so such
// runs are started once more, one at a time; any other failure stands.
void retry_startup_failures(const std::vector<Job>& jobs, std::vector<JobResult>& res, const fs::path& dir,
                            const VerifyOptions& o) {
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (res[i].exit_code == 0 || res[i].timed_out || !res[i].error.empty()) continue;
    if (read_text(dir / jobs[i].log).find("before MPI_INIT") == std::string::npos) continue;
    res[i] = run_jobs({jobs[i]}, 1, o.time_limit).front();
  }
}

std::vector<JobResult> run_points(std::vector<Point>& pts, RealCode rc, const std::string& exe, const fs::path& dir,
                                  const VerifyOptions& o) {
  std::vector<Job> jobs;
  for (const Point& p : pts) jobs.push_back({real_command(rc, exe, p.script), dir.string(), p.log});
  std::vector<JobResult> res = run_jobs(jobs, o.parallel, o.time_limit);
  retry_startup_failures(jobs, res, dir, o);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::string log = read_text(dir / pts[i].log);
    const std::string tail = log.substr(log.size() > 600 ? log.size() - 600 : 0);
    if (!res[i].error.empty()) throw std::runtime_error("verify: " + pts[i].script + ": " + res[i].error);
    if (res[i].timed_out)
      throw std::runtime_error("verify: " + pts[i].script + " exceeded the time limit of " +
                               std::to_string(o.time_limit) + " s (--time-limit)");
    if (res[i].exit_code != 0)
      throw std::runtime_error("verify: " + pts[i].script + " exited with " + std::to_string(res[i].exit_code) +
                               "; the end of its log " + pts[i].log + ":\n" + tail);
    const std::string out = pts[i].output.empty() ? log : read_text(dir / pts[i].output);
    try {
      pts[i].real = real_restitution(rc, out, pts[i].phases);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("verify: " + pts[i].script + ": " + e.what() + "; the end of its log:\n" + tail);
    }
  }
  return res;
}

json result_json(const std::vector<Point>& pts, const std::vector<JobResult>& res, const VerifyOptions& o,
                 bool& passed) {
  json points = json::array(), runs = json::array(), scripts = json::array();
  passed = true;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    const std::string& pair = p.pair;
    double worst = 0.0;
    for (std::size_t k = 0; k < p.phases.size(); ++k) {
      const double r = relative(p.real[k], p.replay[k]);
      worst = std::max(worst, r);
      runs.push_back({{"pair", pair}, {"velocity", p.velocity}, {"phase", k},
                      {"start_gap", p.phases[k].setup.start_gap}, {"replay", p.replay[k]}, {"real", p.real[k]},
                      {"relative_difference", std::isfinite(r) ? json(r) : json("inf")}, {"script", p.script}});
    }
    passed = passed && worst <= o.tolerance;
    const json rp = band(p.replay), rl = band(p.real);
    points.push_back({{"pair", pair}, {"velocity", p.velocity}, {"data", std::isfinite(p.data) ? json(p.data) : json()},
                      {"replay", rp}, {"real", rl},
                      {"difference", rl.at("mean").get<double>() - rp.at("mean").get<double>()},
                      {"largest_relative_difference", std::isfinite(worst) ? json(worst) : json("inf")},
                      {"steps", p.steps}});
    scripts.push_back({{"file", p.script}, {"log", p.log}, {"seconds", res[i].seconds},
                       {"cpu_seconds", res[i].cpu_seconds}, {"exit_code", res[i].exit_code}});
  }
  return {{"points", points}, {"runs", runs}, {"scripts", scripts}};
}
}  // namespace

const std::vector<std::string>& verify_codes() {
  static const std::vector<std::string> c{"liggghts-luding", "liggghts-hysteresis", "yade"};
  return c;
}

namespace {
// One fitted pair of the source: its name, atom types and what the export step rule needs.
struct PairSource {
  std::string name;
  int i = 1, j = 1;
  ExportSource s;
};

// The pairs of the source and the one export text all their scripts paste: a `pairs` result's
// N × N export, or the single pair's export.
std::vector<PairSource> sources_of(const std::string& file, const VerifyOptions& o, std::string& text, int& types) {
  const json doc = read_json_file(file);
  std::vector<PairSource> out;
  if (is_pairs_result(doc)) {
    text = export_pairs(doc, o.code, o.dt);
    for (std::size_t k = 0; k < doc.at("pairs").size(); ++k) {
      const json& b = doc.at("pairs").at(k);
      out.push_back({b.value("name", "pair" + std::to_string(k + 1)), b.at("types")[0].get<int>(),
                     b.at("types")[1].get<int>(), export_source_of(b, join_path("pairs", k))});
      types = std::max({types, out.back().i, out.back().j});
    }
  } else {
    ExportSource s = read_export_source(file);
    text = export_at(s, o.code, o.dt);
    out.push_back({s.c.bodies[1].wall ? "sphere-wall" : "sphere-sphere", 1, 1, std::move(s)});
  }
  for (const PairSource& p : out)
    if (p.s.velocities.empty())
      throw InputError("residuals", "no head-on restitution datum for " + p.name + " in " + file +
                                        " (a fit result, or a case with impact)");
  return out;
}

// The scripts of one pair (one per velocity), written into dir.
void add_points(const PairSource& src, const std::string& text, int types, RealCode rc, const VerifyOptions& o,
                const fs::path& dir, std::vector<Point>& pts, double& dt_used) {
  const double dt = export_step(src.s, o.dt);  // the fit's dt unless --dt (docs/dialects.md "Time step")
  // dt = 0: a plain case without dem, exported at t_c/50 on kp (model::fixed_step, as the export).
  const Case d = replay_case(src.s.c, o.code,
                             dt > 0.0 ? dt : model::fixed_step(0.0, model::kMercuryStepsPerPeriod, src.s.c.pair.m_eff, src.s.c.law.kp));
  dt_used = dem_dt(d);
  for (std::size_t i = 0; i < src.s.velocities.size(); ++i) {
    Point p = make_point(d, src.s.velocities[i], src.s.measured[i], o.phases);
    p.pair = src.name;
    for (Phase& ph : p.phases) {
      ph.type1 = src.i;
      ph.type2 = src.j;
    }
    const std::string tag = src.name + "-v" + std::to_string(i + 1);
    const Script sc = real_script(rc, text, p.phases, p.steps, tag, types);
    p.script = tag + (rc == RealCode::yade ? ".py" : ".in");
    p.log = tag + ".log";
    p.output = sc.output;
    std::ofstream(dir / p.script) << sc.text;
    pts.push_back(std::move(p));
  }
}
}  // namespace

json verify(const std::string& file, const VerifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(o);
  std::string text;
  int types = 1;
  const std::vector<PairSource> sources = sources_of(file, o, text, types);
  const std::string exe = executable_for(o);
  const RealCode rc = o.code == "yade" ? RealCode::yade : RealCode::liggghts;
  std::vector<Point> pts;
  const Directory dir(o.keep);
  double dt = 0.0;
  for (const PairSource& src : sources) add_points(src, text, types, rc, o, dir.path, pts, dt);
  const std::vector<JobResult> res = run_points(pts, rc, exe, dir.path, o);
  bool passed = true;
  json j = result_json(pts, res, o, passed);
  double sum = 0.0;
  for (const JobResult& r : res) sum += r.seconds;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  json out = {{"ludingcal", {{"version", LUDINGCAL_VERSION}, {"command", "verify"}}},
              {"source", file}, {"code", o.code}, {"executable", exe}, {"dt", dt}, {"phases", o.phases},
              {"tolerance", o.tolerance}, {"export", text}};
  out["points"] = std::move(j["points"]);
  out["runs"] = std::move(j["runs"]);
  out["scripts"] = std::move(j["scripts"]);
  out["directory"] = o.keep.empty() ? json() : json(dir.path.string());
  out["timing"] = {{"seconds", wall}, {"run_seconds_sum", sum}, {"parallel", o.parallel}, {"cores", cores},
                   {"ratio_to_runs_per_core", wall / (sum / cores)}};
  out["passed"] = passed;
  return out;
}

}  // namespace luding::app
