#include "exports.hpp"

#include <cmath>
#include <stdexcept>

#include "damping.hpp"
#include "export_number.hpp"
#include "model/stiffness.hpp"
#include "model/time_step.hpp"

namespace luding::dem {

namespace {
using text::num;  // export_number.hpp

// Woo's rolling properties (io/dem_oblique.cpp): "0." (Python's float) when off, as before.
std::string zero_dot(double x) { return x == 0.0 ? "0." : num(x); }

// dt, or MercuryDPM's t_c/50 on kp (model::fixed_step, as the replays and Verlet).
double time_step(const ExportInput& in) {
  return model::fixed_step(in.dt, model::kMercuryStepsPerPeriod, in.m_eff, in.kp);
}

// The dt the source assumed (docs/dialects.md "Time step"): the fit's replay step, the continuum
// limit of a fit without `dem`, or nothing for a plain case.
std::string assumed_line(const ExportInput& in) {
  using A = ExportInput::Assumed;
  if (in.assumed == A::replay)
    return "the fit assumed dt = " + num(in.assumed_dt) + " s (" + in.assumed_code + " replay)" +
           (in.assumed_dt == time_step(in) && in.assumed_code == in.target ? ": this export uses the same step."
                                                                           : "; the shift in e is below.");
  if (in.assumed == A::continuum) return "the fit assumed the continuum law (dt -> 0); the shift in e is below.";
  return "";
}

// The code's own stability criterion for dt. Every code integrates with a central-difference
// scheme (velocity Verlet or leapfrog), stable for omega dt < 2 on the stiffest spring kp, i.e.
// dt < 2 sqrt(m*/kp) = (2/pi) t_c; the codes' own checks, where they have one, are stated beside
// (LIGGGHTS' and Aspherix's compare dt with Rayleigh/Hertz times only: the advice line says so).
std::string stability_line(const ExportInput& in) {
  const double limit = 2.0 * std::sqrt(in.m_eff / in.kp), dt = time_step(in);
  const CodeTraits* code = code_by_name(in.target);
  const std::string own = code ? code->own_step(in) : "";  // LAMMPS: none stated
  return own + "stable (central differences on kp) for dt < 2 sqrt(m*/kp) = " + num(limit) + " s: dt = " +
         num(dt / limit) + " of it" + (dt < limit ? "." : ": UNSTABLE, lower dt.");
}

// Time-step advice common to every export: t_c on kp and how many steps the contact gets.
std::string advice(const ExportInput& in, const std::string& c, const std::string& code_note) {
  const double tc = model::contact_period(in.m_eff, in.kp);
  std::string notes;
  const std::string fit = assumed_line(in);
  if (!fit.empty()) notes += c + " " + fit + "\n";
  for (const std::string& n : in.notes) notes += c + " " + n + "\n";
  return c + " units: SI (m, kg, s, N). dt = " + num(time_step(in)) + " s = t_c/" + num(tc / time_step(in)) +
         " with t_c = pi sqrt(m*/kp) = " + num(tc) + " s for this pair (m* = " + num(in.m_eff) + " kg).\n" + c + " " +
         code_note + "\n" + c + " " + stability_line(in) + "\n" + notes + c +
         " The fixed step changes e and the sticking threshold: replay with `ludingcal collide` and a `dem` section.\n";
}

// LIGGGHTS' tangential model name (dem.tangential) and its rolling model (dem.rolling_friction).
std::string tangential_name(const ExportInput& in) {
  const RollingModel r = in.oblique.rolling;
  return std::string(in.oblique.model == TangentialModel::tan_luding ? "tan_luding" : "history") +
         (r == RollingModel::epsd2    ? " rolling_friction epsd2"
          : r == RollingModel::cdt    ? " rolling_friction cdt"
          : r == RollingModel::luding ? " rolling_friction luding"
          : r == RollingModel::epsd   ? " rolling_friction epsd"
                                      : "");
}

// The wall (body 2 of the pair) of LIGGGHTS / Aspherix: `primitive` must come before the model
// settings (LIGGGHTS 3.8.0: "Unknown argument or wrong keyword order: 'primitive'" otherwise).
std::string liggghts_wall(const ExportInput& in, const std::string& model, const std::string& settings) {
  if (!in.wall) return "";
  const std::string head = "fix wall all wall/gran model " + model + " tangential " + tangential_name(in) + " ";
  return "# Wall (body 2 of the fitted pair): the plane z = 0 with the fitted law. Its material is atom type 1\n"
         "# of the peratomtypepair matrices, so type-1 particles also meet each other with this law.\n"
         "# To move the plane, change the 0.0 after zplane (xplane/yplane for another axis).\n" +
         head + "primitive type 1 zplane 0.0" + settings + "\n" +
         "# Alternative, an STL surface of type 1 instead of the plane:\n"
         "# fix cad all mesh/surface file wall.stl type 1\n# " +
         head + "mesh n_meshes 1 meshes cad" + settings + "\n";
}

std::string liggghts_common(const ExportInput& in) {
  std::string out = "fix m1 all property/global coefficientRestitution peratomtypepair 1 " + num(in.restitution) +
                    "\n" + "fix m2 all property/global coefficientFriction peratomtypepair 1 " + num(in.mu) + "\n";
  if (in.oblique.rolling != RollingModel::none)
    out += "fix r1 all property/global coefficientRollingFriction peratomtypepair 1 " + num(in.oblique.mu_r) + "\n";
  else if (in.oblique.mu_r != 0.0)  // a Woo case's statR: LIGGGHTS needs a rolling model for it
    out += "# coefficientRollingFriction " + num(in.oblique.mu_r) +
           " (Woo statR) is not exported: give dem.rolling_friction epsd2 or cdt for LIGGGHTS rolling\n";
  if (in.oblique.rolling == RollingModel::luding)  // rolling_model_luding.h:80-82
    out += "fix r2 all property/global coeffRollingStiffness peratomtypepair 1 " + num(in.oblique.roll_stiffness) +
           "   # kr = k1 * this * R*^2\n";
  if (in.oblique.rolling == RollingModel::luding || in.oblique.rolling == RollingModel::epsd)  // _epsd.h:89-92
    out += "fix r3 all property/global coefficientRollingViscousDamping peratomtypepair 1 " +
           num(in.oblique.roll_visc) + "\n";
  if (in.oblique.model == TangentialModel::tan_luding)  // tangential_model_luding_tn.h:95-102, ratios
    out += "fix t1 all property/global coeffFrictionStiffness peratomtypepair 1 " + num(in.oblique.stiffness_ratio) +
           "   # k_t/k1\nfix t2 all property/global FrictionViscosity peratomtypepair 1 " +
           num(in.oblique.viscosity_ratio) +
           "   # gamma_t/gamma_n\nfix t3 all property/global FluidViscosity peratomtypepair 1 " +
           num(in.oblique.dynamic_ratio) + "   # mu_d/mu_s (a ratio despite its name)\n";
  return out;
}

std::string liggghts_luding(const ExportInput& in) {
  return "# ludingcal export: LIGGGHTS-PUBLIC 3.8.0 `model luding` (normal_model_luding.h)\n" +
         advice(in, "#", "LIGGGHTS does not derive dt from kp (fix check/timestep/gran uses Rayleigh/Hertz only).") +
         liggghts_common(in) + "fix m3 all property/global LoadingStiffness peratomtypepair 1 " + num(in.k1) + "\n" +
         "fix m4 all property/global UnloadingStiffness peratomtypepair 1 " + num(in.kp / in.k1) +
         "   # = kp/k1, a ratio despite its name\n" +
         "fix m5 all property/global coefficientAdhesionStiffness peratomtypepair 1 " + num(in.kc / in.k1) + "\n" +
         "fix m6 all property/global coefficientPlasticityDepth peratomtypepair 1 " + num(in.phi_f) + "\n" +
         "fix m7 all property/global pullOffForce peratomtypepair 1 " + num(in.f0) + "\n" +
         "pair_style gran model luding tangential " + tangential_name(in) + " limitForce " +
         (in.conv.limit_force ? "on" : "off") +
         " tangential_damping on\npair_coeff * *\n" +
         "neigh_modify delay 0 contact_distance_factor 1.01   # so that surfacesClose clears delta_max\n" +
         "timestep " + num(time_step(in)) + "\n" +
         liggghts_wall(in, "luding", std::string(" limitForce ") + (in.conv.limit_force ? "on" : "off") +
                                         " tangential_damping on");
}

std::string liggghts_hysteresis(const ExportInput& in, bool v304) {
  if (in.f0 != 0.0)
    throw std::invalid_argument("hooke/hysteresis has no pull-off force f0 (pullOffForce = " + num(in.f0) + ")");
  const double y = hysteresis_young(in.k1, in.r_eff, in.m_eff, in.v_char, in.poisson);
  const std::string pair =
      v304 ? "# LIGGGHTS 2.x: pair_style gran/hooke/history/hysteresis; 3.0.0-3.0.4: as below\n" : "";
  return std::string("# ludingcal export: LIGGGHTS `model hooke/hysteresis` ") +
         (v304 ? "<= 3.0.4 (behaviour (i), no adhesive reset)\n" : ">= 3.0.5 (consistent reset)\n") +
         advice(in, "#", "LIGGGHTS does not derive dt from kp.") +
         "# hooke/hysteresis has no k1 input: k1 = 16/15 sqrt(R*) Y* (15 m* V^2/(16 sqrt(R*) Y*))^(1/5).\n"
         "# youngsModulus below gives k1 = " +
         num(in.k1) + " N/m ONLY for this pair (R* = " + num(in.r_eff) + " m, m* = " + num(in.m_eff) +
         " kg, nu = " + num(in.poisson) + ", V = " + num(in.v_char) + " m/s).\n" +
         "fix m0 all property/global youngsModulus peratomtype " + num(y) + "\n" +
         "fix m9 all property/global poissonsRatio peratomtype " + num(in.poisson) + "\n" + liggghts_common(in) +
         "fix m5 all property/global characteristicVelocity scalar " + num(in.v_char) + "\n" +
         "fix m6 all property/global coefficientMaxElasticStiffness peratomtypepair 1 " + num(in.kp / in.k1) + "\n" +
         "fix m7 all property/global coefficientAdhesionStiffness peratomtypepair 1 " + num(in.kc / in.k1) + "\n" +
         "fix m8 all property/global coefficientPlasticityDepth peratomtypepair 1 " + num(in.phi_f) + "\n" + pair +
         "pair_style gran model hooke/hysteresis tangential " + tangential_name(in) + "\npair_coeff * *\n" +
         "neigh_modify delay 0 contact_distance_factor 1.01\ntimestep " + num(time_step(in)) + "\n" +
         liggghts_wall(in, "hooke/hysteresis", "");
}

std::string aspherix(const ExportInput& in) {
  const std::string reset = in.conv.adhesive_reset == model::AdhesiveReset::consistent ? "consistent" : "fixed_k2";
  return "# ludingcal export: Aspherix `normal luding` (manual names; the layout is inferred, check it)\n" +
         advice(in, "#", "Aspherix check_timestep compares dt with Rayleigh/Hertz times only.") +
         "# calibrated with dem.adhesive_reset = " + reset + " (Aspherix does not document its reset)\n" +
         "materials {m1}\nmaterial_properties m1 density " + num(in.density) +
         " youngsModulus 5e6 poissonsRatio 0.45 &\n" + "  coefficientRestitution " + num(in.restitution) +
         " coefficientFriction " + num(in.mu) + " elasticStiffness " + num(in.k1) +
         " &\n  coefficientMaxElasticStiffness " + num(in.kp / in.k1) + " coefficientAdhesionStiffness " +
         num(in.kc / in.k1) + " &\n  coefficientPlasticityDepth " + num(in.phi_f) + " pullOffForce " + num(in.f0) +
         "\n" + "particle_contact_model normal luding tangential history settings tangential_damping on viscous off\n" +
         "simulation_timestep " + num(time_step(in)) + "\n" +
         (in.wall ? "# [inferred: Aspherix kept LIGGGHTS' wall/gran; check its manual for the wall command]\n" : "") +
         liggghts_wall(in, "luding", " tangential_damping on");
}

// SlidingFrictionInteraction.cc:117-160: without setSlidingStiffness (default 0) the friction is
// the dissipation alone, 0 unless set: the replay's k_t and γ_t (dem::resolve_tangential).
std::string mercury_sliding(const ExportInput& in) {
  if (in.mu == 0.0) return "";
  const TangentialLaw t = resolve_tangential(Code::mercurydpm, in.oblique, in.mu, in.k1, in.gamma_n);
  return "s->setSlidingStiffness(" + num(t.kt) + ");  // k_t" + (in.oblique.two_sevenths ? " = 2/7 k1" : " = k1") +
         "\ns->setSlidingDissipation(" + num(t.gamma_t) + ");  // gamma_t\n";
}

std::string mercury(const ExportInput& in) {
  const double mass = 2.0 * in.m_eff;  // harmonic-mean mass 2/(1/m1 + 1/m2)
  return "// ludingcal export: MercuryDPM LinearPlasticViscoelasticSlidingFrictionSpecies\n" +
         advice(in, "//", "computeTimeStep(mass) gives t_c/50 on kp; setTimeStep is required.") +
         "// Stiffnesses BEFORE setRestitutionCoefficient (it uses the current k1); never use\n"
         "// setCollisionTimeAndRestitutionCoefficient (it overwrites kp = k1).\n"
         "auto s = speciesHandler.copyAndAddObject(LinearPlasticViscoelasticSlidingFrictionSpecies());\n"
         "s->setDensity(" +
         num(in.density) + ");\n" + "s->setPlasticParameters(" + num(in.k1) + ", " + num(in.kp) + ", " + num(in.kc) +
         ", " + num(in.phi_f) + ");  // k1, kp, kc, phi_f (absolute)\n" + "const Mdouble mHarm = " + num(mass) +
         ";  // 2/(1/m1 + 1/m2) = 2 m*\n" + "s->setRestitutionCoefficient(" + num(in.restitution) +
         ", mHarm);  // gamma_n = " + num(mercury_dissipation(in.restitution, mass, in.k1)) + " N s/m\n" +
         "s->setSlidingFrictionCoefficient(" + num(in.mu) + ");\n" + mercury_sliding(in) + "setTimeStep(" +
         num(time_step(in)) + ");\n" +
         (in.f0 != 0.0 ? "// MercuryDPM has no f0: the pull-off force is not exported\n" : "") +
         (in.wall ? "// Wall (body 2 of the fitted pair), #include \"Walls/InfiniteWall.h\": the plane z = 0 with\n"
                    "// the species s, particles on its z > 0 side (outward normal -z). To move it to z = Z:\n"
                    "// w.set(Vec3D(0, 0, -1), Vec3D(0, 0, Z)).\n"
                    "InfiniteWall w;\nw.setSpecies(s);\nw.set(Vec3D(0, 0, -1), Vec3D(0, 0, 0));\n"
                    "wallHandler.copyAndAddObject(w);\n"
                  : "");
}

// The tangential spring Yade's ks and Woo's ktDivKn kp carry: the case's
// conventions.tangential_stiffness when it gives one, else 2/7 k1.
double tangential_k(const ExportInput& in) { return std::isnan(in.k_t) ? model::two_sevenths(in.k1) : in.k_t; }

std::string yade(const ExportInput& in) {
  return "# ludingcal export: Yade 2023.02a LudingMat (pkg/dem/LudingPM)\n" +
         advice(in, "#", "PWaveTimeStep() does not see LudingMat (returns 1.0): O.dt is set by hand.") +
         "import math\n"
         "mat = O.materials.append(LudingMat(density=" +
         num(in.density) + ", k1=" + num(in.k1) + ", kp=" + num(in.kp) + ", kc=" + num(in.kc) +
         ", PhiF=" + num(in.phi_f) + ",\n    ks=" + num(tangential_k(in)) + ", G0=" + num(in.gamma_n) +
         ", frictionAngle=math.atan(" + num(in.mu) + ")))\n" +
         (in.wall ? "# Yade sphere-wall contacts have delta* = 0: an elastic kp spring, no plasticity, no adhesion\n"
                  : "") +
         "O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()" +
         (in.wall ? ", Bo1_Wall_Aabb()" : "") + "]),\n  InteractionLoop([Ig2_Sphere_Sphere_ScGeom()" +
         (in.wall ? ", Ig2_Wall_Sphere_ScGeom()" : "") +
         "], [Ip2_LudingMat_LudingMat_LudingPhys()],\n"
         "                  [Law2_ScGeom_LudingPhys_Basic()]),\n"
         "  NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]   # the default damping is 0.2\n"
         "O.dt = " +
         num(time_step(in)) + "\n" +
         (in.wall ? "# Wall (body 2): the plane z = 0 with the material (no plasticity, no adhesion, see above).\n"
                    "# To move it, change the first argument (the position along axis 2 = z).\n"
                    "wallId = O.bodies.append(utils.wall(0.0, axis=2, sense=0, material=mat))\n"
                  : "");
}

std::string woo(const ExportInput& in) {
  // l2 is body 2's radius: r* r/(r − r*) cancels when r2 ≫ r (3.3 % off at 1e-9/1e6, inf at 1e-12/1e6).
  const double l2 = in.wall ? in.radius : !std::isnan(in.radius_other) ? in.radius_other
                                                                       : in.r_eff * in.radius / (in.radius - in.r_eff);
  if (!std::isfinite(woo_young(in.kp, in.radius, l2)))
    throw std::invalid_argument("woo: young = kp (l1 + l2)/(pi r^2) is not a finite double for kp = " + num(in.kp) +
                                " N/m and radii " + num(in.radius) + ", " + num(l2) + " m; Woo cannot hold this pair");
  return "# ludingcal export: Woo LudingMat (src/dem/Luding.cpp); ratios are to kp\n" +
         advice(in, "#",
                "DynDt would use the current k2 with 0.9 of the stability limit: dynDtPeriod=0 and S.dt by hand.") +
         (in.oblique.mu_r != 0.0 && !in.oblique.woo_rolling
              ? "# coefficientRollingFriction " + num(in.oblique.mu_r) +
                    " is a LIGGGHTS rolling model's, not Woo's: statR = 0 (give dem.code woo for Woo's)\n"
              : std::string()) +
         "# young gives k2hat = kp = " + num(in.kp) + " N/m for this pair only" +
         (in.wall ? " (Woo wall: a12 = R, half of the other codes)\n" : "\n") +
         "import woo, woo.models\nfrom woo.core import *; from woo.dem import *\n"
         "m = LudingMat(density=" +
         num(in.density) + ", young=" + num(woo_young(in.kp, in.radius, l2)) + ", k1DivKn=" + num(in.k1 / in.kp) +
         ", kaDivKn=" + num(in.kc / in.kp) + ", deltaLimRel=" + num(in.phi_f) + ",\n    viscN=" + num(in.gamma_n) +
         ", tanPhi=" + num(in.mu) + ", ktDivKn=" + num(tangential_k(in) / in.kp) +
         ", dynDivStat=1.0, viscT=0., krDivKn=" + zero_dot(in.oblique.kr_div_kn) +
         ", statR=" + zero_dot(in.oblique.woo_rolling ? in.oblique.mu_r : 0.0) + ", viscR=" + zero_dot(in.oblique.visc_r) +
         ", kwDivKn=0., statW=0., viscW=0.)\n" +
         "S = woo.master.scene = Scene(fields=[DemField(par=[])], dtSafety=0.9,\n"
         "      engines=DemField.minimalEngines(model=woo.models.ContactModelSelector(name='luding'), dynDtPeriod=0))\n"
         "S.dt = " +
         num(time_step(in)) + "\n" +
         (in.wall ? "# Wall (body 2): the plane z = 0 with the material m (not run here: Woo is not installed).\n"
                    "# To move it, change the position (0, 0, 0); sense=1: particles on its z > 0 side.\n"
                    "S.dem.par.add(Wall.make((0, 0, 0), axis=2, sense=1, mat=m))\n"
                  : "");
}

std::string lammps(const ExportInput& in) {
  if (!(in.kp == in.k1 && in.kc == 0.0 && in.f0 == 0.0))
    throw std::invalid_argument(
        "LAMMPS granular has no hysteretic-linear (Luding) normal model: only the elastic limit kp = k1, "
        "kc = 0, f0 = 0 can be exported (kp/k1 = " +
        num(in.kp / in.k1) + ", kc = " + num(in.kc) + ", f0 = " + num(in.f0) + ")");
  return "# ludingcal export: LAMMPS pair_style granular, elastic limit only (hooke + coeff_restitution = eq. 10)\n" +
         advice(in, "#", "fix nve/sphere (velocity Verlet).") + "pair_style granular\npair_coeff * * hooke " +
         num(in.k1) + " " + num(in.restitution) + " tangential linear_history " + num(model::two_sevenths(in.k1)) + " 1.0 " +
         num(in.mu) + " damping coeff_restitution\ntimestep " + num(time_step(in)) + "\n" +
         (in.wall ? "# Wall (body 2): the plane z = 0 (not run here: LAMMPS is not installed); move it: zplane Z NULL\n"
                    "fix wall all wall/gran granular hooke " +
                        num(in.k1) + " " + num(in.restitution) + " tangential linear_history " +
                        num(model::two_sevenths(in.k1)) + " 1.0 " + num(in.mu) + " damping coeff_restitution zplane 0.0 NULL\n"
                  : "");
}
}  // namespace

// The rows' writers (dialect.hpp kCodes) and the codes' own time-step criteria (stability_line).
namespace writers {
std::string mercurydpm(const ExportInput& in) { return mercury(in); }
std::string liggghts_luding(const ExportInput& in) { return dem::liggghts_luding(in); }
std::string liggghts_hysteresis(const ExportInput& in) { return dem::liggghts_hysteresis(in, false); }
std::string liggghts_hysteresis_304(const ExportInput& in) { return dem::liggghts_hysteresis(in, true); }
std::string aspherix(const ExportInput& in) { return dem::aspherix(in); }
std::string yade(const ExportInput& in) { return dem::yade(in); }
std::string woo(const ExportInput& in) { return dem::woo(in); }

std::string mercury_step(const ExportInput& in) {
  return "MercuryDPM's criterion computeTimeStep(mHarm) = t_c/50 on kp = " +
         num(mercury_time_step(in.kp, mercury_dissipation(in.restitution, 2.0 * in.m_eff, in.k1), 2.0 * in.m_eff)) +
         " s; ";
}
std::string woo_step(const ExportInput& in) {
  return "Woo's DynDt would set 0.9 sqrt(2 m/k2) = " +
         num(0.9 * std::sqrt(2.0 * (4.0 * M_PI / 3.0 * std::pow(in.radius, 3) * in.density) / in.kp)) +
         " s (m of body 1, k2 = kp); ";
}
std::string yade_step(const ExportInput&) { return "Yade has no criterion that sees LudingMat; "; }
std::string no_step(const ExportInput&) { return ""; }
}  // namespace writers

const char* comment_marker(const std::string& target) {
  const CodeTraits* code = code_by_name(target);
  return code ? code->comment : "#";  // LAMMPS: "#"
}

const std::vector<std::string>& export_targets() {
  static const std::vector<std::string> t = [] {
    std::vector<std::string> v = code_names();
    v.push_back("lammps");
    return v;
  }();
  return t;
}

std::string export_text(const ExportInput& in) {
  if (in.target == "lammps") return lammps(in);  // not a replayed code: no row
  if (const CodeTraits* code = code_by_name(in.target)) return code->writer(in);
  throw std::invalid_argument("unknown export target \"" + in.target + "\"");
}

}  // namespace luding::dem
