// orient: spherical linear interpolation (slerp), normalised lerp (nlerp) and a fast polynomial slerp.
//
// All functions take unit quaternions a, b and a parameter t, and return the point at fraction t of the
// great-circle arc of the unit 3-sphere from a to b (slerp) or its cheaper approximations. In rotation
// terms, slerp(a, b, t) = a (a* b)^t: the rotation that turns from a towards b about a fixed axis at a
// constant angular rate, reaching b at t = 1.
//
//   name                      arc                         cost                      error (docs/interpolation.md)
//   slerp(a, b, t)            shortest (b and -b same)    atan2 + 3 sinc + 2 sqrt   <= 2.5 eps, unit to 2 eps
//                             (orient::kernels, not libm: see slerp_as_given for speed)
//   slerp_as_given(a, b, t)   the 4D arc from a to b      same                      same for a . b >= 0; long arc 4 eps
//   nlerp(a, b, t)            shortest                    1 sqrt                    <= 2.5 eps from its formula
//   slerp_fast(a, b, t)       shortest                    1 sqrt, ~2N fma, no trig  <= 3 eps (measured 1.6-1.8), unit 2 eps
//
// Shortest arc: b and -b are the same rotation; slerp and nlerp replace b by b' = sign(a . b) b, so
// the 4D angle A between a and b' is at most pi/2 (rotation angle 2A <= pi). When a . b == 0 exactly
// (the rotations are 180 degrees apart, both arcs are equally short), b' = canonical(b), so b and -b
// still give the same result. Near 180 degrees the choice of arc flips discontinuously; that is
// inherent to "shortest", not an accident of rounding.
//
// Bad input (docs/robustness.md): a, b must be unit (debug-asserted, 64 eps of |q|^2; validate with
// checked_unit); NaN in any argument gives NaN; t outside [0, 1] extrapolates (slerp, slerp_as_given:
// accurately along the great circle; nlerp, slerp_fast: with growing error); infinite t gives NaN.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"

namespace orient {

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

/// b' = the representative of b's rotation on a's side of the 3-sphere (a . b' >= 0), chosen so that
/// b and -b always give the same b' (for a . b == 0: canonical(b)). Formed as s * b with s = +-1
/// (exact, the same bits as -b or b) so that the choice is a select, not a branch.
template <class T> constexpr quat<T> same_hemisphere(const quat<T>& a, const quat<T>& b) noexcept {
  const T d = dot(a, b);
  const T s = d < T(0) ? T(-1) : (d > T(0) ? T(1) : canonical_sign(b));
  return s * b;
}

/// Largest |x| for which slerp's coefficients are computed: 2^50. Up to there the kernels' range
/// reduction (n = round(2x/pi) < 2^51, kernels.hpp) is valid, and beyond the domain where it is
/// exact (2^14 double, 2^20 float) its error is at most half an ulp of x -- no more than the rounding
/// of the product x = t A itself, so the result is as accurate as a libm sin of the rounded
/// product. Beyond 2^50 the rounding of t A alone exceeds 1/8 radian (ulp(2^50) = 1/4): the answer
/// has no correct digit, and slerp returns NaN instead of an arbitrary rotation.
template <class T>
inline constexpr T slerp_argument_limit = std::is_same<T, long double>::value ? std::numeric_limits<T>::infinity() : T(0x1p50);

/// sinc(x) for a slerp coefficient: kernels::sinc_bounded (branch-free, vectorises) for
/// |x| < slerp_argument_limit, NaN beyond (and for +-inf or NaN x: infinite t has no point on the arc).
template <class T> ORIENT_KERNELS_INLINE T slerp_sinc(T x) noexcept {
  const T s = kernels::sinc_bounded(x);
  if constexpr (std::is_same<T, long double>::value) {
    return s;  // std::sin underneath: exact for every finite x; sinc(+-inf) = 0 makes t * 0 NaN anyway
  } else {
    // kernels' bit-mask select: GCC 12 keeps a plain ternary here as a branch, which blocks vectorisation.
    return static_cast<T>(kernels::detail::pick(std::fabs(x) < slerp_argument_limit<T>, static_cast<double>(s),
                                                std::numeric_limits<double>::quiet_NaN()));
  }
}

}  // namespace detail

/// Slerp along the 4D great-circle arc from a to b exactly as given, without the shortest-arc sign
/// flip: for a . b < 0 this is the "long way round" (rotation through more than 180 degrees), which
/// is what you want only when the caller has chosen the signs on purpose (e.g. extra spins, or keys
/// already made hemisphere-consistent).
///
///   A  = 2 atan2(|a - b|, |a + b|)            (the 4D angle, well conditioned for every A)
///   s0 = (1-t) sinc((1-t) A) / sinc(A),  s1 = t sinc(t A) / sinc(A)
///   result = s0 a + s1 b                      (= sin((1-t)A)/sin A a + sin(tA)/sin A b)
///
/// Domain: unit a, b (to a few eps); any finite t (t outside [0, 1] extrapolates along the same great
/// circle). Exact at t = 0 and t = 1 (s0, s1 are exactly 1 and 0) and for a == b (returns a). As
/// b -> -a (A -> pi) the great circle is undetermined: the result is ill-conditioned (error ~ eps/(pi - A)).
/// Measured error for A <= pi/2, t in [0, 1]: <= 2.5 eps (rotation angle), unit to 2 eps; on the long
/// arc (A up to pi/2 + 0.5, tests/slerp_test.cpp): <= 4 eps, unit to 3 eps (measured with the kernels
/// 2.8 / 3.2 / 2.9 eps, unit 1.9 / 2.6 / 2.4 for float / double / long double); see docs/interpolation.md.
/// Beyond |t A| = 2^50 (and for infinite or NaN t) the result is NaN: see detail::slerp_argument_limit.
/// Branch-free (selects only), so loops over slerp vectorise at -O3 -march=native with GCC (float and
/// double) and clang (double; clang keeps quat<float> results as <2 x float> pairs that its loop
/// vectoriser does not widen). Speed (bench/orient_bench.cpp, ns per call, g++ 12 -O3 -march=native,
/// shared 2-core EPYC VM, CPU time, before and after in one run): float 62 -> 8.6 (ratio to the faster
/// peer 3.17 -> 0.45), double 75 -> 10.2 (2.29 -> 0.31); GLM / Eigen 19 / 20 float, 33 / 37 double.
template <class T> ORIENT_KERNELS_INLINE quat<T> slerp_as_given(const quat<T>& a, const quat<T>& b, T t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "slerp: a and b must be unit quaternions");
  // orient's kernels (kernels.hpp; long double forwards to std::). The angle is 2 atan2 of two
  // non-negative numbers, so 0 <= angle <= pi: inside sincos_domain, where the branch-free
  // sinc_bounded is exact to its bound. (1-t) A and t A grow with |t| (extrapolation): detail::slerp_sinc
  // takes the same kernel up to 2^50 (see there) and gives NaN beyond. No branch anywhere (the
  // a == b case is a select too), so loops over slerp vectorise.
  // loop_sqrt: kernels::sqrt with AVX (no errno call that blocks vectorisation), else std::sqrt; the
  // two are correctly rounded alike, so the result does not depend on the choice.
  // Written per component: clang passes quat<float> as two <2 x float> halves, and the quat
  // operators' results stay 2-vectors after inlining, which its loop vectoriser cannot widen.
  const T dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  const T pw = a.w + b.w, px = a.x + b.x, py = a.y + b.y, pz = a.z + b.z;
  const T d2 = dw * dw + dx * dx + dy * dy + dz * dz, p2 = pw * pw + px * px + py * py + pz * pz;
  const T angle = T(2) * kernels::atan2(kernels::detail::loop_sqrt(d2), kernels::detail::loop_sqrt(p2));
  const T u = T(1) - t;
  const T sa = kernels::sinc_bounded(angle);
  // Divisions, not a shared reciprocal: x / x == 1 exactly, so the endpoints are exact.
  const T s0 = u * (detail::slerp_sinc(u * angle) / sa);
  const T s1 = t * (detail::slerp_sinc(t * angle) / sa);
  const quat<T> r{s0 * a.w + s1 * b.w, s0 * a.x + s1 * b.x, s0 * a.y + s1 * b.y, s0 * a.z + s1 * b.z};
  // a == b: exactly a (the formula gives (1-t) a + t a, a rounding away), for finite t only, so
  // that slerp(a, a, NaN) is NaN, not a (t - t == 0; fuzz/fuzz_slerp).
  // (bitwise &, not a == b's short-circuit &&, which is control flow that stops GCC vectorising)
  const bool same = (a.w == b.w) & (a.x == b.x) & (a.y == b.y) & (a.z == b.z) & (t - t == T(0));
  using kernels::detail::pick;
  return {pick(same, a.w, r.w), pick(same, a.x, r.x), pick(same, a.y, r.y), pick(same, a.z, r.z)};
}

/// Shortest-arc slerp: slerp_as_given(a, b', t) with b' = sign(a . b) b (see the file comment), so
/// slerp(a, b, t) == slerp(a, -b, t) exactly. This is the rotation a (a* b')^t, turning at the
/// constant rate angle_between(a, b) per unit t, the short way.
///
/// Formula: A = 2 atan2(|a - b'|, |a + b'|) in [0, pi/2], coefficients by sinc (no acos, no lerp
/// fallback: accurate at A = 0, 1e-12, 1e-6 ... pi/2).
/// Domain: unit a, b; any finite t (extrapolation outside [0, 1] stays on the same great circle).
/// Exact: slerp(a, b, 0) == a, slerp(a, b, 1) == b', slerp(a, a, t) == a.
/// Measured (tests/slerp_test.cpp, 113-bit reference, with orient::kernels): rotation-angle error
/// <= 2.5 eps for t in [0, 1] at every angle including 0, 1e-12, 1e-6, random and pi - 1e-6 (measured
/// max 2.03 float, 1.94 double, 1.89 long double); unit to 2 eps (measured 1.86). For t in [-1, 3]:
/// <= 7.5 eps (measured 3.4 float, 5.5 double, 4.7 long double).
template <class T> ORIENT_KERNELS_INLINE quat<T> slerp(const quat<T>& a, const quat<T>& b, T t) noexcept {
  return slerp_as_given(a, detail::same_hemisphere(a, b), t);
}

/// Normalised linear interpolation along the shortest arc: normalize((1-t) a + t b'), b' = sign(a . b) b.
/// Same endpoints and same path as slerp, but not constant speed: its rotation differs from slerp's by
/// about (A^3/3) t(1-t)(1-2t) (max ~0.032 A^3 for the 4D angle A; 0.142 rad at 180 degrees).
/// Domain: unit a, b; t in [0, 1] (outside, it moves along the great circle but the speed degrades).
/// Measured: <= 2.5 eps from the exactly rounded formula (it is that formula, rounded once per step), unit
/// to 1.5 eps. For a . b' == 0 and t = 1/2 the sum is not small (|sum| >= 1/sqrt 2), so never 0 / 0.
template <class T> inline quat<T> nlerp(const quat<T>& a, const quat<T>& b, T t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "nlerp: a and b must be unit quaternions");
  const quat<T> bb = detail::same_hemisphere(a, b);
  return normalize((T(1) - t) * a + t * bb);
}

// ---- fast slerp: Eberly's polynomial with the half-angle split -------------------------------------

namespace detail {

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
  T u[N + 1], v[N + 1];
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

/// Number of series terms slerp_fast uses for T: 6 for float, 16 for double, 20 for long double, the
/// fewest whose truncation error (8.3e-9, 9.9e-18, 3.4e-21) is below 0.1 eps of T.
template <class T>
inline constexpr int slerp_fast_terms = sizeof(T) <= sizeof(float) ? 6 : (sizeof(T) <= sizeof(double) ? 16 : 20);

/// Fast shortest-arc slerp with an explicit number of series terms N: no trigonometric function, one
/// square root, no branch except the sign choice and the half.
///
///   b' = sign(a . b) b,  h = (a + b') / |a + b'|         (half-angle split: the 4D angle a..h is <= pi/4)
///   y  = 1 - a . h
///   t <= 1/2:  u = 2t,     result = f(1-u, y) a + f(u, y) h
///   t >  1/2:  u = 2t - 1, result = f(1-u, y) h + f(u, y) b'
///   f(t, y) ~= sin(tA)/sin(A), Eberly's series truncated at N terms (detail::chebyshev_ratio).
///
/// Exact at t = 0 (returns a) and t = 1 (returns b'), continuous at t = 1/2 (returns h from both sides).
/// Domain: unit a, b; t in [0, 1] (outside, the polynomial extrapolates with growing error: use slerp).
/// Error: coefficient truncation error as listed at detail::slerp_fast_mu, plus rounding.
template <int N, class T> inline quat<T> slerp_fast_n(const quat<T>& a, const quat<T>& b, T t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "slerp_fast: a and b must be unit quaternions");
  const quat<T> bb = detail::same_hemisphere(a, b);
  const quat<T> h = normalize(a + bb);
  const T y = T(1) - dot(a, h);
  const bool first = t <= T(0.5);
  const T u = first ? T(2) * t : T(2) * t - T(1);
  const T s0 = detail::chebyshev_ratio<N>(T(1) - u, y);
  const T s1 = detail::chebyshev_ratio<N>(u, y);
  return first ? s0 * a + s1 * h : s0 * h + s1 * bb;
}

/// Fast shortest-arc slerp with slerp_fast_terms<T> terms (6 float, 16 double, 20 long double):
/// slerp_fast_n<slerp_fast_terms<T>>(a, b, t). A separate name on purpose: it is an approximation whose
/// truncation error is below 0.1 eps of T, so its total error is rounding-level, but it is not slerp.
/// Measured (tests/slerp_test.cpp, docs/interpolation.md): <= 3 eps rotation-angle error vs the exact
/// slerp, unit to 2 eps, t in [0, 1], all angles; exact at t = 0 and t = 1.
template <class T> inline quat<T> slerp_fast(const quat<T>& a, const quat<T>& b, T t) noexcept {
  return slerp_fast_n<slerp_fast_terms<T>>(a, b, t);
}

}  // namespace orient
