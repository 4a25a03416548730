/// \file
/// orient: axis-angle, rotation vectors and the quaternion exponential, logarithm and power.
///
/// A rotation by `angle` radians about the unit axis n is q = (cos(angle/2), sin(angle/2) n).
/// The rotation vector (exponential coordinates, "scaled axis") is r = angle * n.
/// Angles are recovered with atan2 of the vector norm and the scalar part, never acos or asin,
/// which lose sqrt(eps) of accuracy near 0 and near pi.
/// Bad input (docs/robustness.md): NaN in gives NaN out; the zero quaternion gives NaN from
/// to_axis_angle / to_rotation_vector / log; from_axis_angle needs a unit axis (debug-asserted;
/// checked_from_axis_angle validates it).
/// Fast-math builds (-ffast-math, -Ofast): finite input gives the IEEE build's result within 4x its
/// bound (the kernels keep their accuracy, kernels.hpp); the rescaling branches of to_axis_angle /
/// to_rotation_vector test |v|^2 and w by bit pattern, so huge and tiny finite q are still rescaled;
/// checked_from_axis_angle refuses NaN and infinity by bit pattern; the results for NaN or infinite
/// input to the unchecked functions are unspecified.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "checked.hpp"
#include "config.hpp"
#include "detail/lanes.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// An axis (unit vector) and an angle in radians.
template <class T> struct axis_angle {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The rotation axis, a unit vector.
  vec3<T> axis;
  /// The rotation angle, radians.
  T angle;
};

inline namespace ORIENT_ISA_NAMESPACE {

/// The axis and angle converted to U (widening exact, narrowing one rounding per component; see
/// cast(vec3) in vector.hpp).
/// \param a the axis and angle
/// \return the axis and angle in U
template <class U, class T> constexpr axis_angle<U> cast(const axis_angle<T>& a) noexcept {
  return {cast<U>(a.axis), static_cast<U>(a.angle)};
}

/// q = (cos(angle/2), sin(angle/2) axis). `axis` must be unit length: debug builds assert
/// `||axis|^2 - 1| <= detail::assert_unit_tolerance` (config.hpp: 2^-10 by default, the same test as
/// the quaternion preconditions, so quantised axes pass and never-normalised ones do not; NaN
/// passes). Any angle, including negative and beyond 2 pi. Error <= 1.5 eps plus the axis' own
/// deviation from unit (measured with kernels::sincos: 1.03 eps float, 0.96 double; unit 0.67 / 0.68).
/// The angle converts to the axis' T (not deduced: `from_axis_angle(vec3<float>{...}, 0.5)`).
/// checked_from_axis_angle validates the axis.
/// \param axis the rotation axis, unit length
/// \param angle the rotation angle, radians (any value)
/// \return the unit quaternion of the rotation
template <class T> inline quat<T> from_axis_angle(const vec3<T>& axis, detail::type_identity_t<T> angle) noexcept {
  ORIENT_ASSERT(!(std::abs(dot(axis, axis) - T(1)) > detail::assert_unit_tolerance<T>),
                "from_axis_angle: axis must be unit length");
  // Checked kernel: user angles may exceed sincos_domain, where it falls back to std::.
  const kernels::sincos_result<T> sc = kernels::sincos(angle / T(2));
  return make_quat(sc.cos, sc.sin * axis);
}

namespace detail {
/// The vector part of c divided by its largest |component| m, its norm, and c.w / m: for the rare
/// q whose |v|^2 over- or underflows (then atan2(un, w) is the angle and u / un the axis, with no
/// overflow: un is in [1, sqrt 3]). NaN and infinite components give NaN (inf / inf).
template <class T> struct rescaled_vector_part {
  vec3<T> u;
  T un, w;
};
template <class T> inline rescaled_vector_part<T> rescale_vector_part(const quat<T>& c) noexcept {
  const T m = std::fmax(std::abs(c.x), std::fmax(std::abs(c.y), std::abs(c.z)));
  const vec3<T> u = c.vec() / m;
  return {u, norm(u), c.w / m};
}
/// True when |v|^2 is in [square_floor, inf) (not zero, not near the subnormals, no overflow, not
/// NaN); by bit pattern under -ffinite-math-only (vector.hpp, normal_square_length).
template <class T> inline bool normal_square(T v2) noexcept { return normal_square_length(v2); }
/// True when w is a positive finite number (the scale of an identity rotation): by bit pattern, so
/// that -ffinite-math-only cannot fold the upper end away.
template <class T> inline bool positive_finite(T w) noexcept { return w > T(0) && is_finite(w); }

/// q, or -q when q.w < 0 (w = -0 keeps q, so that at exactly pi the given vector part's sign is
/// kept), as a sign factor chosen by a bit-mask select: the branch mispredicted on random
/// rotations half the time (to_rotation_vector 30% faster without it, g++ 12).
template <class T> inline quat<T> with_nonnegative_w(const quat<T>& q) noexcept {
  return detail::pick(q.w < T(0), T(-1), T(1)) * q;
}

/// atan2(vn, w) for vn >= sqrt(min of T) and w >= 0 (the first quadrant; NaN w gives NaN): with
/// mn = min(vn, w), mx = max(vn, w), a = atan(mn / mx) by kernels::detail::atan_first_octant
/// (the reduction, polynomials and compensation of kernels::atan2 without its octant, sign and
/// special-value logic), and the result is a, or pi/2 - a (pi/2 in two parts) above the diagonal,
/// chosen by a select. Float is evaluated in double (the float polynomial, 2^-35 relative), so
/// only the final rounding counts. Double: a carries up to 1.52 ulp of a <= pi/4 (kernels.hpp,
/// atan2_d: 1.5 plus the polynomial, where mn / mx and a fall in different binades), and pi/2 - a
/// (>= pi/4, so its ulp is at least twice a's) one more rounding: <= 1.52 ulp of the result
/// (exp_log_test asserts it; measured 1.47). Measured through to_rotation_vector and to_axis_angle
/// (docs/accuracy.md). Its domain keeps the kernel's x + m y finite: m = 1 needs mx < mn /
/// tan(pi/8), and mn <= vn <= sqrt(max of T) on the callers' fast path. Long double: std::atan2.
/// Twice as fast as kernels::atan2 in to_rotation_vector (g++ 12, -O2 and -O3 -march=native).
template <class T> inline T atan2_first_quadrant(T vn, T w) noexcept {
  if constexpr (std::is_same<T, long double>::value) {
    return kernels::atan2(vn, w);
  } else {
    namespace kd = kernels::detail;
    const double y = static_cast<double>(vn), x = static_cast<double>(w);
    const bool above = y > x;
    const double mn = above ? x : y, mx = above ? y : x;  // NaN w: mx = NaN, a = NaN
    const double a = kd::atan_first_octant<std::is_same<T, float>::value>(mn, mx, kd::first_octant_mid(mn * mn, mx * mx));
    return static_cast<T>(
        detail::pick(above, (2.0 * kd::pi4_hi - a) + 2.0 * kd::pi4_lo, a));  // pi/2 in two parts, exact doubling
  }
}
}  // namespace detail

/// Axis and angle of the rotation q (any non-zero q), with angle in [0, pi]:
///   q is canonicalised to w >= 0, angle = 2 atan2(|v|, w), axis = v / |v|.
/// For the identity (v = 0) the axis is (1, 0, 0) and the angle 0; the zero quaternion and a NaN or
/// infinite component give NaN.
/// Stable for tiny angles and at pi. Components whose squares over- or underflow are rescaled (a
/// rarely taken branch), so huge, tiny and subnormal q give the rotation of q / |q|.
/// The angle uses detail::atan2_first_quadrant (measured 0.500 ulp float, 1.44 ulp double).
/// \param q the rotation (any non-zero quaternion)
/// \return the unit axis and the angle in [0, pi], radians
template <class T> inline axis_angle<T> to_axis_angle(const quat<T>& q) noexcept {
  const quat<T> c = detail::with_nonnegative_w(q);
  const vec3<T> v = c.vec();
  const T v2 = dot(v, v);
  if (!detail::normal_square(v2)) {  // rare: v = 0, NaN, or |v|^2 over- / underflows
    if (v.x == T(0) && v.y == T(0) && v.z == T(0)) {
      // The zero quaternion, and a NaN or infinite w, are no rotation: NaN, not an identity that
      // would hide the failure (fuzz/fuzz_exp_log).
      if (!detail::positive_finite(c.w)) return {detail::nan_vec3<T>(), std::numeric_limits<T>::quiet_NaN()};
      return {{T(1), T(0), T(0)}, T(0)};
    }
    const detail::rescaled_vector_part<T> s = detail::rescale_vector_part(c);
    return {s.u / s.un, T(2) * kernels::atan2(s.un, s.w) + (c.w - c.w)};
  }
  const T vn = std::sqrt(v2);
  // + (w - w): NaN for an infinite w, which atan2 alone would turn into the angle 0.
  return {v / vn, T(2) * detail::atan2_first_quadrant(vn, c.w) + (c.w - c.w)};
}

/// Exponential map: the unit quaternion of the rotation vector r (angle |r| about r / |r|),
///   q = (cos(|r|/2), (sin(|r|/2) / |r|) r).
/// sin(x)/x is accurate in IEEE arithmetic down to the smallest normals, so only r = 0 needs a branch.
/// Measured <= 3 eps for angles 1e-10 .. pi (docs/accuracy.md; with kernels::sincos 2.27 eps float,
/// 2.52 double, unit 1.06 / 1.23).
/// \param r the rotation vector, angle (radians) times unit axis
/// \return the unit quaternion of the rotation
template <class T> inline quat<T> from_rotation_vector(const vec3<T>& r) noexcept {
  const T angle = norm(r);
  // Checked kernel: |r| is a user value and may exceed sincos_domain (then std:: is used).
  const kernels::sincos_result<T> sc = kernels::sincos(angle / T(2));
  const T k = angle == T(0) ? T(0.5) : sc.sin / angle;
  return make_quat(sc.cos, k * r);
}

/// Logarithm map: the rotation vector r = angle * axis of q, with angle in [0, pi]:
///   q is canonicalised to w >= 0, angle = 2 atan2(|v|, w), r = (angle / |v|) v.
/// Works for non-unit q (the angle is that of q / |q|), including components whose squares over- or
/// underflow (rescaled, as in to_axis_angle); the zero quaternion gives NaN. At exactly pi both +r and -r are valid; the
/// sign of the given vector part is kept. Measured <= 2 eps relative for angles 1e-10 .. pi
/// (docs/accuracy.md: 1.23 eps float, 1.61 double). Cost: one square root, one first-quadrant atan2
/// (detail::atan2_first_quadrant) and one division, no branch on the data (the sign of w is a
/// select); docs/performance.md has the speed and the comparison with GLM (acos-based, whose angle
/// and axis are inaccurate near 0 and pi) and Eigen.
/// \param q the rotation (any non-zero quaternion)
/// \return the rotation vector r = angle * axis, angle in [0, pi] radians
template <class T> inline vec3<T> to_rotation_vector(const quat<T>& q) noexcept {
  const quat<T> c = detail::with_nonnegative_w(q);
  const vec3<T> v = c.vec();
  const T v2 = dot(v, v);
  if (!detail::normal_square(v2)) {  // rare: v = 0, NaN, or |v|^2 over- / underflows
    // For v = 0 the limit of 2 atan2(vn, w) / vn is 2 / w (w > 0 here); v = 0, so any finite
    // factor gives the zero vector, and 2 / w would overflow for a subnormal w (NaN for the
    // identity scaled by 1e-44, fuzz/fuzz_exp_log). w == 0, infinite or NaN (no rotation): NaN.
    if (v.x == T(0) && v.y == T(0) && v.z == T(0))
      return (detail::positive_finite(c.w) ? T(1) : std::numeric_limits<T>::quiet_NaN()) * v;
    const detail::rescaled_vector_part<T> s = detail::rescale_vector_part(c);
    return (T(2) * kernels::atan2(s.un, s.w) / s.un + (c.w - c.w)) * s.u;
  }
  const T vn = std::sqrt(v2);
  // + (w - w): NaN for an infinite w, which atan2 would turn into the zero vector.
  return (T(2) * detail::atan2_first_quadrant(vn, c.w) / vn + (c.w - c.w)) * v;
}

/// The quaternion exponential exp(w + v) = e^w (cos|v|, (sin|v| / |v|) v), for any quaternion.
/// For a pure quaternion (0, r/2) this is from_rotation_vector(r).
/// \param q any quaternion
/// \return exp(q)
template <class T> inline quat<T> exp(const quat<T>& q) noexcept {
  const vec3<T> v = q.vec();
  const T vn = norm(v);
  const T k = vn == T(0) ? T(1) : std::sin(vn) / vn;
  const T ew = std::exp(q.w);
  return make_quat(ew * std::cos(vn), (ew * k) * v);
}

/// The principal quaternion logarithm log(q) = (ln|q|, (atan2(|v|, w) / |v|) v), for non-zero q,
/// so that exp(log(q)) == q. Not canonicalised: for a unit q with w < 0 the vector part has length
/// in (pi/2, pi], the "long way round"; use log(canonical(q)) or to_rotation_vector() for the
/// rotation's own logarithm (half its rotation vector). The zero quaternion gives NaN; a negative
/// real q (v = 0, w < 0) gives ln|q| + pi times the x axis (any unit vector would do).
/// \param q a non-zero quaternion
/// \return the principal logarithm of q
template <class T> inline quat<T> log(const quat<T>& q) noexcept {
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
/// \param q a non-zero quaternion
/// \param t the exponent (converted to q's T)
/// \return q^t
template <class T> inline quat<T> pow(const quat<T>& q, detail::type_identity_t<T> t) noexcept { return exp(t * log(q)); }

/// from_axis_angle(axis, angle), refusing what it cannot turn into a unit quaternion: not_finite for
/// a NaN or infinite axis component or angle, zero_norm for a zero axis, not_unit when
/// ||axis|^2 - 1| > tolerance (default 64 eps: any normalised vector passes; the unchecked function
/// would scale the vector part by |axis| and return a non-unit quaternion).
/// \param axis the rotation axis
/// \param angle the rotation angle, radians
/// \param tolerance the largest accepted `||axis|^2 - 1|` (default 64 eps)
/// \return the unit quaternion with status::ok, or NaN with not_finite, zero_norm or not_unit
template <class T>
inline checked<quat<T>> checked_from_axis_angle(const vec3<T>& axis, detail::type_identity_t<T> angle,
                                                detail::type_identity_t<T> tolerance = T(64) * eps_v<T>) noexcept {
  if (!(detail::is_finite(axis.x) && detail::is_finite(axis.y) && detail::is_finite(axis.z) && detail::is_finite(angle)))
    return {detail::nan_quat<T>(), status::not_finite};
  const T n2 = dot(axis, axis);
  if (n2 == T(0)) return {detail::nan_quat<T>(), status::zero_norm};
  if (!(std::abs(n2 - T(1)) <= tolerance)) return {detail::nan_quat<T>(), status::not_unit};
  return {from_axis_angle(axis, angle), status::ok};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
