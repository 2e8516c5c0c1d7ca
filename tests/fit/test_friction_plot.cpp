// The oblique panels of the friction fit's plot (io/fit_plot_oblique.cpp) on the worked example
// cases/fit-friction.json at the parameters its data were made with (μ = 0.092, k_t/k1 = 2/7,
// the case's description): the data as given, and a model curve that is the fitted physics —
// where the bead slides throughout (large angles), e_t follows the sliding closed form of
// issue 22, e_t = −1 + (1 + m R²/I) μ (1 + e_n) cot θ with m R²/I = 5/2 for a solid sphere.
#include <catch2/catch.hpp>

#include <cmath>

#include "io/fit_plot_oblique.hpp"
#include "io/target.hpp"

using namespace luding;

namespace {
std::string case_file(const std::string& name) { return std::string(LUDINGCAL_CASES_DIR) + "/" + name; }
}  // namespace

TEST_CASE("friction fit plot: e_t, e_n and rebound angle data with the model against the angle", "[fit_cli][friction]") {
  const io::Target t = io::load_target(case_file("fit-friction.json"));
  fit::FitResult r;
  r.law = t.c.law;
  r.law.tangential.mu = 0.092;
  r.law.tangential.kt_ratio = 2.0 / 7.0;
  const std::vector<io::Plot> panels = io::oblique_fit_panels(t, r);
  REQUIRE(panels.size() == 2);
  const io::Plot &et = panels[0], &rb = panels[1];
  // e_t panel: model e_t, model e_n, e_t data (12), e_n data (4); rebound: model, data (12), mirror.
  REQUIRE(et.series.size() == 4);
  REQUIRE(rb.series.size() == 3);
  CHECK(et.series[2].rows.size() == 12);
  CHECK(et.series[3].rows.size() == 4);
  CHECK(rb.series[1].rows.size() == 12);
  for (const io::ObliqueDatum& d : t.oblique) {  // every datum plotted at its angle, value, sigma
    const io::Series& s = d.quantity == "restitution_tangential" ? et.series[2]
                          : d.quantity == "restitution"           ? et.series[3]
                                                                  : rb.series[1];
    bool found = false;
    for (const auto& row : s.rows) found = found || (row == std::vector<double>{d.angle_deg, d.value, d.sigma});
    CHECK(found);
  }
  // The last curve point (85°, the data's 80° + 5): sliding throughout.
  const auto &e_t = et.series[0].rows.back(), &e_n = et.series[1].rows.back(), &angle = rb.series[0].rows.back();
  REQUIRE(e_t.size() == 2);
  REQUIRE(e_n.size() == 2);
  CHECK(e_t[0] == 85.0);
  const double closed = -1.0 + 3.5 * 0.092 * (1.0 + e_n[1]) / std::tan(85.0 * M_PI / 180.0);
  INFO("e_t " << e_t[1] << " e_n " << e_n[1] << " closed form " << closed);
  CHECK(e_t[1] == Approx(closed).epsilon(1e-3));
  // Rebound angle of the centres while sliding: the tangential impulse is μ of the normal one,
  // v_t,out = v_t,in − μ (1 + e_n) v_n, so tan β = (tan θ − μ (1 + e_n)) / e_n.
  REQUIRE(angle.size() == 2);
  const double beta = (std::tan(85.0 * M_PI / 180.0) - 0.092 * (1.0 + e_n[1])) / e_n[1];
  INFO("rebound " << angle[1] << " deg, sliding form " << std::atan(beta) * 180.0 / M_PI);
  CHECK(std::tan(angle[1] * M_PI / 180.0) == Approx(beta).epsilon(1e-3));
  // No oblique data: no oblique panels.
  io::Target head_on = t;
  head_on.oblique.clear();
  CHECK(io::oblique_fit_panels(head_on, r).empty());
}
