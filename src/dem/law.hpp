#pragma once
// The law's values in a DEM-code input (docs/dialects.md): the one place that decides which
// fields of model::LawParams a code receives. Both structs are a model::LawParams (absolute k1,
// kp, kc [N/m], φf, γn [N s/m], f0 [N], δc [m]) with the code's a12 and switches beside.
#include "dialect.hpp"
#include "exports.hpp"
#include "model/params.hpp"

namespace luding::dem {

// The routine's parameters: the law's, with f0 where the code has it (has_f0) and δc where it
// has the eq. (8) ramp (has_delta_c), else 0. The rest of `code` (the code, a12 as the code
// forms it, conv: limitForce, reset) is kept.
Params with_law(Params code, const model::LawParams& p);

// An export's parameters: k1, kp, kc, φf, γn and f0 as given, whatever the target. A target
// whose code has no f0 refuses it (hooke/hysteresis, LAMMPS) or says it is not exported
// (MercuryDPM), so an f0 is never dropped silently. The rest of `in` (a12, conv) is kept.
ExportInput with_law(ExportInput in, const model::LawParams& p);

}  // namespace luding::dem
