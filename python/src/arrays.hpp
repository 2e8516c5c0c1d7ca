#pragma once
// The dense parts of the results as NumPy columns (float64; bool for `stuck`; str for branch
// names), under a result's "arrays" key: one array per field instead of a list of records.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include "engine/curve.hpp"
#include "model/collision.hpp"

namespace luding::python {

// {"vertices": {overlap, force, f_hys, delta_max, branch, kind}, "points": {overlap, force, f_hys, branch}}
pybind11::dict curve_arrays(const engine::Curve& c);
// {velocity, restitution, stuck, contact_time (NaN when stuck), max_overlap, max_force,
//  residual_overlap, exit_velocity}: the columns of `sweep --csv`, from the document's points.
pybind11::dict sweep_arrays(const nlohmann::json& doc);
// {"trajectory": {t, overlap, rate, force, branch}}: the columns of `collide --csv`.
pybind11::dict collision_arrays(const model::CollisionResult& r);

}  // namespace luding::python
