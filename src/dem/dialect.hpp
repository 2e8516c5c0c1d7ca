#pragma once
// DEM-code dialects of the Luding normal law (docs/dialects.md): each code's force routine as its
// source reads, in the shape of model::hysteretic_force — pure, returns {force, branch, next
// state}; the caller commits the state. <cmath> and model/ only.
#include <cmath>
#include <string>
#include <vector>

#include "model/branch.hpp"
#include "model/params.hpp"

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

// limitForce is on unless the input says otherwise (LIGGGHTS normal_model_luding.h:77-78; the
// Aspherix manual): the one default of the switch (dem.limit_force, the routine's, the export's).
inline constexpr bool kLimitForceDefault = true;

// What a code's contact with a fixed wall takes as 2R* (a12): 2R (LIGGGHTS reff = radi,
// MercuryDPM), R (Woo Wall.cpp:82, lens (r, r)), 0 (Yade LudingPM.cpp:62-69: a = 0 for a
// non-sphere).
enum class WallReach { two_r, r, zero };

// The integrator and its order of calls (docs/dialects.md "Integrators"): fix nve/sphere-style
// velocity Verlet (LIGGGHTS, Aspherix, MercuryDPM: forces once before the loop); Yade's leapfrog
// (ForceResetter → InteractionLoop → NewtonIntegrator: the force first, at v_{n−½}); Woo's
// (Leapfrog with the previous forces → ContactLoop: the kick first, no force at t = 0).
enum class Integrator { velocity_verlet, leapfrog_force_first, leapfrog_kick_first };

// A code's wall rule: what it takes as 2R* (a12) and whether δ = 0 is already a contact.
struct WallRule {
  WallReach reach;
  // LIGGGHTS 3.8.0 wall/gran (luding, hooke/hysteresis): a sphere that just touches the wall,
  // δ = 0, is in contact (its dashpot acts), unlike a sphere pair (r < R_i + R_j); seen with the
  // real binary (`ludingcal verify`), docs/dialects.md "Other quirks".
  bool touch_is_contact;
};

struct ExportInput;  // dem/exports.hpp
// The code's export text (dem/exports.cpp), and its own time-step criterion as a sentence
// ending in "; " ("" for a code without one the advice states).
using ExportWriter = std::string (*)(const ExportInput&);
namespace writers {
std::string mercurydpm(const ExportInput&);
std::string liggghts_luding(const ExportInput&);
std::string liggghts_hysteresis(const ExportInput&);
std::string liggghts_hysteresis_304(const ExportInput&);
std::string aspherix(const ExportInput&);
std::string yade(const ExportInput&);
std::string woo(const ExportInput&);
std::string mercury_step(const ExportInput&);  // computeTimeStep(mHarm), t_c/50 on kp
std::string woo_step(const ExportInput&);      // DynDt, 0.9 √(2 m/k2)
std::string yade_step(const ExportInput&);     // none that sees LudingMat
std::string no_step(const ExportInput&);
}  // namespace writers

// One row per DEM code (docs/dialects.md), in the order of Code: adding a code is a row here,
// its routine (routines.hpp: detail::<code> and its line in routine<C>) and its export writer.
struct CodeTraits {
  Code code;
  const char* name;  // `dem.code`, `export --to`
  Integrator integrator;
  // Which law fields its routine has: the constant pull-off force f0 (LIGGGHTS `pullOffForce`,
  // Aspherix), the non-contact range δc of eq. (8) (Aspherix), `limitForce`.
  bool f0, delta_c, limit_force;
  // Its reset of δmax on the adhesive branch: Singh's fixed k2 (MercuryDPM, LIGGGHTS luding, Yade),
  // the consistent quadratic (hooke/hysteresis >= 3.0.5), none (3.0.4, Woo); `reset_input`: the
  // input chooses (Aspherix does not document it, dem.adhesive_reset; `reset` is the default).
  model::AdhesiveReset reset;
  bool reset_input;
  WallRule wall;
  double phi_f_max;     // the largest φf its input accepts (MercuryDPM setPlasticParameters: ≤ 1)
  const char* comment;  // the comment marker of its input
  ExportWriter writer, own_step;
};
using model::AdhesiveReset;
inline constexpr CodeTraits kCodes[] = {
    {Code::mercurydpm, "mercurydpm", Integrator::velocity_verlet, false, false, false, AdhesiveReset::fixed_k2, false,
     {WallReach::two_r, false}, 1.0, "//", writers::mercurydpm, writers::mercury_step},
    {Code::liggghts_luding, "liggghts-luding", Integrator::velocity_verlet, true, false, true, AdhesiveReset::fixed_k2,
     false, {WallReach::two_r, true}, INFINITY, "#", writers::liggghts_luding, writers::no_step},
    {Code::liggghts_hysteresis, "liggghts-hysteresis", Integrator::velocity_verlet, false, false, false,
     AdhesiveReset::consistent, false, {WallReach::two_r, true}, INFINITY, "#", writers::liggghts_hysteresis,
     writers::no_step},
    {Code::liggghts_hysteresis_304, "liggghts-hysteresis-3.0.4", Integrator::velocity_verlet, false, false, false,
     AdhesiveReset::none, false, {WallReach::two_r, false}, INFINITY, "#", writers::liggghts_hysteresis_304,
     writers::no_step},
    {Code::aspherix, "aspherix", Integrator::velocity_verlet, true, true, true, AdhesiveReset::consistent, true,
     {WallReach::two_r, false}, INFINITY, "#", writers::aspherix, writers::no_step},
    {Code::yade, "yade", Integrator::leapfrog_force_first, false, false, false, AdhesiveReset::fixed_k2, false,
     {WallReach::zero, false}, INFINITY, "#", writers::yade, writers::yade_step},
    {Code::woo, "woo", Integrator::leapfrog_kick_first, false, false, false, AdhesiveReset::none, false,
     {WallReach::r, false}, INFINITY, "#", writers::woo, writers::woo_step},
};
constexpr const CodeTraits& traits(Code c) { return kCodes[static_cast<int>(c)]; }
static_assert(traits(Code::woo).code == Code::woo && traits(Code::mercurydpm).code == Code::mercurydpm,
              "kCodes is in the order of Code");

// The accepted `dem.code` names, in the order of Code.
const std::vector<std::string>& code_names();
// The row of the code named `name`, nullptr for none.
const CodeTraits* code_by_name(const std::string& name);
constexpr const char* code_name(Code c) { return traits(c).name; }
constexpr Integrator integrator(Code c) { return traits(c).integrator; }
constexpr bool velocity_verlet(Code c) { return integrator(c) == Integrator::velocity_verlet; }
constexpr bool has_f0(Code c) { return traits(c).f0; }
constexpr bool has_delta_c(Code c) { return traits(c).delta_c; }
constexpr bool has_limit_force(Code c) { return traits(c).limit_force; }

// One contact as the code sees it (per pair, after the code's own mixing rules): the law's
// parameters (model::LawParams, the same names and units: absolute k1, kp, kc [N/m], φf, γn
// [N s/m], f0 <= 0 [N], δc [m]) as the code receives them (dem::with_law: f0 and δc only where
// the code has them), with a12 = 2R* as the code forms it (Woo wall: R; Yade wall: 0),
// conv.limit_force the code's `limitForce` (liggghts-luding, aspherix; default on) and
// conv.adhesive_reset its reset (CodeTraits::reset; Aspherix's from the input).
struct Params : model::LawParams {
  Params() { conv.limit_force = kLimitForceDefault; }
  Code code = Code::mercurydpm;
  bool touch_is_contact = false;  // a wall contact at δ = 0 (WallRule::touch_is_contact)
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

// δ* as the code forms it: model.md eq. (2) on the code's a12 (0 for a Yade wall).
using model::delta_star;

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
