#include "arrays.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>

#include "io/result_fields.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace luding::python {

namespace {
template <class Row, class Get>
py::array_t<double> column(const std::vector<Row>& rows, Get get) {
  py::array_t<double> a(py::ssize_t(rows.size()));
  double* out = a.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) out[i] = get(rows[i]);
  return a;
}

// Names as a NumPy str array (dtype <U…), so that `a["branch"] == "loading"` is a mask.
template <class Row, class Get>
py::object names(const std::vector<Row>& rows, Get get) {
  py::list l(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) l[i] = py::str(get(rows[i]));
  return py::module_::import("numpy").attr("array")(l, "dtype"_a = "str");
}

py::dict vertex_arrays(const std::vector<engine::Vertex>& v, bool with_kind) {
  using V = engine::Vertex;
  py::dict d;
  d["overlap"] = column(v, [](const V& x) { return x.overlap; });
  d["force"] = column(v, [](const V& x) { return x.force; });
  d["f_hys"] = column(v, [](const V& x) { return x.f_hys; });
  d["branch"] = names(v, [](const V& x) { return model::branch_name(x.branch); });
  if (with_kind) {
    d["delta_max"] = column(v, [](const V& x) { return x.delta_max; });
    d["kind"] = names(v, [](const V& x) { return engine::vertex_kind_name(x.kind); });
  }
  return d;
}
}  // namespace

py::dict curve_arrays(const engine::Curve& c) {
  py::dict d;
  d["vertices"] = vertex_arrays(c.vertices, true);
  if (!c.points.empty()) d["points"] = vertex_arrays(c.points, false);
  return d;
}

py::dict sweep_arrays(const nlohmann::json& doc) {
  const nlohmann::json& p = doc.at("points");
  auto number = [&](const char* key) {  // null (a stuck point's contact_time) → NaN
    py::array_t<double> a(py::ssize_t(p.size()));
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto& x = p[i].at(key);
      a.mutable_data()[i] = x.is_null() ? NAN : x.get<double>();
    }
    return a;
  };
  py::dict d;
  d["velocity"] = number("velocity");
  // The sweep's cells of the field table (io/result_fields.hpp), in the CSV's column order.
  for (std::size_t c = 0; c < std::size(io::kSweepCsvCells); ++c) {
    if (c == 1) {  // the stuck column sits before contact_time
      py::array_t<bool> stuck(py::ssize_t(p.size()));
      for (std::size_t i = 0; i < p.size(); ++i) stuck.mutable_data()[i] = p[i].at("stuck").get<bool>();
      d["stuck"] = stuck;
    }
    d[io::kSweepCsvCells[c].name] = number(io::kSweepCsvCells[c].name);
  }
  // Oblique points (every point separated) carry the table's oblique rows too.
  const bool oblique = !p.empty() && std::all_of(p.begin(), p.end(), [](const auto& x) { return x.contains("spin_out"); });
  if (oblique) d["restitution_tangential"] = number("restitution_tangential");
  if (oblique)
    for (const io::ResultField& f : io::kResultFields)
      if (f.when == io::FieldWhen::oblique && f.group == io::FieldGroup::none) d[f.key] = number(f.key);
  return d;
}

py::dict collision_arrays(const model::CollisionResult& r) {
  using S = model::Sample;
  const auto& s = r.trajectory;
  py::dict t;
  t["t"] = column(s, [](const S& x) { return x.t; });
  t["overlap"] = column(s, [](const S& x) { return x.overlap; });
  t["rate"] = column(s, [](const S& x) { return x.rate; });
  t["force"] = column(s, [](const S& x) { return x.force; });
  t["branch"] = names(s, [](const S& x) { return model::branch_name(x.branch); });
  py::dict d;
  d["trajectory"] = t;
  return d;
}

}  // namespace luding::python
