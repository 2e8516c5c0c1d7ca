// Fuzz property of the force law (docs/model.md eq. 2–8): parameters drawn inside their valid
// ranges, an overlap sequence (large jumps, tiny moves, points at the switching levels), and at
// every step the result of model::hysteretic_force must be finite, on the branch its force says,
// inside the branch's domain of the switching table, inside the bounds of eq. (5), and — for the
// continuous resets (`consistent`, `none`) — a continuous function of the overlap.
#include <algorithm>
#include <cmath>
#include <string>

#include "byte_reader.hpp"
#include "checks.hpp"
#include "invariants.hpp"
#include "model/law.hpp"
#include "model/switching.hpp"

namespace luding::fuzz {

namespace {
using model::Branch;
constexpr const char* kTarget = "law";
constexpr int kMaxSteps = 256;

// Ranges of the fuzz issue: kp/k1 ∈ (1, 1e6], kc/k1 ∈ [0, 1e3], φf ∈ [1e-6, 1], f0 ≤ 0.
model::LawParams decode_law(ByteReader& in) {
  model::LawParams p;
  const std::uint8_t conv = in.byte();
  p.conv.above_plastic_limit = conv & 1 ? model::AbovePlasticLimit::k1_unbounded : model::AbovePlasticLimit::kp_line;
  const int reset = (conv >> 1) & 3;
  p.conv.adhesive_reset = reset == 1   ? model::AdhesiveReset::fixed_k2
                          : reset == 2 ? model::AdhesiveReset::none
                                       : model::AdhesiveReset::consistent;
  p.conv.limit_force = conv & 8;
  p.k1 = in.log_uniform(1e-3, 1e9);
  p.kp = p.k1 * (1.0 + in.log_uniform(1e-12, 1e6 - 1.0));
  p.kc = in.byte() < 32 ? 0.0 : p.k1 * in.log_uniform(1e-6, 1e3);
  p.phi_f = in.log_uniform(1e-6, 1.0);
  p.a12 = in.log_uniform(1e-6, 1.0);
  const double ds = model::delta_star(p);
  p.f0 = in.byte() < 64 ? 0.0 : -p.k1 * ds * in.log_uniform(1e-6, 10.0);
  p.delta_c = in.byte() < 64 ? 0.0 : ds * in.log_uniform(1e-3, 1.0);
  return p;
}

// Next overlap: a jump, a tiny additive or relative move, or (near) a switching level.
double next_overlap(ByteReader& in, const model::LawParams& p, const model::History& h, double prev) {
  const double ds = model::delta_star(p);
  const std::uint8_t mode = in.byte();
  if (mode < 100) return ds * in.uniform(-0.2, 3.0);
  const double sign = in.byte() & 1 ? 1.0 : -1.0;
  if (mode < 180) return prev + sign * ds * std::pow(10.0, -in.uniform(2.0, 15.0));
  if (mode < 220) return prev * (1.0 + sign * std::pow(10.0, -in.uniform(1.0, 16.0)));
  const model::Line l = model::unloading_line(p, h.delta_max);
  const double levels[] = {h.delta_max, model::delta_min(p, l), l.delta0, ds, 0.0, -p.delta_c};
  const double level = levels[in.byte() % 6];
  const int ulps = int(in.byte() % 9) - 4;  // a few roundings either side of the level
  return level * (1.0 + ulps * 2.220446049250313e-16);
}

struct Step {
  const model::LawParams& p;
  const model::History& before;
  double delta;
  const model::HysteresisResult& r;
  double tol;  // force tolerance: rounding of k2 (δ − δ0) at this scale

  void require(bool ok, const std::string& what) const {
    if (!ok)
      fail(kTarget, what + " [delta = " + num(delta) + ", delta_max before = " + num(before.delta_max) +
                        ", after = " + num(r.next.delta_max) + ", force = " + num(r.force) + ", branch " +
                        model::branch_name(r.branch) + ", k1 = " + num(p.k1) + ", kp = " + num(p.kp) +
                        ", kc = " + num(p.kc) + ", phi_f = " + num(p.phi_f) + ", a12 = " + num(p.a12) + "]");
  }
  bool near(double a, double b) const { return std::fabs(a - b) <= tol; }
};

// eq. (5), (6) and the switching table at one step with δ > 0.
void check_in_contact(const Step& s) {
  const model::LawParams& p = s.p;
  const double d = s.delta, f = s.r.force, ds = model::delta_star(p);
  const bool kp_line = p.conv.above_plastic_limit == model::AbovePlasticLimit::kp_line;
  s.require(model::in_contact(s.r.branch), "open branch at a positive overlap");
  s.require(s.r.next.delta_max >= d * (1.0 - 1e-12), "history below the current overlap (eq. 6)");
  if (s.r.peak)
    s.require(s.r.next.delta_max == d && (s.r.branch == Branch::loading || s.r.branch == Branch::plastic_limit),
              "a new maximum must be on the loading line or the kp line");
  const model::LinearForce bf = model::branch_force(p, s.r.next, s.r.branch, 0.0);
  // c − f0 first: F_n = k δ + c includes f0, which may dwarf f_hys at small overlaps.
  const double table = bf.k * d + (bf.c - p.f0);
  s.require(std::fabs(table - f) <= s.tol + 4e-16 * std::fabs(p.f0),
            "force differs from the switching table's branch_force " + num(table));
  const double upper = kp_line && d > ds ? std::max(p.k1 * d, p.kp * (d - p.phi_f * p.a12)) : p.k1 * d;
  s.require(f >= -p.kc * d - s.tol && f <= upper + s.tol, "force outside [-kc δ, upper bound " + num(upper) + "]");
  auto value = [&](model::Switch k) { return model::switch_value(p, s.r.next, k, d, 0.0, 0.0); };
  const double dtol = 1e-12 * std::max(d, s.r.next.delta_max);
  switch (s.r.branch) {
    case Branch::loading:
      if (kp_line) s.require(d <= ds * (1.0 + 1e-12), "loading line beyond δ* with kp_line");
      break;
    case Branch::plastic_limit: s.require(kp_line && d >= ds * (1.0 - 1e-12), "kp line below δ*"); break;
    case Branch::unloading:
      s.require(value(model::Switch::adhesion) >= -dtol, "un/reloading line below its adhesion level δmin");
      s.require(value(model::Switch::reload) <= dtol, "un/reloading line above its reload level");
      break;
    case Branch::adhesive:
    case Branch::free:
      s.require(f == -p.kc * d, "adhesive branch force is not -kc δ");
      s.require((p.kc > 0.0) == (s.r.branch == Branch::adhesive), "adhesive/free does not match kc > 0");
      if (p.conv.adhesive_reset == model::AdhesiveReset::consistent) {
        const model::Line l = model::unloading_line(p, s.r.next.delta_max);
        s.require(s.near(l.k2 * (d - l.delta0), -p.kc * d), "consistent reset leaves the point off the new line");
      }
      break;
    default: break;
  }
}

void check_total_force(const Step& s) {
  const model::LawParams& p = s.p;
  const double F = model::total_normal_force(p, s.r.force, s.delta, 0.0, 0.0);
  s.require(std::isfinite(F), "total normal force not finite");
  if (s.delta > 0.0) {
    const bool clip = p.conv.limit_force && model::cohesionless(p) && s.r.force + p.f0 < 0.0;
    s.require(F == (clip ? 0.0 : s.r.force + p.f0), "total force is not f_hys + f0 (eq. 7)");
  } else {
    s.require(F <= 0.0 && F >= p.f0, "non-contact force outside [f0, 0] (eq. 8)");
    if (s.delta <= -p.delta_c) s.require(F == 0.0, "non-contact force beyond δc");
  }
}
}  // namespace

void check_law_input(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const model::LawParams p = decode_law(in);
  const bool continuous = p.conv.adhesive_reset != model::AdhesiveReset::fixed_k2;
  const double lip = std::max({p.k1, p.kp, p.kc});  // largest slope of any branch, eq. (5)
  model::History h;
  double prev = 0.0, prev_force = 0.0;
  for (int i = 0; i < kMaxSteps && !in.empty(); ++i) {
    const double d = next_overlap(in, p, h, prev);
    const model::HysteresisResult r = model::hysteretic_force(p, h, d);
    const double tol = 1e-13 * (p.kp + p.kc) * std::max({std::fabs(d), h.delta_max, r.next.delta_max});
    const Step s{p, h, d, r, tol};
    s.require(std::isfinite(r.force), "force not finite");
    s.require(std::isfinite(r.next.delta_max) && r.next.delta_max >= 0.0, "history not finite or negative");
    if (d > 0.0)
      check_in_contact(s);
    else
      s.require(r.force == 0.0 && r.branch == Branch::separated && r.next.delta_max == 0.0,
                "open contact must have no force and a cleared history");
    check_total_force(s);
    if (continuous) {
      const model::HysteresisResult again = model::hysteretic_force(p, r.next, d);
      s.require(s.near(again.force, r.force),
                "re-evaluation with the committed history changes the force to " + num(again.force));
      const double jump_tol = tol + 1e-12 * (p.kp + p.kc) * std::fabs(prev);
      s.require(std::fabs(r.force - prev_force) <= lip * std::fabs(d - prev) * (1.0 + 1e-12) + jump_tol,
                "force jumps from " + num(prev_force) + " at " + num(prev));
    }
    h = r.next;
    prev = d;
    prev_force = r.force;
  }
}

}  // namespace luding::fuzz
