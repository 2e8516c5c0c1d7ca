// Generator of the docs/dialects.md table "e and sticking threshold vs dt": one contact (two
// 1 mm spheres, ρ = 2500, k1 = 1e3 N/m, kp/k1 = 5, kc/k1 = 2, φf = 0.05, e = 0.9), every dialect
// at dt = t_c/N (t_c = π √(m*/kp)), N = 10, 20, 50, 200, 16 start phases, against the continuum
// (exact solver). The sticking window [v_lo, v_hi] is found on a log grid of 30 speeds in
// [1e-3, 10] m/s, edges refined by bisection (given phase only). Run: build/tests/dem/dem_table.
#include <cmath>
#include <cstdio>
#include <utility>

#include "engine/collide.hpp"
#include "model/damping.hpp"
#include "scenes.hpp"
#include "engine/replay.hpp"

using namespace luding;

namespace {
constexpr double kV0 = 2.0;  // above the sticking window, beyond δ*

Scene scene(dem::Code code, double n, double v) {
  Scene s = make_scene("table", code, 1e3, 5, 2.0, 0.05, 0, 0.9, v, 1.0, 0);
  s.setup.dt = dem::contact_period(s.setup, s.setup.law.kp) / n;
  return s;
}

// Sticking window of a stuck(v) predicate: grid scan, then bisection of the first and last edge.
template <class Stuck>
std::pair<double, double> window(Stuck stuck) {
  const int n = 30;
  auto v = [](int i) { return 1e-3 * std::pow(1e4, i / 29.0); };
  int first = -1, last = -1;
  for (int i = 0; i < n; ++i)
    if (stuck(v(i))) (first < 0 ? first : last) = i, last = i;
  if (first < 0) return {NAN, NAN};
  auto edge = [&](double in, double out) {
    for (int k = 0; k < 30; ++k) {
      const double mid = std::sqrt(in * out);
      (stuck(mid) ? in : out) = mid;
    }
    return in;
  };
  const double lo = first > 0 ? edge(v(first), v(first - 1)) : v(0);
  const double hi = last < n - 1 ? edge(v(last), v(last + 1)) : v(n - 1);
  return {lo, hi};
}

model::LawParams continuum() {
  const Scene s = scene(dem::Code::mercurydpm, 50, kV0);
  model::LawParams p;
  p.k1 = s.setup.law.k1;
  p.kp = s.setup.law.kp;
  p.kc = s.setup.law.kc;
  p.phi_f = s.setup.law.phi_f;
  p.a12 = s.setup.law.a12;
  p.gamma_n = s.setup.law.gamma_n;
  return p;
}

double continuum_e(double v) {
  model::Scene sc;
  sc.pair = {make_scene("t", dem::Code::mercurydpm, 1e3, 5, 2.0, 0.05, 0, 0.9, v, 1.0, 0).in.m_eff, 0.0005};
  sc.approach_speed = v;
  engine::SolverConfig c;
  c.method = {engine::MethodFamily::exact};
  return engine::collide(continuum(), sc, c).restitution;
}

}  // namespace

int main() {
  std::printf(
      "| code | N = t_c/dt | e at v0 = 2 m/s (mean [min, max] of 16 phases) | sticking window [m/s] "
      "|\n|---|---|---|---|\n");
  const auto wc = window([](double v) { return continuum_e(v) == 0.0; });
  std::printf("| continuum (exact) | - | %.4f | [%.4g, %.4g] |\n", continuum_e(kV0), wc.first, wc.second);
  for (std::size_t c = 0; c < dem::code_names().size(); ++c) {
    for (double n : {10.0, 20.0, 50.0, 200.0}) {
      const auto code = static_cast<dem::Code>(c);
      const dem::PhaseSummary ps = luding::engine::replay_phases(scene(code, n, kV0).setup, 16);
      const auto w = window([&](double v) { return luding::engine::replay_result(scene(code, n, v).setup).stuck; });
      std::printf("| %s | %g | %.4f [%.4f, %.4f] | [%.4g, %.4g] |\n", dem::code_name(code), n, ps.mean, ps.min, ps.max,
                  w.first, w.second);
    }
  }
  return 0;
}
