// What a parameter on its bound means (fit/advice.hpp, docs/fit.md "Warnings"): physical words,
// and never a k1 bound further from the material's Hertz-equivalent k_H.
#include <catch2/catch.hpp>

#include "fit/advice.hpp"

using namespace luding::fit;
using Catch::Matchers::Contains;

TEST_CASE("on bound: k1 is judged against Hertz, never widened away from it", "[fit][advice]") {
  const double kh = 2.906e6;
  // The glass-bead story: k1 on the lower hertz_factor bound k_H/10.
  const std::string soft = bound_advice({Param::k1, true, kh / 10, kh * 10, kh / 10, kh / 10, kh, false});
  CHECK_THAT(soft, Contains("softer than Hertz by a factor 10 or more"));
  CHECK_THAT(soft, !Contains("widen"));
  CHECK_THAT(soft, Contains("a bound further from the material is no remedy"));
  // Upper bound above Hertz: stiffer, no widening either.
  const std::string stiff = bound_advice({Param::k1, false, kh / 10, kh * 5, kh * 5, kh * 5, kh, false});
  CHECK_THAT(stiff, Contains("stiffer than Hertz by a factor 5 or more"));
  CHECK_THAT(stiff, !Contains("widen"));
  // A user's lower bound that lies above k_H: moving it towards k_H is the remedy.
  const std::string towards = bound_advice({Param::k1, true, 3 * kh, 30 * kh, 3 * kh, 3 * kh, kh, false});
  CHECK_THAT(towards, Contains("move it towards k_H (lower bound 2.906e+06)"));
  // Without a material the old advice stands: widen by a decade.
  const std::string none = bound_advice({Param::k1, true, 100, 1e5, 100, 100, NAN, false});
  CHECK_THAT(none, Contains("widen free.k1 (lower bound to 10"));
}

TEST_CASE("on bound: the other parameters in physical words", "[fit][advice]") {
  CHECK_THAT(bound_advice({Param::phi_f, true, 1e-4, 1, 1e-4, 1e5, NAN, true}),
             Contains("plastic flow from the smallest overlaps") && Contains("the bound was derived"));
  CHECK_THAT(bound_advice({Param::phi_f, false, 1e-4, 1, 1, 1e5, NAN, true}),
             Contains("no plastic limit") && Contains("the bound is the parameter's domain") && !Contains("widen"));
  CHECK_THAT(bound_advice({Param::kp, true, 1.01e5, 1e7, 1.01e5, 1e5, NAN, false}),
             Contains("no plastic dissipation (kp -> k1"));
  CHECK_THAT(bound_advice({Param::kp, false, 1.01e5, 1e6, 1e6, 1e5, NAN, false}), Contains("kp/k1 = 10"));
  CHECK_THAT(bound_advice({Param::kc, true, 0, 1e6, 0, 1e5, NAN, true}), Contains("fix kc = 0"));
  CHECK_THAT(bound_advice({Param::e, false, 0.05, 1, 1, 1e5, NAN, true}), Contains("drop e from free"));
  CHECK_THAT(bound_advice({Param::e, true, 0.05, 1, 0.05, 1e5, NAN, true}),
             Contains("more damping than e = 0.05") && !Contains("widen"));
}
