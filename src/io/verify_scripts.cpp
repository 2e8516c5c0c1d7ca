#include "verify_scripts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace luding::io {

namespace {
// Every digit of the double (%.17g), as the codes' parsers read it back exactly.
std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

bool wall(const Phase& p) { return p.setup.m2 == 0.0; }

// Body positions and velocities as the replay starts them (Runner in dem/replay.cpp): body 1 at
// x1, body 2 at x1 + r1 + r2 + gap, each with its momentum share. Against the wall the sphere
// falls along −z onto the plane z = 0 from z = r1 + gap (replay x = −z).
struct Start {
  double x1, x2, v1, v2;
};
Start start_of(const dem::ReplaySetup& s) {
  if (s.m2 == 0.0) return {s.r1 + s.start_gap, 0.0, -s.v0, 0.0};
  const double share1 = s.m2 / (s.m1 + s.m2);
  return {s.x1, s.x1 + s.r1 + s.r2 + s.start_gap, s.v0 * share1, -s.v0 * (1.0 - share1)};
}

// The pitch between phases and the reach of every body over the run: no body leaves the box, no
// two phases come within the neighbour cut-off of each other.
struct Layout {
  double pitch, reach, skin;
};
Layout layout(const std::vector<Phase>& ph, long steps) {
  double r = 0.0, gap = 0.0;
  for (const Phase& p : ph) {
    r = std::max({r, p.setup.r1, p.setup.r2});
    gap = std::max(gap, p.setup.start_gap);
  }
  const double travel = 1.5 * ph.front().setup.v0 * double(steps) * ph.front().setup.dt;
  return {8.0 * r + 2.0 * travel, 4.0 * r + gap + travel, 0.25 * r};
}

std::string liggghts(const std::string& text, const std::vector<Phase>& ph, long steps, const std::string& dump,
                     int types) {
  const Layout l = layout(ph, steps);
  const bool w = wall(ph.front());
  const double span = l.pitch * double(ph.size());
  std::string s = "# ludingcal verify: the export below, unchanged, with " + std::to_string(ph.size()) +
                  " head-on collisions side by side (one per start phase)\n"
                  "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
                  "communicate single vel yes\n";
  s += w ? "region box block " + num(-l.pitch) + " " + num(span) + " " + num(-l.pitch) + " " + num(l.pitch) + " " +
               num(-l.pitch) + " " + num(l.reach + l.pitch) + " units box\n"
         : "region box block " + num(-l.reach - l.pitch) + " " + num(l.reach + l.pitch) + " " + num(-l.pitch) + " " +
               num(span) + " " + num(-l.pitch) + " " + num(2.0 * l.pitch) + " units box\n";
  s += "create_box " + std::to_string(types) + " box\nneighbor " + num(l.skin) + " bin\n" + text;
  const std::string lift = num(l.pitch);  // sphere pairs: one pitch above any wall of the export at z = 0
  int id = 0;
  for (std::size_t k = 0; k < ph.size(); ++k) {
    const Start st = start_of(ph[k].setup);
    const double y = l.pitch * double(k);
    if (w) {
      s += "create_atoms " + std::to_string(ph[k].type1) + " single " + num(y) + " 0 " + num(st.x1) + " units box\n";
      s += "set atom " + std::to_string(++id) + " diameter " + num(2 * ph[k].setup.r1) + " density " +
           num(ph[k].density1) + " vz " + num(st.v1) + "\n";
      continue;
    }
    s += "create_atoms " + std::to_string(ph[k].type1) + " single " + num(st.x1) + " " + num(y) + " " + lift +
         " units box\n";
    s += "create_atoms " + std::to_string(ph[k].type2) + " single " + num(st.x2) + " " + num(y) + " " + lift +
         " units box\n";
    s += "set atom " + std::to_string(++id) + " diameter " + num(2 * ph[k].setup.r1) + " density " +
         num(ph[k].density1) + " vx " + num(st.v1) + "\n";
    s += "set atom " + std::to_string(++id) + " diameter " + num(2 * ph[k].setup.r2) + " density " +
         num(ph[k].density2) + " vx " + num(st.v2) + "\n";
  }
  // LIGGGHTS 3.8.0 refuses a run whose atoms are all of types > 1 ("Atom types must start from 1
  // for granular simulations", properties.cpp:120): a B-B or B-wall script gets one resting type-1
  // atom, half a pitch off the first phase (never within reach), with the last id (not read back).
  const bool type1 = std::any_of(ph.begin(), ph.end(), [&](const Phase& p) { return p.type1 == 1 || (!w && p.type2 == 1); });
  if (!type1) {
    const std::string at = w ? num(-0.5 * l.pitch) + " 0 " + num(start_of(ph.front().setup).x1)
                             : "0 " + num(-0.5 * l.pitch) + " " + lift;
    s += "# a resting type-1 atom: LIGGGHTS needs one (properties.cpp:120); it never touches the others\n"
         "create_atoms 1 single " + at + " units box\nset atom " + std::to_string(++id) + " diameter " +
         num(2 * ph.front().setup.r1) + " density " + num(ph.front().density1) + "\n";
  }
  return s + "fix integr all nve/sphere\ndump d all custom " + std::to_string(steps) + " " + dump +
         (w ? " id z vz" : " id x vx") + "\ndump_modify d format \"%d %.17g %.17g\" sort id\nrun " +
         std::to_string(steps) + "\n";
}

// Several types (a `pairs` export): each sphere takes its type's material mats[T], and sphere
// pairs sit one pitch above the plane z = 0 of any wall in the export (as in LIGGGHTS).
std::string yade(const std::string& text, const std::vector<Phase>& ph, long steps, int types) {
  const Layout l = layout(ph, steps);
  const bool w = wall(ph.front());
  const auto mat = [&](int t) { return types > 1 ? "mats[" + std::to_string(t) + "]" : std::string("mat"); };
  const std::string z = types > 1 ? num(l.pitch) : "0";
  std::string s = "# ludingcal verify: the export below, unchanged, with " + std::to_string(ph.size()) +
                  " head-on collisions side by side (one per start phase)\n" + text + "pairs = []\n";
  for (std::size_t k = 0; k < ph.size(); ++k) {
    const Start st = start_of(ph[k].setup);
    const std::string y = num(l.pitch * double(k));
    if (w) {
      s += "a = O.bodies.append(utils.sphere((" + y + ",0," + num(st.x1) + "), " + num(ph[k].setup.r1) +
           ", material=" + mat(ph[k].type1) + "))\nO.bodies[a].state.vel = (0,0," + num(st.v1) + ")\npairs.append((a, None))\n";
      continue;
    }
    s += "a = O.bodies.append(utils.sphere((" + num(st.x1) + "," + y + "," + z + "), " + num(ph[k].setup.r1) +
         ", material=" + mat(ph[k].type1) + "))\nb = O.bodies.append(utils.sphere((" + num(st.x2) + "," + y + "," + z +
         "), " + num(ph[k].setup.r2) + ", material=" + mat(ph[k].type2) + "))\nO.bodies[a].state.vel = (" + num(st.v1) +
         ",0,0)\nO.bodies[b].state.vel = (" + num(st.v2) + ",0,0)\npairs.append((a, b))\n";
  }
  s += "O.run(" + std::to_string(steps) + ", True)\nfor k, (a, b) in enumerate(pairs):\n";
  s += w ? "    print('R', k, repr(O.bodies[a].state.pos[2]), repr(O.bodies[a].state.vel[2]))\n"
         : "    print('R', k, repr(O.bodies[a].state.pos[0]), repr(O.bodies[a].state.vel[0]), "
           "repr(O.bodies[b].state.pos[0]), repr(O.bodies[b].state.vel[0]))\n";
  return s + "import sys\nsys.stdout.flush()\nsys.exit(0)\n";
}

// e from the end state: apart and separating gives the separation speed over v0, else 0 (stuck).
double restitution(const Phase& p, const std::vector<double>& v) {
  const dem::ReplaySetup& s = p.setup;
  if (s.m2 == 0.0) return v[0] > s.r1 && v[1] > 0.0 ? v[1] / s.v0 : 0.0;
  const double gap = v[2] - v[0] - s.r1 - s.r2, speed = v[3] - v[1];
  return gap > 0.0 && speed > 0.0 ? speed / s.v0 : 0.0;
}

// LIGGGHTS dump: the last frame's "id a b" rows (z vz or x vx), by id.
std::map<int, std::vector<double>> last_frame(const std::string& dump) {
  std::map<int, std::vector<double>> rows;
  std::istringstream in(dump);
  std::string line;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM:", 0) == 0) {
      atoms = line.rfind("ITEM: ATOMS", 0) == 0;
      if (line == "ITEM: TIMESTEP") rows.clear();
      continue;
    }
    if (!atoms) continue;
    std::istringstream l(line);
    int id;
    double a, b;
    if (l >> id >> a >> b) rows[id] = {a, b};
  }
  return rows;
}
}  // namespace

Script real_script(RealCode code, const std::string& export_text, const std::vector<Phase>& phases, long steps,
                   const std::string& tag, int types) {
  if (phases.empty()) throw std::invalid_argument("verify: a script needs at least one phase");
  if (code == RealCode::liggghts)
    return {liggghts(export_text, phases, steps, tag + ".dump", types), tag + ".dump"};
  return {yade(export_text, phases, steps, types), ""};
}

std::vector<std::string> real_command(RealCode code, const std::string& executable, const std::string& file) {
  if (code == RealCode::liggghts) return {executable, "-in", file, "-echo", "none", "-log", "none"};
  return {executable, "-j1", "-n", "-x", file};
}

std::vector<double> real_restitution(RealCode code, const std::string& text, const std::vector<Phase>& phases) {
  std::vector<double> e;
  const bool w = wall(phases.front());
  if (code == RealCode::liggghts) {
    const auto rows = last_frame(text);
    for (std::size_t k = 0; k < phases.size(); ++k) {
      const int a = w ? int(k) + 1 : 2 * int(k) + 1;
      if (!rows.count(a) || (!w && !rows.count(a + 1)))
        throw std::runtime_error("phase " + std::to_string(k) + " missing from the LIGGGHTS dump");
      std::vector<double> v = rows.at(a);
      if (!w) v.insert(v.end(), rows.at(a + 1).begin(), rows.at(a + 1).end());
      e.push_back(restitution(phases[k], v));
    }
    return e;
  }
  std::map<int, std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("R ", 0) != 0) continue;
    std::istringstream l(line.substr(2));
    int k;
    std::vector<double> v;
    double x;
    if (!(l >> k)) continue;
    while (l >> x) v.push_back(x);
    rows[k] = v;
  }
  for (std::size_t k = 0; k < phases.size(); ++k) {
    if (!rows.count(int(k)) || rows.at(int(k)).size() != (w ? 2u : 4u))
      throw std::runtime_error("phase " + std::to_string(k) + " missing from the Yade output");
    e.push_back(restitution(phases[k], rows.at(int(k))));
  }
  return e;
}

}  // namespace luding::io
