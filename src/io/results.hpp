#pragma once
// Results → JSON / CSV (docs/cli.md). NaN is written as null in JSON, as an empty cell in CSV.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::io {

nlohmann::json number_or_null(double x);
nlohmann::json curve_json(const engine::Curve& c);

nlohmann::json derived_json(const model::LawParams& p, const model::Pair& pair);
nlohmann::json collision_json(const model::CollisionResult& r, bool with_events);
// Why a fixed-step result's energy sinks need not add up to the impact energy (issue 12 item 4;
// tests/stress/test_ledger.cpp measures the gap: up to pi/N of the largest term at N steps per period).
inline constexpr const char* kVerletEnergyNote =
    "fixed-step (verlet) accounts: the sinks differ from the impact energy by the scheme's own energy "
    "error (order dt^2, larger in f0 wells); use method exact or a GSL stepper for a balanced ledger";
std::string trajectory_csv(const model::CollisionResult& r);

}  // namespace luding::io
