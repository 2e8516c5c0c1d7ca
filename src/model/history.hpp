#pragma once
// Contact history (state), kept apart from parameters: the law returns the next state and the
// caller commits it, so a rejected trial step can never corrupt the history.

namespace luding::model {

struct History {
  double delta_max = 0.0;  // largest overlap of the current un/reloading line, eq. (6)
};

// The un/reloading line f = k2 (δ − δ0) belonging to a history, eq. (3), (4).
struct Line {
  double k2 = 0.0;
  double delta0 = 0.0;
  double dk = 0.0;  // k2 − k1, formed without cancellation (eq. 3): (kp − k1) δmax/δ*
};

}  // namespace luding::model
