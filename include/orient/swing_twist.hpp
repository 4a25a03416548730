/// \file
/// orient: swing-twist decomposition of a rotation about an axis (animation: twist bones, joint limits).
///
///       swing_twist(q, twist_axis)   {swing, twist} with q == swing * twist: twist a rotation about
///                                    twist_axis, swing a rotation about an axis perpendicular to it
///       twist_angle(q, twist_axis)   the signed angle of that twist, in (-pi, pi]
///
/// Convention (docs/conventions.md): Hamilton product, q * p = "apply p, then q", so q == swing * twist
/// means "apply the twist about twist_axis first (a bone about its own length axis in its rest pose),
/// then the swing", which carries the axis where q does: rotate(swing, a) == rotate(q, a). The twist
/// axis need not be unit: any non-zero finite length is normalised internally (with scaling, so 1e-30
/// or 1e30 give the result of the unit axis); only its direction matters.
///
/// Formula, a = twist_axis / |twist_axis|, q = (w, v), p = v . a:
///
///       twist = (s w, s p a) / |(w, p)|        the projection of q onto the rotations about a, normalised
///       swing = q * conjugate(twist)           (= (s |(w, p)|, s (w (v - p a) - p (v x a)) / |(w, p)|))
///
/// with s = sign(w), or sign(p) when w == 0. The swing's vector part w (v - p a) - p (v x a) is
/// perpendicular to a; the twist's is parallel to it.
/// Signs: s makes twist.w >= 0, so twist is the canonical representative of the twist, the same for q
/// and -q (bit for bit), and swing = q * conjugate(twist) carries q's sign: swing_twist(-q) gives the
/// same twist and exactly -swing. For w == 0 (a 180-degree twist) s = sign(p) makes the twist (0, |p| a)
/// / |p|, +180 degrees about a. Reversing the axis (-a) gives the same twist and swing (for w != 0).
/// twist_angle is 2 atan2(s p, |w|) (orient::kernels::atan2, never acos), counter-clockwise about a
/// (right-hand rule) positive, the same for q and -q; -pi_v<T> is returned as pi_v<T>, so the range
/// is (-pi_v<T>, pi_v<T>]. It is the angle of swing_twist's twist: twist == (cos(angle / 2), sin(angle
/// / 2) a) to rounding.
///
/// The singular case: when the projection (w, p) is exactly zero (w == 0 and p == 0: q is a rotation
/// by exactly 180 degrees about an axis perpendicular to a, a pure swing of 180 degrees) the twist is
/// undefined: every twist about a completes some swing. orient returns the identity twist and
/// swing == q (as given), twist_angle 0. Near it the split is ill-conditioned, as the problem itself
/// is: a change of q by d moves the exact twist by up to |d| / |(w, p)| (rotation angle 2 |d| / |(w,
/// p)|), and along a ray (w, p) = r (c, s) the twist is the constant 2 atan2(s, c) for every r > 0,
/// tiny or subnormal, then the identity at r = 0. |(w, p)| / |q| = cos(swing angle / 2).
/// Every result is valid there too: unit twist, swing perpendicular to a, q == swing * twist to
/// rounding, no NaN, whatever the size of the projection.
///
/// Domain: q any finite non-zero quaternion (a unit quaternion for a rotation): twist is unit, swing
/// has q's length (both unit for unit q), swing * twist == q. Computed in working_t<T> (double for
/// float, so the float results are rounded once), with q scaled by a power of two when |q|^2 over- or
/// underflows (a rarely taken branch; swing keeps q's scale).
/// Bad input (docs/robustness.md): a zero or non-finite twist_axis, a zero or non-finite q give NaN
/// swing and twist (all components) and a NaN twist_angle, classified by bits, so in every
/// floating-point mode (under -ffast-math, subnormal inputs may be flushed to zero first).
///
/// Accuracy (tests/swing_twist_test.cpp, against the exact decomposition of the rounded inputs in
/// 113-bit arithmetic; rotation-angle errors in eps of T; n = |(w, p)| / |q| = cos(swing angle / 2) is
/// the conditioning: 1 for a pure twist, -> 0 towards the singular case):
///
///                                   bound    measured  float    double   long double
///       twist, swing                4 / n              0.75/n   2.92/n   2.96/n     (worst error x n)
///         with n >= 1/2 (swing <= 120 degrees)  6      0.76     3.33     2.81
///       twist_angle (absolute)      4 / n              0.99/n   2.08/n   1.99/n
///       |swing twist - q| / |q|     5                  0.66     3.23     3.12
///       ||twist| - 1|               2                  0.39     1.37     1.33
///       ||swing| - |q|| / |q|       3                  0.38     2.03     2.01
///       |swing . a| / |q|           2                  0.33     1.55     1.55       (the swing's part about a)
///       |twist x a|                 2                  0.35     0.72     0.72       (the twist's part off a)
///       |R(swing) a - R(q) a|       8                  0.72     2.05     1.99       (the swing carries a as q)
///
/// float computes in double, so its errors are its final rounding's at every n above ~1e-8. A priori
/// (derived and asserted by fuzz/fuzz_animation.cpp): twist <= 2 + 7 / n, swing <= 4 + 7 / n,
/// |swing . a| <= 6 eps |q| (n cancels there), the rest as above. The errors are measured at random
/// rotations and axes, at axes along, perpendicular and 1e-8 from perpendicular to q's axis, at axis
/// and q lengths from subnormal to max / 8, at swings up to pi - 1e-10 and at projections down to
/// subnormal ones. -ffast-math (g++ -O2, clang++ -O3 -march=native): within the 4x of
/// docs/robustness.md (measured 3.28 / n in double).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"
#include "detail/lanes.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// The result of swing_twist: q == swing * twist, twist about the twist axis (twist.w >= 0), swing
/// about an axis perpendicular to it.
template <class T> struct swing_twist_result {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The swing, about an axis perpendicular to the twist axis: q * conjugate(twist), with q's sign and length.
  quat<T> swing;
  /// The twist about the twist axis, a unit quaternion with twist.w >= 0 (the same for q and -q).
  quat<T> twist;
};

inline namespace ORIENT_ISA_NAMESPACE {

/// The swing-twist decomposition q == swing * twist about twist_axis (any non-zero finite length):
/// twist = (s w, s p a) / |(w, p)|, swing = q * conjugate(twist), with a = twist_axis / |twist_axis|,
/// p = q.vec() .\ a, s = sign(w) (sign(p) for w == 0). twist.w >= 0 (the same twist for q and -q);
/// swing has q's sign and length. Projection exactly zero (a 180-degree swing, q's axis perpendicular
/// to a): identity twist, swing == q. NaN for a zero or non-finite q or axis. See the file comment
/// of swing_twist.hpp (signs, the singular case, measured accuracy).
/// \param q the rotation, any finite non-zero quaternion (a unit quaternion for a rotation).
/// \param twist_axis the twist axis, any non-zero finite length (only its direction matters).
/// \return {swing, twist} with q == swing * twist (NaN in all components for bad input).
template <class T> inline swing_twist_result<T> swing_twist(const quat<T>& q, const vec3<T>& twist_axis) noexcept;

/// The signed angle, in (`-pi_v<T>`, `pi_v<T>`], of the twist of swing_twist(q, twist_axis): positive
/// counter-clockwise about twist_axis (right-hand rule), 2 atan2(s p, |w|) (see swing_twist), the
/// same for q and -q; 0 in the singular case; NaN for a zero or non-finite q or axis.
/// \param q the rotation, any finite non-zero quaternion (a unit quaternion for a rotation).
/// \param twist_axis the twist axis, any non-zero finite length (only its direction matters).
/// \return the twist angle in radians, in (-pi, pi].
template <class T> inline T twist_angle(const quat<T>& q, const vec3<T>& twist_axis) noexcept;

namespace detail {

/// The projection of s q onto the rotations about the unit axis a, in W = working_t<T>: (w, p a) with
/// w = |q.w| >= 0 and p = s (q.vec() . a), s = sign(q.w) or, for q.w == 0, sign(q.vec() . a). For a
/// q whose |q|^2 is outside the normal range of W, of the power-of-two multiple of q with its largest
/// component in [1, 2) (the twist depends on q's direction only); a (w, p) whose w^2 + p^2 underflows
/// is scaled by a power of two too (scale_projection).
template <class W> struct twist_projection {
  W w, p;
  vec3<W> axis;
};

/// Whether swing_twist and twist_angle can split q about twist_axis: both finite (bit classification,
/// valid under -ffast-math) and non-zero.
template <class T> inline bool can_split(const quat<T>& q, const vec3<T>& twist_axis) noexcept {
  const bool axis_finite = is_finite(twist_axis.x) && is_finite(twist_axis.y) && is_finite(twist_axis.z);
  const bool axis_zero = twist_axis.x == T(0) && twist_axis.y == T(0) && twist_axis.z == T(0);
  return all_finite(q) && axis_finite && !axis_zero && !(q == quat<T>{});
}

/// q scaled by 2^-e so that its largest component is in [1, 2) (exact unless a component underflows
/// below eps of the largest). Out of line (ORIENT_NOINLINE), as normalize's scaled path, so that the
/// rarely taken branch stays a branch under -ffast-math.
template <class W> ORIENT_NOINLINE quat<W> scaled_for_projection(const quat<W>& q) noexcept {
  return times_power_of_two(q, -scale_exponent(q));
}

/// (w, p) scaled by 2^-e so that the larger magnitude is in [1, 2) (exact: both are scaled up), for a
/// projection whose w^2 + p^2 underflows (only within ~sqrt(min) of the singular case): the twist's
/// vector part p a is formed from the scaled p, so that its products with the axis components stay
/// normal numbers (unscaled, a subnormal p a_i kept ~27 of 53 bits: the twist 755 eps off the axis,
/// found by fuzz/fuzz_animation). Out of line, as above.
template <class W> ORIENT_NOINLINE void scale_projection(W& w, W& p) noexcept {
  const int e = std::ilogb(std::fmax(w, std::fabs(p)));
  w = std::ldexp(w, -e);
  p = std::ldexp(p, -e);
}

template <class T> inline twist_projection<working_t<T>> project_on_axis(const quat<T>& q, const vec3<T>& twist_axis) noexcept {
  using W = working_t<T>;
  quat<W> s{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  if (!norm2_within(dot(s, s), square_floor<W>)) s = scaled_for_projection(s);  // rare (never for float)
  const vec3<W> a = normalize(vec3<W>{static_cast<W>(twist_axis.x), static_cast<W>(twist_axis.y), static_cast<W>(twist_axis.z)});
  const W p = dot(s.vec(), a);
  // sign(w), or sign(p) at w == +-0: (|w|, sign p) is then the same for q and -q, bit for bit.
  const bool negate = s.w < W(0) || (s.w == W(0) && p < W(0));
  W w = std::fabs(s.w), pp = negate ? -p : p;
  const bool zero = w == W(0) && pp == W(0);
  if (!zero && !(w * w + pp * pp >= (std::numeric_limits<W>::min)())) scale_projection(w, pp);  // rare
  return {w, pp, a};
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T> inline swing_twist_result<T> swing_twist(const quat<T>& q, const vec3<T>& twist_axis) noexcept {
  using W = detail::working_t<T>;
  if (!detail::can_split(q, twist_axis)) return {detail::nan_quat<T>(), detail::nan_quat<T>()};
  const detail::twist_projection<W> t = detail::project_on_axis(q, twist_axis);
  if (t.w == W(0) && t.p == W(0)) return {q, quat<T>::identity()};  // the singular case: no twist is defined
  // normalize() rescales a projection whose squares under- or overflow (tiny (w, p): near the singular case).
  const quat<W> twist = normalize(quat<W>{t.w, t.p * t.axis.x, t.p * t.axis.y, t.p * t.axis.z});
  const quat<W> qw{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  const quat<W> swing = qw * conjugate(twist);
  return {{static_cast<T>(swing.w), static_cast<T>(swing.x), static_cast<T>(swing.y), static_cast<T>(swing.z)},
          {static_cast<T>(twist.w), static_cast<T>(twist.x), static_cast<T>(twist.y), static_cast<T>(twist.z)}};
}

template <class T> inline T twist_angle(const quat<T>& q, const vec3<T>& twist_axis) noexcept {
  using W = detail::working_t<T>;
  if (!detail::can_split(q, twist_axis)) return std::numeric_limits<T>::quiet_NaN();
  const detail::twist_projection<W> t = detail::project_on_axis(q, twist_axis);
  if (t.w == W(0) && t.p == W(0)) return T(0);
  const T angle = static_cast<T>(W(2) * kernels::atan2(t.p, t.w));
  // atan2(p, |w|) is in [-pi/2, pi/2]; -pi/2 only when |w| is below rounding of |p|: the same rotation as +pi.
  const T pi = pi_v<T>;
  return angle <= -pi ? pi : angle;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
