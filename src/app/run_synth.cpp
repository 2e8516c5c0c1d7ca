// `synth SPEC.json` (docs/fit.md "Worked examples"): a synthetic TARGET from known parameters.
#include "app/runs.hpp"
#include "app/synth.hpp"

namespace luding::app {

Reply run_synth(const Request& r) {
  std::optional<unsigned long long> seed;
  if (auto s = r.values.integer("seed")) seed = static_cast<unsigned long long>(*s);
  Reply out;
  out.doc = in_source(r, [&] { return synthesize(r.doc, r.values.toggle("noise"), seed); });
  return out;
}

}  // namespace luding::app
