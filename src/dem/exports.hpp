#pragma once
// Ready-to-paste input for each DEM code (docs/dialects.md "Exports"): the code's own parameter
// names, its ratio/absolute conventions, its damping input and its time-step advice. Pure text.
#include <cmath>
#include <string>
#include <vector>

#include "dialect.hpp"
#include "oblique.hpp"
#include "model/params.hpp"

namespace luding::dem {

// The law (model::LawParams: absolute k1, kp, kc [N/m], φf, f0 [N], γn [N s/m]; dem::with_law),
// the code's switches in conv (limitForce of liggghts-luding / aspherix, default on; Aspherix's
// reset, not an input of the code: stated in a comment) and the pair's data.
struct ExportInput : model::LawParams {
  ExportInput() { conv.limit_force = kLimitForceDefault; }
  std::string target;        // a code_names() entry or "lammps"
  double restitution = 1.0;  // e of eq. (10) for this pair (derived from γ_n when γ_n is given)
  double mu = 0.0;           // Coulomb friction
  ObliqueLaw oblique;        // tangential model and tan_luding ratios; MercuryDPM's k_t choice
  double k_t = NAN;          // tangential spring [N/m] (Yade ks, Woo ktDivKn kp); NaN: 2/7 k1
  double density = 0.0;      // [kg/m³] (body 1)
  double radius = 0.0;       // body 1 [m]
  double radius_other = NAN;  // body 2 [m] (NaN: unknown or a wall): Woo's l2, never r* r/(r − r*)
  bool wall = false;         // body 2 is a wall
  double m_eff = 0.0, r_eff = 0.0;
  double dt = 0.0;                  // [s]; 0: the export proposes t_c/50 on kp
  double v_char = 1.0;              // hooke/hysteresis characteristicVelocity [m/s]
  double poisson = 0.45;            // hooke/hysteresis poissonsRatio
  // What the source assumed about the time step (docs/dialects.md "Time step"): a plain case
  // (none), a fit of the continuum law (dt -> 0), or a fit through `assumed_code`'s replay at
  // `assumed_dt`.
  enum class Assumed { none, continuum, replay };
  Assumed assumed = Assumed::none;
  double assumed_dt = 0.0;
  std::string assumed_code;
  std::vector<std::string> notes;  // further comment lines (the replayed shift in e), after the advice
};

// The comment marker of a target's input ("//" for MercuryDPM's C++, else "#").
const char* comment_marker(const std::string& target);

// Every accepted `--to` value.
const std::vector<std::string>& export_targets();

// Throws std::invalid_argument (message says why) for LAMMPS beyond the elastic limit, an
// unknown target, or parameters the code cannot express.
std::string export_text(const ExportInput& in);

}  // namespace luding::dem
