#pragma once
// DEM-code dialects of the Luding normal law (docs/dialects.md): each code's force routine as its
// source reads, in the shape of model::hysteretic_force — pure, returns {force, branch, next
// state}; the caller commits the state. <cmath> and model/ only.
#include <cmath>
#include <string>
#include <vector>

#include "model/branch.hpp"

namespace luding::dem {

enum class Code {
  mercurydpm,               // LinearPlasticViscoelasticInteraction.cc:116-180
  liggghts_luding,          // LIGGGHTS-PUBLIC 3.8.0 normal_model_luding.h:110-200
  liggghts_hysteresis,      // normal_model_hooke_hysteresis.h (>= 3.0.5): consistent reset
  liggghts_hysteresis_304,  // <= 3.0.4 and 2.x gran/hooke/history/hysteresis: (i), no reset
  aspherix,                 // closed source: LIGGGHTS formulas + f0 + non-contact ramp
  yade,                     // pkg/dem/LudingPM.cpp:113-162
  woo                       // src/dem/Luding.cpp:141-232
};

// Aspherix's normal reset is not public: both readings (docs/dialects.md "Aspherix").
enum class Reset { consistent, fixed_k2 };

// limitForce is on unless the input says otherwise (LIGGGHTS normal_model_luding.h:77-78; the
// Aspherix manual): the one default of the switch (dem.limit_force, the routine's, the export's).
inline constexpr bool kLimitForceDefault = true;

// What a code's contact with a fixed wall takes as 2R* (a12): 2R (LIGGGHTS reff = radi,
// MercuryDPM), R (Woo Wall.cpp:82, lens (r, r)), 0 (Yade LudingPM.cpp:62-69: a = 0 for a
// non-sphere).
enum class WallReach { two_r, r, zero };

// One row per DEM code (docs/dialects.md), in the order of Code: its `dem.code` name, its
// integrator, which law fields its routine has — the constant pull-off force f0 (LIGGGHTS
// `pullOffForce`, Aspherix), the non-contact range δc of eq. (8) (Aspherix), `limitForce` —, its
// wall rule and the largest φf its input accepts. The routine is detail::<code> (routines.hpp),
// the export text dem/exports.cpp.
struct CodeTraits {
  Code code;
  const char* name;
  bool velocity_verlet;  // false: leapfrog (reports v(t − dt/2))
  bool f0, delta_c, limit_force;
  WallReach wall;
  double phi_f_max;  // MercuryDPM setPlasticParameters needs φf ≤ 1
};
inline constexpr CodeTraits kCodes[] = {
    {Code::mercurydpm, "mercurydpm", true, false, false, false, WallReach::two_r, 1.0},
    {Code::liggghts_luding, "liggghts-luding", true, true, false, true, WallReach::two_r, INFINITY},
    {Code::liggghts_hysteresis, "liggghts-hysteresis", true, false, false, false, WallReach::two_r, INFINITY},
    {Code::liggghts_hysteresis_304, "liggghts-hysteresis-3.0.4", true, false, false, false, WallReach::two_r, INFINITY},
    {Code::aspherix, "aspherix", true, true, true, true, WallReach::two_r, INFINITY},
    {Code::yade, "yade", false, false, false, false, WallReach::zero, INFINITY},
    {Code::woo, "woo", false, false, false, false, WallReach::r, INFINITY},
};
constexpr const CodeTraits& traits(Code c) { return kCodes[static_cast<int>(c)]; }
static_assert(traits(Code::woo).code == Code::woo && traits(Code::mercurydpm).code == Code::mercurydpm,
              "kCodes is in the order of Code");

// The accepted `dem.code` names, in the order of Code.
const std::vector<std::string>& code_names();
constexpr const char* code_name(Code c) { return traits(c).name; }
constexpr bool velocity_verlet(Code c) { return traits(c).velocity_verlet; }
constexpr bool has_f0(Code c) { return traits(c).f0; }
constexpr bool has_delta_c(Code c) { return traits(c).delta_c; }
constexpr bool has_limit_force(Code c) { return traits(c).limit_force; }

// One contact as the code sees it (per pair, after the code's own mixing rules).
struct Params {
  Code code = Code::mercurydpm;
  double k1 = 0.0, kp = 0.0, kc = 0.0;  // [N/m], absolute
  double phi_f = 0.0;                   // plasticity depth [-]
  double a12 = 0.0;                     // 2R* as the code forms it (Woo wall: R; Yade wall: 0)
  double f0 = 0.0;                      // [N], <= 0 (liggghts-luding, aspherix)
  double delta_c = 0.0;                 // aspherix non-contact range (cdf − 1)(R_i + R_j) [m]
  double gamma_n = 0.0;                 // normal dashpot [N s/m]
  bool limit_force = kLimitForceDefault;  // liggghts-luding / aspherix `limitForce`
  Reset reset = Reset::consistent;      // aspherix only
  // LIGGGHTS wall/gran (luding, hooke/hysteresis): a sphere that just touches the wall, δ = 0, is
  // in contact (its dashpot acts), unlike a sphere pair (r < R_i + R_j); seen in LIGGGHTS 3.8.0,
  // docs/dialects.md "Other quirks".
  bool touch_is_contact = false;
};

// History slots of all dialects (each code uses a subset). `active`: the contact exists.
struct State {
  bool active = false;
  double delta_max = 0.0;   // history[0] / DeltMax / deltaMax
  double delta_null = 0.0;  // Yade DeltNull
  double delta_prev = 0.0;  // Yade DeltPrev
  double k1 = 0.0;          // Yade phys.k1 (the law lowers it to k2)
  double k2 = 0.0;          // Yade phys.k2 from the previous DeltMax
};

struct Force {
  double force = 0.0;  // total normal force, repulsive positive [N]
  double f_hys = 0.0;  // hysteretic part (no dashpot, no f0)
  model::Branch branch = model::Branch::separated;
  State next;
};

// δ* as the code forms it: kp/(kp − k1) φf a12 (0 for a Yade wall).
inline double delta_star(const Params& p) { return p.kp / (p.kp - p.k1) * p.phi_f * p.a12; }

// One call of the code's normal force routine at overlap δ and normal rate δ' = −v_n (> 0
// approaching), the velocity that code's dashpot sees.
Force contact_force(const Params& p, const State& s, double delta, double delta_dot);

// δ0 of the code's un/reloading line for history s: the overlap at which its hysteretic force
// would be zero (the dent, model.md eq. 3, as each code forms the line; Yade's DeltNull).
// 0 for a history without contact.
double plastic_overlap(const Params& p, const State& s);

// k2 of the code's un/reloading line for history s (with plastic_overlap, the line
// f_hys = k2 (δ − δ0) a capture rests or orbits on): the k2 ramp as the code forms it, kp on
// its kp line, Yade's lagged phys.k2; k1 for a history without contact.
double line_stiffness(const Params& p, const State& s);

}  // namespace luding::dem
