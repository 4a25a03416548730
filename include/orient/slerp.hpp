/// \file
/// orient: spherical linear interpolation (slerp), normalised lerp (nlerp) and a fast polynomial slerp.
///
/// All functions take unit quaternions a, b and a parameter t, and return the point at fraction t of the
/// great-circle arc of the unit 3-sphere from a to b (slerp) or its cheaper approximations. In rotation
/// terms, slerp(a, b, t) = a (a* b)^t: the rotation that turns from a towards b about a fixed axis at a
/// constant angular rate, reaching b at t = 1.
///
///       name                      arc                         cost                      error (docs/interpolation.md)
///       slerp(a, b, t)            shortest (b and -b same)    atan + 2 sin + 1 sqrt     <= 2.5 eps, unit to 2 eps
///                                 (orient::kernels, not libm: see slerp_as_given for speed)
///       slerp_as_given(a, b, t)   the 4D arc from a to b      same                      same for a . b >= 0; long arc 4 eps,
///                                                                                       unit 3 eps; b = -a: see there
///       nlerp(a, b, t)            shortest                    1 sqrt                    <= 2.5 eps from its formula
///       slerp_fast(a, b, t)       shortest                    1 sqrt, ~2N fma, no trig  <= 3 eps (measured 1.6-1.8), unit 2 eps
///
/// Shortest arc: b and -b are the same rotation; slerp and nlerp replace b by b' = sign(a . b) b, so
/// the 4D angle A between a and b' is at most pi/2 (rotation angle 2A <= pi). When a . b == 0 exactly
/// (the rotations are 180 degrees apart, both arcs are equally short), b' = canonical(b), so b and -b
/// still give the same result. Near 180 degrees the choice of arc flips discontinuously; that is
/// inherent to "shortest", not an accident of rounding.
///
/// same_hemisphere(reference, q) (public) is the b' = sign(a . b) b these functions use, with its tie
/// rule at a . b == 0; t converts to the quaternions' T (slerp(qd, qd, 0.5f)).
///
/// Bad input (docs/robustness.md): a, b must be unit (debug-asserted, ||q|^2 - 1| <= 2^-10 by default,
/// config.hpp; validate with checked_unit); NaN in any argument gives NaN; t outside [0, 1]
/// extrapolates (slerp, slerp_as_given: accurately along the great circle, NaN beyond
/// |t A| = detail::slerp_argument_limit; nlerp, slerp_fast: with growing error); infinite t gives NaN.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "detail/lanes.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// q or -q (the same rotation), whichever lies on reference's side of the 3-sphere: -q when
/// dot(reference, q) < 0, q when it is > 0, and canonical(q) (quaternion.hpp: w > 0, or for w == 0
/// the first non-zero of x, y, z positive) when it is zero or NaN. Formed as s q with s = +-1, so
/// the result is q or -q bit for bit (a select, no branch; -ffast-math may drop the sign of a zero
/// component), and the tie rule makes
/// same_hemisphere(r, q) == same_hemisphere(r, -q) for every r and q: it depends only on q's
/// rotation, not on its sign. This is the b' = sign(a . b) b of the shortest-arc slerp, nlerp and
/// slerp_fast (and of batch::slerp / batch::nlerp); align_hemispheres (curve_support.hpp) applies it
/// along a sequence of keys. Non-unit q keep their length; a NaN reference makes the dot NaN, so
/// the result is canonical(q) (still q or -q, the choice carries no information). constexpr.
/// \param reference the quaternion whose side of the 3-sphere is wanted (any length; NaN gives canonical(q)).
/// \param q the quaternion to keep or negate (any length; its length is kept).
/// \return q or -q bit for bit: -q when dot(reference, q) < 0, q when it is > 0, canonical(q) when it is zero or NaN.
template <class T> constexpr quat<T> same_hemisphere(const quat<T>& reference, const quat<T>& q) noexcept;

/// Slerp along the 4D great-circle arc from a to b exactly as given, without the shortest-arc sign
/// flip: for dot(a, b) < 0 this is the "long way round" (rotation through more than 180 degrees), which
/// is what you want only when the caller has chosen the signs on purpose (for instance extra spins, or keys
/// already made hemisphere-consistent).
///
///     A  = 2 atan2(|a - b|, |a + b|)            (the 4D angle, well conditioned for every A)
///     s0 = (1-t) sinc((1-t) A) / sinc(A),  s1 = t sinc(t A) / sinc(A)
///     result = s0 a + s1 b                      (= sin((1-t)A)/sin A a + sin(tA)/sin A b)
///
/// Domain: unit a, b (to a few eps); any finite t (t outside [0, 1] extrapolates along the same great
/// circle). Exact at t = 0 and t = 1 (s0, s1 are exactly 1 and 0) and for a == b (returns a).
/// Long arcs, A > 2 pi / 3 (a . b < -1/2): one rarely taken branch to detail::slerp_long_arc, which
/// splits the arc at its midpoint, because the coefficients (~1 / sin A) cancel as A -> pi. The
/// result is unit there too (to 2 eps for t in [0, 1], measured 1.02); near b = -a the great circle itself is
/// ill-conditioned, error ~ eps / (pi - A) (measured <= 0.53 (4 + 2 / (pi - A)) eps,
/// AsGivenNearlyAntipodalStaysUnit). b == -a exactly: every great circle through a passes through
/// -a; the result is a cos(t pi) + (a i) sin(t pi) = a (-1)^t (orient's pow, log(-1) = pi i), a full
/// turn about a's own x axis, the same in every build (before: the zero quaternion at t = 1/2, or
/// |q| up to 1.59). Because of that branch, loops over slerp_as_given do not vectorise; loops over
/// slerp, which never takes it, do.
///
/// Measured error for A <= pi/2, t in [0, 1]: <= 2.5 eps (rotation angle), unit to 2 eps; on the long
/// arc (A up to pi/2 + 0.5, tests/slerp_test.cpp): <= 4 eps (measured 1.23 / 2.76 / 3.45 eps for
/// float / double / long double), unit to 3 eps (measured 1.00 / 1.16 / 0.72); see docs/interpolation.md.
/// Beyond |t A| = detail::slerp_argument_limit (float 2^21, double 2^50, long double 2^61), and for
/// infinite or NaN t, the result is NaN.
///
/// Two implementations of this one formula, chosen at compile time in one place
/// (detail::slerp_uses_branch_free):
///   - with AVX (-march=native and the like): detail::slerp_branch_free, the branch-free one that
///     batch::slerp runs too (selects only, two sines instead of three sinc; loops over slerp
///     vectorise at -O3 with GCC (float and double) and clang (double));
///   - without (plain x86-64 SSE2, scalar code), and for float under clang (which keeps quat<float>
///     results as <2 x float> pairs that its loop vectoriser does not widen, so the loop stays
///     scalar): detail::slerp_scalar, which takes a short path for t in [0, 1] and A < pi/2
///     (first-octant atan, sinc by its Taylor series, no range reduction) after one well-predicted
///     branch, and slerp_branch_free for everything else.
///
/// Both meet the bounds above; tests/slerp_test.cpp checks both in every build. Which build runs
/// which, and their speed against GLM and Eigen: docs/interpolation.md, docs/performance.md.
/// \param a the start, a unit quaternion (returned at t = 0).
/// \param b the end, a unit quaternion taken with its sign as given (returned at t = 1).
/// \param t the fraction of the arc: any finite value (outside [0, 1] it extrapolates); converts to T.
/// \return the point at fraction t of the 4D great-circle arc from a to b; NaN for infinite or NaN t
///   and beyond |t A| = detail::slerp_argument_limit.
template <class T>
ORIENT_KERNELS_INLINE quat<T> slerp_as_given(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept;

/// Shortest-arc slerp: slerp_as_given(a, b', t) with b' = sign(a .\ b) b (see slerp.hpp's file comment), so
/// slerp(a, b, t) == slerp(a, -b, t) exactly. This is the rotation a (a* b')^t, turning at the
/// constant rate angle_between(a, b) per unit t, the short way.
///
/// Formula: A = 2 atan2(|a - b'|, |a + b'|) in [0, pi/2], coefficients by sinc (no acos, no lerp
/// fallback: accurate at A = 0, 1e-12, 1e-6 ... pi/2).
/// Domain: unit a, b; any finite t (extrapolation outside [0, 1] stays on the same great circle).
/// Exact: slerp(a, b, 0) == a, slerp(a, b, 1) == b', slerp(a, a, t) == a.
/// Measured (tests/slerp_test.cpp, 113-bit reference, with orient::kernels): rotation-angle error
/// <= 2.5 eps for t in [0, 1] at every angle including 0, 1e-12, 1e-6, random, near pi and pi (measured
/// max over both paths: float 0.89, double 2.23, long double 1.95, the worst near 180 degrees);
/// unit to 2 eps (measured 0.55 float, 1.40 double, 0.76 long double, with the unit step of
/// detail::slerp_combine; UnitToTwoEpsNearNinetyDegrees4D). For t outside [0, 1] (the branch-free
/// code on both paths) the 4D angle's own error (~2 eps relative) is multiplied by |t| (and doubled
/// in rotation angle): bound (4 + 8 |t|) eps, asserted by fuzz/fuzz_slerp and, per sample, by
/// tests/slerp_test.cpp; measured 0.96 float, 7.49 double, 9.97 long double on that test's sample of
/// t in [-1, 3] (at most 0.40 of the bound).
/// t converts to the quaternions' T (not deduced: slerp(qd, qd, 0.5f) is slerp of quat<double>); so
/// for slerp_as_given, nlerp, slerp_fast and slerp_fast_n.
/// \param a the start rotation, a unit quaternion (returned at t = 0).
/// \param b the end rotation, a unit quaternion (b and -b give the same result).
/// \param t the fraction of the arc: any finite value (outside [0, 1] it extrapolates); converts to T.
/// \return the unit quaternion a (a* b')^t, at fraction t of the shortest arc from a to b.
template <class T> ORIENT_KERNELS_INLINE quat<T> slerp(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept;

/// Normalised linear interpolation along the shortest arc: normalize((1-t) a + t b'), b' = sign(a .\ b) b.
/// Same endpoints and same path as slerp, but not constant speed: its rotation differs from slerp's by
/// about (A^3/3) t(1-t)(1-2t) (max ~0.032 A^3 for the 4D angle A; 0.142 rad at 180 degrees).
/// Domain: unit a, b; t in [0, 1] (outside, it moves along the great circle but the speed degrades).
/// Measured: <= 2.5 eps from the exactly rounded formula (it is that formula, rounded once per step), unit
/// to 1.5 eps. For a . b' == 0 and t = 1/2 the sum is not small (|sum| >= 1/sqrt 2), so never 0 / 0.
/// \param a the start rotation, a unit quaternion (returned at t = 0).
/// \param b the end rotation, a unit quaternion (b and -b give the same result).
/// \param t the interpolation parameter, in [0, 1]; converts to T.
/// \return the unit quaternion normalize((1-t) a + t b').
template <class T> inline quat<T> nlerp(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept;

// ---- fast slerp: Eberly's polynomial with the half-angle split -------------------------------------

/// Number of series terms slerp_fast uses for T: 6 for float, 16 for double, 20 for long double, the
/// fewest whose truncation error (8.3e-9, 9.9e-18, 3.4e-21) is below 0.1 eps of T.
template <class T>
inline constexpr int slerp_fast_terms = sizeof(T) <= sizeof(float) ? 6 : (sizeof(T) <= sizeof(double) ? 16 : 20);

/// Fast shortest-arc slerp with an explicit number of series terms N: no trigonometric function, one
/// square root, no branch except the sign choice and the half.
///
///     b' = sign(a . b) b,  h = (a + b') / |a + b'|         (half-angle split: the 4D angle a..h is <= pi/4)
///     y  = 1 - a . h
///     t <= 1/2:  u = 2t,     result = f(1-u, y) a + f(u, y) h
///     t >  1/2:  u = 2t - 1, result = f(1-u, y) h + f(u, y) b'
///     f(t, y) ~= sin(tA)/sin(A), Eberly's series truncated at N terms (detail::chebyshev_ratio).
///
/// Exact at t = 0 (returns a) and t = 1 (returns b'), continuous at t = 1/2 (returns h from both sides).
/// Domain: unit a, b; t in [0, 1] (outside, the polynomial extrapolates with growing error: use slerp).
/// Error: coefficient truncation error as listed at detail::slerp_fast_mu, plus rounding.
/// \param a the start rotation, a unit quaternion (returned exactly at t = 0).
/// \param b the end rotation, a unit quaternion (b and -b give the same result; b' is returned at t = 1).
/// \param t the interpolation parameter, in [0, 1]; converts to T.
/// \return the approximation of slerp(a, b, t) by N series terms.
template <int N, class T> inline quat<T> slerp_fast_n(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept;

/// Fast shortest-arc slerp with slerp_fast_terms<T> terms (6 float, 16 double, 20 long double):
/// slerp_fast_n<slerp_fast_terms<T>>(a, b, t). A separate name on purpose: it is an approximation whose
/// truncation error is below 0.1 eps of T, so its total error is rounding-level, but it is not slerp.
/// Measured (tests/slerp_test.cpp, docs/interpolation.md): <= 3 eps rotation-angle error vs the exact
/// slerp, unit to 2 eps, t in [0, 1], all angles; exact at t = 0 and t = 1.
/// \param a the start rotation, a unit quaternion (returned exactly at t = 0).
/// \param b the end rotation, a unit quaternion (b and -b give the same result; b' is returned at t = 1).
/// \param t the interpolation parameter, in [0, 1]; converts to T.
/// \return the approximation of slerp(a, b, t), within 3 eps of it in rotation angle.
template <class T> inline quat<T> slerp_fast(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept {
  return slerp_fast_n<slerp_fast_terms<T>>(a, b, t);
}

namespace detail {

/// sin(x) / x, with the limit 1 at x = 0, via std::sin (kept for curve_support.hpp; slerp itself
/// uses kernels::sinc). IEEE sin is accurate for tiny arguments, so only 0 / 0 is avoided.
template <class T> inline T sinc(T x) noexcept { return x == T(0) ? T(1) : std::sin(x) / x; }

/// +1 or -1: the sign that makes q canonical (canonical(q) == canonical_sign(q) * q, see quaternion.hpp).
/// Nested value selects, no side effects, so compilers turn them into blends inside loops.
template <class T> constexpr T canonical_sign(const quat<T>& q) noexcept {
  const T lead = q.w != T(0) ? q.w : (q.x != T(0) ? q.x : (q.y != T(0) ? q.y : q.z));
  return lead < T(0) ? T(-1) : T(1);
}

/// The public orient::same_hemisphere under its earlier detail:: name (tests and fuzz targets call
/// it so); the same function.
using ::orient::same_hemisphere;

/// 2^k for k >= 0, as a constant of T.
template <class T> constexpr T power_of_two(int k) noexcept {
  T r = T(1);
  for (int i = 0; i < k; ++i) r *= T(2);
  return r;
}

/// Largest |x| = |t A| (or |(1 - t) A|) for which slerp's coefficients are computed:
/// 2^(p - 3) for a p-bit significand, i.e. float 2^21 = 2.1e6, double 2^50 = 1.1e15, long double
/// 2^61 = 2.3e18 (x87; 2^110 for binary128, 2^50 where it is double). x = t A is rounded in T, and
/// at 2^(p - 3) that rounding alone reaches 1/8 radian (ulp = 1/4): beyond it the answer has no
/// correct digit (the two phases, rounded independently, no longer add up to A: float t = 2.7e9 on
/// a 1-radian arc gave |q| = 0.92 or 0.02 when this limit was 2^50 for every type), and slerp
/// returns NaN instead of an arbitrary rotation. Below it the error stays within the documented
/// (4 + 8 |t|) eps, unit (4 + 4 |t|) eps (tests/slerp_test.cpp, ArgumentLimitIsWhereAccuracyEnds,
/// measures at and beyond it per type). The kernels' range reduction is valid there (n = round(2x/pi)
/// < 2^51, and its error beyond the exact domain, 2^14 double, 2^20 float, is at most half an ulp of
/// x); where the compiler may reassociate (ORIENT_ASSOCIATIVE_MATH) the reduction takes n from 32
/// bits, valid for |x| < 2^31 pi/2, so double's limit is 2^31 there. Long double uses std::sin,
/// which has no such bound.
template <class T>
inline constexpr T slerp_argument_limit = power_of_two<T>(!std::is_same<T, long double>::value && ORIENT_ASSOCIATIVE_MATH &&
                                                                  std::numeric_limits<T>::digits - 3 > 31
                                                              ? 31
                                                              : std::numeric_limits<T>::digits - 3);

/// sin(x) for a slerp coefficient, x = t A or (1 - t) A, in the working precision W: branch-free
/// (vectorises) for |x| < slerp_argument_limit<T>, NaN beyond (and for +-inf or NaN x: infinite t
/// has no point on the arc). W = float is the batch layer's float evaluation
/// (kernels::detail::sincos_in_float, twice the vector lanes; its reduction holds to 2^18 pi/2, so
/// the limit is 2^18 there); double is kernels::sin_bounded; long double std::sin.
template <class T, class W> ORIENT_KERNELS_INLINE W slerp_sin(W x) noexcept {
  constexpr W limit = std::is_same<W, float>::value ? W(262144) : static_cast<W>(slerp_argument_limit<T>);
  if constexpr (std::is_same<W, long double>::value) {
    return std::fabs(x) < limit ? std::sin(x) : std::numeric_limits<W>::quiet_NaN();
  } else {
    W s;
    if constexpr (std::is_same<W, float>::value)
      s = kernels::detail::sincos_in_float(x).sin;
    else
      s = kernels::sin_bounded(x);
    // A bit-mask select: GCC 12 keeps a plain ternary here as a branch, which blocks vectorisation.
    return pick(std::fabs(x) < limit, s, std::numeric_limits<W>::quiet_NaN());
  }
}

/// sin and cos of x = t A together, for slerp_branch_free's one-sincos coefficients (the batch
/// layer), with slerp_sin's limit (NaN beyond). W = float: kernels::detail::sincos_in_float; double:
/// kernels::detail::sincos_d_lanes32 (the results of sincos_bounded; a 32-bit quadrant index, which
/// lets GCC interleave two vectors of the latency-bound loop; valid for |x| < 2^31 pi/2, so the limit
/// is 2^31 there); long double: std::sin, std::cos.
template <class T, class W> ORIENT_KERNELS_INLINE kernels::sincos_result<W> slerp_sincos(W x) noexcept {
  constexpr W limit = std::is_same<W, float>::value    ? W(262144)
                      : std::is_same<W, double>::value ? std::min(W(2147483648.0), static_cast<W>(slerp_argument_limit<T>))
                                                       : static_cast<W>(slerp_argument_limit<T>);
  constexpr W nan = std::numeric_limits<W>::quiet_NaN();
  if constexpr (std::is_same<W, long double>::value) {
    if (!(std::fabs(x) < limit)) return {nan, nan};
    return {std::sin(x), std::cos(x)};
  } else {
    kernels::sincos_result<W> r;
    if constexpr (std::is_same<W, float>::value)
      r = kernels::detail::sincos_in_float(x);
    else
      r = kernels::detail::sincos_d_lanes32(x);
    const bool inside = std::fabs(x) < limit;
    return {pick(inside, r.sin, nan), pick(inside, r.cos, nan)};
  }
}

/// The half angle A/2 = atan(|a - b| / |a + b|) of slerp_branch_free from p = |a - b| |a + b| and
/// ns2 = |a + b|^2 (so p / ns2 = tan(A/2)) and nd2 = |a - b|^2. ShortArc (the caller guarantees
/// A <= pi/2, i.e. tan(A/2) <= 1: slerp's b' in a's hemisphere, the halves of a long arc): one
/// polynomial in tan^2 without octant logic (kernels::detail::atan_unit_*, <= 1.3 ulp); else
/// kernels::atan2 (1.52 ulp double), for A up to pi. Long double: std::atan2.
template <bool ShortArc, class W> ORIENT_KERNELS_INLINE W slerp_half_angle(W p, W nd2, W ns2) noexcept {
  if constexpr (ShortArc && std::is_same<W, float>::value) {
    const W r = W(1) / ns2;
    return kernels::detail::atan_unit_f(p * r, nd2 * r);
  } else if constexpr (ShortArc && std::is_same<W, double>::value) {
    const W r = W(1) / ns2;
    return kernels::detail::atan_unit_d(p * r, nd2 * r);
  } else {
    (void)nd2;
    return kernels::atan2(p, ns2);
  }
}

/// The combination r = c0 a + c1 b of slerp's formula in W (working_t<T>: double for float,
/// detail/lanes.hpp; the batch layer's float evaluation: float; the caller rounds to T), for double
/// and long double followed by the unit step: for t strictly inside (0, 1), one
/// Newton step towards unit length, r + r (1 - |r|^2) / 2, when 1 - |r|^2 is within 16 eps (r is
/// then unit up to the coefficients' rounding; else r is left as it is). Why: the three sinc
/// values, the division by sinc(A) (which scales the whole result) and A's own error (with it the
/// coefficients no longer match a . b) each move |r| by up to ~1 eps, and for 4D angles near pi/2
/// they add up: measured 2.39 eps in double and 2.7 eps in long double, over the 2-eps contract.
/// After the step: measured 0.82 with the select, 1.50 with the rare branch (below; 10^5 samples
/// near 4D angle pi/2; tests/slerp_test.cpp, UnitToTwoEpsNearNinetyDegrees4D asserts 2). The
/// step is quadratic in the defect and moves the direction by at most the one rounding of each
/// component. Not applied at t = 0 and t = 1 (the endpoints stay exact), for t outside [0, 1]
/// (documented (4 + 4 |t|) eps) or to a result far from unit (non-unit inputs: the result scales
/// with them, as documented). Rare = false: a select, no branch (slerp_branch_free: vectorises).
/// Rare = true (the scalar short path): a branch taken only when |r| is off by more than 1 eps (3.7 %
/// of random calls), which costs less there than the select's chain of dependent operations.
/// float: no step; the combination in double (the float products are exact there) rounds the
/// result once, which is enough (measured 1.9 eps in a 10^5-sample run, before 2.0).
template <class T, bool Rare, class W = working_t<T>>
ORIENT_KERNELS_INLINE quat<W> slerp_combine(W c0, W c1, const quat<T>& a, const quat<T>& b, T t) noexcept {
  const W w = c0 * static_cast<W>(a.w) + c1 * static_cast<W>(b.w), x = c0 * static_cast<W>(a.x) + c1 * static_cast<W>(b.x);
  const W y = c0 * static_cast<W>(a.y) + c1 * static_cast<W>(b.y), z = c0 * static_cast<W>(a.z) + c1 * static_cast<W>(b.z);
  if constexpr (std::is_same<T, float>::value) {
    (void)t;
    return {w, x, y, z};
  } else {
    const W d = W(1) - ((w * w + x * x) + (y * y + z * z));
    const W tol = W(16) * eps_v<T>;
    const bool inside = (t > T(0)) & (t < T(1)) & (d <= tol) & (d >= -tol);
    if constexpr (Rare) {
      // One comparison first (measured faster than one branch on the combined condition).
      if (std::fabs(d) > W(2) * eps_v<T>) {
        if (inside) {
          const W c = W(0.5) * d;
          return {w + w * c, x + x * c, y + y * c, z + z * c};
        }
      }
      return {w, x, y, z};
    } else {
      const W c = detail::pick(inside, W(0.5) * d, W(0));
      return {w + w * c, x + x * c, y + y * c, z + z * c};
    }
  }
}

/// The scalar code's square root for slerp_branch_free: kernels::sqrt with AVX (no errno call that
/// blocks vectorisation), std::sqrt otherwise; both correctly rounded, so the result is the same.
struct loop_sqrt_fn {
  template <class W> ORIENT_KERNELS_INLINE W operator()(W x) const noexcept { return kernels::detail::loop_sqrt(x); }
};

/// The branch-free slerp: the one formula of every slerp that must vectorise (slerp and
/// slerp_as_given with AVX, the scalar code's rare cases, batch::slerp), selects only:
///   nd2 = |a - b|^2,  ns2 = |a + b|^2,  p = sqrt(nd2 ns2) = |a - b| |a + b|
///   A = 2 atan(|a - b| / |a + b|)             (slerp_half_angle: well conditioned for every A)
///   1 / sin A = (nd2 + ns2) / (2 p)           (sin A = 2 tan(A/2) / (1 + tan^2(A/2)), from the norms)
///   s0 = sin((1 - t) A) / sin A,  s1 = sin(t A) / sin A
///   result = s0 a + s1 b in W, then slerp_combine's unit step (double, long double)
/// The coefficients come from two sines (slerp_sin), or, with OneSincos, from one sincos(t A)
/// (slerp_sincos) by sin((1 - t) A) = sin A cos tA - cos A sin tA: s0 = cos tA - cot A sin tA with
/// cot A = (ns2 - nd2) / (2 p). One sincos is about half the work, but s0's rounding is then absolute
/// (cos tA and cot A sin tA are both ~1 where s0 is small, t near 1), not relative: double 2.89 eps
/// against 2.05 with two sines, over the scalar contract of 2.5 eps, so only the batch layer, whose
/// contract is 5 eps from the scalar slerp, takes it (batch::slerp f64: 4.3 ns per element against
/// 7.9 with two sines, -O3 -march=native, AVX-512).
/// t = 0 and t = 1 set (s0, s1) = (1, 0) or (0, 1) by select, so the endpoints are exact;
/// p = 0 (a == b to rounding) takes the limit weights 1 - t and t; a == b exactly returns a for
/// finite t. The caller keeps A <= 2 pi / 3 (slerp_as_given's long arcs go through slerp_long_arc),
/// where 1 / sin A <= 1.16.
/// Template parameters: W, the working precision (working_t<T>, double for float, so the float result
/// is rounded once; the batch layer passes float for float: twice the vector lanes, at about twice
/// the error); ShortArc, the caller's guarantee that A <= pi/2 (slerp_half_angle); OneSincos (above);
/// Sqrt, the square root (loop_sqrt_fn, correctly rounded; the batch layer's Newton square root,
/// 1 ulp, shorter in the loop's dependency chain).
/// Measured against the 113-bit reference (3 x 10^4 random pairs, t in [0, 1], b' in a's hemisphere),
/// two sines: float 1.01 eps (unit 0.61), double 2.05 (unit 0.76 after the step); 4D angles
/// pi/2 .. 2 pi / 3: float 1.12, double 2.75; t in [-1, 3]: float 1.82, double 10.45 (within slerp's
/// (4 + 8 |t|) eps). The formula it replaced (three sinc and a division by sinc A) measured 1.65 /
/// 2.22 / 3.24 / 3.96 / 10.4 / 11.3 on the same samples and took 8.8 / 10.4 ns per element in a loop
/// (float / double, -O3 -march=native) against 6.2 / 9.2 now.
/// Called directly by tests/slerp_test.cpp, so that builds without AVX test it too.
template <class T, class W = working_t<T>, bool ShortArc = false, bool OneSincos = false, class Sqrt = loop_sqrt_fn>
ORIENT_KERNELS_INLINE quat<T> slerp_branch_free(const quat<T>& a, const quat<T>& b, T t, Sqrt sqrt_fn = Sqrt{}) noexcept {
  // Written per component: clang passes quat<float> as two <2 x float> halves, and the quat
  // operators' results stay 2-vectors after inlining, which its loop vectoriser cannot widen.
  const W aw = static_cast<W>(a.w), ax = static_cast<W>(a.x), ay = static_cast<W>(a.y), az = static_cast<W>(a.z);
  const W bw = static_cast<W>(b.w), bx = static_cast<W>(b.x), by = static_cast<W>(b.y), bz = static_cast<W>(b.z);
  const W dw = aw - bw, dx = ax - bx, dy = ay - by, dz = az - bz;
  const W sw = aw + bw, sx = ax + bx, sy = ay + by, sz = az + bz;
  const W nd2 = dw * dw + dx * dx + dy * dy + dz * dz, ns2 = sw * sw + sx * sx + sy * sy + sz * sz;
  const W p = sqrt_fn(nd2 * ns2);
  const W angle = W(2) * slerp_half_angle<ShortArc>(p, nd2, ns2);
  const W tw = static_cast<W>(t), u = W(1) - tw;
  const bool limit = p == W(0);
  W s0, s1;
  if constexpr (OneSincos) {
    const W rec = W(1) / (W(2) * p);  // inf for p = 0: not used then
    const W inv_sin = (nd2 + ns2) * rec, cot = (ns2 - nd2) * rec;
    const kernels::sincos_result<W> sc = slerp_sincos<T>(tw * angle);
    s0 = pick(limit, u, sc.cos - cot * sc.sin);
    s1 = pick(limit, tw, sc.sin * inv_sin);
    s0 = pick(t == T(1), W(0), s0);  // cos A - cot A sin A is 0 only to rounding
  } else {
    const W inv_sin = (nd2 + ns2) / (W(2) * p);              // inf for p = 0: not used then
    s0 = pick(limit, u, slerp_sin<T>(u * angle) * inv_sin);  // t = 1: sin(0) = 0
    s1 = pick(limit, tw, slerp_sin<T>(tw * angle) * inv_sin);
  }
  s0 = pick(t == T(0), W(1), s0);  // (t = 0 gives sin(0) = 0 in s1)
  s1 = pick(t == T(1), W(1), s1);
  const quat<W> r = slerp_combine<T, false, W>(s0, s1, a, b, t);
  // a == b: exactly a (the formula gives (1-t) a + t a, a rounding away), for finite t only, so
  // that slerp(a, a, NaN) is NaN, not a (t - t == 0; fuzz/fuzz_slerp).
  // (bitwise &, not a == b's short-circuit &&, which is control flow that stops GCC vectorising)
  const bool same = (a.w == b.w) & (a.x == b.x) & (a.y == b.y) & (a.z == b.z) & (t - t == T(0));
  return {pick(same, a.w, static_cast<T>(r.w)), pick(same, a.x, static_cast<T>(r.x)), pick(same, a.y, static_cast<T>(r.y)),
          pick(same, a.z, static_cast<T>(r.z))};
}

/// slerp_branch_free out of line (or slerp_long_arc for a long arc), for the scalar code's rare
/// cases: inlined, its ~700 instructions would sit in the middle of every slerp loop and cost the
/// short path registers (spills); a cold call keeps the loop small (docs/performance.md).
/// Whether slerp_as_given(a, b, t) takes its long-arc path: the 4D angle A exceeds 2 pi / 3, i.e.
/// |a - b|^2 > 3 |a + b|^2 (tan(A/2) > sqrt 3). False for NaN and for every a, b' slerp passes.
template <class T> ORIENT_KERNELS_INLINE bool slerp_is_long_arc(const quat<T>& a, const quat<T>& b) noexcept {
  const quat<T> d = a - b, p = a + b;
  return dot(d, d) > T(3) * dot(p, p);
}

/// slerp_as_given for 4D angles A in (2 pi / 3, pi], where s0 and s1 (sin((1-t)A) / sin A and
/// sin(tA) / sin A, both ~1 / (pi - A)) cancel: the formula gave |q| up to 1.59 near b = -a, and
/// for b == -a exactly (sin A = 0) the zero quaternion at t = 1/2 or a non-unit one, depending on the
/// compiler's flags. Here the arc is split at its midpoint h, at A/2 from both ends:
///   t <= 1/2:  slerp_branch_free(a, h, 2t)      t > 1/2:  slerp_branch_free(h, b, 2t - 1)
/// two arcs of A/2 in (pi/3, pi/2], each unit to slerp's 2 eps. h = (a + b) / |a + b| (a + b is
/// exact where b is near -a, so h is the midpoint of the given inputs' arc; normalize() rescales it
/// when |a + b|^2 underflows). For b == -a (a + b == 0) every great circle through a passes through
/// -a, so none is "the" arc: the path is then a cos(t pi) + (a i) sin(t pi), h = a i =
/// (-a.x, a.w, a.z, -a.y) (exactly perpendicular to a), i.e. a (-1)^t with orient's pow and
/// log(-1) = pi i: a full turn about a's own x axis, deterministic in every build. Near b = -a the
/// result stays unit; its position is as ill-conditioned as the problem (error ~ eps / (pi - A)).
/// Endpoints exact (slerp_branch_free(a, h, 0) = a, slerp_branch_free(h, b, 1) = b), continuous at
/// t = 1/2 (both halves give h exactly), NaN t gives NaN, t outside [0, 1] extrapolates on the same
/// circle. Out of line and cold: only slerp_as_given's long arcs come here.
template <class T> ORIENT_COLD quat<T> slerp_long_arc(const quat<T>& a, const quat<T>& b, T t) noexcept {
  const quat<T> s = a + b;
  const quat<T> h = s == quat<T>{} ? quat<T>{-a.x, a.w, a.z, -a.y} : normalize(s);
  // Each half is an arc of A/2 <= pi/2.
  return t <= T(0.5) ? slerp_branch_free<T, working_t<T>, true>(a, h, T(2) * t)
                     : slerp_branch_free<T, working_t<T>, true>(h, b, T(2) * t - T(1));
}

/// ShortArc: b is in a's hemisphere (slerp's b'), so the arc is never long and the branch-free
/// code is the one slerp runs with AVX, bit for bit.
template <class T, bool ShortArc> ORIENT_COLD quat<T> slerp_general(const quat<T>& a, const quat<T>& b, T t) noexcept {
  if constexpr (ShortArc) {
    return slerp_branch_free<T, working_t<T>, true>(a, b, t);
  } else {
    if (slerp_is_long_arc(a, b)) return slerp_long_arc(a, b, t);
    return slerp_branch_free(a, b, t);
  }
}

/// The short path of the scalar slerp (slerp_scalar, slerp_shortest_scalar), for t in [0, 1] (float:
/// (0, 1), see slerp_short_path_applies) and a 4D angle A < pi/2, given d2 = |a - s b|^2 < p2 = |a + s b|^2 (s = +-1, b' = s b), in double also for
/// float (float a, b, t are exact in double, and float's kernels work in double anyway: so the float
/// result is rounded once, at the end, and no conversion sits on the dependency chain):
///   A = 2 atan(|a - b'| / |a + b'|)   kernels::detail::atan_first_octant (no octant logic)
///   sinc(A), sinc(tA), sinc((1-t)A)   kernels::detail::sinc_taylor: every argument is in [0, A] and
///                                     A <= pi/2, so its series needs no range reduction
///   result = s0 a + (s s1) b          s0, s1 as in slerp_branch_free; (s s1) b == s1 b' exactly.
/// d2 == 0 (a == b', or, for double a and b, so close that |a - b'|^2 underflows) returns a, and
/// b' = s b at t = 1. The kernels are about as accurate as the general ones (float variants 2^-35
/// relative; double atan 1.39 ulp against atan2's 1.47, sinc 1.39 ulp against sinc_bounded's 1.02,
/// tests/kernels_test.cpp), and the accuracy contract holds on either path (tests/slerp_test.cpp
/// measures both).
template <class T>
ORIENT_KERNELS_INLINE quat<T> slerp_short_path(const quat<T>& a, const quat<T>& b, T t, T s, double d2, double p2) noexcept {
  constexpr bool is_float = std::is_same<T, float>::value;
  const auto w = [](double c0, double c1, T ai, T bi) {
    return static_cast<T>(c0 * static_cast<double>(ai) + c1 * static_cast<double>(bi));
  };
  if (d2 == 0.0) {
    // a == b' (then a exactly, for every t), or (double) a and b' so close that |a - b'|^2
    // underflows, |a - b'| < 1e-154: a is then the answer to far below an ulp of the rotation, but
    // t = 1 must still give b' bit for bit (found by fuzz_slerp: a and b 1e-195 apart).
    return t == T(1) ? s * b : a;
  }
  // sqrt(d2) <= sqrt(p2) (sqrt is monotone and correctly rounded), p2 > 0: the first octant.
  const double m = kernels::detail::first_octant_mid(d2, p2);  // from the squares: off the sqrt's chain
  const double y = std::sqrt(d2), x = std::sqrt(p2);
  const double angle = 2.0 * kernels::detail::atan_first_octant<is_float>(y, x, m);
  const double td = static_cast<double>(t), u = 1.0 - td;  // u in [0, 1], exact for float t
  // u A and t A are in [0, A], A <= pi/2 (+ an ulp) < sinc_taylor_domain.
  using kernels::detail::sinc_taylor;
  double s0, s1;
  if constexpr (is_float) {
    // 1 / sinc(A) = A / sin A with sin A = 2 sin(A/2) cos(A/2) = 2 x y / (x^2 + y^2): the division
    // runs beside atan instead of after a third polynomial. It is consistent with A to atan's 2^-35
    // and double rounding, invisible in a float result; t = 0 and t = 1, where s0 and s1 must be
    // exactly 1 and 0, never come here (slerp_short_path_applies).
    const double q = angle * ((d2 + p2) / (2.0 * (x * y)));
    s0 = (u * q) * sinc_taylor<true>(u * angle);
    s1 = (static_cast<double>(s) * td * q) * sinc_taylor<true>(td * angle);
  } else {
    const double sa = sinc_taylor<false>(angle);
    // Divisions, not a shared reciprocal: x / x == 1 exactly, so the endpoints are exact.
    s0 = u * (sinc_taylor<false>(u * angle) / sa);
    s1 = static_cast<double>(s) * (td * (sinc_taylor<false>(td * angle) / sa));
  }
  if constexpr (is_float) {
    // Rounded once from double: unit to 0.7 eps as it is (tests/slerp_test.cpp).
    return {w(s0, s1, a.w, b.w), w(s0, s1, a.x, b.x), w(s0, s1, a.y, b.y), w(s0, s1, a.z, b.z)};
  } else {
    return slerp_combine<T, true>(s0, s1, a, b, t);  // with the unit step (its comment gives the why)
  }
}

/// Whether t is inside slerp_short_path's range: [0, 1] for double (exact endpoints by x / x = 1),
/// (0, 1) for float (whose coefficients are not exact there; the endpoints take the general path).
/// NaN is outside.
template <class T> ORIENT_KERNELS_INLINE bool slerp_short_path_applies(T t) noexcept {
  if constexpr (std::is_same<T, float>::value) {
    return (t > T(0)) & (t < T(1));
  } else {
    return (t >= T(0)) & (t <= T(1));
  }
}

/// |a - b|^2 and |a + b|^2 in double, per component (see slerp_branch_free for why).
template <class T> ORIENT_KERNELS_INLINE void slerp_norms(const quat<T>& a, const quat<T>& b, double& d2, double& p2) noexcept {
  const double aw = static_cast<double>(a.w), ax = static_cast<double>(a.x), ay = static_cast<double>(a.y),
               az = static_cast<double>(a.z);
  const double bw = static_cast<double>(b.w), bx = static_cast<double>(b.x), by = static_cast<double>(b.y),
               bz = static_cast<double>(b.z);
  const double dw = aw - bw, dx = ax - bx, dy = ay - by, dz = az - bz;
  const double pw = aw + bw, px = ax + bx, py = ay + by, pz = az + bz;
  d2 = (dw * dw + dx * dx) + (dy * dy + dz * dz);  // pairwise: shorter dependency chain
  p2 = (pw * pw + px * px) + (py * py + pz * pz);
}

/// slerp_as_given's code for scalar targets (no AVX: SSE2 x86-64, where nothing vectorises it and the
/// branch-free kernels' bit-mask selects, range reductions and divisions cost ~700 instructions a
/// call at -O2, against ~250 on the short path). The common case, 0 <= t <= 1 and |a - b| < |a + b| (4D angle A < pi/2), takes
/// slerp_short_path after one well-predicted branch; everything else (t outside [0, 1], long arcs,
/// NaN, zero quaternions) takes slerp_branch_free. Long double always takes slerp_branch_free (its
/// kernels are libm's).
template <class T> ORIENT_KERNELS_INLINE quat<T> slerp_scalar(const quat<T>& a, const quat<T>& b, T t) noexcept {
  if constexpr (std::is_same<T, long double>::value) {
    if (slerp_is_long_arc(a, b)) return slerp_long_arc(a, b, t);
    return slerp_branch_free(a, b, t);
  } else {
    double d2, p2;
    slerp_norms(a, b, d2, p2);
    // NaN anywhere fails a comparison: the general path gives NaN. (& not &&: one branch, not three)
    const bool in_range = slerp_short_path_applies(t);
    if (!((d2 < p2) & in_range)) return slerp_general<T, false>(a, b, t);
    return slerp_short_path(a, b, t, T(1), d2, p2);
  }
}

/// slerp(a, b, t) = slerp_as_given(a, same_hemisphere(a, b), t) for scalar targets, without forming
/// b' = s b before the norms: |a - b'|^2 and |a + b'|^2 are |a -+ b|^2 (bit for bit: a - (-b) and
/// a + b round alike), so they are computed from a and b while a . b is. The order of the two agrees
/// with the sign s of a . b except within rounding of a . b = 0 (both arcs equally long); there, for
/// a . b == 0 exactly, and for every case slerp_short_path does not cover, the general path with
/// same_hemisphere decides, so b' is always same_hemisphere's. s = copysign(1, a . b) and the
/// arithmetic swap below have no branch: GCC compiles same_hemisphere's nested ternaries, and a min /
/// max pair here, to a branch that mispredicts half of the time on random pairs.
template <class T> ORIENT_KERNELS_INLINE quat<T> slerp_shortest_scalar(const quat<T>& a, const quat<T>& b, T t) noexcept {
  if constexpr (std::is_same<T, long double>::value) {
    return slerp_branch_free<T, working_t<T>, true>(a, same_hemisphere(a, b), t);
  } else {
    double dm, dp;
    slerp_norms(a, b, dm, dp);
    const bool in_range = slerp_short_path_applies(t);
    T s;
    bool fast;
    if constexpr (std::is_same<T, float>::value) {
      // No float dot: dp - dm = 4 a . b exactly in reals, and for float inputs dm, dp are exact
      // in double but for two roundings each, so diff is 4 a . b to within 2^-50 (dm + dp). The
      // float dot same_hemisphere rounds is within gamma_4 sum |a_i b_i| <= eps (dm + dp) / 2 of
      // a . b (sum |a_i b_i| <= (|a|^2 + |b|^2) / 2 = (dm + dp) / 4). So where |diff| > 16 eps
      // (dm + dp), a . b > 4 eps (dm + dp) in magnitude and the float dot has diff's sign: s is
      // same_hemisphere's. Below the threshold (within ~1e-6 of 180 degrees) the general path
      // decides.
      const double diff = dp - dm;
      s = static_cast<T>(std::copysign(1.0, diff));
      fast = (std::fabs(diff) > 16.0 * static_cast<double>(std::numeric_limits<float>::epsilon()) * (dm + dp)) & in_range;
    } else {
      const T d = dot(a, b);  // in T, as same_hemisphere computes it
      s = std::copysign(T(1), d);
      fast = (d != T(0)) & (static_cast<double>(s) * (dp - dm) > 0.0) & in_range;
    }
    const double sd = static_cast<double>(s);
    if (!fast) return slerp_general<T, true>(a, same_hemisphere(a, b), t);
    // (d2, p2) = (dm, dp) for s = 1, (dp, dm) for s = -1, exactly (one product of each pair is by 0).
    const double h = 0.5 * (1.0 + sd), g = 1.0 - h;
    return slerp_short_path(a, b, t, s, h * dm + g * dp, h * dp + g * dm);
  }
}

/// Which of the two implementations slerp and slerp_as_given use (see slerp_as_given): the
/// branch-free one with AVX, where loops over it vectorise, except float under clang, whose loop
/// vectoriser does not widen quat<float> results (kept as <2 x float> pairs): there the branch-free
/// body runs scalar (clang 14 -O3 -march=native: 3.3x the faster peer's time per call) and the
/// scalar path is the faster one (1.5x).
template <class T>
inline constexpr bool slerp_uses_branch_free =
#if ORIENT_HAS_AVX && ORIENT_COMPILER_CLANG
    !std::is_same<T, float>::value;
#elif ORIENT_HAS_AVX
    true;
#else
    false;
#endif

/// slerp(a, b, t) for a call that no loop vectorises (the curves' t-dependent de Casteljau and squad
/// levels, each evaluation behind its own segment search): the scalar body whatever the ISA.
/// slerp() itself takes the branch-free body with AVX, which is right for loops over slerp, but
/// costs every branch's work in a single call (bezier_spline g++ -O2 -mavx2 -mfma: 251 ns with it,
/// 204 without AVX). The same result within slerp's bound (the two bodies differ by rounding).
template <class T> ORIENT_KERNELS_INLINE quat<T> slerp_single(const quat<T>& a, const quat<T>& b, T t) noexcept {
  return slerp_shortest_scalar(a, b, t);
}

// ---- fast slerp: Eberly's polynomial with the half-angle split -------------------------------------

/// 1 + mu_N for the truncated series of sin(tA)/sin(A) in y = 1 - cos A (Eberly 2011, "A Fast and
/// Accurate Algorithm for Computing SLERP", JGGT 15(3)). These are orient's own minimax fits for the
/// range used after the half-angle split, A <= pi/4 (y <= 1 - cos(pi/4)), computed in 40-digit
/// arithmetic by tests/slerp_fast_fit.py; Eberly's published factors are fitted for A <= pi/2 instead.
/// Maximum coefficient error of the fit: N=6 8.3e-9, N=8 1.2e-10, N=16 9.9e-18, N=20 3.4e-21.
inline constexpr long double slerp_fast_mu[25] = {0.0L,
                                                  1.10214790584016465878L,
                                                  1.12393497888081589484L,
                                                  1.13518861762826657478L,
                                                  1.14211561053763257979L,
                                                  1.14680896586597888135L,
                                                  1.15020165265061111249L,
                                                  1.15281605544182809709L,
                                                  1.15480145807984930550L,
                                                  1.15647026950348802349L,
                                                  1.15776715766508024751L,
                                                  1.15890233748136639395L,
                                                  1.15987989043130040916L,
                                                  1.16066571286605464263L,
                                                  1.16137274111752830071L,
                                                  1.16201279633275207506L,
                                                  1.16259519635274796272L,
                                                  1.16306536882051872575L,
                                                  1.16348868942179093414L,
                                                  1.16388021088982478915L,
                                                  1.16424369740562253163L,
                                                  1.16458206915621419761L,
                                                  1.16489793160749841170L,
                                                  1.16519347898076277527L,
                                                  1.16542995585967399550L};

/// The series' constants for N terms in T: u_i = 1/(i(2i+1)), v_i = i/(2i+1), the last pair scaled by
/// 1 + mu_N, so that b_i = v_i - u_i t^2 = (i^2 - t^2)/(i(2i+1)) costs one multiply-add (no division).
template <int N, class T> struct slerp_fast_table {
  T u[static_cast<std::size_t>(N) + 1], v[static_cast<std::size_t>(N) + 1];
  constexpr slerp_fast_table() : u{}, v{} {
    for (int i = 1; i <= N; ++i) {
      const long double scale = i == N ? slerp_fast_mu[N] : 1.0L;
      u[i] = static_cast<T>(scale / static_cast<long double>(i * (2 * i + 1)));
      v[i] = static_cast<T>(scale * static_cast<long double>(i) / static_cast<long double>(2 * i + 1));
    }
  }
};

template <int N, class T> inline constexpr slerp_fast_table<N, T> slerp_fast_constants{};

/// sin(tA)/sin(A) by the N-term series in Horner form:
///   f = t (1 + b_1 y (1 + b_2 y (... (1 + (1+mu_N) b_N y)))),  b_i = v_i - u_i t^2,
/// which is exactly 0 at t = 0 and exactly 1 at t = 1 (b_1 = 1/3 - t^2/3 vanishes there: u_1 and v_1
/// are the same rounded constant 1/3).
template <int N, class T> inline T chebyshev_ratio(T t, T y) noexcept {
  static_assert(N >= 1 && N <= 24, "slerp_fast supports N = 1 .. 24 terms");
  const auto& c = slerp_fast_constants<N, T>;
  const T t2 = t * t;
  T acc = T(1);
  for (int i = N; i >= 1; --i) acc = T(1) + (c.v[i] - c.u[i] * t2) * y * acc;
  return t * acc;
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T> constexpr quat<T> same_hemisphere(const quat<T>& reference, const quat<T>& q) noexcept {
  const T d = dot(reference, q);
  const T s = d < T(0) ? T(-1) : (d > T(0) ? T(1) : detail::canonical_sign(q));
  return s * q;
}

template <class T>
ORIENT_KERNELS_INLINE quat<T> slerp_as_given(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "slerp: a and b must be unit quaternions");
  if constexpr (detail::slerp_uses_branch_free<T>) {
    if (detail::slerp_is_long_arc(a, b)) return detail::slerp_long_arc(a, b, t);  // rare, out of line
    return detail::slerp_branch_free(a, b, t);
  } else {
    return detail::slerp_scalar(a, b, t);  // long arcs: slerp_general
  }
}

template <class T>
ORIENT_KERNELS_INLINE quat<T> slerp(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "slerp: a and b must be unit quaternions");
  if constexpr (detail::slerp_uses_branch_free<T>) {
    // Directly, not through slerp_as_given: b' is never on a long arc, and without that branch
    // loops over slerp vectorise.
    return detail::slerp_branch_free<T, detail::working_t<T>, true>(a, same_hemisphere(a, b), t);
  } else {
    return detail::slerp_shortest_scalar(a, b, t);
  }
}

template <class T> inline quat<T> nlerp(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "nlerp: a and b must be unit quaternions");
  const quat<T> bb = same_hemisphere(a, b);
  return normalize((T(1) - t) * a + t * bb);
}

template <int N, class T> inline quat<T> slerp_fast_n(const quat<T>& a, const quat<T>& b, detail::type_identity_t<T> t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "slerp_fast: a and b must be unit quaternions");
  const quat<T> bb = same_hemisphere(a, b);
  const quat<T> h = normalize(a + bb);
  const T y = T(1) - dot(a, h);
  const bool first = t <= T(0.5);
  const T u = first ? T(2) * t : T(2) * t - T(1);
  const T s0 = detail::chebyshev_ratio<N>(T(1) - u, y);
  const T s1 = detail::chebyshev_ratio<N>(u, y);
  return first ? s0 * a + s1 * h : s0 * h + s1 * bb;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
