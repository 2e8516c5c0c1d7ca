// The quasi-static curve walker against model.md §5 (closed-form values of eq. 2–6) and the
// exactness of linear interpolation between its vertices (every vertex is a branch change).
#include <catch2/catch.hpp>

#include "engine/curve.hpp"
#include "model/law.hpp"
#include "section5.hpp"

using namespace luding;
using Catch::Matchers::WithinAbs;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)
using model::Branch;

namespace {
struct Expect {
  double overlap, force;
  Branch branch;
};

// Reference: the law itself stepped densely along segments of the path (history committed at
// every step); returns the force at the end of `steps` of `n` along segment `segment`.
double law_along(const model::LawParams& p, const std::vector<double>& path, std::size_t segment, int steps, int n) {
  model::History h = model::hysteretic_force(p, {}, path[0]).next;
  double f = 0;
  for (std::size_t i = 1; i <= segment; ++i) {
    for (int k = 1; k <= (i == segment ? steps : n); ++k) {
      const auto r = model::hysteretic_force(p, h, path[i - 1] + (path[i] - path[i - 1]) * double(k) / n);
      h = r.next;
      f = r.force;
    }
  }
  return f;
}
}  // namespace

TEST_CASE("curve vertices reproduce model.md section 5", "[curve]") {
  const model::LawParams p = table();
  const auto c = engine::quasi_static_curve(p, {0, 0.02, 0.005, 0.04, 0});
  const Expect expected[] = {
      {0.0, 0.0, Branch::loading},
      {0.02, 2.0, Branch::unloading},
      {0.0112280701754386, -1.12280701754386, Branch::adhesive},  // δmin
      {0.005, -0.5, Branch::unloading},                           // turn, reset onto the new line
      {0.0116855865354369, 1.16855865354369, Branch::loading},    // back on k1 δ
      {0.03125, 3.125, Branch::plastic_limit},                    // δ*
      {0.04, 7.5, Branch::plastic_limit},
      {0.03125, 3.125, Branch::unloading},
      {0.0208333333333333, -2.08333333333333, Branch::adhesive},  // δmin*
      {0.0, 0.0, Branch::adhesive},
  };
  REQUIRE(c.vertices.size() == std::size(expected));
  for (std::size_t i = 0; i < c.vertices.size(); ++i) {
    INFO("vertex " << i);
    CHECK_THAT(c.vertices[i].overlap, WithinAbs(expected[i].overlap, 1e-15));
    CHECK_THAT(c.vertices[i].force, WithinAbs(expected[i].force, 1e-12));
    CHECK(c.vertices[i].branch == expected[i].branch);
  }
  CHECK(c.vertices.front().kind == engine::VertexKind::start);
  CHECK(c.vertices[3].kind == engine::VertexKind::turning_point);
  CHECK(c.vertices.back().kind == engine::VertexKind::end);
}

TEST_CASE("linear interpolation between vertices is the law", "[curve]") {
  const model::LawParams p = table();
  const std::vector<double> path{0, 0.02, 0.005, 0.04, 0};
  const auto c = engine::quasi_static_curve(p, path, 7);
  // Table rows of §5 that lie between vertices: 0.016 → 0.576, 0.01 (reload) → 0.747877538267963,
  // 0.03 (unload from 0.04) → 2.5, 0.02 → −2.0, 0.01 → −1.0.
  auto interp = [&](double x, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      const auto& a = c.vertices[i];
      const auto& b = c.vertices[i + 1];
      if ((x - a.overlap) * (x - b.overlap) <= 0 && a.overlap != b.overlap)
        return a.force + (x - a.overlap) / (b.overlap - a.overlap) * (b.force - a.force);
    }
    return double(NAN);
  };
  CHECK_THAT(interp(0.016, 1, 2), WithinAbs(0.576, 1e-12));
  CHECK_THAT(interp(0.01, 3, 4), WithinAbs(0.747877538267963, 1e-12));
  CHECK_THAT(interp(0.03, 7, 8), WithinAbs(2.5, 1e-12));
  CHECK_THAT(interp(0.02, 8, 9), WithinAbs(-2.0, 1e-12));
  CHECK_THAT(interp(0.01, 8, 9), WithinAbs(-1.0, 1e-12));
  // And against the law evaluated densely along the path (independent of the walker's levels).
  // Segment 3 runs 0.005 → 0.04: 5/7 of it is 0.03.
  CHECK_THAT(interp(0.03, 4, 6), WithinAbs(law_along(p, path, 3, 5000, 7000), 1e-12));
  CHECK(c.points.size() == 7 * (c.vertices.size() - 1) + 1);
}

TEST_CASE("kc = 0: the dent is force free and reloading starts at the dent", "[curve]") {
  model::LawParams p = table();
  p.kc = 0;
  const auto c = engine::quasi_static_curve(p, {0, 0.02, 0.005, 0.02});
  const double d0 = model::unloading_line(p, 0.02).delta0;
  REQUIRE(c.vertices.size() == 6);
  CHECK_THAT(c.vertices[2].overlap, WithinAbs(d0, 1e-15));
  CHECK(c.vertices[2].branch == Branch::free);
  CHECK(c.vertices[3].force == 0.0);
  CHECK(c.vertices[3].branch == Branch::unloading);
  // Reload line through (0.005, 0) with slope k2(δmax') meets k1 δ at the reset δmax' (eq. 6).
  const double dmax = model::consistent_reset(p, 0.005);
  CHECK_THAT(c.vertices[4].overlap, WithinAbs(dmax, 1e-15));
  CHECK_THAT(c.vertices[4].force, WithinAbs(p.k1 * dmax, 1e-12));
  CHECK(c.vertices[4].branch == Branch::loading);
  CHECK_THAT(c.vertices[5].force, WithinAbs(p.k1 * 0.02, 1e-12));
}

TEST_CASE("f0 and the non-contact ramp add to the curve", "[curve]") {
  model::LawParams p = table();
  p.kc = 0;
  p.f0 = -0.2;
  p.delta_c = 0.01;
  const auto c = engine::quasi_static_curve(p, {-0.02, 0.01, -0.02});
  // −0.02 (separated) → −δc (enter range, eq. 8 = 0) → 0 (f0) → 0.01 (k1 δ + f0) → back.
  REQUIRE(c.vertices.size() >= 5);
  CHECK(c.vertices[0].branch == Branch::separated);
  CHECK_THAT(c.vertices[1].overlap, WithinAbs(-0.01, 1e-15));
  CHECK(c.vertices[1].branch == Branch::non_contact);
  CHECK_THAT(c.vertices[2].force, WithinAbs(-0.2, 1e-15));
  CHECK_THAT(c.vertices[3].force, WithinAbs(100 * 0.01 - 0.2, 1e-12));
}

TEST_CASE("no range: the force jumps from f0 to 0 at contact, two vertices", "[curve]") {
  model::LawParams p = table();
  p.f0 = -0.2;
  const auto c = engine::quasi_static_curve(p, {0.01, -0.01});
  std::size_t at_zero = 0;
  for (const auto& v : c.vertices) at_zero += v.overlap == 0.0;
  CHECK(at_zero == 2);
}
