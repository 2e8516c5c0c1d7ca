#pragma once
// Branches of the normal force law (docs/model.md eq. 5, 7, 8). Returned by the law and reported,
// never re-derived from floats elsewhere.

namespace luding::model {

enum class Branch {
  loading,        // f = k1 δ (virgin loading line)
  unloading,      // f = k2 (δ − δ0) (un- and reloading line)
  adhesive,       // f = −kc δ (kc > 0)
  plastic_limit,  // f = kp (δ − δ0*) beyond δ* (kp_line convention)
  non_contact,    // −δc < δ ≤ 0: f = f0 (1 + δ/δc), eq. (8)
  free,           // force-free dent 0 < δ < δ0 when kc = 0 (damping still acts)
  separated       // out of the interaction range: no force at all
};

// Number of branches (enumerators of Branch): the size of any table indexed by a branch.
inline constexpr int kBranchCount = static_cast<int>(Branch::separated) + 1;

inline const char* branch_name(Branch b) {
  switch (b) {
    case Branch::loading: return "loading";
    case Branch::unloading: return "unloading";
    case Branch::adhesive: return "adhesive";
    case Branch::plastic_limit: return "plastic_limit";
    case Branch::non_contact: return "non_contact";
    case Branch::free: return "free";
    case Branch::separated: return "separated";
  }
  return "separated";
}

// Branches on which the overlap is positive (the contact is closed).
inline bool in_contact(Branch b) {
  return b == Branch::loading || b == Branch::unloading || b == Branch::adhesive || b == Branch::plastic_limit ||
         b == Branch::free;
}

}  // namespace luding::model
