#pragma once
// Kinds of collision events (reported in every result). Which switch of the table produces which
// kind is model::event_of (switching.hpp).

namespace luding::model {

enum class EventKind {
  contact_start,  // δ ↑ 0
  peak,           // maximum overlap of a compression (δ' = 0 on loading / plastic_limit)
  branch_change,  // any other switch of branch
  turning_point,  // δ' = 0 without a branch change (on the k2 line)
  separation,     // δ ↓ 0
  enter_range,    // δ ↑ −δc
  leave_range,    // δ ↓ −δc
  stuck,          // capture decided (orbit or rest)
  stick,          // oblique: the tangential contact starts sticking (eq. 12, inside the cone)
  slip            // oblique: the tangential contact starts sliding (on the Coulomb cone)
};

inline const char* event_name(EventKind k) {
  switch (k) {
    case EventKind::contact_start: return "contact_start";
    case EventKind::peak: return "peak";
    case EventKind::branch_change: return "branch_change";
    case EventKind::turning_point: return "turning_point";
    case EventKind::separation: return "separation";
    case EventKind::enter_range: return "enter_range";
    case EventKind::leave_range: return "leave_range";
    case EventKind::stuck: return "stuck";
    case EventKind::stick: return "stick";
    case EventKind::slip: return "slip";
  }
  return "branch_change";
}

}  // namespace luding::model
