#pragma once
// Oblique two-body replays of the leapfrog codes (Yade, Woo; docs/dialects.md "Oblique
// replays"): the planar state both codes integrate — positions and velocities in the plane of
// motion (x, z), spins about y (model/oblique.hpp) — and what a replay needs besides the normal
// law. Yade and Woo integrate in 3-D; a planar start (all y components and the x, z spins zero)
// stays planar in both (every cross product of a y spin with an in-plane vector is in-plane),
// and the twist about the normal is zero. The step of each code is tangential_yade.hpp and
// tangential_woo.hpp; the loop and its result engine/replay_oblique_leapfrog.cpp.
#include <cmath>

#include "model/oblique.hpp"
#include "replay.hpp"

namespace luding::dem {

using model::Vec2;

// y component of a × b for in-plane a, b: (a × b)_y = a_z b_x − a_x b_z.
inline double cross_y(Vec2 a, Vec2 b) { return a.z * b.x - a.x * b.z; }

struct LeapfrogSetup {
  ReplaySetup s;             // the normal law, masses, radii, v0 (normal approach speed), gap, dt
  double angle_deg = 0.0;    // impact angle of the relative velocity from the normal, 0 ≤ θ < 90
  double inertia1 = 0.0;     // [kg m²]
  double inertia2 = 0.0;     // [kg m²] (unused for a wall)
  double spin1 = 0.0, spin2 = 0.0;  // initial spins about y [rad/s]
  // Tangential: Yade's tan(frictionAngle) and ks (G0 = law.gamma_n shears as well); Woo's
  // tanPhi, kt = ktDivKn k̂2, viscT and dynDivStat.
  double tan_phi = 0.0, k_t = 0.0, visc_t = 0.0, dyn_div_stat = 1.0;
  // Woo's rolling resistance as Cp2_LudingMat_LudingPhys forms it (Luding.cpp:33-42): kr =
  // k̂2 krDivKn a12, statR, viscR (dynDivStat as above). Yade's LudingPM has none.
  double k_r = 0.0, stat_r = 0.0, visc_r = 0.0;
};

// The two bodies in the plane (body 2 is a wall when ReplaySetup::m2 = 0: the plane
// x = x2.x, never moving). Velocities are the leapfrog's mid-step ones.
struct Planar {
  Vec2 x1, x2, v1, v2;
  double w1 = 0.0, w2 = 0.0;
};

// What one call of a code's contact gives the integrator: the force on body 1 (body 2 gets
// −f1) and both torques about y; for the energy tally the normal force fn (repulsive positive,
// its part on body 1 is −fn n) and its hysteretic part f_hys, the rest of f1 being tangential.
struct PairLoad {
  Vec2 f1;
  double t1 = 0.0, t2 = 0.0;
  double fn = 0.0, f_hys = 0.0;
  Vec2 n;
};

// The contact geometry both codes form from the positions: the unit normal n from body 1 to
// body 2 (Yade Ig2_Sphere_Sphere_ScGeom: relPos / |relPos|; a wall: its plane's normal) and the
// overlap δ = r1 + r2 − |relPos| (wall: r1 − (x2 − x1)·n).
struct Geometry {
  Vec2 n;
  double delta = 0.0, dist = 0.0;
};
inline Geometry geometry(const Planar& p, double r1, double r2, bool wall) {
  Geometry g;
  if (wall) {
    g.n = {1.0, 0.0};
    g.dist = p.x2.x - p.x1.x;
    g.delta = r1 - g.dist;
    return g;
  }
  const Vec2 rel = p.x2 - p.x1;
  g.dist = std::sqrt(rel.x * rel.x + rel.z * rel.z);
  g.n = {rel.x / g.dist, rel.z / g.dist};
  g.delta = r1 + r2 - g.dist;
  return g;
}

// What a pass of either code's contact (tangential_yade.hpp, tangential_woo.hpp) leaves for the
// loop to read (engine/replay_oblique_leapfrog.cpp), and the two steps both make on it: keeping
// the normal law's result, and erasing the interaction when Law2 returns false (δ < 0). CRTP over
// the contact's own members st_, n_, first_, delta_, fn_, branch_ (a friend), so that they stay
// where each contact lays them out: a base holding them moved them to the front and cost Yade's
// step 0.5 % more instructions (callgrind, tests/dem/oblique_bench).
template <class Contact>
class LeapfrogContact {
 public:
  bool active() const { return self().st_.active; }
  double overlap() const { return self().delta_; }  // δ of the last pass
  double normal_force() const { return self().fn_; }
  model::Branch branch() const { return self().branch_; }
  Vec2 normal() const { return self().n_; }
  Vec2 first_normal() const { return self().first_; }  // n when the contact was made

 protected:
  void keep(const Force& r) {
    Contact& c = self();
    c.st_ = r.next;
    c.fn_ = r.force;
    c.branch_ = r.branch;
  }
  void erase() {
    Contact& c = self();
    c.st_ = {};
    c.branch_ = model::Branch::separated;
    c.fn_ = 0.0;
  }

 private:
  const Contact& self() const { return static_cast<const Contact&>(*this); }
  Contact& self() { return static_cast<Contact&>(*this); }
};

// Throws std::invalid_argument naming the field for a setup the oblique replay cannot run.
void check_oblique(const LeapfrogSetup& o);

}  // namespace luding::dem
