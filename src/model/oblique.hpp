#pragma once
// Oblique two-body impacts in the plane of motion (x, z), spins about y (docs/oblique.md).
// Shared by every engine that reports an oblique outcome: the continuum engines and the DEM
// replays compute e_n, e_t and the rebound angle here, in the frame of the first contact normal
// (the experimenters' frame) and in the frame at separation. Pure: <cmath> only.
#include <cmath>

namespace luding::model {

// How the contact frame moves (conventions.kinematics). fixed_normal: the normal stays the first
// contact's and the tangential motion never acts on the normal one (eq. 12 as the manual writes
// it). rigid_body: positions, velocities and spins of both bodies are integrated and the normal
// follows the line of centres, as DEM codes do.
enum class Kinematics { fixed_normal, rigid_body };

struct Vec2 {
  double x = 0.0, z = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.z + b.z}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.z}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.z * b.z; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.z); }
// ω ŷ × a for a spin ω about y (right-handed x, y, z): ŷ × x̂ = −ẑ, ŷ × ẑ = x̂.
inline Vec2 spin_cross(double w, Vec2 a) { return {w * a.z, -w * a.x}; }
// The tangent of normal n: n turned by +90° about y, t = ŷ × n.
inline Vec2 tangent_of(Vec2 n) { return spin_cross(1.0, n); }

// Relative velocity of the contact points, u = (v_i − v_j) + (R_i ω_i + R_j ω_j) × n, with n the
// unit normal from body i to body j (a wall: R_j ω_j = 0). `lever_spin` = R_i ω_i + R_j ω_j.
inline Vec2 contact_velocity(Vec2 g, double lever_spin, Vec2 n) { return g + spin_cross(lever_spin, n); }

// The relative motion of the pair before or after contact: g = v_i − v_j and R_i ω_i + R_j ω_j.
struct RelativeMotion {
  Vec2 g;
  double lever_spin = 0.0;
};

// Outcome in one frame (unit normal n from i to j, t oriented so that the incoming contact-point
// velocity has u_in·t ≥ 0): e_n = −(g_out·n)/(g_in·n), e_t = −(u_out·t)/(u_in·t) (NaN when
// u_in·t = 0: head-on), and the rebound angle of the centres' relative velocity from the normal,
// atan2(g_out·t, −g_out·n) in degrees (positive: the pair keeps moving forward along t).
struct FrameOutcome {
  double restitution = NAN, restitution_tangential = NAN, rebound_angle_deg = NAN;
};

inline Vec2 oriented_tangent(const RelativeMotion& in, Vec2 n) {
  const Vec2 t = tangent_of(n);
  return dot(contact_velocity(in.g, in.lever_spin, n), t) < 0.0 ? -1.0 * t : t;
}

inline FrameOutcome frame_outcome(const RelativeMotion& in, const RelativeMotion& out, Vec2 n) {
  const Vec2 t = oriented_tangent(in, n);
  const double ut_in = dot(contact_velocity(in.g, in.lever_spin, n), t);
  const double ut_out = dot(contact_velocity(out.g, out.lever_spin, n), t);
  FrameOutcome f;
  f.restitution = -dot(out.g, n) / dot(in.g, n);
  if (ut_in != 0.0) f.restitution_tangential = -ut_out / ut_in;
  f.rebound_angle_deg = std::atan2(dot(out.g, t), -dot(out.g, n)) * 180.0 / M_PI;
  return f;
}

// Angle from n0 to n1 in degrees, positive when n1 turns towards tangent_of(n0).
inline double turn_deg(Vec2 n0, Vec2 n1) {
  return std::atan2(dot(n1, tangent_of(n0)), dot(n1, n0)) * 180.0 / M_PI;
}

}  // namespace luding::model
