// Quasi-static stress: 1e5 load/unload cycles through engine::quasi_static_curve must not drift
// (every cycle's vertices repeat bit for bit, or converge for the contracting fixed_k2 reset),
// and the hysteresis loop work of the curve matches the closed form W(δmax) of docs/model.md §4
// over a wide parameter grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/curve.hpp"
#include "model/law.hpp"
#include "section5.hpp"

using namespace luding;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)

namespace {
constexpr int kCycles = 100000;

// Path 0 → hi, then kCycles × (lo → hi).
std::vector<double> cycles(double hi, double lo) {
  std::vector<double> path{0.0, hi};
  for (int i = 0; i < kCycles; ++i) {
    path.push_back(lo);
    path.push_back(hi);
  }
  return path;
}

// Indices of the vertices that end a cycle (every arrival at the top of the path).
std::vector<std::size_t> tops(const engine::Curve& c, double hi) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < c.vertices.size(); ++i)
    if (c.vertices[i].kind != engine::VertexKind::branch_change && c.vertices[i].overlap == hi &&
        (idx.empty() || idx.back() != i - 1))
      idx.push_back(i);
  return idx;
}

bool same(const engine::Vertex& a, const engine::Vertex& b, double rel) {
  auto close = [&](double x, double y) { return std::fabs(x - y) <= rel * std::fmax(std::fabs(x), std::fabs(y)); };
  return a.branch == b.branch && a.kind == b.kind && close(a.overlap, b.overlap) && close(a.force, b.force) &&
         close(a.f_hys, b.f_hys) && close(a.delta_max, b.delta_max);
}

// Cycle k (vertices after top k up to top k+1) against the cycle `ref`; rel = 0 is bit for bit.
void require_periodic(const engine::Curve& c, double hi, std::size_t ref, double rel) {
  const std::vector<std::size_t> t = tops(c, hi);
  REQUIRE(t.size() == std::size_t(kCycles) + 1);
  const std::size_t period = t[ref + 1] - t[ref];
  REQUIRE(period >= 2);
  std::size_t bad = 0;
  for (std::size_t k = ref; k + 1 < t.size(); ++k) {
    if (t[k + 1] - t[k] != period) {
      ++bad;
      continue;
    }
    for (std::size_t j = 0; j < period; ++j)
      if (!same(c.vertices[t[k] + j], c.vertices[t[ref] + j], rel)) {
        ++bad;
        break;
      }
  }
  INFO("cycles differing from cycle " << ref << ": " << bad << " of " << kCycles);
  CHECK(bad == 0);
}
}  // namespace

TEST_CASE("1e5 cycles into the adhesive branch repeat bit for bit (consistent reset)", "[quasi_static]") {
  const model::LawParams p = table();
  // 0.02 → 0.005 → 0.02: δmin = 0.01123 is crossed, the reset of eq. (6) A2 lowers δmax, the
  // reload meets the loading line again at δmax' = 0.01169 (model.md §5 table); the state at the
  // top (δmax = 0.02) is the same every cycle, so the vertices must be identical.
  const engine::Curve c = engine::quasi_static_curve(p, cycles(0.02, 0.005));
  require_periodic(c, 0.02, 0, 0.0);
  // Beyond δ*: 0.04 → 0.01 → 0.04 on the kp line (A1 kp_line), adhesive below δmin* = 1/48.
  require_periodic(engine::quasi_static_curve(p, cycles(0.04, 0.01)), 0.04, 0, 0.0);
}

TEST_CASE("1e5 cycles on the reset line itself do not drift", "[quasi_static]") {
  // 0.03 ↔ 0.005 below the reload level: every arrival at 0.005 resets δmax to the same
  // consistent_reset(0.005) (a fixed point by construction), the top stays on that line.
  model::LawParams p = table();
  const double top = 0.9 * model::consistent_reset(p, 0.005);  // below the line's reload level
  std::vector<double> path{0.0, 0.03, 0.005};
  for (int i = 0; i < kCycles; ++i) path.insert(path.end(), {top, 0.005});
  const engine::Curve c = engine::quasi_static_curve(p, path);
  const engine::Vertex& last = c.vertices.back();
  CHECK(last.delta_max == model::consistent_reset(p, 0.005));  // bit for bit, after 1e5 cycles
  // On the adhesive branch (or on the line at its δmin, decided by one rounding): f = −kc δ.
  CHECK(std::fabs(last.f_hys + p.kc * 0.005) <= 1e-14 * p.kp * model::delta_star(p));
}

TEST_CASE("1e5 cycles with the other conventions repeat", "[quasi_static]") {
  model::LawParams p = table();
  SECTION("k1_unbounded beyond delta*") {
    p.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;
    require_periodic(engine::quasi_static_curve(p, cycles(0.04, 0.01)), 0.04, 0, 0.0);
  }
  SECTION("reset none") {
    p.conv.adhesive_reset = model::AdhesiveReset::none;
    require_periodic(engine::quasi_static_curve(p, cycles(0.02, 0.005)), 0.02, 0, 0.0);
  }
  SECTION("fixed_k2 (the DEM per-step reset) from the top every cycle") {
    p.conv.adhesive_reset = model::AdhesiveReset::fixed_k2;
    require_periodic(engine::quasi_static_curve(p, cycles(0.02, 0.005)), 0.02, 0, 0.0);
  }
  SECTION("through the non-contact range (f0, delta_c): history cleared every cycle") {
    p.f0 = -0.5;
    p.delta_c = 0.002;
    require_periodic(engine::quasi_static_curve(p, cycles(0.02, -0.001)), 0.02, 0, 0.0);
  }
  SECTION("on the un/reloading line only (no branch change)") {
    require_periodic(engine::quasi_static_curve(p, cycles(0.02, 0.016)), 0.02, 0, 0.0);
  }
}

namespace {
// −∮ f_hys dδ along the vertices (linear between them: trapezoids are exact).
double loop_work(const engine::Curve& c) {
  double w = 0.0;
  for (std::size_t i = 0; i + 1 < c.vertices.size(); ++i) {
    const engine::Vertex& a = c.vertices[i];
    const engine::Vertex& b = c.vertices[i + 1];
    w += 0.5 * (a.f_hys + b.f_hys) * (b.overlap - a.overlap);
  }
  return w;
}

// model.md §4: W(δmax) = ½ k1 δmax² (1 − k1/k2) + kc (k2 − k1)² δmax² / (2 k2 (k2 + kc)), with the
// line of eq. (3) (kp_line: δmax capped at δ*, the elastic core stores and returns the rest).
double loop_work_closed(const model::LawParams& p, double dmax) {
  const double ds = model::delta_star(p);
  if (p.conv.above_plastic_limit == model::AbovePlasticLimit::kp_line) dmax = std::fmin(dmax, ds);
  const double k1 = p.k1, kc = p.kc;
  const double k2 = dmax >= ds ? p.kp : k1 + (p.kp - k1) * dmax / ds;
  return 0.5 * k1 * dmax * dmax * (1.0 - k1 / k2) + kc * (k2 - k1) * (k2 - k1) * dmax * dmax / (2.0 * k2 * (k2 + kc));
}
}  // namespace

TEST_CASE("loop work of the quasi-static curve against W(dmax) over a parameter grid", "[quasi_static][grid]") {
  double worst = 0.0;
  int points = 0;
  for (double kp : {1.0 + 1e-9, 1.01, 5.0, 100.0, 1e6})
    for (double kc : {0.0, 0.01, 1.0, 1e3})
      for (double phi : {1e-6, 0.05, 1.0})
        for (double frac : {0.3, 1.0, 2.5})
          for (auto a1 : {model::AbovePlasticLimit::kp_line, model::AbovePlasticLimit::k1_unbounded}) {
            model::LawParams p;
            p.k1 = 1000.0;
            p.kp = kp * p.k1;
            p.kc = kc * p.k1;
            p.phi_f = phi;
            p.a12 = 2e-3;
            p.conv.above_plastic_limit = a1;
            const double dmax = frac * model::delta_star(p);
            const engine::Curve c = engine::quasi_static_curve(p, {0.0, dmax, 0.0});
            const double w = loop_work(c), w_cf = loop_work_closed(p, dmax);
            // Rounding: each trapezoid carries ε·kp δmax², and the loop is the small difference
            // of the loading and unloading areas (½ k1 δmax² each): scale kp δmax².
            const double err = std::fabs(w - w_cf) / (p.kp * dmax * dmax + p.kc * dmax * dmax);
            worst = std::fmax(worst, err);
            ++points;
            INFO("kp/k1 " << kp << " kc/k1 " << kc << " phi_f " << phi << " dmax/delta* " << frac << " W " << w
                          << " closed form " << w_cf);
            CHECK(err <= 1e-13);
            // The entry into the adhesive branch (or the dent) is at δmin of eq. (5).
            const model::Line l = model::unloading_line(p, c.vertices[1].delta_max);
            const double dmin = model::delta_min(p, l);
            bool found = false;
            for (const engine::Vertex& v : c.vertices)
              if (v.branch == model::Branch::adhesive || v.branch == model::Branch::free) {
                CHECK(std::fabs(v.overlap - dmin) <= 1e-12 * dmax);
                found = true;
                break;
              }
            CHECK(found);
            // A closed contact is never labelled open (the walker's branch probe, see below).
            for (const engine::Vertex& v : c.vertices)
              if (v.overlap > 0.0) CHECK(v.branch != model::Branch::separated);
          }
  std::printf("stress quasi-static loop work: %d curves, worst |W - W_closed| / (kp + kc) dmax^2 = %.2e\n", points,
              worst);
}

// Regression (engine/curve.cpp, Walker::moving_branch): a branch probe of 1e-12 δ* beyond the
// vertex once stepped past δmin = 1.8e-13 m (δ* = 4 m: kp/k1 = 1 + 1e-9) and labelled the
// adhesive stretch `separated`; and the level δ − g(δ) taken at δmax lost δmin's digits. The probe
// now stops short of the next structural level and levels are −g(0); δmin is eq. (5).
TEST_CASE("a shallow load keeps the adhesive label down to separation", "[quasi_static]") {
  model::LawParams p;
  p.k1 = 1000;
  p.kp = (1 + 1e-9) * 1000;
  p.kc = 1e6;
  p.phi_f = 1e-6;
  p.a12 = 2e-3;
  const double dmax = 0.3 * model::delta_star(p);
  const engine::Curve c = engine::quasi_static_curve(p, {0.0, dmax, 0.0});
  REQUIRE(c.vertices.size() == 4);
  const double dmin = model::delta_min(p, model::unloading_line(p, dmax));  // eq. (5): 1.8e-13 m
  CHECK(std::fabs(c.vertices[2].overlap - dmin) <= 1e-12 * dmax);
  CHECK(c.vertices[2].branch == model::Branch::adhesive);
  CHECK(c.vertices[3].overlap == 0.0);
}
