// ludingcal._core: the CLI's commands as functions on Python dicts (docs/python.md). Thin: every
// call goes through adapter.hpp into the same library the ludingcal executable links.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "adapter.hpp"
#include "arrays.hpp"
#include "convert.hpp"
#include "document.hpp"
#include "interrupt.hpp"
#include "io/error.hpp"

#include <cmath>
#include <limits>

#include "engine/sweep.hpp"
#include "io/command_results.hpp"
#include "io/target.hpp"
#include "io/text.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using luding::python::Interrupt;
using luding::python::SolverKeywords;

namespace luding::python::bind {
namespace {

using Opt = std::optional<std::string>;
using OptD = std::optional<double>;

// An integer keyword read as the CLI reads its option: a Python int (or NumPy integer, not a bool)
// in [lo, hi], else InputError naming the keyword; 2**32 + 1 is refused like 300, never wrapped.
std::optional<long long> integer_keyword(py::handle h, const char* name, long long lo, long long hi,
                                         const char* none = "") {
  if (h.is_none()) return std::nullopt;
  const std::string range = "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + none;
  if (PyBool_Check(h.ptr()) || !PyIndex_Check(h.ptr()))
    throw io::InputError(name, range + ", got a " + io::printable(Py_TYPE(h.ptr())->tp_name, 80));
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow == 0 && !(v == -1 && PyErr_Occurred()) && v >= lo && v <= hi) return v;
  PyErr_Clear();
  throw io::InputError(name, range + ", got " + io::printable(py::str(index), 40));
}

unsigned thread_count(py::handle threads) {  // 0: all cores, as the CLI's default
  return unsigned(integer_keyword(threads, "threads", 1, engine::kMaxThreads, " (or None: all cores)").value_or(0));
}

// Result document as a dict, with its dense columns under "arrays".
py::dict with_arrays(const nlohmann::json& doc, py::dict arrays) {
  py::dict d = to_python(doc);
  d["arrays"] = std::move(arrays);
  return d;
}

py::dict curve(py::handle c, py::handle points_arg) {
  const int points = int(integer_keyword(points_arg, "points", 0, io::kMaxCurveDensity).value_or(0));
  const Document d = document(c);
  engine::Curve out;
  const nlohmann::json doc = d.guard([&] { return python::curve(d.json, points, &out); });
  return with_arrays(doc, curve_arrays(out));
}

py::dict collide(py::handle c, Opt method, OptD rel_tol, OptD abs_tol, bool trajectory) {
  const Document d = document(c);
  model::CollisionResult out;
  const SolverKeywords k{method, rel_tol, abs_tol};
  const nlohmann::json doc = d.guard([&] { return python::collide(d.json, k, trajectory, &out); });
  if (!trajectory) return to_python(doc);
  return with_arrays(doc, collision_arrays(out));
}

py::dict sweep(py::handle c, py::handle threads, bool events, Opt method, OptD rel_tol, OptD abs_tol) {
  const Document d = document(c);
  const SolverKeywords k{method, rel_tol, abs_tol};
  const unsigned n = thread_count(threads);
  Interrupt stop;
  const nlohmann::json doc =
      stop.run([&] { return d.guard([&] { return python::sweep(d.json, k, n, events, [&] { stop.poll(); }); }); });
  return with_arrays(doc, sweep_arrays(doc));
}

py::dict fit(py::handle target, Opt method, OptD rel_tol, OptD abs_tol, Opt algorithm, py::handle max_evaluations,
             py::handle seed) {
  const auto evaluations = integer_keyword(max_evaluations, "max_evaluations", io::kMinEvaluations, io::kMaxEvaluations);
  const auto s = integer_keyword(seed, "seed", 0, 0xFFFFFFFFll);
  const Document d = document(target);
  const FitKeywords k{{method, rel_tol, abs_tol},
                      algorithm,
                      evaluations ? std::optional<long>(long(*evaluations)) : std::nullopt,
                      s ? std::optional<unsigned>(unsigned(*s)) : std::nullopt};
  Interrupt stop;
  return to_python(stop.run([&] { return d.guard([&] { return python::fit(d.json, k, [&] { stop.poll(); }); }); }));
}

py::dict synth(py::handle spec, std::optional<bool> noise, py::handle seed_arg) {
  const auto s = integer_keyword(seed_arg, "seed", 0, std::numeric_limits<long long>::max());
  const std::optional<unsigned long long> seed = s ? std::optional<unsigned long long>(*s) : std::nullopt;
  const Document d = document(spec);
  return to_python(d.guard([&] { return python::synth(d.json, noise, seed); }));
}

py::array_t<double> restitution(py::handle c, py::array_t<double, py::array::c_style | py::array::forcecast> v,
                                py::handle threads, Opt method, OptD rel_tol, OptD abs_tol) {
  const Document d = document(c);
  if (v.ndim() != 1)
    throw std::invalid_argument("velocities: must be one-dimensional, got " + std::to_string(v.ndim()) + " dimensions");
  std::vector<double> in(v.data(), v.data() + v.size());
  for (std::size_t i = 0; i < in.size(); ++i)  // JSON cannot hold them, so io/ would show them as null
    if (!std::isfinite(in[i]))
      throw io::InputError("velocities[" + std::to_string(i) + "]",
                           std::string("must be finite, got ") + (in[i] != in[i] ? "nan" : in[i] > 0 ? "inf" : "-inf"));
  const SolverKeywords k{method, rel_tol, abs_tol};
  const unsigned n = thread_count(threads);
  Interrupt stop;  // released GIL; restitution has no progress hook, it returns in ~µs per velocity
  const std::vector<double> e =
      stop.run([&] { return d.guard([&] { return python::restitution(d.json, in, k, n); }); });
  return py::array_t<double>(py::ssize_t(e.size()), e.data());
}

std::string export_text(py::handle doc, const std::string& code, OptD dt) {
  const Document d = document(doc);
  return d.guard([&] { return python::export_text(d.json, code, dt); });
}

}  // namespace
}  // namespace luding::python::bind

PYBIND11_MODULE(_core, m) {
  namespace lp = luding::python;
  m.doc() =
      "ludingcal: the Luding (2008) adhesive elasto-plastic contact law - exact curves, collisions, "
      "sweeps, calibration (docs/python.md)";
  m.attr("__version__") = lp::version();
  lp::register_errors(m);
  m.def("curve", &lp::bind::curve, "case"_a, "points"_a = 0,
        "Quasi-static force-overlap curve along case['path'] (ludingcal curve).");
  m.def("collide", &lp::bind::collide, "case"_a, py::kw_only(), "method"_a = py::none(), "rel_tol"_a = py::none(),
        "abs_tol"_a = py::none(), "trajectory"_a = false,
        "One two-body collision at case['impact'] (ludingcal collide).");
  m.def("sweep", &lp::bind::sweep, "case"_a, "threads"_a = py::none(), py::kw_only(), "events"_a = false,
        "method"_a = py::none(), "rel_tol"_a = py::none(), "abs_tol"_a = py::none(),
        "Collisions over case['sweep']['velocities'] with sticking windows (ludingcal sweep); releases the GIL.");
  m.def("fit", &lp::bind::fit, "target"_a, py::kw_only(), "method"_a = py::none(), "rel_tol"_a = py::none(),
        "abs_tol"_a = py::none(), "algorithm"_a = py::none(), "max_evaluations"_a = py::none(), "seed"_a = py::none(),
        "Calibrate the free parameters of a TARGET document (ludingcal fit); releases the GIL.");
  m.def("synth", &lp::bind::synth, "spec"_a, py::kw_only(), "noise"_a = py::none(), "seed"_a = py::none(),
        "Synthetic TARGET document from known parameters (ludingcal synth).");
  m.def("restitution", &lp::bind::restitution, "case"_a, "velocities"_a, py::kw_only(), "threads"_a = py::none(),
        "method"_a = py::none(), "rel_tol"_a = py::none(), "abs_tol"_a = py::none(),
        "Normal restitution at each velocity (NumPy float64 in and out), without JSON results.");
  m.def("export", &lp::bind::export_text, "result_or_case"_a, "code"_a, py::kw_only(), "dt"_a = py::none(),
        "Ready-to-paste DEM input text for a fit result (one pair or `pairs`) or a case, at the step "
        "`ludingcal export` uses (the fit's dt; t_c/50 for a continuum fit; dt when given).");
  m.def(
      "_echo", [](py::handle doc) { return lp::to_python(lp::to_json(doc)); },
      "The document through the JSON conversion and back (tests, benchmarks).");
  m.def(
      "params", [] { return lp::to_python(lp::params()); }, "The contact parameter table (ludingcal params).");
}
