/// \file
/// orient: uniformly distributed random rotations (Monte Carlo, test data, random restarts).
///
///       random_rotation<T>(g)             uniform over SO(3) (the Haar measure)
///       random_rotation<T>(g, max_angle)  uniform over the rotations by at most max_angle (radians)
///
/// g is any standard UniformRandomBitGenerator (std::mt19937_64, std::minstd_rand, pcg, ...): its raw
/// output is turned into uniforms by orient's own conversion, not std::uniform_real_distribution or
/// std::generate_canonical (whose results are implementation-defined and differ between standard
/// libraries), so that a fixed seed gives the same rotation with libstdc++, libc++ and MSVC.
///
/// Bits to uniforms (the reproducibility promise): a 64-bit word is assembled from g's outputs, most
/// significant first. With span = g.max() - g.min(), b = floor(log2(span + 1)) bits are used per call:
/// an output o gives v = o - g.min(); when span + 1 is not a power of two, a v >= 2^b is rejected and g
/// called again (rejection keeps the bits uniform; a 2^64-range generator such as std::mt19937_64 is
/// called exactly once per word); the word is (v1 << b | v2) << b | ... over ceil(64 / b) accepted
/// values, keeping the low 64 bits. A uniform is then u = (word >> (64 - p)) 2^-p with p =
/// min(digits of W, 64), W = working_t<T> (p = 53 for float and double, 64 for x87 long double): an
/// exact multiple of 2^-p in [0, 1 - 2^-p], never 1. Both functions draw exactly three uniforms, in
/// the order u1, u2, u3, whatever the arguments, so the rest of g's stream does not depend on them.
/// The uniforms are the same bit for bit everywhere; the rotation is then the same to rounding of the
/// sin/cos used (orient's own kernels for float and double, std:: for long double; a compiler that
/// contracts to FMA may change the last bit), i.e. to ~2 eps on every platform (tests/
/// random_rotation_test.cpp keeps a golden value for std::mt19937_64 seeded with 20261225).
///
/// Unrestricted (Shoemake, "Uniform Random Rotations", Graphics Gems III, 1992): with r1 = sqrt(1 -
/// u1), r2 = sqrt(u1), a1 = 2 pi u2, a2 = 2 pi u3 (sin and cos of 2 pi u from u = k / 4 + r, k an
/// integer, |r| <= 1/8, both exact: the sincos of 2 pi r turned by k quarter turns),
///
///       q = (w, x, y, z) = (r2 cos a2, r1 sin a1, r1 cos a1, r2 sin a2),
///
/// uniform on the unit 3-sphere, so uniform over SO(3) (the sphere covers SO(3) twice, q and -q alike,
/// so q and -q are equally likely: w has either sign). u1 = 0 gives (0, sin a1, cos a1, 0), a 180-degree
/// rotation, not a special case; no uniform value gives NaN.
///
/// Restricted to rotation angles theta <= max_angle = M: the Haar measure has the rotation angle
/// density (1 - cos theta) / pi on [0, pi] and an axis uniform on the sphere independent of it, so the
/// restriction has angle density (1 - cos theta) / h(M) on [0, M], h(t) = t - sin t, and the CDF
/// F(theta) = h(theta) / h(M). The sampler inverts F exactly:
///
///       theta solves h(theta) = u1 h(M)
///
/// by Newton's method (h' = 1 - cos = 2 sin^2(theta / 2), no cancellation) safeguarded by bisection in
/// the bracket [0, M], from theta0 = M cbrt(u1), iterated to a step below eps theta (a fixed function of
/// u1 and M, so reproducible; ~4 steps). h is evaluated by its Taylor series t^3 / 6 (1 - t^2 / 20 (1 -
/// t^2 / 42 (...))) for t < 1 (no cancellation) and directly as t - sin t for t >= 1 (relative error
/// <= eps / (1 - sin 1) ~ 6.3 eps). The inversion is well-conditioned: d theta / theta = (1 / 3) du / u
/// for small angles, du / (u theta h'(theta) / h(theta)) <= ~du / u in general. For M below
/// sqrt(20 eps of W) (h(t) = t^3 / 6 to rounding there) theta = M cbrt(u1) directly, so a tiny M
/// (even 1e-300 or subnormal) does not underflow. The axis is uniform on the sphere (Archimedes: z
/// uniform in [-1, 1]): z = 1 - 2 u2, rho = 2 sqrt(u2 (1 - u2)) (= sqrt(1 - z^2) without cancellation),
/// phi = 2 pi u3 (computed as above), axis = (rho cos phi, rho sin phi, z), and
///
///       q = (cos(theta / 2), sin(theta / 2) axis),  w >= 0.
///
/// (The restricted sampler returns the representative with w >= 0; the unrestricted one, both signs.)
///
/// Domain and special values: max_angle >= pi (and +inf) is the unrestricted sampler, the same result
/// for the same generator state; max_angle <= 0 (and -inf: only the zero angle qualifies, or none)
/// gives the identity; NaN max_angle gives the all-NaN quaternion (classified by bits, so also under
/// -ffast-math). Both still draw their three uniforms. Not noexcept unless g() is (std::random_device
/// may throw).
///
/// Accuracy (tests/random_rotation_test.cpp; against the same uniforms mapped in 113-bit arithmetic):
///
///                                       bound    measured  float    double   long double
///       unrestricted, rotation error    2 eps              0.78     1.72     1.75
///       unrestricted ||q| - 1|          2 eps              0.38     0.81     0.84
///       restricted, rotation error      6 eps              0.75     4.04     4.59      (worst near max_angle ~ pi;
///         relative to max_angle below 1 rad: the angle's relative error)
///       restricted ||q| - 1|            2 eps              0.39     0.83     0.83
///
/// float computes in double and rounds once. Distribution (same test, fixed seeds, std::mt19937_64):
/// the angle's Kolmogorov-Smirnov statistic against (theta - sin theta) / pi and against h(theta) /
/// h(M), a chi-square of the axes over 64 cells of equal area and the sign of w, each below its 1e-3
/// critical value. -ffast-math (g++ -O2, clang++ -O3 -march=native): the same bounds times 4 (docs/
/// robustness.md), the uniforms still bit for bit (measured: the IEEE figures, restricted unit defect
/// 1.03 in double; the golden value passes).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "detail/fp_bits.hpp"
#include "detail/lanes.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// A rotation uniformly distributed over SO(3) (Shoemake 1992), from three uniforms made from g's raw
/// bits by orient's own, reproducible conversion (the same rotation for the same seed with every
/// standard library). Unit to 2 eps; q and -q equally likely. See the file comment of random_rotation.hpp
/// (the bits-to-uniforms conversion, the method, measured accuracy).
/// \param g any standard UniformRandomBitGenerator (std::mt19937_64, std::minstd_rand, ...); three uniforms
///   are drawn from it.
/// \return a random unit quaternion, uniform on the unit 3-sphere (either sign of w).
template <class T, class URBG> inline quat<T> random_rotation(URBG& g) noexcept(noexcept(std::declval<URBG&>()()));

/// A rotation uniformly distributed over the rotations by at most max_angle radians (the Haar measure
/// restricted: angle density proportional to 1 - cos theta on [0, max_angle], uniform axis), by exact
/// inversion of the angle's CDF (theta - sin theta) / (M - sin M); w >= 0. max_angle >= pi: the same
/// as `random_rotation<T>(g)`; max_angle <= 0: the identity; NaN: all-NaN. Draws three uniforms always.
/// \param g any standard UniformRandomBitGenerator (std::mt19937_64, std::minstd_rand, ...); three uniforms
///   are drawn from it.
/// \param max_angle the largest rotation angle M, radians (>= pi or +inf: unrestricted; <= 0: identity).
/// \return a random unit quaternion with rotation angle at most max_angle, w >= 0 (for max_angle >= pi,
///   random_rotation(g)'s result, either sign; for NaN max_angle, all-NaN).
template <class T, class URBG> inline quat<T> random_rotation(URBG& g, T max_angle) noexcept(noexcept(std::declval<URBG&>()()));

namespace detail {

/// The number b of uniform bits one call of a generator with g.max() - g.min() == span gives: the
/// largest b with 2^b - 1 <= span.
constexpr int random_bits_per_call(std::uint64_t span) noexcept {
  int b = 0;
  while (b < 64 && (span >> b) != 0) ++b;  // b = bit length of span
  return (b == 64 || span == (std::uint64_t(1) << b) - 1) ? b : b - 1;
}

/// 64 uniform random bits from g, as the file comment says (most significant first, rejection of the
/// values above the largest power of two the range holds).
template <class URBG> inline std::uint64_t random_word(URBG& g) noexcept(noexcept(std::declval<URBG&>()())) {
  using R = typename URBG::result_type;
  static_assert(std::is_integral<R>::value && std::is_unsigned<R>::value && std::numeric_limits<R>::digits <= 64,
                "random_rotation: g must be a UniformRandomBitGenerator with an unsigned result of at most 64 bits");
  constexpr std::uint64_t lo = static_cast<std::uint64_t>((URBG::min)());
  constexpr std::uint64_t span = static_cast<std::uint64_t>((URBG::max)()) - lo;
  static_assert(span >= 1, "random_rotation: g must produce at least two values");
  constexpr int b = random_bits_per_call(span);
  std::uint64_t word = 0;
  if constexpr (b == 64) {
    word = static_cast<std::uint64_t>(g()) - lo;
  } else {
    constexpr bool power_of_two = span == (std::uint64_t(1) << b) - 1;
    for (int have = 0; have < 64;) {
      const std::uint64_t v = static_cast<std::uint64_t>(g()) - lo;
      if (!power_of_two && (v >> b) != 0) continue;  // rejected: keeps the b bits uniform
      word = (word << b) | v;
      have += b;
    }
  }
  return word;
}

/// A uniform in [0, 1 - 2^-p], an exact multiple of 2^-p, p = min(digits of W, 64).
template <class W, class URBG> inline W random_uniform(URBG& g) noexcept(noexcept(std::declval<URBG&>()())) {
  constexpr int p = std::numeric_limits<W>::digits < 64 ? std::numeric_limits<W>::digits : 64;
  const std::uint64_t k = random_word(g) >> (64 - p);
  return std::ldexp(static_cast<W>(k), -p);  // k < 2^p: exact in W
}

/// sin and cos of 2 pi u for u in [0, 1), a multiple of 2^-p: u = k / 4 + r with k = round(4 u) and
/// |r| <= 1/8 (both exact), (sin, cos) of 2 pi r (|2 pi r| <= pi / 4, so the product's rounding is
/// below eps / 4 absolute), then turned by k quarter turns (exact swaps and negations).
template <class W> inline kernels::sincos_result<W> sincos_of_turn(W u) noexcept {
  const W k = std::floor(W(4) * u + W(0.5));
  const W r = u - k / W(4);  // exact: u and k / 4 are multiples of 2^-p within 1/8 of each other
  const kernels::sincos_result<W> a = kernels::sincos_bounded(W(2) * pi_v<W> * r);
  switch (static_cast<int>(k) & 3) {
    case 1:
      return {a.cos, -a.sin};
    case 2:
      return {-a.sin, -a.cos};
    case 3:
      return {-a.cos, a.sin};
    default:
      return a;
  }
}

/// Shoemake's map of three uniforms to a uniform unit quaternion, in W.
template <class W> inline quat<W> shoemake(W u1, W u2, W u3) noexcept {
  const W r1 = std::sqrt(W(1) - u1), r2 = std::sqrt(u1);  // 1 - u1 exact: u1 is a multiple of 2^-p
  const kernels::sincos_result<W> a1 = sincos_of_turn(u2), a2 = sincos_of_turn(u3);
  return {r2 * a2.cos, r1 * a1.sin, r1 * a1.cos, r2 * a2.sin};
}

/// h(t) = t - sin t for t >= 0, without cancellation: the Taylor series below 1, directly above.
template <class W> inline W angle_cdf_numerator(W t) noexcept {
  if (t >= W(1)) return t - std::sin(t);
  const W t2 = t * t;
  W r = W(1);
  // Terms down to t^35 / 35!: below 1e-40 of t^3 / 6 for t < 1 (enough for a 113-bit long double).
  for (int k = 17; k >= 2; --k) r = W(1) - t2 / static_cast<W>((2 * k) * (2 * k + 1)) * r;
  return t2 * t / W(6) * r;
}

/// The angle theta in [0, M] with h(theta) = u h(M), 0 < M < pi, 0 <= u < 1 (see the file comment).
template <class W> inline W restricted_angle(W u, W m) noexcept {
  if (u == W(0)) return W(0);
  const W theta0 = m * std::cbrt(u);
  if (m < std::sqrt(W(20) * std::numeric_limits<W>::epsilon())) return theta0;  // h(t) = t^3 / 6 to rounding
  const W c = u * angle_cdf_numerator(m);
  W lo = W(0), hi = m, theta = theta0;
  for (int i = 0; i < 200; ++i) {
    const W f = angle_cdf_numerator(theta) - c;
    if (f == W(0)) break;
    if (f > W(0))
      hi = theta;
    else
      lo = theta;
    const W s = std::sin(theta / W(2));
    const W slope = W(2) * s * s;  // h'(theta) = 1 - cos theta
    W next = slope > W(0) ? theta - f / slope : lo;
    if (!(next > lo && next < hi)) next = lo + (hi - lo) / W(2);  // outside the bracket: bisect
    const W step = std::fabs(next - theta);
    theta = next;
    if (step <= std::numeric_limits<W>::epsilon() * theta || hi - lo <= std::numeric_limits<W>::epsilon() * hi) break;
  }
  return theta;
}

template <class T, class W> inline quat<T> narrow(const quat<W>& q) noexcept {
  return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T, class URBG> inline quat<T> random_rotation(URBG& g) noexcept(noexcept(std::declval<URBG&>()())) {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using W = detail::working_t<T>;
  const W u1 = detail::random_uniform<W>(g);
  const W u2 = detail::random_uniform<W>(g);
  const W u3 = detail::random_uniform<W>(g);
  return detail::narrow<T>(detail::shoemake(u1, u2, u3));
}

template <class T, class URBG> inline quat<T> random_rotation(URBG& g, T max_angle) noexcept(noexcept(std::declval<URBG&>()())) {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using W = detail::working_t<T>;
  const W u1 = detail::random_uniform<W>(g);
  const W u2 = detail::random_uniform<W>(g);
  const W u3 = detail::random_uniform<W>(g);
  if (detail::is_nan(max_angle)) return detail::nan_quat<T>();
  const W m = static_cast<W>(max_angle);
  if (!(m > W(0))) return quat<T>::identity();
  if (m >= pi_v<W>) return detail::narrow<T>(detail::shoemake(u1, u2, u3));
  const W theta = detail::restricted_angle(u1, m);
  const kernels::sincos_result<W> half = kernels::sincos_bounded(theta / W(2));
  const W z = W(1) - W(2) * u2;                      // exact
  const W rho = W(2) * std::sqrt(u2 * (W(1) - u2));  // sqrt(1 - z^2) without cancellation
  const kernels::sincos_result<W> phi = detail::sincos_of_turn(u3);
  return detail::narrow<T>(quat<W>{half.cos, half.sin * rho * phi.cos, half.sin * rho * phi.sin, half.sin * z});
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
