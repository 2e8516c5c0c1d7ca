#include "case_mutator.hpp"

#include <cmath>
#include <string>

#include "byte_reader.hpp"

namespace luding::fuzz {

namespace {
using nlohmann::json;

const char* const kTemplates[] = {
    R"({"bodies": [{"radius": 1e-3, "density": 2000, "youngsModulus": 5e6, "poissonsRatio": 0.45},
                   {"radius": 2e-3, "density": 3000, "youngsModulus": 1e7, "poissonsRatio": 0.3}],
        "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                    "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.05,
                    "coefficientRestitution": 0.9, "pullOffForce": -1e-4, "coefficientFriction": 0.3,
                    "contact_distance_factor": 1.01},
        "impact": {"velocity": 0.5, "angle_deg": 30}, "path": [0, 2e-5, 5e-6, 3e-5, 0],
        "sweep": {"velocities": {"from": 0.01, "to": 1, "count": 5, "spacing": "log"}},
        "solver": {"method": "rk8pd", "rel_tol": 1e-10, "abs_tol": 1e-14}})",
    R"({"bodies": [{"radius": 0.5, "density": 1}, {"wall": true}],
        "contact": {"k1": 100, "kp": 500, "kc": 100, "phi_f": 0.05, "f0": -0.5, "gamma_n": 0.1},
        "conventions": {"above_plastic_limit": "k1_unbounded", "adhesive_reset": "fixed_k2"},
        "impact": {"velocity": 1}, "path": [0.02, 0.005, 0.04, -0.001],
        "sweep": {"velocities": [0.1, 1, 10]}, "solver": {"method": "verlet", "dt": 1e-4}})",
    R"({"bodies": [{"radius": 1e-3, "density": 2000, "youngsModulus": 1e8, "poissonsRatio": 0.2},
                   {"wall": true, "youngsModulus": 2e11, "poissonsRatio": 0.3}],
        "contact": {"characteristicVelocity": 1, "useCharacteristicVelocity": "on",
                    "coefficientMaxElasticStiffness": 2, "coefficientPlasticityDepth": 0.1,
                    "viscous": "on", "FluidViscosity": 1e-3, "CriticalStokes": 10, "MaximumRestitution": 0.9},
        "conventions": {"stokes": "impact", "limit_force": true}, "impact": {"velocity": 0.1}})"};

// Keys worth pushing to their limits (JSON pointers; missing parents are created).
const char* const kFields[] = {"/bodies/0/radius",
                               "/bodies/0/density",
                               "/bodies/1/radius",
                               "/bodies/1/density",
                               "/bodies/0/youngsModulus",
                               "/bodies/0/poissonsRatio",
                               "/bodies/1/youngsModulus",
                               "/bodies/1/poissonsRatio",
                               "/bodies/1/wall",
                               "/contact/elasticStiffness",
                               "/contact/coefficientMaxElasticStiffness",
                               "/contact/coefficientAdhesionStiffness",
                               "/contact/coefficientPlasticityDepth",
                               "/contact/pullOffForce",
                               "/contact/coefficientRestitution",
                               "/contact/contact_distance_factor",
                               "/contact/characteristicVelocity",
                               "/contact/coefficientFriction",
                               "/contact/FluidViscosity",
                               "/contact/CriticalStokes",
                               "/contact/MaximumRestitution",
                               "/contact/k1",
                               "/contact/kp",
                               "/contact/kc",
                               "/contact/phi_f",
                               "/contact/f0",
                               "/contact/gamma_n",
                               "/impact/velocity",
                               "/impact/angle_deg",
                               "/path/0",
                               "/path/1",
                               "/path/2",
                               "/sweep/velocities/from",
                               "/sweep/velocities/to",
                               "/sweep/velocities/count",
                               "/sweep/velocities/0",
                               "/solver/rel_tol",
                               "/solver/abs_tol",
                               "/solver/dt",
                               "/solver/steps_per_period"};

// Boundary values of the validation and of double arithmetic.
const double kValues[] = {0.0,
                          -0.0,
                          4.9e-324,
                          2.2250738585072014e-308,
                          1e-300,
                          1e-16,
                          0.9999999999999999,
                          1.0,
                          1.0000000000000002,
                          2.0,
                          0.05,
                          0.0500000001,
                          89.99999999999999,
                          90.0,
                          5e6,
                          4999999.999999999,
                          0.5,
                          0.49999999999999994,
                          -1.0,
                          1e16,
                          1e154,
                          1e300,
                          1.7976931348623157e308,
                          -1e308,
                          -4.9e-324,
                          3.0,
                          1e-9,
                          1e9};

json value(ByteReader& in) {
  const std::uint8_t k = in.byte();
  if (k < 160) return kValues[k % (sizeof kValues / sizeof kValues[0])];
  if (k < 200) {  // any magnitude, either sign
    const double x = std::pow(10.0, in.uniform(-320.0, 308.0));
    return k & 1 ? -x : x;
  }
  if (k < 215) return json(int(in.byte()) - 8);
  if (k < 225) return json("on");
  if (k < 232) return json(nullptr);
  if (k < 240) return json(k & 1);
  if (k < 248) return json::array({1.0, 2.0});
  return json::object();
}
}  // namespace

namespace {
template <std::size_t NT, std::size_t NF>
json mutate(const char* const (&templates)[NT], const char* const (&fields)[NF], const std::uint8_t* data,
            std::size_t size) {
  ByteReader in(data, size);
  json j = json::parse(templates[in.byte() % NT]);
  for (int edit = 0; edit < 8 && !in.empty(); ++edit) {
    const std::uint8_t f = in.byte();
    const json::json_pointer ptr(fields[f % NF]);
    try {
      if (f >= 240 && j.contains(ptr.parent_pointer()) && j.at(ptr.parent_pointer()).is_object())
        j.at(ptr.parent_pointer()).erase(ptr.back());  // remove the key
      else
        j[ptr] = value(in);
    } catch (const json::exception&) {
      // the template has another shape there (e.g. a list instead of an object): skip the edit
    }
  }
  return j;
}

const char* const kTargetTemplates[] = {
    R"({"case": {"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}],
                 "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                             "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.05}},
        "free": {"k1": [100, 1e5], "phi_f": {"bounds": [1e-4, 0.5], "start": 0.1, "scale": "log"},
                 "kc": [0, 1e4], "f0": [-1, 0]},
        "targets": {"restitution": [{"velocity": 0.1, "value": 0.84, "sigma": 0.01}],
                    "pull_off": [{"preload_force": 1e-3, "value": -2e-4, "sigma": 1e-5}],
                    "contact_time": [{"velocity": 0.1, "value": 2.1e-4, "sigma": 1e-6}]},
        "optimizer": {"algorithm": "auto", "max_evaluations": 500, "seed": 7, "starts": 2, "global_fraction": 0.5}})"};

const char* const kTargetFields[] = {"/case/bodies/0/radius",
                                     "/case/bodies/0/density",
                                     "/case/bodies/1/radius",
                                     "/case/contact/elasticStiffness",
                                     "/case/contact/coefficientMaxElasticStiffness",
                                     "/case/contact/coefficientAdhesionStiffness",
                                     "/case/contact/coefficientPlasticityDepth",
                                     "/case/contact/kp",
                                     "/free/k1/0",
                                     "/free/k1/1",
                                     "/free/kp/0",
                                     "/free/kp/1",
                                     "/free/phi_f/bounds/0",
                                     "/free/phi_f/bounds/1",
                                     "/free/phi_f/start",
                                     "/free/kc/0",
                                     "/free/kc/1",
                                     "/free/f0/0",
                                     "/free/f0/1",
                                     "/targets/restitution/0/velocity",
                                     "/targets/restitution/0/value",
                                     "/targets/restitution/0/sigma",
                                     "/targets/pull_off/0/preload_force",
                                     "/targets/pull_off/0/preload_overlap",
                                     "/targets/pull_off/0/value",
                                     "/targets/pull_off/0/sigma",
                                     "/targets/contact_time/0/value",
                                     "/targets/contact_time/0/velocity",
                                     "/optimizer/max_evaluations",
                                     "/optimizer/seed",
                                     "/optimizer/starts",
                                     "/optimizer/global_fraction",
                                     "/truth/k1"};
}  // namespace

json mutated_case(const std::uint8_t* data, std::size_t size) { return mutate(kTemplates, kFields, data, size); }

json mutated_target(const std::uint8_t* data, std::size_t size) {
  return mutate(kTargetTemplates, kTargetFields, data, size);
}

}  // namespace luding::fuzz
