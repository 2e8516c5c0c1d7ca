// Fuzz property of TARGET.json parsing (interface.md "TARGET.json", io/target.hpp): every input
// either yields a fit problem that is well posed as io/ promises (bounds inside each symbol's
// domain, starts inside the bounds, finite data with σ > 0, a valid embedded case), or is refused
// with io::InputError. Any other exception is a bug.
#include <cmath>
#include <exception>
#include <set>
#include <string>

#include "case_mutator.hpp"
#include "checks.hpp"
#include "invariants.hpp"
#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/target.hpp"

namespace luding::fuzz {

namespace {
constexpr const char* kTarget = "target";

void require(bool ok, const std::string& what) {
  if (!ok) fail(kTarget, what);
}

void check_free(const io::Target& t) {
  require(!t.free.empty(), "no free parameter");
  std::set<std::string> seen;
  for (const io::FreeBound& f : t.free) {
    const std::string at = "free." + f.symbol() + ": ";
    require(seen.insert(f.symbol()).second, at + "listed twice");
    using luding::fit::Param;
    require(f.param == Param::k1 || f.param == Param::kp || f.param == Param::kc || f.param == Param::phi_f ||
                f.param == Param::f0,
            at + "unknown symbol");
    require(std::isfinite(f.lo) && std::isfinite(f.hi) && f.lo < f.hi,
            at + "bounds [" + num(f.lo) + ", " + num(f.hi) + "] must be finite with lo < hi");
    if (f.param == Param::k1 || f.param == Param::kp || f.param == Param::phi_f)
      require(f.lo > 0.0, at + "lower bound <= 0");
    if (f.param == Param::kc) require(f.lo >= 0.0, at + "lower bound < 0");
    if (f.param == Param::f0) require(f.hi <= 0.0, at + "upper bound > 0");
    require(std::isnan(f.start) || (f.start >= f.lo && f.start <= f.hi),
            at + "start " + num(f.start) + " outside the bounds");
    if (f.scale == luding::fit::Scale::log) require(f.lo > 0.0, at + "log scale with lo <= 0");
  }
}

void check_data(const io::Target& t) {
  require(!t.restitution.empty() || !t.pull_off.empty() || !t.contact_time.empty(), "no target data");
  auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  for (const auto& d : t.restitution)
    require(pos(d.velocity) && std::isfinite(d.value) && pos(d.sigma),
            "restitution datum v = " + num(d.velocity) + ", value " + num(d.value) + ", sigma " + num(d.sigma));
  for (const auto& d : t.contact_time)
    require(pos(d.velocity) && pos(d.value) && pos(d.sigma),
            "contact_time datum v = " + num(d.velocity) + ", value " + num(d.value) + ", sigma " + num(d.sigma));
  for (const auto& d : t.pull_off) {
    require(pos(d.preload_force) != pos(d.preload_overlap), "pull_off datum needs exactly one preload");
    require(std::isfinite(d.value) && pos(d.sigma), "pull_off datum value " + num(d.value) + ", sigma " + num(d.sigma));
  }
  const io::OptimizerSettings& o = t.optimizer;
  // 0: the default budget of fit::default_budget (scaled with free parameters and data).
  require(!o.algorithm.empty(), "empty optimizer.algorithm");
  require((o.max_evaluations == 0 || o.max_evaluations >= 10) && o.max_evaluations <= 100000000,
          "optimizer.max_evaluations = " + std::to_string(o.max_evaluations));
  if (o.starts) require(*o.starts >= 1 && *o.starts <= 50, "optimizer.starts = " + std::to_string(*o.starts));
  if (o.global_fraction)
    require(*o.global_fraction >= 0.0 && *o.global_fraction < 1.0,
            "optimizer.global_fraction = " + num(*o.global_fraction));
}
}  // namespace

void check_target_input(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = io::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz input");
  } catch (const io::InputError&) {  // invalid JSON, or over a limit of io/limits.hpp (depth, duplicates)
    j = mutated_target(data, size);  // not JSON: structured edits of a valid target instead
  }
  io::Target t;
  try {
    t = io::parse_target(j);
  } catch (const io::InputError&) {
    return;
  } catch (const std::exception& e) {
    fail(kTarget, std::string("parse_target threw a non-InputError exception: ") + e.what());
  } catch (...) {
    fail(kTarget, "parse_target threw a non-std exception");
  }
  check_free(t);
  check_data(t);
  std::string free;
  for (const io::FreeBound& f : t.free) free += f.symbol() + " ";
  const bool collisions = !t.restitution.empty() || !t.contact_time.empty();
  check_case(kTarget, t.c, io::Needs{.mass = collisions}, free);
}

}  // namespace luding::fuzz
