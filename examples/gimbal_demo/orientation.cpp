// gimbal_demo: the adapter between the demo and orient's rotation API (see orientation.hpp).
#include "orientation.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace gimbal_demo {

namespace {
constexpr real pi = orient::pi_v<real>;

vec3 unit_axis(int a) noexcept {
  return {a == 0 ? real(1) : real(0), a == 1 ? real(1) : real(0), a == 2 ? real(1) : real(0)};
}
}  // namespace

real deg(real r) noexcept { return r * (real(180) / pi); }
real rad(real d) noexcept { return d * (pi / real(180)); }
real wrap_deg(real a) noexcept {
  real r = std::fmod(a, real(360));
  if (r <= real(-180)) r += real(360);
  if (r > real(180)) r -= real(360);
  return r;
}

const std::array<std::array<int, 3>, 12>& sequences() noexcept {
  static const std::array<std::array<int, 3>, 12> s{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                                     {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}}};
  return s;
}

bool parse_convention(const std::string& name, convention& out, std::string& error) {
  if (name.size() != 3) {
    error = "order '" + name + "' must be three axis letters, e.g. ZYX (intrinsic) or zyx (extrinsic)";
    return false;
  }
  const bool upper = std::isupper(static_cast<unsigned char>(name[0])) != 0;
  convention c;
  c.intrinsic = upper;
  for (std::size_t i = 0; i < 3; ++i) {
    const char ch = name[i];
    const bool is_upper = std::isupper(static_cast<unsigned char>(ch)) != 0;
    const int lower = std::tolower(static_cast<unsigned char>(ch));
    if (is_upper != upper || (lower != 'x' && lower != 'y' && lower != 'z')) {
      error = "order '" + name + "': use x, y, z, all uppercase (intrinsic) or all lowercase (extrinsic)";
      return false;
    }
    c.axes[i] = lower - 'x';
  }
  if (c.axes[0] == c.axes[1] || c.axes[1] == c.axes[2]) {
    error = "order '" + name + "': consecutive axes must differ (12 valid sequences: xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz)";
    return false;
  }
  out = c;
  return true;
}

std::string name_of(const convention& c) {
  std::string s(3, 'x');
  for (std::size_t i = 0; i < 3; ++i) s[i] = static_cast<char>((c.intrinsic ? 'X' : 'x') + c.axes[i]);
  return s;
}

quat axis_angle(const vec3& unit_axis_, real angle_rad) { return orient::from_axis_angle(unit_axis_, angle_rad); }
vec3 rotate(const quat& q, const vec3& v) { return orient::rotate(q, v); }
mat4 to_mat4(const quat& q) { return orient::to_mat4(q); }
mat3 to_mat3(const quat& q) { return orient::to_mat3(q); }

// ---- Euler angles -------------------------------------------------------------------------------
// PROVISIONAL until orient/euler.hpp lands: from_angles composes three orient::from_axis_angle
// quaternions in the convention's order; extract() reports "not available".
quat from_angles(const angles_deg& a, const convention& c) {
  const quat q0 = orient::from_axis_angle(unit_axis(c.axes[0]), rad(a[0]));
  const quat q1 = orient::from_axis_angle(unit_axis(c.axes[1]), rad(a[1]));
  const quat q2 = orient::from_axis_angle(unit_axis(c.axes[2]), rad(a[2]));
  return c.intrinsic ? q0 * q1 * q2 : q2 * q1 * q0;
}

extraction extract(const quat&, const convention&, const angles_deg&) {
  extraction e;
  e.available = false;
  e.note = "to_euler is not in this build of orient (orient/euler.hpp missing)";
  return e;
}

real lock_angle_deg(const convention& c, int which) noexcept {
  if (c.proper()) return which == 0 ? real(0) : real(180);
  return which == 0 ? real(90) : real(-90);
}

gimbal_chain make_chain(const angles_deg& a, const convention& c) {
  gimbal_chain g;
  for (int r = 0; r < 3; ++r) {
    const int idx = c.intrinsic ? r : 2 - r;
    g.angle_index[static_cast<std::size_t>(r)] = idx;
    g.axis[static_cast<std::size_t>(r)] = c.axes[static_cast<std::size_t>(idx)];
    g.angle_rad[static_cast<std::size_t>(r)] = rad(a[static_cast<std::size_t>(idx)]);
  }
  quat f = quat::identity();
  for (std::size_t r = 0; r < 3; ++r) {
    f = f * orient::from_axis_angle(unit_axis(g.axis[r]), g.angle_rad[r]);
    g.frame[r] = f;
  }
  return g;
}

lock_state lock_of(const angles_deg& a, const convention& c) {
  lock_state s;
  // The demo's criterion: the middle angle within 0.01 degree of a lock value (what a user can set
  // with the slider or the keys); see extract() for what orient itself reports.
  const real tolerance = real(0.01);
  const real d0 = std::fabs(wrap_deg(a[1] - lock_angle_deg(c, 0)));
  const real d1 = std::fabs(wrap_deg(a[1] - lock_angle_deg(c, 1)));
  s.locked = d0 <= tolerance || d1 <= tolerance;
  s.source = "middle angle";
  if (s.locked) {
    s.lost_angle = 2;  // scipy's rule: the third angle is set to 0, its motion folded into the first
    s.coplanar_rings = {0, 1};
  }
  return s;
}

// ---- interpolation ------------------------------------------------------------------------------
const char* method_name(method m) noexcept {
  switch (m) {
    case method::euler_lerp: return "Euler-angle lerp";
    case method::slerp: return "slerp";
    case method::spline: return "orient spline";
  }
  return "?";
}

bool method_available(method m) noexcept { return m != method::spline; }

quat interpolate(const key_set& ks, method m, real t) {
  const std::size_t n = ks.keys.size();
  if (n == 0) return quat::identity();
  if (n == 1) return from_angles(ks.keys[0], ks.conv);
  if (t < 0) t = 0;
  const real last = static_cast<real>(n - 1);
  if (t > last) t = last;
  std::size_t i = static_cast<std::size_t>(std::floor(t));
  if (i >= n - 1) i = n - 2;
  const real u = t - static_cast<real>(i);
  switch (m) {
    case method::euler_lerp: {
      angles_deg a{};
      for (std::size_t k = 0; k < 3; ++k) a[k] = (1 - u) * ks.keys[i][k] + u * ks.keys[i + 1][k];
      return from_angles(a, ks.conv);
    }
    case method::slerp:
    case method::spline: {
      // PROVISIONAL until orient's slerp lands: a (a^-1 b')^u through orient::pow, b' the
      // shortest-arc sign of b.
      const quat qa = from_angles(ks.keys[i], ks.conv);
      quat qb = from_angles(ks.keys[i + 1], ks.conv);
      if (orient::dot(qa, qb) < 0) qb = -qb;
      return qa * orient::pow(orient::conjugate(qa) * qb, u);
    }
  }
  return quat::identity();
}

}  // namespace gimbal_demo
