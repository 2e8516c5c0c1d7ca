// Several pairs for the codes that hold parameters per material (issue 20 item 2, docs/dialects.md
// "Several materials"): Yade and Woo (materials per type, mixed by the code's rule) and LIGGGHTS
// hooke/hysteresis (per-type youngsModulus, peratomtypepair N matrices for the rest); Aspherix
// (peratomtypepair N matrices, inferred). Pure text, as exports_multi.cpp.
#include "exports_multi_types.hpp"

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "damping.hpp"
#include "export_number.hpp"
#include "exports_mix.hpp"
#include "model/stiffness.hpp"
#include "model/time_step.hpp"

namespace luding::dem {

namespace {
using text::num;  // export_number.hpp
std::string str(int t) { return std::to_string(t); }

using Value = double (*)(const ExportInput&);

// A per-type parameter of the pair value v that the code mixes by mix(a, b); other(known, c):
// the other type's value that mixes with `known` to c (NaN: none).
MixedParameter per_type(const std::string& name, const std::string& rule, Value v, double (*mix)(double, double),
                        double (*other)(double, double)) {
  return {name, rule, [v](const PairExport& p) { return v(p.in); },
          [mix](const PairExport&, double a, double b) { return mix(a, b); },
          [v](const PairExport& p) { return v(p.in); },
          [v, other](const PairExport& p, double known, bool) { return other(known, v(p.in)); }};
}
// Mixed by 2ab/(a + b) as Yade's `reduced` (and LIGGGHTS' Y* for youngsModulus).
MixedParameter harmonic(const std::string& name, const std::string& rule, Value v) {
  return per_type(name, rule, v, yade_reduced, yade_reduced_other);
}
MixedParameter minimum(const std::string& name, const std::string& rule, Value v) {
  return per_type(name, rule, v, [](double a, double b) { return std::min(a, b); }, min_other);
}
MixedParameter mean(const std::string& name, const std::string& rule, Value v) {
  return per_type(name, rule, v, [](double a, double b) { return 0.5 * (a + b); }, [](double known, double c) {
    const double x = 2.0 * c - known;
    return x >= 0.0 ? x : NAN;
  });
}

// Density and radius of each particle type, from a pair whose body 1 it is (every particle type has
// its own pair (t, t), export_pairs checks it).
std::map<int, const ExportInput*> particle_types(const std::vector<PairExport>& pairs) {
  std::map<int, const ExportInput*> m;
  for (const PairExport& p : pairs) m.emplace(p.i, &p.in);
  return m;
}

// A type's density; a wall type has none of its own (the codes ignore it): the first particle's.
double density_of(const std::map<int, const ExportInput*>& body, int t) {
  return body.count(t) ? body.at(t)->density : body.begin()->second->density;
}

std::string dt_lines(const std::vector<PairExport>& pairs, double dt) {
  std::string s = "# dt = " + num(dt) + " s for every pair:\n";
  for (const PairExport& p : pairs)
    s += "#   " + p.name + " (types " + str(p.i) + " " + str(p.j) + (p.in.wall ? ", a wall" : "") + "): t_c/" +
         num(model::contact_period(p.in.m_eff, p.in.kp) / dt) + ", stable for dt < 2 sqrt(m*/kp) = " +
         num(2.0 * std::sqrt(p.in.m_eff / p.in.kp)) + " s" +
         (p.in.assumed == ExportInput::Assumed::replay ? ", fitted at dt = " + num(p.in.assumed_dt) + " s" : "") + "\n";
  return s;
}

std::set<int> wall_types(const std::vector<PairExport>& pairs) {
  std::set<int> w;
  for (const PairExport& p : pairs)
    if (p.in.wall) w.insert(p.j);
  return w;
}
}  // namespace

std::string yade_pairs(const std::vector<PairExport>& pairs, int n, double dt) {
  const std::string r = "Yade's reduced(a, b) = 2ab/(a + b) (pkg/dem/LudingPM.cpp:29-35, 91-94)";
  const auto k1 = solve_types(harmonic("k1", r, [](const ExportInput& in) { return in.k1; }), pairs, n, "yade");
  const auto kp = solve_types(harmonic("kp", r, [](const ExportInput& in) { return in.kp; }), pairs, n, "yade");
  const auto kc = solve_types(harmonic("kc", r, [](const ExportInput& in) { return in.kc; }), pairs, n, "yade");
  const auto phi = solve_types(harmonic("PhiF", r, [](const ExportInput& in) { return in.phi_f; }), pairs, n, "yade");
  const auto g0 = solve_types(harmonic("G0 (gamma_n)", r, [](const ExportInput& in) { return in.gamma_n; }), pairs, n, "yade");
  const auto mu = solve_types(minimum("tan(frictionAngle)", "Yade's tan(min(frictionAngle)) (pkg/dem/LudingPM.cpp:78)",
                                      [](const ExportInput& in) { return in.mu; }),
                              pairs, n, "yade");
  const auto body = particle_types(pairs);
  const std::set<int> walls = wall_types(pairs);
  std::string s = "# ludingcal export: Yade 2023.02a LudingMat (pkg/dem/LudingPM), " + str(int(pairs.size())) +
                  " pairs of " + str(n) + " types, one material per type\n" +
                  "# Two materials mix by " + r + "\n# for k1, kp, kc, ks, PhiF, G0"
                  "# and tan(min(frictionAngle)) (:78): the materials below are solved so that every pair's mix is\n"
                  "# its fitted value (checked to 1e-9). PWaveTimeStep() does not see LudingMat: O.dt is set by hand.\n" +
                  dt_lines(pairs, dt) + "import math\nmats = {}\n";
  for (int t = 1; t <= n; ++t) {
    const double density = density_of(body, t);
    s += "mats[" + str(t) + "] = O.materials.append(LudingMat(density=" + num(density) + ", k1=" + num(k1.at(t)) +
         ", kp=" + num(kp.at(t)) + ", kc=" + num(kc.at(t)) + ", PhiF=" + num(phi.at(t)) + ",\n    ks=" +
         num(model::two_sevenths(k1.at(t))) + ", G0=" + num(g0.at(t)) + ", frictionAngle=math.atan(" + num(mu.at(t)) + ")))" +
         (walls.count(t) ? "  # the wall's" : "") + "\n";
  }
  s += "mat = mats[1]   # a sphere of type t: utils.sphere(center, radius, material=mats[t])\n";
  const bool w = !walls.empty();
  if (w) s += "# Yade sphere-wall contacts have delta* = 0: an elastic kp spring, no plasticity, no adhesion\n";
  s += std::string("O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()") +
       (w ? ", Bo1_Wall_Aabb()" : "") + "]),\n  InteractionLoop([Ig2_Sphere_Sphere_ScGeom()" +
       (w ? ", Ig2_Wall_Sphere_ScGeom()" : "") +
       "], [Ip2_LudingMat_LudingMat_LudingPhys()],\n                  [Law2_ScGeom_LudingPhys_Basic()]),\n"
       "  NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]   # the default damping is 0.2\nO.dt = " + num(dt) + "\n";
  for (int t : walls)
    s += "# Wall of type " + str(t) + ": the plane z = 0 (change the first argument, the position along z, to move it)\n"
         "O.bodies.append(utils.wall(0.0, axis=2, sense=0, material=mats[" + str(t) + "]))\n";
  return s;
}

std::string hysteresis_pairs(const std::vector<PairExport>& pairs, int n, double dt) {
  const ExportInput& first = pairs.front().in;
  for (const PairExport& p : pairs) {
    if (p.in.f0 != 0.0)
      throw std::invalid_argument("pair \"" + p.name + "\": hooke/hysteresis has no pull-off force f0 (pullOffForce = " +
                                  num(p.in.f0) + ")");
    if (p.in.v_char != first.v_char || p.in.poisson != first.poisson)
      throw std::invalid_argument("pair \"" + p.name + "\": hooke/hysteresis has one characteristicVelocity and one "
                                  "poissonsRatio for all pairs here");
  }
  // Y* = 1/((1 − ν²)/Y_i + (1 − ν²)/Y_j): with one ν the per-type Y mix harmonically, so the Y of
  // one material giving a pair's k1 (damping.hpp, E1) is the harmonic mean of its two types' Y.
  const auto y = solve_types(harmonic("k1 (youngsModulus)", "LIGGGHTS' Y* = 1/((1-nu^2)/Y1 + (1-nu^2)/Y2) in k1 of E1 "
                                      "(normal_model_hooke_hysteresis.h:139)",
                                      [](const ExportInput& in) { return hysteresis_young(in.k1, in.r_eff, in.m_eff, in.v_char, in.poisson); }),
                             pairs, n, "liggghts-hysteresis");
  std::string s = "# ludingcal export: LIGGGHTS `model hooke/hysteresis` >= 3.0.5, " + str(int(pairs.size())) + " pairs of " +
                  str(n) + " atom types (create_box " + str(n) + " …)\n# units: SI.\n" + dt_lines(pairs, dt) +
                  "# hooke/hysteresis has no k1 input: k1 = 16/15 sqrt(R*) Y* (15 m* V^2/(16 sqrt(R*) Y*))^(1/5) per pair.\n"
                  "# The per-type youngsModulus below give each pair its fitted k1:\n";
  for (const PairExport& p : pairs) s += "#   " + p.name + ": k1 = " + num(p.in.k1) + " N/m (R* = " + num(p.in.r_eff) + " m, m* = " + num(p.in.m_eff) + " kg)\n";
  s += "fix m0 all property/global youngsModulus peratomtype";
  for (int t = 1; t <= n; ++t) s += " " + num(y.at(t));
  s += "\nfix m9 all property/global poissonsRatio peratomtype";
  for (int t = 1; t <= n; ++t) s += " " + num(first.poisson);
  s += "\n" + pair_matrix("m1", "coefficientRestitution", n, pairs, [](const ExportInput& in) { return in.restitution; }) +
       pair_matrix("m2", "coefficientFriction", n, pairs, [](const ExportInput& in) { return in.mu; }) +
       "fix m5 all property/global characteristicVelocity scalar " + num(first.v_char) + "\n" +
       pair_matrix("m6", "coefficientMaxElasticStiffness", n, pairs, [](const ExportInput& in) { return in.kp / in.k1; }) +
       pair_matrix("m7", "coefficientAdhesionStiffness", n, pairs, [](const ExportInput& in) { return in.kc / in.k1; }) +
       pair_matrix("m8", "coefficientPlasticityDepth", n, pairs, [](const ExportInput& in) { return in.phi_f; }) +
       "pair_style gran model hooke/hysteresis tangential history\npair_coeff * *\n"
       "neigh_modify delay 0 contact_distance_factor 1.01\ntimestep " + num(dt) + "\n";
  int k = 0;
  for (int t : wall_types(pairs))
    s += "# Wall of type " + str(t) + ": the plane z = 0 (change the 0.0 after zplane to move it)\n"
         "fix wall" + str(++k) + " all wall/gran model hooke/hysteresis tangential history primitive type " + str(t) + " zplane 0.0\n";
  return s;
}

std::string aspherix_pairs(const std::vector<PairExport>& pairs, int n, double dt) {
  std::string s = "# ludingcal export: Aspherix `normal luding`, " + str(int(pairs.size())) + " pairs of " + str(n) +
                  " types. [inferred: Aspherix documents its per-pair layout only as LIGGGHTS' peratomtypepair N\n"
                  "# matrices, the manual's names; check them against your version.]\n" + dt_lines(pairs, dt) +
                  "fix m0 all property/global youngsModulus peratomtype";
  for (int t = 1; t <= n; ++t) s += " 5e6";
  s += "\nfix m9 all property/global poissonsRatio peratomtype";
  for (int t = 1; t <= n; ++t) s += " 0.45";
  s += "\n" + pair_matrix("m1", "coefficientRestitution", n, pairs, [](const ExportInput& in) { return in.restitution; }) +
       pair_matrix("m2", "coefficientFriction", n, pairs, [](const ExportInput& in) { return in.mu; }) +
       pair_matrix("m3", "elasticStiffness", n, pairs, [](const ExportInput& in) { return in.k1; }) +
       pair_matrix("m4", "coefficientMaxElasticStiffness", n, pairs, [](const ExportInput& in) { return in.kp / in.k1; }) +
       pair_matrix("m5", "coefficientAdhesionStiffness", n, pairs, [](const ExportInput& in) { return in.kc / in.k1; }) +
       pair_matrix("m6", "coefficientPlasticityDepth", n, pairs, [](const ExportInput& in) { return in.phi_f; }) +
       pair_matrix("m7", "pullOffForce", n, pairs, [](const ExportInput& in) { return in.f0; }) +
       "particle_contact_model normal luding tangential history settings tangential_damping on viscous off\n"
       "simulation_timestep " + num(dt) + "\n";
  int k = 0;
  for (int t : wall_types(pairs))
    s += "# Wall of type " + str(t) + " [inferred: LIGGGHTS' wall/gran], the plane z = 0 (change the 0.0 after zplane)\n"
         "fix wall" + str(++k) + " all wall/gran model luding tangential history primitive type " + str(t) +
         " zplane 0.0 tangential_damping on\n";
  return s;
}

namespace {
// Woo's k̂2 of a pair (FrictMat.cpp:39, L6Geom.cpp:61-66): 1/(l1/(E1 A) + l2/(E2 A)), A = π min(l)²;
// against a wall both lens are the sphere's radius (Wall.cpp:82).
struct WooLens {
  double li, lj, area;
};
WooLens woo_lens(const PairExport& p, const std::map<int, const ExportInput*>& body) {
  const double ri = body.at(p.i)->radius, rj = p.in.wall ? ri : body.at(p.j)->radius;
  return {ri, rj, M_PI * std::pow(std::min(ri, rj), 2)};
}
MixedParameter woo_young_of(const std::map<int, const ExportInput*>& body) {
  const std::string rule = "Woo's k2hat = 1/(l1/(E1 A) + l2/(E2 A)) (FrictMat.cpp:39)";
  return {"young (kp)", rule, [](const PairExport& p) { return p.in.kp; },
          [body](const PairExport& p, double a, double b) {
            const WooLens l = woo_lens(p, body);
            return 1.0 / (l.li / (a * l.area) + l.lj / (b * l.area));
          },
          [](const PairExport& p) { return woo_young(p.in.kp, p.in.radius, p.in.radius); },
          [body](const PairExport& p, double known, bool known_is_i) {
            const WooLens l = woo_lens(p, body);
            const double rest = 1.0 / p.in.kp - (known_is_i ? l.li : l.lj) / (known * l.area);
            return rest > 0.0 ? (known_is_i ? l.lj : l.li) / (l.area * rest) : NAN;
          }};
}
}  // namespace

std::string woo_pairs(const std::vector<PairExport>& pairs, int n, double dt) {
  const auto body = particle_types(pairs);
  const std::string mean_rule = "Woo's arithmetic mean (Luding.cpp:28-33)", min_rule = "Woo's minimum (Luding.cpp:38)";
  const auto young = solve_types(woo_young_of(body), pairs, n, "woo");
  const auto r1 = solve_types(mean("k1DivKn", mean_rule, [](const ExportInput& in) { return in.k1 / in.kp; }), pairs, n, "woo");
  const auto ra = solve_types(mean("kaDivKn", mean_rule, [](const ExportInput& in) { return in.kc / in.kp; }), pairs, n, "woo");
  const auto dl = solve_types(mean("deltaLimRel", mean_rule, [](const ExportInput& in) { return in.phi_f; }), pairs, n, "woo");
  const auto vn = solve_types(minimum("viscN", min_rule, [](const ExportInput& in) { return in.gamma_n; }), pairs, n, "woo");
  const auto tp = solve_types(minimum("tanPhi", "Woo's min(tanPhi) (FrictMat.cpp:43)", [](const ExportInput& in) { return in.mu; }),
                              pairs, n, "woo");
  const std::set<int> walls = wall_types(pairs);
  std::string s = "# ludingcal export: Woo LudingMat (src/dem/Luding.cpp), " + str(int(pairs.size())) + " pairs of " +
                  str(n) + " types, one material per type; ratios are to kp\n"
                  "# Woo mixes k2hat in series (FrictMat.cpp:39), the ratios as arithmetic means (Luding.cpp:28-33) and\n"
                  "# viscN, tanPhi as minima: the materials below are solved so that every pair's mix is its fitted value.\n"
                  "# DynDt would use the current k2: dynDtPeriod=0 and S.dt by hand. Woo walls: a12 = R.\n" +
                  dt_lines(pairs, dt) + "import woo, woo.models\nfrom woo.core import *; from woo.dem import *\nm = {}\n";
  for (int t = 1; t <= n; ++t) {
    const double density = density_of(body, t);
    s += "m[" + str(t) + "] = LudingMat(density=" + num(density) + ", young=" + num(young.at(t)) + ", k1DivKn=" + num(r1.at(t)) +
         ", kaDivKn=" + num(ra.at(t)) + ", deltaLimRel=" + num(dl.at(t)) + ",\n    viscN=" + num(vn.at(t)) + ", tanPhi=" +
         num(tp.at(t)) + ", ktDivKn=" + num(model::two_sevenths(r1.at(t))) +
         ", dynDivStat=1.0, viscT=0., krDivKn=0., statR=0., viscR=0., kwDivKn=0., statW=0., viscW=0.)" +
         (walls.count(t) ? "  # the wall's" : "") + "\n";
  }
  s += "# a sphere of type t takes mat=m[t]\nS = woo.master.scene = Scene(fields=[DemField(par=[])], dtSafety=0.9,\n"
       "      engines=DemField.minimalEngines(model=woo.models.ContactModelSelector(name='luding'), dynDtPeriod=0))\n"
       "S.dt = " + num(dt) + "\n";
  for (int t : walls)
    s += "# Wall of type " + str(t) + ": the plane z = 0 (change the position (0, 0, 0) to move it; not run here)\n"
         "S.dem.par.add(Wall.make((0, 0, 0), axis=2, sense=1, mat=m[" + str(t) + "]))\n";
  return s;
}

}  // namespace luding::dem
