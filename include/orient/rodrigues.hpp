/// \file
/// orient: Rodrigues parameters, classical (the Gibbs vector) and modified (MRP): three-number
/// rotations for attitude estimation and optimisation (spacecraft attitude filters, bundle adjustment).
///
///       to_mrp(q)          p = s v / (|q| + |w|), the MRP of angle <= pi: |p| = tan(theta / 4) <= 1
///       from_mrp(p)        q = (1 - |p|^2, 2 p) / (1 + |p|^2), any p (|p| > 1 too; huge |p| near identity)
///       mrp_shadow(p)      -p / |p|^2, the other MRP of the same rotation (|p| <-> 1 / |p|)
///       to_gibbs(q)        g = v / w = tan(theta / 2) axis (infinite at 180 degrees, see below)
///       from_gibbs(g)      q = (1, g) / sqrt(1 + |g|^2), w > 0
///
/// Names (Shuster, "A Survey of Attitude Representations", J. Astronautical Sciences 41(4), 1993;
/// Schaub & Junkins, "Analytical Mechanics of Space Systems"): for the rotation by theta about the unit
/// axis a, q = (cos(theta / 2), sin(theta / 2) a), the three vectors along a are
///
///       rotation vector  theta a            orient's to_rotation_vector / from_rotation_vector (exp_log.hpp)
///       Gibbs vector     tan(theta / 2) a   the classical Rodrigues parameters (Rodrigues 1840, Gibbs)
///       MRP              tan(theta / 4) a   the modified Rodrigues parameters (Wiener 1962, Marandi & Modi)
///
/// Ceres (rotation.h: AngleAxisToQuaternion, QuaternionToAngleAxis, AngleAxisToRotationMatrix) and
/// OpenCV (cv::Rodrigues) call the rotation vector theta a "angle-axis" or "Rodrigues" (after Rodrigues'
/// rotation formula, which maps it to a matrix): that is NOT either parameter set here, but orient's
/// rotation vector. Neither Ceres nor Eigen has Gibbs vectors or MRPs.
/// scipy (Rotation.as_mrp / from_mrp): the same MRP formulas and the same choice |p| <= 1 (scipy's
/// quaternions are scalar-last, (x, y, z, w)); scipy's from_mrp keeps the formula's sign w = (1 - |p|^2)
/// / (1 + |p|^2), as from_mrp does here. At exactly 180 degrees (w == 0) scipy returns v / 1 for q's
/// own sign; orient picks the sign below, so to_mrp(q) == to_mrp(-q) always. scipy has no Gibbs vector.
///
/// Signs. to_mrp: s = sign(w), so p is the same for q and -q (bit for bit) and |p| <= 1 (angle in [0,
/// pi]); for w == +-0 (exactly 180 degrees, |p| == 1: both p and -p are the rotation) s makes the first
/// non-zero of (x, y, z) positive. to_gibbs: v / w is the same for q and -q without a choice.
/// from_mrp: w = (1 - |p|^2) / (1 + |p|^2) has the sign of 1 - |p|: p and mrp_shadow(p) give q and -q.
/// from_gibbs: w > 0 (>= 0 after underflow for |g| beyond 1 / min).
///
/// Formulas and their conditioning, q = (w, v) any finite non-zero quaternion (the rotation of q / |q|):
/// - to_mrp: p = s v / (|q| + |w|): the denominator is a sum of non-negative terms (no cancellation,
///
///       unlike v / (1 + w) for w near -1, which the sign choice avoids anyway); the MRP is bounded and
///       well-conditioned everywhere, 180 degrees included. q is scaled by a power of two when |q|^2 would
///       over- or underflow.
///
/// - from_mrp: with n2 = |p|^2, q = ((1 - n2) / (1 + n2), (2 / (1 + n2)) p); 1 - n2 loses only absolute
///
///       accuracy near |p| = 1, harmless for a unit quaternion component. When n2 overflows (|p| beyond
///       ~sqrt(max / 2)) the limit form q = (-1, 2 p / |p|^2) with p scaled by 2^-e first (|p| / 2^e in
///       [1, 2 sqrt 3)): never overflow, huge p give the near-identity -(1, -2 p / |p|^2) ("the shadow set").
///
/// - mrp_shadow: -p / |p|^2 with p scaled by 2^-e first (never an intermediate over- or underflow; the
///
///       result over- or underflows only when its value does). Zero p: NaN (its shadow is at infinity).
///
/// - to_gibbs: g = v / w in T, one rounding per component. At w == +-0 (180 degrees) g does not exist:
///
///       to_gibbs returns +-infinity in each component where v is non-zero, with the sign of s v (s as for
///       to_mrp: the first non-zero component positive, the same for q and -q), and +0 where v is exactly
///       zero: the axis' signs and zero pattern survive, its ratios do not. |v_i / w| above max (w tiny but
///       non-zero) also gives +-infinity (that is the value's rounding).
///
/// - from_gibbs: (1, g) / sqrt(1 + |g|^2), with g scaled by 2^-e when max |g_i| > 1 (so (2^-e, g 2^-e)
///
///       is normalised: no overflow for any finite g; |g| = 1e300 gives w = 1e-300, a 180-degree rotation
///       to rounding). An infinite component is bad input (the axis is lost): NaN.
///
/// Computed in working_t<T> (double for float, rounded once), except to_gibbs (one division in T).
///
/// Bad input (docs/robustness.md): NaN or infinite components (any function), a zero q, a zero p for
/// mrp_shadow give all-NaN results, classified by bits (detail::is_finite), so in every floating-point
/// mode; subnormal inputs may be flushed to zero under -ffast-math.
///
/// Accuracy (tests/rodrigues_test.cpp, against the formulas in 113-bit arithmetic of the rounded input;
/// eps of T; rotation errors are rotation angles, vector errors |x - exact| / |exact|):
///
///                                       bound    measured  float    double   long double
///       to_mrp                          3                  0.47     1.31     1.27
///       from_mrp (rotation)             3                  0.78     1.18     1.30
///       from_mrp ||q| - 1|              2                  0.34     1.11     1.29
///       mrp_shadow                      3                  0.47     1.40     1.48
///       to_gibbs (per component, rel.)  0.5                0.49     0.49     0.49
///       from_gibbs (rotation)           3                  0.77     0.69     0.75
///       from_gibbs ||q| - 1|            2                  0.35     1.11     1.19
///       from_mrp(to_mrp(q)) vs q        4                  1.18     2.69     2.45      (rotation)
///       from_gibbs(to_gibbs(q)) vs q    4                  0.99     1.41     1.19      (rotation)
///       to_mrp(from_mrp(p)) vs p        6                  0.93     1.77     1.80      (or vs its shadow, |p| > 1)
///
/// measured at random rotations, rotations by 1e-30 .. 1e-3 radians, within 1e-10 of and at exactly 180
/// degrees, |p| and |g| from subnormal to max, and scipy's test cases (test_rotation.py: from_mrp /
/// as_mrp, with scipy's tolerance, rtol 4 sqrt(eps)). -ffast-math: within 4x (docs/robustness.md).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "detail/fp_bits.hpp"
#include "detail/lanes.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The modified Rodrigues parameters of the rotation of q (any finite non-zero quaternion): p = s v /
/// (|q| + |w|) = tan(theta / 4) axis, |p| <= 1, the same for q and -q (s = sign(w); at w == 0 the first
/// non-zero vector component is made positive). NaN for a zero or non-finite q.
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \return the MRP p, |p| <= 1; all NaN for a zero or non-finite q
template <class T> inline vec3<T> to_mrp(const quat<T>& q) noexcept;

/// The unit quaternion of the MRP p (any finite p): ((1 - |p|^2), 2 p) / (1 + |p|^2), w < 0 for |p|
/// > 1; no overflow for huge p (near identity, as its shadow). NaN for non-finite p.
/// \param p modified Rodrigues parameters, any finite vector (|p| > 1 too)
/// \return the unit quaternion; all NaN for a non-finite p
template <class T> inline quat<T> from_mrp(const vec3<T>& p) noexcept;

/// The shadow MRP -p / |p|^2 (the same rotation; from_mrp gives the opposite quaternion). Scaled: no
/// intermediate over- or underflow. NaN for a zero or non-finite p.
/// \param p modified Rodrigues parameters, finite and non-zero
/// \return -p / |p|^2; all NaN for a zero or non-finite p
template <class T> inline vec3<T> mrp_shadow(const vec3<T>& p) noexcept;

/// The Gibbs vector (classical Rodrigues parameters) g = v / w = tan(theta / 2) axis of q (any finite
/// non-zero quaternion; the same for q and -q). At w == 0 (180 degrees): +-infinity where v is non-zero
/// (signs as for to_mrp), +0 where it is zero. NaN for a zero or non-finite q.
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \return the Gibbs vector g (components +-infinity or +0 at 180 degrees); all NaN for a zero or
///         non-finite q
template <class T> inline vec3<T> to_gibbs(const quat<T>& q) noexcept;

/// The unit quaternion (1, g) / sqrt(1 + |g|^2) of the Gibbs vector g (any finite g; w > 0, no
/// overflow for huge g). NaN for a non-finite g (an infinite Gibbs vector has lost its axis).
/// \param g a Gibbs vector, any finite vector
/// \return the unit quaternion, w > 0 (>= 0 after underflow for |g| beyond 1 / min); all NaN for a
///         non-finite g
template <class T> inline quat<T> from_gibbs(const vec3<T>& g) noexcept;

namespace detail {

/// +1 or -1: the sign that makes w positive, or at w == +-0 the first non-zero of (x, y, z) positive.
template <class T> inline T rodrigues_sign(const quat<T>& q) noexcept {
  if (q.w != T(0)) return q.w > T(0) ? T(1) : T(-1);
  const T first = q.x != T(0) ? q.x : (q.y != T(0) ? q.y : q.z);
  return first < T(0) ? T(-1) : T(1);
}

/// The exponent e = ilogb(max |v_i|) (v finite and non-zero), so that 2^-e v has its largest component
/// in [1, 2).
template <class T> inline int vector_exponent(const vec3<T>& v) noexcept {
  return std::ilogb(std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))));
}
template <class T> inline vec3<T> times_power_of_two(const vec3<T>& v, int k) noexcept {
  return {std::ldexp(v.x, k), std::ldexp(v.y, k), std::ldexp(v.z, k)};
}

template <class W, class T> inline vec3<W> widen(const vec3<T>& v) noexcept {
  return {static_cast<W>(v.x), static_cast<W>(v.y), static_cast<W>(v.z)};
}
template <class T, class W> inline vec3<T> narrow3(const vec3<W>& v) noexcept {
  return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}
template <class T, class W> inline quat<T> narrow4(const quat<W>& q) noexcept {
  return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}

/// from_mrp for |p|^2 beyond max / 2: the limit (-1, 2 p / |p|^2), p scaled by 2^-e (out of line:
/// a rarely taken branch).
template <class W> ORIENT_NOINLINE quat<W> from_huge_mrp(const vec3<W>& p) noexcept {
  const int e = vector_exponent(p);
  const vec3<W> t = times_power_of_two(p, -e);
  const vec3<W> v = times_power_of_two(t * (W(2) / dot(t, t)), -e);
  return {W(-1), v.x, v.y, v.z};
}

}  // namespace detail

// Definitions of the functions declared above.
/// \cond ORIENT_DEFINITIONS

template <class T> inline vec3<T> to_mrp(const quat<T>& q) noexcept {
  using W = detail::working_t<T>;
  if (!detail::all_finite(q) || q == quat<T>{}) return detail::nan_vec3<T>();
  quat<W> c{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  if (!detail::norm2_within(dot(c, c), (std::numeric_limits<W>::min)()))
    c = detail::times_power_of_two(c, -detail::scale_exponent(c));  // rare (never for float)
  const W s = detail::rodrigues_sign(c);
  const W k = s / (std::sqrt(dot(c, c)) + std::fabs(c.w));
  return detail::narrow3<T>(vec3<W>{c.x * k, c.y * k, c.z * k});
}

template <class T> inline quat<T> from_mrp(const vec3<T>& p) noexcept {
  using W = detail::working_t<T>;
  if (!detail::all_finite(p)) return detail::nan_quat<T>();
  const vec3<W> pw = detail::widen<W>(p);
  const W n2 = dot(pw, pw);
  if (!(n2 <= (std::numeric_limits<W>::max)() / W(2))) return detail::narrow4<T>(detail::from_huge_mrp(pw));  // rare
  const W d = W(1) + n2;
  const W k = W(2) / d;
  return detail::narrow4<T>(quat<W>{(W(1) - n2) / d, k * pw.x, k * pw.y, k * pw.z});
}

template <class T> inline vec3<T> mrp_shadow(const vec3<T>& p) noexcept {
  using W = detail::working_t<T>;
  if (!detail::all_finite(p) || p == vec3<T>{}) return detail::nan_vec3<T>();
  const vec3<W> pw = detail::widen<W>(p);
  const int e = detail::vector_exponent(pw);
  const vec3<W> t = detail::times_power_of_two(pw, -e);
  return detail::narrow3<T>(detail::times_power_of_two(t * (W(-1) / dot(t, t)), -e));
}

template <class T> inline vec3<T> to_gibbs(const quat<T>& q) noexcept {
  if (!detail::all_finite(q) || q == quat<T>{}) return detail::nan_vec3<T>();
  if (q.w != T(0)) return {q.x / q.w, q.y / q.w, q.z / q.w};
  const T s = detail::rodrigues_sign(q);
  const T inf = std::numeric_limits<T>::infinity();
  const auto component = [&](T v) { return v == T(0) ? T(0) : (s * v > T(0) ? inf : -inf); };
  return {component(q.x), component(q.y), component(q.z)};
}

template <class T> inline quat<T> from_gibbs(const vec3<T>& g) noexcept {
  using W = detail::working_t<T>;
  if (!detail::all_finite(g)) return detail::nan_quat<T>();
  const vec3<W> gw = detail::widen<W>(g);
  const W m = std::fmax(std::fabs(gw.x), std::fmax(std::fabs(gw.y), std::fabs(gw.z)));
  if (m <= W(1)) {
    const W k = W(1) / std::sqrt(W(1) + dot(gw, gw));
    return detail::narrow4<T>(quat<W>{k, k * gw.x, k * gw.y, k * gw.z});
  }
  const int e = detail::vector_exponent(gw);
  const vec3<W> t = detail::times_power_of_two(gw, -e);
  const W c = std::ldexp(W(1), -e);  // 2^-e, subnormal or 0 only when w is below min anyway
  const W k = W(1) / std::sqrt(c * c + dot(t, t));
  return detail::narrow4<T>(quat<W>{c * k, k * t.x, k * t.y, k * t.z});
}

/// \endcond
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
