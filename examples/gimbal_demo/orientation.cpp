// gimbal_demo: the adapter between the demo and orient's rotation API (see orientation.hpp).
#include "orientation.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace gimbal_demo {

namespace {
vec3 unit_axis(int a) noexcept { return {a == 0 ? real(1) : real(0), a == 1 ? real(1) : real(0), a == 2 ? real(1) : real(0)}; }
}  // namespace

real deg(real r) noexcept { return orient::rad_to_deg(r); }
real rad(real d) noexcept { return orient::deg_to_rad(d); }
real wrap_deg(real a) noexcept {
  real r = std::fmod(a, real(360));
  if (r <= real(-180)) r += real(360);
  if (r > real(180)) r -= real(360);
  return r;
}

orient::euler_order to_order(const convention& c) noexcept {
  return {static_cast<std::size_t>(c.axes[0]), static_cast<std::size_t>(c.axes[1]), static_cast<std::size_t>(c.axes[2]),
          c.intrinsic ? orient::euler_frame::intrinsic : orient::euler_frame::extrinsic};
}

const std::array<std::array<int, 3>, 12>& sequences() noexcept {
  static const std::array<std::array<int, 3>, 12> s{{{0, 1, 2},
                                                     {0, 2, 1},
                                                     {1, 0, 2},
                                                     {1, 2, 0},
                                                     {2, 0, 1},
                                                     {2, 1, 0},
                                                     {0, 1, 0},
                                                     {0, 2, 0},
                                                     {1, 0, 1},
                                                     {1, 2, 1},
                                                     {2, 0, 2},
                                                     {2, 1, 2}}};
  return s;
}

bool parse_convention(const std::string& name, convention& out, std::string& error) {
  const orient::checked<orient::euler_order> parsed = orient::parse_euler_order(name);
  if (parsed.error != orient::status::ok) {
    error = "order '" + name + "': " + orient::to_string(parsed.error) +
            "; expected three axes, uppercase intrinsic (ZYX) or lowercase extrinsic (zyx), consecutive axes different";
    return false;
  }
  const orient::euler_order& o = parsed.value;
  out.axes = {static_cast<int>(o.axis(0)), static_cast<int>(o.axis(1)), static_cast<int>(o.axis(2))};
  out.intrinsic = o.is_intrinsic();
  return true;
}

std::string name_of(const convention& c) { return to_order(c).name(); }

quat axis_angle(const vec3& unit_axis_, real angle_rad) { return orient::from_axis_angle(unit_axis_, angle_rad); }
vec3 rotate(const quat& q, const vec3& v) { return orient::rotate(q, v); }
mat4 to_mat4(const quat& q) { return orient::to_mat4(q); }
mat3 to_mat3(const quat& q) { return orient::to_mat3(q); }

// ---- Euler angles (orient/euler.hpp) ------------------------------------------------------------
namespace {
orient::euler<real> to_rad(const angles_deg& a) { return orient::deg_to_rad(orient::euler<real>{a[0], a[1], a[2]}); }
angles_deg to_deg(const orient::euler<real>& e) {
  const orient::euler<real> d = orient::rad_to_deg(e);
  return {d.a0, d.a1, d.a2};
}
}  // namespace

quat from_angles(const angles_deg& a, const convention& c) { return orient::from_euler(to_rad(a), to_order(c)); }

extraction extract(const quat& q, const convention& c, const angles_deg& previous_deg) {
  extraction e;
  const orient::euler_order order = to_order(c);
  const orient::euler_decomposition<real> d = orient::to_euler_decomposition(q, order, lock_tolerance_rad);
  e.available = true;
  e.canonical = to_deg(d.angles);
  e.continuous = to_deg(orient::to_euler(q, order, to_rad(previous_deg), lock_tolerance_rad));
  e.lock_at_default_tolerance = orient::to_euler_decomposition(q, order).gimbal_lock;
  e.gimbal_lock = d.gimbal_lock;
  e.lost_angle = d.gimbal_lock ? 2 : -1;
  e.lock_distance_deg = deg(d.lock_distance);
  e.coupling = d.coupling;
  e.coupled_deg = deg(d.coupled_angle);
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
  // What orient reports for the rotation the angles describe: to_euler_decomposition with lock_tolerance_rad.
  lock_state s;
  const orient::euler_decomposition<real> d = orient::to_euler_decomposition(from_angles(a, c), to_order(c), lock_tolerance_rad);
  s.locked = d.gimbal_lock;
  s.source = "to_euler_decomposition";
  if (s.locked) {
    s.lost_angle = 2;  // scipy's rule: the third angle is set to 0, its motion folded into the first
    s.coplanar_rings = {0, 1};
  }
  return s;
}

// ---- interpolation ------------------------------------------------------------------------------
const char* method_name(method m) noexcept {
  switch (m) {
    case method::euler_lerp:
      return "Euler-angle lerp";
    case method::slerp:
      return "slerp";
    case method::spline:
      return "orient spline";
  }
  return "?";
}

bool method_available(method) noexcept { return true; }

interpolator::interpolator(const key_set& ks) : keys_(ks) {
  std::vector<quat> q;
  for (const angles_deg& k : ks.keys) q.push_back(from_angles(k, ks.conv));
  quats_ = q;
  if (q.size() >= 2) spline_ = orient::bezier_spline<real>(q);
}

quat interpolator::at(method m, real t) const {
  const std::size_t n = quats_.size();
  if (n == 0) return quat::identity();
  if (n == 1) return quats_[0];
  const real last = static_cast<real>(n - 1);
  t = t < 0 ? real(0) : (t > last ? last : t);
  std::size_t i = static_cast<std::size_t>(std::floor(t));
  if (i >= n - 1) i = n - 2;
  const real u = t - static_cast<real>(i);
  switch (m) {
    case method::euler_lerp: {
      // The naive way: interpolate the three numbers, then build the rotation.
      angles_deg a{};
      for (std::size_t k = 0; k < 3; ++k) a[k] = (1 - u) * keys_.keys[i][k] + u * keys_.keys[i + 1][k];
      return from_angles(a, keys_.conv);
    }
    case method::slerp:
      return orient::slerp(quats_[i], quats_[i + 1], u);
    case method::spline:
      return spline_.evaluate(t);
  }
  return quat::identity();
}

}  // namespace gimbal_demo
