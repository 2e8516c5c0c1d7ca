// The tangential law of a case (io/contact.cpp, model::TangentialLaw): LIGGGHTS tan_luding's ratio
// properties coeffFrictionStiffness (k_t/k1) and FrictionViscosity (γ_t/γ_n), the conventions they
// replace, and their refusals (exit 2 naming the key).
#include <catch2/catch.hpp>

#include <string>

#include "io/case.hpp"
#include "io/error.hpp"
#include "model/stiffness.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
json base() {
  return json::parse(R"({"bodies": [{"radius": 1e-3, "density": 2000}, {"wall": true}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                "coefficientPlasticityDepth": 0.05, "coefficientRestitution": 0.8, "coefficientFriction": 0.3},
    "impact": {"velocity": 0.5, "angle_deg": 30}})");
}
io::Case parse(const json& j) { return io::parse_case(j, io::Needs{.mass = true, .impact = true}); }
std::string error_of(const json& j) {
  try {
    parse(j);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("defaults: k_t = k1, gamma_t = gamma_n, exactly as before the ratios existed", "[tangential]") {
  const io::Case c = parse(base());
  CHECK(c.scene.tangential.k_t == c.law.k1);
  CHECK(c.scene.tangential.gamma_t == c.law.gamma_n);
  CHECK(c.law.tangential.mu == 0.3);
  CHECK(c.law.tangential.kt_ratio == 1.0);
  CHECK(c.law.tangential.gt_ratio == 1.0);
  json j = base();
  j["conventions"] = {{"tangential_stiffness", "two_sevenths"}};
  j["contact"]["tangential_damping"] = "off";
  const io::Case d = parse(j);
  CHECK(d.scene.tangential.k_t == model::two_sevenths(d.law.k1));  // bit for bit
  CHECK(d.scene.tangential.gamma_t == 0.0);
  CHECK(d.law.tangential.gt_ratio == 0.0);
}

TEST_CASE("coeffFrictionStiffness and FrictionViscosity scale k1 and gamma_n", "[tangential]") {
  json j = base();
  j["contact"]["coeffFrictionStiffness"] = 0.4;
  j["contact"]["FrictionViscosity"] = 0.5;
  const io::Case c = parse(j);
  CHECK(c.scene.tangential.k_t == 0.4 * c.law.k1);
  CHECK(c.scene.tangential.gamma_t == 0.5 * c.law.gamma_n);
  CHECK(c.resolved["contact"]["coeffFrictionStiffness"] == 0.4);
  CHECK_FALSE(parse(base()).resolved["contact"].contains("coeffFrictionStiffness"));  // echoed when given
}

TEST_CASE("a ratio against its convention, or outside its domain, is refused naming the key", "[tangential]") {
  json j = base();
  j["contact"]["coeffFrictionStiffness"] = 0.4;
  j["conventions"] = {{"tangential_stiffness", "two_sevenths"}};
  CHECK_THAT(error_of(j), Contains("contact.coeffFrictionStiffness: given together with"));
  j = base();
  j["contact"]["FrictionViscosity"] = 0.5;
  j["contact"]["tangential_damping"] = "off";
  CHECK_THAT(error_of(j), Contains("contact.FrictionViscosity: given together with tangential_damping off"));
  j = base();
  j["contact"]["coeffFrictionStiffness"] = 0.0;
  CHECK_THAT(error_of(j), Contains("contact.coeffFrictionStiffness: must be"));
  j = base();
  j["contact"]["FrictionViscosity"] = -1.0;
  CHECK_THAT(error_of(j), Contains("contact.FrictionViscosity: must be"));
}
