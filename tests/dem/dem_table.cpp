// Generator of the docs/dialects.md table "e and sticking threshold vs dt": one contact (two
// 1 mm spheres, ρ = 2500, k1 = 1e4 N/m, kp/k1 = 5, kc/k1 = 0.5, φf = 0.05, e = 0.8), every dialect
// at dt = t_c/N (t_c = π √(m*/kp)), N = 10, 20, 50, 200, 16 start phases, against the continuum
// (exact solver). Run: build/tests/dem/dem_table  (prints a Markdown table).
#include <cstdio>

#include "engine/collide.hpp"
#include "model/damping.hpp"
#include "scenes.hpp"

using namespace luding;

namespace {
constexpr double kV0 = 1.0;

Scene scene(dem::Code code, double n, double v) {
  Scene s = make_scene("table", code, 1e4, 5, 0.5, 0.05, 0, 0.8, v, 1.0, 0);
  s.setup.dt = M_PI * std::sqrt(dem::effective_mass(s.setup) / s.setup.law.kp) / n;
  return s;
}

// Largest v in [lo, hi] with every phase stuck, by bisection on `stuck` (all 16 phases).
double threshold(dem::Code code, double n) {
  double lo = 1e-4, hi = kV0;
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    (dem::replay_phases(scene(code, n, mid).setup, 16).stuck > 0 ? lo : hi) = mid;
  }
  return lo;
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
  sc.pair = {make_scene("t", dem::Code::mercurydpm, 1e4, 5, 0.5, 0.05, 0, 0.8, v, 1.0, 0).in.m_eff, 0.0005};
  sc.approach_speed = v;
  engine::SolverConfig c;
  c.method = "exact";
  return engine::collide(continuum(), sc, c).restitution;
}

double continuum_threshold() {
  double lo = 1e-4, hi = kV0;
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    (continuum_e(mid) == 0.0 ? lo : hi) = mid;
  }
  return lo;
}
}  // namespace

int main() {
  std::printf("| code | N = t_c/dt | e at v0 = 1 m/s (mean [min, max] of 16 phases) | sticking threshold [m/s] |\n|---|---|---|---|\n");
  std::printf("| continuum (exact) | - | %.4f | %.4g |\n", continuum_e(kV0), continuum_threshold());
  for (std::size_t c = 0; c < dem::code_names().size(); ++c) {
    for (double n : {10.0, 20.0, 50.0, 200.0}) {
      const auto code = static_cast<dem::Code>(c);
      const dem::PhaseSummary ps = dem::replay_phases(scene(code, n, kV0).setup, 16);
      std::printf("| %s | %g | %.4f [%.4f, %.4f] | %.4g |\n", dem::code_name(code), n, ps.mean, ps.min, ps.max,
                  threshold(code, n));
    }
  }
  return 0;
}
