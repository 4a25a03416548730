// orient: axis-angle, rotation vectors and the quaternion exponential, logarithm and power.
//
// A rotation by `angle` radians about the unit axis n is q = (cos(angle/2), sin(angle/2) n).
// The rotation vector (exponential coordinates, "scaled axis") is r = angle * n.
// Angles are recovered with atan2 of the vector norm and the scalar part, never acos or asin,
// which lose sqrt(eps) of accuracy near 0 and near pi (ALGORITHMS.md section 6).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// An axis (unit vector) and an angle in radians.
template <class T>
struct axis_angle {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  vec3<T> axis;
  T angle;
};

/// q = (cos(angle/2), sin(angle/2) axis). `axis` must be unit length (debug-asserted); any angle,
/// including negative and beyond 2 pi. Error <= 1.5 eps plus the axis' own deviation from unit
/// (measured with kernels::sincos: 1.03 eps float, 0.96 double; unit 0.67 / 0.68).
template <class T>
inline quat<T> from_axis_angle(const vec3<T>& axis, T angle) noexcept {
  ORIENT_ASSERT(!(std::abs(dot(axis, axis) - T(1)) > T(16) * eps_v<T>), "from_axis_angle: axis must be unit length");
  // Checked kernel: user angles may exceed sincos_domain, where it falls back to std::.
  const kernels::sincos_result<T> sc = kernels::sincos(angle / T(2));
  return make_quat(sc.cos, sc.sin * axis);
}

/// Axis and angle of the rotation q (any non-zero q), with angle in [0, pi]:
///   q is canonicalised to w >= 0, angle = 2 atan2(|v|, w), axis = v / |v|.
/// For the identity (v = 0) the axis is (1, 0, 0) and the angle 0. Stable for tiny angles and at pi.
/// The angle uses kernels::atan2 (<= 0.5004 ulp float, 1.47 ulp double, all inputs).
/// The zero quaternion (and a NaN or infinite w with v = 0) gives NaN, not the identity (fuzz/fuzz_exp_log).
template <class T>
inline axis_angle<T> to_axis_angle(const quat<T>& q) noexcept {
  const quat<T> c = q.w < T(0) ? -q : q;
  const vec3<T> v = c.vec();
  const T vn = norm(v);
  if (vn == T(0)) {
    if (!(c.w > T(0) && c.w <= std::numeric_limits<T>::max())) return {detail::nan_vec3<T>(), std::numeric_limits<T>::quiet_NaN()};
    return {{T(1), T(0), T(0)}, T(0)};
  }
  // Where |v|^2 is subnormal (angles below ~1e-19 float, 1e-154 double) v / |v| is off unit by up
  // to 2^-12 relative (fuzz/fuzz_exp_log): scale v by its largest component first.
  const vec3<T> axis = vn >= std::sqrt(std::numeric_limits<T>::min())
                           ? v / vn
                           : normalize(v / std::fmax(std::fmax(std::abs(v.x), std::abs(v.y)), std::abs(v.z)));
  // + (w - w): NaN for an infinite w, which atan2 alone would turn into the angle 0.
  return {axis, T(2) * kernels::atan2(vn, c.w) + (c.w - c.w)};
}

/// Exponential map: the unit quaternion of the rotation vector r (angle |r| about r / |r|),
///   q = (cos(|r|/2), (sin(|r|/2) / |r|) r).
/// sin(x)/x is accurate in IEEE arithmetic down to the smallest normals, so only r = 0 needs a branch.
/// Measured <= 3 eps for angles 1e-10 .. pi (docs/accuracy.md; with kernels::sincos 2.27 eps float,
/// 2.52 double, unit 1.06 / 1.23).
template <class T>
inline quat<T> from_rotation_vector(const vec3<T>& r) noexcept {
  const T angle = norm(r);
  // Checked kernel: |r| is a user value and may exceed sincos_domain (then std:: is used).
  const kernels::sincos_result<T> sc = kernels::sincos(angle / T(2));
  const T k = angle == T(0) ? T(0.5) : sc.sin / angle;
  return make_quat(sc.cos, k * r);
}

/// Logarithm map: the rotation vector r = angle * axis of q, with angle in [0, pi]:
///   q is canonicalised to w >= 0, angle = 2 atan2(|v|, w), r = (angle / |v|) v.
/// Works for non-unit q (the angle is that of q / |q|). At exactly pi both +r and -r are valid; the
/// sign of the given vector part is kept. Measured <= 2 eps relative for angles 1e-10 .. pi (with
/// kernels::atan2: 1.23 eps float, 1.24 double). Speed (-O2, ns, medians of 5, noisy shared VM):
/// float 24 -> 14, double 27 -> 22 with the kernel instead of libm; Eigen 17-19, GLM 5-6 (GLM's
/// acos-based angle and axis are inaccurate near 0 and pi, PEERS.md).
template <class T>
inline vec3<T> to_rotation_vector(const quat<T>& q) noexcept {
  const quat<T> c = q.w < T(0) ? -q : q;
  const vec3<T> v = c.vec();
  const T vn = norm(v);
  // For vn == 0 the limit of 2 atan2(vn, w) / vn is 2 / w (w > 0 here); v = 0, so any finite k
  // gives the zero vector, and 2 / w would overflow for a subnormal w (NaN for the identity scaled
  // by 1e-44, fuzz/fuzz_exp_log). w == 0, infinite or NaN (no rotation): NaN.
  // (+ (w - w): NaN for an infinite w, which atan2 would turn into the zero vector.)
  const T k = vn == T(0) ? (c.w > T(0) && c.w <= std::numeric_limits<T>::max() ? T(1) : std::numeric_limits<T>::quiet_NaN())
                         : T(2) * kernels::atan2(vn, c.w) / vn + (c.w - c.w);
  return k * v;
}

/// The quaternion exponential exp(w + v) = e^w (cos|v|, (sin|v| / |v|) v), for any quaternion.
/// For a pure quaternion (0, r/2) this is from_rotation_vector(r).
template <class T>
inline quat<T> exp(const quat<T>& q) noexcept {
  const vec3<T> v = q.vec();
  const T vn = norm(v);
  const T k = vn == T(0) ? T(1) : std::sin(vn) / vn;
  const T ew = std::exp(q.w);
  return make_quat(ew * std::cos(vn), (ew * k) * v);
}

/// The principal quaternion logarithm log(q) = (ln|q|, (atan2(|v|, w) / |v|) v), for non-zero q,
/// so that exp(log(q)) == q. Not canonicalised: for a unit q with w < 0 the vector part has length
/// in (pi/2, pi], the "long way round"; use log(canonical(q)) or to_rotation_vector() for the
/// rotation's own logarithm (half its rotation vector).
template <class T>
inline quat<T> log(const quat<T>& q) noexcept {
  const vec3<T> v = q.vec();
  const T vn = norm(v);
  const T qn = norm(q);
  // For vn == 0 and w > 0 the limit of atan2(vn, w) / vn is 1 / w. For w < 0 (a negative real)
  // the logarithm is ln|q| + pi u for any unit u: the x axis is returned, documented.
  if (vn == T(0)) {
    if (q.w < T(0)) return {std::log(qn), pi_v<T>, T(0), T(0)};
    return make_quat(std::log(qn), v / q.w);
  }
  return make_quat(std::log(qn), (std::atan2(vn, q.w) / vn) * v);
}

/// Principal power q^t = exp(t log q). For a unit q with w >= 0 this is the rotation by t times
/// q's angle about q's axis; apply it to canonical(q) to get that for any sign of q.
template <class T>
inline quat<T> pow(const quat<T>& q, T t) noexcept {
  return exp(t * log(q));
}

}  // namespace orient
