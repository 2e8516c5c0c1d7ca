#include "switching.hpp"

#include "law.hpp"

namespace luding::model {

namespace {
bool kp_line_reached(const LawParams& p, const History& h) {
  return p.conv.above_plastic_limit == AbovePlasticLimit::kp_line && h.delta_max >= delta_star(p);
}
void add(Guards& gs, Switch s, int dir, Branch next) { gs.list[gs.count++] = {s, dir, next}; }
// Leaving the line downwards: adhesive branch (kc > 0) or the force-free dent (kc = 0).
Branch below_line(const LawParams& p) { return p.kc > 0.0 ? Branch::adhesive : Branch::free; }
}  // namespace

Branch branch_outside(const LawParams& p) { return has_non_contact(p) ? Branch::non_contact : Branch::separated; }

LinearForce branch_force(const LawParams& p, const History& h, Branch b, double gamma) {
  switch (b) {
    case Branch::loading: return {p.k1, p.f0, gamma};
    case Branch::unloading:
    case Branch::plastic_limit: {
      const Line l = unloading_line(p, b == Branch::plastic_limit ? delta_star(p) : h.delta_max);
      return {l.k2, -l.k2 * l.delta0 + p.f0, gamma};
    }
    case Branch::adhesive: return {-p.kc, p.f0, gamma};
    case Branch::free: return {0.0, p.f0, clipping(p) ? 0.0 : gamma};
    case Branch::non_contact: return has_non_contact(p) ? LinearForce{p.f0 / p.delta_c, p.f0, 0.0} : LinearForce{};
    case Branch::separated: return {};
  }
  return {};
}

const char* switch_name(Switch s) {
  switch (s) {
    case Switch::turning: return "turning_point";
    case Switch::reload: return "reload";
    case Switch::adhesion: return "adhesion";
    case Switch::plastic_limit: return "plastic_limit";
    case Switch::contact: return "contact";
    case Switch::range: return "range";
    case Switch::force_zero: return "force_zero";
  }
  return "contact";
}

Guards guards(const LawParams& p, const History& h, Branch b) {
  Guards gs;
  const bool none = p.conv.adhesive_reset == AdhesiveReset::none;
  const bool kp_line = p.conv.above_plastic_limit == AbovePlasticLimit::kp_line;
  switch (b) {
    case Branch::loading:
      add(gs, Switch::turning, -1, Branch::unloading);
      if (kp_line) add(gs, Switch::plastic_limit, +1, Branch::plastic_limit);
      break;
    case Branch::plastic_limit:
      add(gs, Switch::turning, -1, Branch::plastic_limit);
      add(gs, Switch::plastic_limit, -1, Branch::unloading);
      break;
    case Branch::unloading:
      add(gs, Switch::reload, +1, kp_line_reached(p, h) ? Branch::plastic_limit : Branch::loading);
      add(gs, Switch::adhesion, -1, below_line(p));
      add(gs, Switch::turning, +1, Branch::unloading);
      add(gs, Switch::turning, -1, Branch::unloading);
      if (clipping(p)) add(gs, Switch::force_zero, -1, Branch::free);
      break;
    case Branch::adhesive:
    case Branch::free:
      if (none)
        add(gs, Switch::adhesion, +1, Branch::unloading);
      else if (!(b == Branch::free && clipping(p)))
        add(gs, Switch::turning, +1, Branch::unloading);
      add(gs, Switch::contact, -1, branch_outside(p));
      break;
    case Branch::non_contact:
      add(gs, Switch::contact, +1, Branch::loading);
      add(gs, Switch::range, -1, Branch::separated);
      break;
    case Branch::separated:
      if (has_non_contact(p))
        add(gs, Switch::range, +1, Branch::non_contact);
      else
        add(gs, Switch::contact, +1, Branch::loading);
      break;
  }
  return gs;
}

double switch_value(const LawParams& p, const History& h, Switch s, double delta, double delta_dot, double gamma) {
  switch (s) {
    case Switch::turning: return delta_dot;
    case Switch::reload: return kp_line_reached(p, h) ? delta - delta_star(p) : delta - h.delta_max;
    case Switch::adhesion: return delta - delta_min(p, unloading_line(p, h.delta_max));
    case Switch::plastic_limit: return delta - delta_star(p);
    case Switch::contact: return delta;
    case Switch::range: return delta + p.delta_c;
    case Switch::force_zero: {
      const Line l = unloading_line(p, h.delta_max);
      return l.k2 * (delta - l.delta0) + gamma * delta_dot + p.f0;
    }
  }
  return delta;
}

double level(const LawParams& p, const History& h, Switch s) {
  return 0.0 - switch_value(p, h, s, 0.0, 0.0, 0.0);  // 0 − g(0): +0 at δ = 0 (contact)
}

EventKind event_of(const Guard& g, Branch from) {
  switch (g.kind) {
    case Switch::contact: return g.direction > 0 ? EventKind::contact_start : EventKind::separation;
    case Switch::range: return g.direction > 0 ? EventKind::enter_range : EventKind::leave_range;
    case Switch::turning:
      if (g.direction < 0 && (from == Branch::loading || from == Branch::plastic_limit)) {
        return EventKind::peak;  // a compression peak (δ' ↓ 0 while δmax grows)
      }
      return g.next == from ? EventKind::turning_point : EventKind::branch_change;
    default: return EventKind::branch_change;
  }
}

History history_on_branch(const LawParams& p, const History& committed, Branch b, double delta) {
  switch (b) {
    case Branch::loading: return {delta > committed.delta_max ? delta : committed.delta_max};
    case Branch::plastic_limit: return {delta > committed.delta_max ? delta : committed.delta_max};
    case Branch::adhesive:
    case Branch::free:
      if (p.conv.adhesive_reset == AdhesiveReset::none) return committed;
      return {consistent_reset(p, delta)};
    case Branch::unloading: return committed;
    case Branch::non_contact:
    case Branch::separated: return {};
  }
  return committed;
}

History commit(const LawParams& p, const History& committed, Branch from, const Guard& g, double delta) {
  if (g.kind == Switch::contact || g.kind == Switch::range) return {};
  History h = history_on_branch(p, committed, from, delta);
  if (g.kind == Switch::plastic_limit && from == Branch::loading) h.delta_max = delta_star(p);
  return h;
}

}  // namespace luding::model
