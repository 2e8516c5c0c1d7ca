// Several pairs in the codes that hold parameters per material (dem/exports_multi_types.cpp,
// exports_mix.cpp): per-type materials are chosen (the truth), the pairs' values made by each
// code's own mixing rule as its source reads (Yade LudingPM.cpp:29-35, 78, 91-94; Woo
// FrictMat.cpp:39, Luding.cpp:28-38; LIGGGHTS' Y* in hooke/hysteresis' k1, E1); the export must
// give back the truth per type, and refuse, naming it, a pair the rule cannot reproduce.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <regex>

#include "dem/exports_multi.hpp"

using namespace luding;
using dem::PairExport;

namespace {
struct Type {
  double r, rho;
  bool wall;
  double k1, kp, kc, phi, g0, mu;  // per-material values (Yade's; Woo's k1, kp stand for k1DivKn, young)
};
// A (type 1, 1 mm glass), B (type 2, 2 mm steel), a wall (type 3).
const std::map<int, Type> kTypes = {{1, {1e-3, 2500, false, 1000, 5000, 500, 0.05, 0.01, 0.3}},
                                    {2, {2e-3, 7800, false, 4000, 30000, 100, 0.10, 0.05, 0.5}},
                                    {3, {0.0, 0.0, true, 8000, 90000, 0, 0.02, 0.04, 0.2}}};
const std::vector<std::pair<int, int>> kPairs = {{1, 1}, {2, 2}, {1, 2}, {1, 3}, {2, 3}};

double reduced(double a, double b) { return a == 0 && b == 0 ? 0.0 : a == 0 ? 2 * b : b == 0 ? 2 * a : 2 * a * b / (a + b); }

PairExport base(const std::string& target, int i, int j) {
  const Type &a = kTypes.at(i), &b = kTypes.at(j);
  PairExport p{"p" + std::to_string(i) + std::to_string(j), i, j, {}};
  p.in.target = target;
  p.in.wall = b.wall;
  p.in.density = a.rho;
  p.in.radius = a.r;
  p.in.radius_other = b.wall ? NAN : b.r;
  const double m1 = 4.0 / 3.0 * M_PI * std::pow(a.r, 3) * a.rho, m2 = b.wall ? INFINITY : 4.0 / 3.0 * M_PI * std::pow(b.r, 3) * b.rho;
  p.in.m_eff = b.wall ? m1 : m1 * m2 / (m1 + m2);
  p.in.r_eff = b.wall ? a.r : a.r * b.r / (a.r + b.r);
  p.in.dt = 1e-6;
  p.in.restitution = 0.8;
  return p;
}

// Yade: every pair's parameters are the code's mix of the two materials.
std::vector<PairExport> yade_pairs() {
  std::vector<PairExport> out;
  for (auto [i, j] : kPairs) {
    PairExport p = base("yade", i, j);
    const Type &a = kTypes.at(i), &b = kTypes.at(j);
    p.in.k1 = reduced(a.k1, b.k1), p.in.kp = reduced(a.kp, b.kp), p.in.kc = reduced(a.kc, b.kc);
    p.in.phi_f = reduced(a.phi, b.phi), p.in.gamma_n = reduced(a.g0, b.g0), p.in.mu = std::min(a.mu, b.mu);
    out.push_back(p);
  }
  return out;
}

double field(const std::string& text, const std::string& head, const std::string& key) {
  const std::size_t at = text.find(head);
  REQUIRE(at != std::string::npos);
  const std::size_t k = text.find(key + "=", at);
  return std::stod(text.substr(k + key.size() + 1));
}

std::vector<double> numbers_after(const std::string& text, const std::string& head) {
  const std::size_t at = text.find(head);
  REQUIRE(at != std::string::npos);
  std::istringstream in(text.substr(at + head.size(), text.find('\n', at) - at - head.size()));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}
}  // namespace

TEST_CASE("yade export of several pairs: one material per type, the truth back, a pair off its rule refused", "[dem][pairs]") {
  const std::string text = dem::export_pairs_text(yade_pairs(), 3);
  for (int t = 1; t <= 3; ++t) {
    const std::string head = "mats[" + std::to_string(t) + "] = O.materials.append(LudingMat(";
    const Type& m = kTypes.at(t);
    CHECK(field(text, head, "k1") == Approx(m.k1).epsilon(1e-12));
    CHECK(field(text, head, "kp") == Approx(m.kp).epsilon(1e-12));
    CHECK(field(text, head, "kc") == Approx(m.kc).margin(1e-9));  // the wall's kc = 0: reduced(a, 0) = 2a
    CHECK(field(text, head, "PhiF") == Approx(m.phi).epsilon(1e-12));
    CHECK(field(text, head, "G0") == Approx(m.g0).epsilon(1e-12));
  }
  CHECK(text.find("utils.wall(0.0, axis=2, sense=0, material=mats[3])") != std::string::npos);
  auto off = yade_pairs();
  off[2].in.k1 *= 1.01;  // A-B's k1 1 % above the harmonic mean of A's and B's own
  CHECK_THROWS_WITH(dem::export_pairs_text(off, 3),
                    Catch::Contains("yade cannot represent pair \"p12\" (types [1, 2])") && Catch::Contains("k1") &&
                        Catch::Contains("2ab/(a + b)"));
  off = yade_pairs();
  off[4].in.mu = 0.6;  // B-wall above B's own 0.5: tan(min(frictionAngle)) cannot exceed it
  CHECK_THROWS_WITH(dem::export_pairs_text(off, 3), Catch::Contains("pair \"p23\" (types [2, 3])") && Catch::Contains("min(frictionAngle)"));
}

TEST_CASE("hysteresis export of several pairs: per-type youngsModulus giving each pair's k1 (E1)", "[dem][pairs]") {
  const std::map<int, double> young = {{1, 5e7}, {2, 2e8}, {3, 1e9}};
  const double nu = 0.45, v = 1.0;
  std::vector<PairExport> pairs;
  for (auto [i, j] : kPairs) {
    PairExport p = base("liggghts-hysteresis", i, j);
    const double y_eff = 1.0 / ((1 - nu * nu) / young.at(i) + (1 - nu * nu) / young.at(j));  // LIGGGHTS' Y*
    const double sr = std::sqrt(p.in.r_eff);
    p.in.k1 = 16.0 / 15.0 * sr * y_eff * std::pow(15.0 * p.in.m_eff * v * v / (16.0 * sr * y_eff), 0.2);  // E1
    p.in.kp = 5 * p.in.k1, p.in.kc = 0.5 * p.in.k1, p.in.phi_f = 0.05 + 0.01 * i, p.in.mu = 0.3;
    p.in.poisson = nu, p.in.v_char = v;
    pairs.push_back(p);
  }
  const std::string text = dem::export_pairs_text(pairs, 3);
  const std::vector<double> y = numbers_after(text, "youngsModulus peratomtype");
  REQUIRE(y.size() == 3);
  for (int t = 1; t <= 3; ++t) CHECK(y[t - 1] == Approx(young.at(t)).epsilon(1e-9));
  const std::vector<double> phi = numbers_after(text, "coefficientPlasticityDepth peratomtypepair 3");
  REQUIRE(phi.size() == 9);
  CHECK(phi[1] == pairs[2].in.phi_f);  // (1, 2)
  CHECK(phi[5] == pairs[4].in.phi_f);  // (2, 3)
  CHECK(text.find("wall/gran model hooke/hysteresis tangential history primitive type 3 zplane 0.0") != std::string::npos);
  pairs[2].in.k1 *= 1.02;
  CHECK_THROWS_WITH(dem::export_pairs_text(pairs, 3), Catch::Contains("pair \"p12\" (types [1, 2])"));
  pairs[2].in.k1 /= 1.02;
  pairs[3].in.f0 = -1e-4;
  CHECK_THROWS_WITH(dem::export_pairs_text(pairs, 3), Catch::Contains("pair \"p13\": hooke/hysteresis has no pull-off force"));
}

TEST_CASE("aspherix export of several pairs: N x N matrices of each pair's own values", "[dem][pairs]") {
  std::vector<PairExport> pairs = yade_pairs();
  for (PairExport& p : pairs) p.in.target = "aspherix", p.in.k1 *= 1.0 + 0.1 * p.i * p.j;  // any per-pair values
  const std::string text = dem::export_pairs_text(pairs, 3);
  const std::vector<double> k = numbers_after(text, "elasticStiffness peratomtypepair 3");
  REQUIRE(k.size() == 9);
  CHECK(k[1] == pairs[2].in.k1);
  CHECK(k[3] == pairs[2].in.k1);  // symmetric
  CHECK(k[7] == pairs[4].in.k1);
  CHECK(k[8] == k[6]);  // wall-wall (never acts) repeats a valid entry of its row
}

TEST_CASE("woo export of several pairs: young in series, ratios as means, the truth back", "[dem][pairs]") {
  const std::map<int, double> young = {{1, 3e7}, {2, 9e7}, {3, 4e8}}, ratio = {{1, 0.2}, {2, 0.3}, {3, 0.5}};
  std::vector<PairExport> pairs;
  for (auto [i, j] : kPairs) {
    PairExport p = base("woo", i, j);
    const double li = kTypes.at(i).r, lj = kTypes.at(j).wall ? li : kTypes.at(j).r;  // a wall: lens (r, r)
    const double area = M_PI * std::pow(std::min(li, lj), 2);
    p.in.kp = 1.0 / (li / (young.at(i) * area) + lj / (young.at(j) * area));  // FrictMat.cpp:39
    p.in.k1 = p.in.kp * 0.5 * (ratio.at(i) + ratio.at(j));                   // Luding.cpp:28
    p.in.kc = 0.1 * p.in.kp, p.in.phi_f = 0.05, p.in.gamma_n = 0.01, p.in.mu = 0.4;
    pairs.push_back(p);
  }
  const std::string text = dem::export_pairs_text(pairs, 3);
  for (int t = 1; t <= 3; ++t) {
    const std::string head = "m[" + std::to_string(t) + "] = LudingMat(";
    CHECK(field(text, head, "young") == Approx(young.at(t)).epsilon(1e-9));
    CHECK(field(text, head, "k1DivKn") == Approx(ratio.at(t)).epsilon(1e-9));
  }
  pairs[2].in.k1 = 0.9 * pairs[2].in.kp;
  CHECK_THROWS_WITH(dem::export_pairs_text(pairs, 3), Catch::Contains("woo cannot represent pair \"p12\" (types [1, 2])"));
}
