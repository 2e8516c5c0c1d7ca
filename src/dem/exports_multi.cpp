#include "exports_multi.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "damping.hpp"
#include "export_number.hpp"
#include "exports_multi_types.hpp"
#include "model/time_step.hpp"

namespace luding::dem {

namespace {
using text::num;  // export_number.hpp

double step_of(const ExportInput& in) { return model::fixed_step(in.dt, model::kMercuryStepsPerPeriod, in.m_eff, in.kp); }

// (i, j) → pair, both orders.
std::map<std::pair<int, int>, const PairExport*> by_types(const std::vector<PairExport>& pairs) {
  std::map<std::pair<int, int>, const PairExport*> m;
  for (const PairExport& p : pairs) m[{p.i, p.j}] = m[{p.j, p.i}] = &p;
  return m;
}

}  // namespace

// One `fix property/global NAME peratomtypepair N` row-major matrix. A pair no contact can form
// (two walls) repeats a value of a pair with type a: LIGGGHTS checks every entry (e in (0.05, 1]).
std::string pair_matrix(const std::string& id, const std::string& name, int n, const std::vector<PairExport>& pairs,
                        double (*value)(const ExportInput&)) {
  const auto m = by_types(pairs);
  std::string s = "fix " + id + " all property/global " + name + " peratomtypepair " + std::to_string(n);
  for (int a = 1; a <= n; ++a)
    for (int b = 1; b <= n; ++b) {
      auto it = m.find({a, b});
      for (int c = 1; it == m.end() && c <= n; ++c) it = m.find({a, c});
      s += " " + num(value(it->second->in));
    }
  return s + "\n";
}

namespace {
std::string liggghts(const std::vector<PairExport>& pairs, int n) {
  const double dt = step_of(pairs.front().in);
  std::string s = "# ludingcal export: LIGGGHTS-PUBLIC 3.8.0 `model luding`, " + std::to_string(pairs.size()) +
                  " pairs of " + std::to_string(n) + " atom types (create_box " + std::to_string(n) + " …)\n"
                  "# units: SI (m, kg, s, N). dt = " + num(dt) + " s for every pair:\n";
  for (const PairExport& p : pairs) {
    const double tc = model::contact_period(p.in.m_eff, p.in.kp), limit = 2.0 * std::sqrt(p.in.m_eff / p.in.kp);
    s += "#   " + p.name + " (types " + std::to_string(p.i) + " " + std::to_string(p.j) + (p.in.wall ? ", a wall" : "") +
         "): t_c/" + num(tc / dt) + ", stable for dt < 2 sqrt(m*/kp) = " + num(limit) + " s" +
         (p.in.assumed == ExportInput::Assumed::replay ? ", fitted at dt = " + num(p.in.assumed_dt) + " s" : "") + "\n";
  }
  s += "# coefficientRestitution gives each pair's gamma_n from its own m* (eq. 10): the e of a pair is its own.\n";
  s += pair_matrix("m1", "coefficientRestitution", n, pairs, [](const ExportInput& in) { return in.restitution; });
  s += pair_matrix("m2", "coefficientFriction", n, pairs, [](const ExportInput& in) { return in.mu; });
  s += pair_matrix("m3", "LoadingStiffness", n, pairs, [](const ExportInput& in) { return in.k1; });
  s += pair_matrix("m4", "UnloadingStiffness", n, pairs, [](const ExportInput& in) { return in.kp / in.k1; });
  s += pair_matrix("m5", "coefficientAdhesionStiffness", n, pairs, [](const ExportInput& in) { return in.kc / in.k1; });
  s += pair_matrix("m6", "coefficientPlasticityDepth", n, pairs, [](const ExportInput& in) { return in.phi_f; });
  s += pair_matrix("m7", "pullOffForce", n, pairs, [](const ExportInput& in) { return in.f0; });
  const std::string lf = pairs.front().in.conv.limit_force ? "on" : "off";
  s += "pair_style gran model luding tangential history limitForce " + lf + " tangential_damping on\npair_coeff * *\n" +
       "neigh_modify delay 0 contact_distance_factor 1.01   # so that surfacesClose clears delta_max\n" +
       "timestep " + num(dt) + "\n";
  std::map<int, bool> walls;
  int w = 0;
  for (const PairExport& p : pairs)
    if (p.in.wall && !walls[p.j]) {
      walls[p.j] = true;
      s += "# Wall of type " + std::to_string(p.j) + ": the plane z = 0 (change the 0.0 after zplane to move it;\n"
           "# the primitive comes before the settings, as LIGGGHTS 3.8.0 requires)\n"
           "fix wall" + std::to_string(++w) + " all wall/gran model luding tangential history primitive type " +
           std::to_string(p.j) + " zplane 0.0 limitForce " + lf + " tangential_damping on\n";
    }
  return s;
}

std::string mercury(const std::vector<PairExport>& pairs, int n) {
  const double dt = step_of(pairs.front().in);
  std::string s = "// ludingcal export: MercuryDPM LinearPlasticViscoelasticSlidingFrictionSpecies, one species per type,\n"
                  "// mixed species per pair of types. Stiffnesses BEFORE setRestitutionCoefficient.\n";
  std::map<int, const PairExport*> type_of;
  for (const PairExport& p : pairs) {
    type_of.emplace(p.i, &p);
    if (!p.in.wall) type_of.emplace(p.j, &p);
  }
  for (int t = 1; t <= n; ++t) {
    s += "auto s" + std::to_string(t) + " = speciesHandler.copyAndAddObject(LinearPlasticViscoelasticSlidingFrictionSpecies());\n";
    if (type_of.count(t)) s += "s" + std::to_string(t) + "->setDensity(" + num(type_of.at(t)->in.density) + ");\n";
  }
  for (const PairExport& p : pairs) {
    const std::string v = p.i == p.j ? "s" + std::to_string(p.i)
                                     : "speciesHandler.getMixedObject(s" + std::to_string(p.i) + ", s" + std::to_string(p.j) + ")";
    const double mass = 2.0 * p.in.m_eff;
    s += "// " + p.name + " (types " + std::to_string(p.i) + " " + std::to_string(p.j) + "): mHarm = 2 m* = " + num(mass) + "\n";
    s += v + "->setPlasticParameters(" + num(p.in.k1) + ", " + num(p.in.kp) + ", " + num(p.in.kc) + ", " + num(p.in.phi_f) + ");\n";
    s += v + "->setRestitutionCoefficient(" + num(p.in.restitution) + ", " + num(mass) + ");  // gamma_n = " +
         num(mercury_dissipation(p.in.restitution, mass, p.in.k1)) + " N s/m\n";
    s += v + "->setSlidingFrictionCoefficient(" + num(p.in.mu) + ");\n";
    if (p.in.f0 != 0.0) s += "// MercuryDPM has no f0: the pull-off force of " + p.name + " is not exported\n";
    if (p.in.wall)
      s += "{ InfiniteWall w; w.setSpecies(s" + std::to_string(p.j) +
           "); w.set(Vec3D(0, 0, -1), Vec3D(0, 0, 0)); wallHandler.copyAndAddObject(w); }  // the plane z = 0\n";
  }
  return s + "setTimeStep(" + num(dt) + ");\n";
}
}  // namespace

std::string export_pairs_text(const std::vector<PairExport>& pairs, int types) {
  if (pairs.empty()) throw std::invalid_argument("no pair to export");
  const ExportInput& first = pairs.front().in;
  for (const PairExport& p : pairs) {
    if (step_of(p.in) != step_of(first))
      throw std::invalid_argument("pairs \"" + pairs.front().name + "\" and \"" + p.name + "\" were fitted at different dt (" +
                                  num(step_of(first)) + " s, " + num(step_of(p.in)) + " s): give --dt");
    if (p.in.conv.limit_force != first.conv.limit_force)
      throw std::invalid_argument("pairs \"" + pairs.front().name + "\" and \"" + p.name +
                                  "\" differ in dem.limit_force: LIGGGHTS has one limitForce setting");
  }
  const double dt = step_of(first);
  // The target by its kCodes row (its name is the `--to` string); lammps has no row.
  if (const CodeTraits* code = code_by_name(first.target)) switch (code->code) {
      case Code::liggghts_luding: return liggghts(pairs, types);
      case Code::mercurydpm: return mercury(pairs, types);
      case Code::liggghts_hysteresis: return hysteresis_pairs(pairs, types, dt);
      case Code::aspherix: return aspherix_pairs(pairs, types, dt);
      case Code::yade: return yade_pairs(pairs, types, dt);
      case Code::woo: return woo_pairs(pairs, types, dt);
      case Code::liggghts_hysteresis_304: break;  // the 3.0.4 dialect: one pair only
    }
  const std::string why = first.target == "lammps" ? "the LAMMPS export is the elastic limit of one pair only"
                                                   : "ludingcal writes that code for one pair only";
  throw std::invalid_argument("several pairs cannot be exported to " + first.target + ": " + why +
                              "; export each pair's fit alone");
}

}  // namespace luding::dem
