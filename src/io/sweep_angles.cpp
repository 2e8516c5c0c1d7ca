#include "sweep_angles.hpp"

#include <cmath>

#include "error.hpp"
#include "json_read.hpp"
#include "limits.hpp"
#include "parameters.hpp"

namespace luding::io {

namespace {
constexpr std::size_t kMaxAngles = 1000000;  // as the velocity list's guard
// An angle sweep is oblique throughout: 0 (head-on: no e_t, no rebound angle) and 90 (grazing:
// no normal motion) are outside it.
double angle(const json& x, const std::string& path) {
  const double a = as_number(x, path);
  if (!(a > 0.0 && a < 90.0)) throw InputError(path, "must be an impact angle in (0, 90) degrees, got " + show(x));
  return a;
}
}  // namespace

std::vector<double> AngleSweep::normal_speeds() const {
  std::vector<double> v;
  v.reserve(angles_deg.size());
  for (double a : angles_deg) v.push_back(speed * std::cos(a * M_PI / 180.0));
  return v;
}

AngleSweep parse_angle_sweep(const json& s, const std::string& path) {
  AngleSweep out;
  const std::string ap = join_path(path, "angles"), sp = join_path(path, "speed");
  const auto speed = optional_number(s, "speed", path);
  if (!speed) throw InputError(sp, "missing (the impact speed |v| of every angle, m/s)");
  out.speed = limits::velocity(sp, *speed);
  const json& a = s.at("angles");
  if (a.is_array()) {
    if (a.empty()) throw InputError(ap, "must be a non-empty array of angles in degrees, got " + show(a));
    if (a.size() > kMaxAngles) throw InputError(ap, "too many angles (" + std::to_string(a.size()) + " > 1000000)");
    for (std::size_t i = 0; i < a.size(); ++i) out.angles_deg.push_back(angle(a[i], join_path(ap, i)));
  } else {
    expect_object(a, ap);
    reject_unknown_keys(a, ap, {"from", "to", "count"});
    for (const char* k : {"from", "to", "count"})
      if (!a.contains(k)) throw InputError(join_path(ap, k), "missing");
    const double from = angle(a.at("from"), join_path(ap, "from")), to = angle(a.at("to"), join_path(ap, "to"));
    const double n = check_bound(join_path(ap, "count"), Bound::closed(2, double(kMaxAngles)),
                                 as_number(a.at("count"), join_path(ap, "count")));
    if (n != std::floor(n)) throw InputError(join_path(ap, "count"), "must be an integer, got " + show(a.at("count")));
    for (std::size_t i = 0; i < std::size_t(n); ++i) out.angles_deg.push_back(from + (to - from) * double(i) / (n - 1));
    out.angles_deg.back() = to;
  }
  // Each normal speed |v| cos θ must itself be a valid impact velocity (limits::velocity).
  const std::vector<double> vn = out.normal_speeds();
  for (std::size_t i = 0; i < vn.size(); ++i)
    limits::velocity(join_path(ap, i) + " (normal speed |v| cos(angle))", vn[i]);
  return out;
}

}  // namespace luding::io
