/// \file
/// orient/batch/elements.hpp (internal to the batch layer, namespace orient::batch::detail): the
/// element bodies of the batch operations -- the scalar formulas written branch-free (mask selects,
/// orient's Newton sqrt and reciprocal sqrt, the *_bounded kernels, no libm call) so that the loops
/// of orient/batch/ops.hpp vectorise -- and the choice, per operation, between these bodies and the
/// scalar API's function (ORIENT_BATCH_VECTOR_ELEMENTS, below). docs/batch.md has which loops
/// vectorise with which compiler and flags, and the speed.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "../detail/lanes.hpp"
#include "../euler.hpp"
#include "../kernels.hpp"
#include "../rotation_matrix.hpp"
#include "../slerp.hpp"
#include "views.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace batch {

/// true when the batch layer uses its own vectorisable element bodies (ORIENT_BATCH_VECTOR_ELEMENTS).
///
/// ORIENT_BATCH_VECTOR_ELEMENTS selects the element bodies of to_quat, normalize, nlerp, slerp,
/// from_euler and to_euler: 1 = the branch-free bodies of batch/elements.hpp (orient's Newton sqrt,
/// mask selects, the *_bounded kernels), written so that the loops vectorise; 0 = the scalar API's function per
/// element (orient::to_quat, orient::slerp, ...), except float normalize / nlerp, which keep the
/// vector body (it vectorises with SSE2 too). Default (platform.hpp): 1 when the target has AVX, where
/// those loops vectorise and are 2-10x faster than the scalar loop; 0 otherwise, where GCC keeps
/// most of them scalar and the vector-style bodies are slower than the scalar API's (g++ 12,
/// ns per element, scalar API / vector body at -O3 without -march: to_quat 7.8 / 33, slerp 62 / 86,
/// to_euler 38 / 65 in float; docs/batch.md has the -O2 table). The other ops (multiply, rotate,
/// to_mat3) use the scalar formulas either way. Define it to 0 or 1 before including orient to
/// override; it is part of the ISA namespace's name, so translation units built with different
/// values do not share these inline functions.
inline constexpr bool vector_elements = ORIENT_BATCH_VECTOR_ELEMENTS != 0;

namespace detail {

// ---- branch-free square root and reciprocal square root -----------------------------------------

// Bit access and the select (detail/lanes.hpp).
using orient::detail::from_bits;
using orient::detail::lane_bits;
using orient::detail::pick;
using orient::detail::to_bits;

/// Constants of the Newton reciprocal square root for T:
///   guess   y0 = bits^-1(magic - bits(x) / 2), relative error < 3.5 % for every normal x (the
///           exponent is halved and negated, the linear interpolation of the significand is off
///           by at most that; Lomont 2003, "Fast inverse square root", gives the constants)
///   steps   y <- y (3/2 - (x/2) y^2): the relative error e goes to ~(3/2) e^2, so
///           3.5e-2 -> 1.8e-3 -> 5e-6 -> 4e-11 -> 2e-21; float needs 3 steps (below its rounding),
///           double 4.
///   tiny    below `tiny` (subnormal range and just above) x is first scaled by 2^(2 s), which
///           the guess needs (subnormal bits are not log-linear), and the result by 2^-s.
template <class T> struct rsqrt_constants;
template <> struct rsqrt_constants<float> {
  static constexpr std::uint32_t magic = 0x5f375a86u;
  static constexpr int steps = 3;
  static constexpr float tiny = 0x1p-100f, up = 0x1p60f, back = 0x1p30f;
};
template <> struct rsqrt_constants<double> {
  static constexpr std::uint64_t magic = 0x5fe6eb50c7b537a9u;
  static constexpr int steps = 4;
  static constexpr double tiny = 0x1p-900, up = 0x1p200, back = 0x1p100;
};

/// The guess and Newton steps of rsqrt_constants for a normal x (1/sqrt(x) to T's rounding), finite
/// for x = 0; no scaling, no special cases.
template <class T> ORIENT_BATCH_INLINE T rsqrt_newton(T x) noexcept {
  using C = rsqrt_constants<T>;
  T y = from_bits<T>(static_cast<typename lane_bits<T>::type>(C::magic - (to_bits(x) >> 1)));
  const T h = T(0.5) * x;
  for (int k = 0; k < C::steps; ++k) y = y * (T(1.5) - h * y * y);
  return y;
}

/// 1/sqrt(xs) of the scaled argument xs (x itself, or x 2^(2s) for tiny x), finite for x = 0;
/// no special cases (see rsqrt/sqrt).
template <class T> ORIENT_BATCH_INLINE T rsqrt_scaled(T x, T& xs, bool& tiny) noexcept {
  using C = rsqrt_constants<T>;
  tiny = x < C::tiny;
  xs = pick(tiny, x * C::up, x);
  return rsqrt_newton(xs);
}

/// std::copysign(m, s) for m >= 0 (or NaN) by bit masks: clang 14 does not vectorise the call.
template <class T> ORIENT_BATCH_INLINE T copy_sign(T m, T s) noexcept {
  using U = typename lane_bits<T>::type;
  constexpr U sign_bit = U(1) << (sizeof(U) * 8 - 1);
  return from_bits<T>(static_cast<U>((to_bits(m) & ~sign_bit) | (to_bits(s) & sign_bit)));
}

/// 1/sqrt(x): +inf for +-0, 0 for +inf, NaN for x < 0 and NaN (IEEE's 1/sqrt). Branch-free.
/// Error (rsqrt_constants): the Newton steps converge below T's rounding, so the result carries the
/// rounding of the last step only: <= 1.5 ulp (tests/batch_test.cpp checks it against 1/std::sqrt).
template <class T> ORIENT_BATCH_INLINE T rsqrt(T x) noexcept {
  constexpr T inf = std::numeric_limits<T>::infinity();
  T xs;
  bool tiny;
  const T ys = rsqrt_scaled(x, xs, tiny);
  const T y = pick(tiny, ys * rsqrt_constants<T>::back, ys);
  const T r = pick(x == T(0), inf, pick(x == inf, T(0), y));
  return pick(x < T(0), std::numeric_limits<T>::quiet_NaN(), r);
}

/// sqrt(x) = x / sqrt(x), with one Newton correction s + (x - s^2) y/2 of s = x y, done on the
/// scaled argument (so that subnormal x keep full precision): <= 1 ulp. sqrt(+-0) = +-0,
/// sqrt(+inf) = +inf, NaN for x < 0 and NaN. Branch-free. Where subnormals are flushed to zero
/// (FTZ, as -ffast-math sets it), sqrt and rsqrt of x above about 1 / (64 min(T)) are inaccurate
/// (the Newton steps' y^2, near 1 / x, is subnormal); the batch ops only pass them arguments of
/// order |q|^2 <= 16.
template <class T> ORIENT_BATCH_INLINE T sqrt(T x) noexcept {
  constexpr T inf = std::numeric_limits<T>::infinity();
  T xs;
  bool tiny;
  const T y = rsqrt_scaled(x, xs, tiny);  // finite for x = 0, so 0 * y = 0 below
  const T s0 = xs * y;
  const T s1 = s0 + (xs - s0 * s0) * (T(0.5) * y);
  const T s = pick(tiny, s1 * (T(1) / rsqrt_constants<T>::back), s1);  // exact power-of-two scaling
  const T r = pick(x == inf, inf, pick(x == T(0), x, s));
  return pick(x < T(0), std::numeric_limits<T>::quiet_NaN(), r);
}

/// The working type of the Euler extraction (as the scalar to_euler: float is computed in double).
using orient::detail::working_t;

// ---- element functions (the scalar formulas, branch-free) -----------------------------------------

/// nlerp / slerp's b' = sign(a . b) b, canonical(b) when a . b == 0 (orient::same_hemisphere),
/// as one sign factor.
template <class T> ORIENT_BATCH_INLINE quat<T> same_hemisphere_lanes(const quat<T>& a, const quat<T>& b) noexcept {
  const T d = dot(a, b);
  // Flat selects (a nested ternary chain is control flow GCC does not always if-convert).
  T lead = b.z;
  lead = pick(b.y != T(0), b.y, lead);
  lead = pick(b.x != T(0), b.x, lead);
  lead = pick(b.w != T(0), b.w, lead);
  const T key = pick((d < T(0)) | (d > T(0)), d, lead);
  const T s = pick(key < T(0), T(-1), T(1));
  return s * b;
}

/// The range [below, above] of |c|^2 over which normalize_map uses the Newton reciprocal square
/// root directly: float 2^+-120, double 2^+-1000. Inside it y ~ 1 / |c| and the steps' y^2 and
/// h y^2 are normal numbers, so the result is as accurate as for |c| = 1 (the steps are exact under
/// scaling by an even power of two).
template <class T> struct normalize_range;
template <> struct normalize_range<float> { static constexpr float above = 0x1p120f, below = 0x1p-120f; };
template <> struct normalize_range<double> { static constexpr double above = 0x1p1000, below = 0x1p-1000; };

/// The loop of normalize and nlerp (vector element bodies): out[i] = c / |c| with c = f(in[i]...),
/// by the Newton reciprocal square root of |c|^2 (rsqrt_newton, <= 1.5 ulp). Where |c|^2 leaves
/// normalize_range -- |c|^2 over- or underflowed (huge, tiny, subnormal components), c = 0, or an
/// infinite component -- the loop stores c itself and notes it in an OR-reduced flag; only then a
/// second, scalar pass finishes every stored element that is not unit (|v|^2 outside (1/2, 2): those
/// c, and NaN elements, which stay NaN) with orient::normalize, whose scaled branch gives the unit
/// result (NaN for zero and infinite c). The second pass reads and writes out only, so in-place
/// calls (out == an input, or any exact aliasing validate() accepts) are fine. For the common case
/// the vector loop is all there is: two comparisons and one select per component besides the
/// Newton steps, none of rsqrt's special cases (tiny-argument scaling, zero / inf / negative
/// selects) on the dependency chain; the result equals c * rsqrt(|c|^2) bit for bit for |c|^2 in
/// [2^-100, above] (docs/batch.md has the speed).
template <class F, class Out, class... In> inline void normalize_map(F f, const Out& out, const In&... in) noexcept {
  using S = typename value_t<Out>::value_type;
  using U = typename lane_bits<S>::type;
  using R = normalize_range<S>;
  const std::size_t n = common_size(out, in...);
  U outside = 0;
  ORIENT_BATCH_LOOP
  for (std::size_t i = 0; i < n; ++i) {
    // cppcheck-suppress redundantAssignment ; false positive of cppcheck 2.10: f is the callable parameter, called, not assigned
    const quat<S> c = f(access<In>::load(in, i)...);
    const S n2 = dot(c, c);
    const bool keep = (n2 > R::above) | (n2 < R::below);
    const quat<S> r = c * rsqrt_newton(n2);
    access<Out>::store(out, i, quat<S>{pick(keep, c.w, r.w), pick(keep, c.x, r.x), pick(keep, c.y, r.y), pick(keep, c.z, r.z)});
    outside |= static_cast<U>(keep);
  }
  if (outside == 0) return;
  for (std::size_t i = 0; i < n; ++i) {
    const quat<S> v = access<Out>::load(out, i);
    const S v2 = dot(v, v);
    if (!(v2 > S(0.5) && v2 < S(2))) access<Out>::store(out, i, orient::normalize(v));
  }
}

/// to_quat(mat3) with the four magnitudes computed together and the largest-component choice as
/// selects (rotation_matrix.hpp has the derivation).
template <class T> ORIENT_BATCH_INLINE quat<T> to_quat_lanes(const mat3<T>& m) noexcept {
  const T r00 = m(0, 0), r11 = m(1, 1), r22 = m(2, 2);
  const T wx = m(2, 1) - m(1, 2), wy = m(0, 2) - m(2, 0), wz = m(1, 0) - m(0, 1);
  const T xy = m(1, 0) + m(0, 1), xz = m(0, 2) + m(2, 0), yz = m(2, 1) + m(1, 2);
  const T dw = r00 + r11 + r22, dx = r00 - r11 - r22, dy = r11 - r00 - r22, dz = r22 - r00 - r11;
  const auto magnitude = [](T d, T a, T b, T c) {
    const T big = T(1) + d, small_value = (a * a + b * b + c * c) / (T(3) - d);
    return T(0.5) * sqrt(pick(d > T(0), big, small_value));
  };
  const T w = magnitude(dw, wx, wy, wz), x = magnitude(dx, wx, xy, xz);
  const T y = magnitude(dy, wy, xy, yz), z = magnitude(dz, wz, xz, yz);
  const bool kw = (dw >= dx) & (dw >= dy) & (dw >= dz);
  const bool kx = (!kw) & (dx >= dy) & (dx >= dz);
  const bool ky = (!kw) & (!kx) & (dy >= dz);
  // Bitwise & and selects: GCC 12 keeps && chains and ternaries here as control flow for AVX2
  // targets (the loop then stays scalar; AVX-512's mask registers if-convert them).
  const T sw = pick(kw, T(1), pick(kx, wx, pick(ky, wy, wz)));
  const T sx = pick(kw, wx, pick(kx, T(1), pick(ky, xy, xz)));
  const T sy = pick(kw, wy, pick(kx, xy, pick(ky, T(1), yz)));
  const T sz = pick(kw, wz, pick(kx, xz, pick(ky, yz, T(1))));
  const quat<T> q{copy_sign(w, sw), copy_sign(x, sx), copy_sign(y, sy), copy_sign(z, sz)};
  const T flip = pick(q.w < T(0), T(-1), T(1));
  return flip * q;
}

/// nlerp's quaternion before the normalisation: (1 - t) a + t b', b' = same_hemisphere_lanes(a, b).
template <class T> ORIENT_BATCH_INLINE quat<T> nlerp_sum_lanes(const quat<T>& a, const quat<T>& b, T t) noexcept {
  const quat<T> bb = same_hemisphere_lanes(a, b);
  return (T(1) - t) * a + t * bb;
}

/// sqrt above as a function object, for orient::detail::slerp_branch_free's square root parameter.
struct lanes_sqrt_fn {
  template <class T> ORIENT_BATCH_INLINE T operator()(T x) const noexcept { return sqrt(x); }
};

/// orient::slerp's element body: the scalar API's branch-free code (orient::detail::slerp_branch_free,
/// slerp.hpp) on b' = same_hemisphere_lanes(a, b), so the 4D angle is <= pi/2 (ShortArc: atan by one
/// polynomial), with its one-sincos coefficients (half the trigonometry of the scalar API's two
/// sines, within the batch contract of 5 eps from the scalar slerp), float evaluated in float (twice
/// the vector lanes of a double evaluation) and the batch square root (sqrt above: 1 ulp, shorter in
/// the loop's dependency chain than the correctly rounded kernels::sqrt). Measured (3 x 10^4 random
/// pairs, t in [0, 1], against the 113-bit reference): float 2.96 eps, double 2.89. Speed:
/// docs/batch.md.
template <class T> ORIENT_BATCH_INLINE quat<T> slerp_lanes(const quat<T>& a, const quat<T>& b, T t) noexcept {
  return orient::detail::slerp_branch_free<T, T, true, true>(a, same_hemisphere_lanes(a, b), t, lanes_sqrt_fn{});
}

/// from_euler for the convention euler_orders[I] (axes known at compile time).
template <std::size_t I, class T> ORIENT_BATCH_INLINE quat<T> from_euler_lanes(const euler<T>& e) noexcept {
  constexpr euler_order order = euler_orders[I];
  constexpr bool in = order.is_intrinsic();
  constexpr std::size_t first = order.axis(in ? 2 : 0), mid = order.axis(1), last = order.axis(in ? 0 : 2);
  const auto c0 = kernels::sincos_bounded((in ? e.a2 : e.a0) / T(2));
  const auto c1 = kernels::sincos_bounded(e.a1 / T(2));
  const auto c2 = kernels::sincos_bounded((in ? e.a0 : e.a2) / T(2));
  quat<T> q = orient::detail::axis_quat(first, c0.cos, c0.sin);
  q = orient::detail::axis_times(mid, c1.cos, c1.sin, q);
  return orient::detail::axis_times(last, c2.cos, c2.sin, q);
}

/// The batch layer's square root for orient::detail::euler_core (sqrt above).
struct euler_newton_sqrt {
  template <class W> static ORIENT_BATCH_INLINE W sqrt(W x) noexcept { return detail::sqrt(x); }
};

/// to_euler for the convention euler_orders[I]: orient::detail::euler_core (the scalar to_euler's
/// extraction, every choice a select) with the axes known at compile time and the Newton sqrt.
template <std::size_t I, class T> ORIENT_BATCH_INLINE euler<T> to_euler_lanes(const quat<T>& qt) noexcept {
  using W = working_t<T>;
  constexpr orient::detail::euler_axes axes = orient::detail::extrinsic_axes(euler_orders[I]);
  constexpr W lock_slope = orient::detail::default_lock_slope<T>;
  const quat<W> q{static_cast<W>(qt.w), static_cast<W>(qt.x), static_cast<W>(qt.y), static_cast<W>(qt.z)};
  const euler<W> e = orient::detail::euler_core<std::is_same<T, float>::value, euler_newton_sqrt>(q, axes, lock_slope).angles;
  return {static_cast<T>(e.a0), static_cast<T>(e.a1), static_cast<T>(e.a2)};
}

// ---- element dispatch: the bodies above, or the scalar API (ORIENT_BATCH_VECTOR_ELEMENTS) -------

template <class T> ORIENT_BATCH_INLINE quat<T> to_quat_e(const mat3<T>& m) noexcept {
  if constexpr (vector_elements)
    return to_quat_lanes(m);
  else
    return orient::to_quat(m);
}
/// normalize and nlerp in float keep the vector body on every target: with SSE2 alone GCC
/// vectorises them (4 lanes), 1.6x (normalize) and 1.1x (nlerp) faster than the scalar loop at -O3
/// and 1.1x / 1.04x at -O2; in double, and for the other ops, the vector body is slower there.
template <class T> inline constexpr bool vector_normalize = vector_elements || std::is_same<T, float>::value;

template <class T> ORIENT_BATCH_INLINE quat<T> slerp_e(const quat<T>& a, const quat<T>& b, T t) noexcept {
  if constexpr (vector_elements)
    return slerp_lanes(a, b, t);
  else
    return orient::slerp(a, b, t);
}
template <std::size_t I, class T> ORIENT_BATCH_INLINE quat<T> from_euler_e(const euler<T>& e) noexcept {
  if constexpr (vector_elements)
    return from_euler_lanes<I>(e);
  else
    return orient::from_euler(e, euler_orders[I]);
}
template <std::size_t I, class T> ORIENT_BATCH_INLINE euler<T> to_euler_e(const quat<T>& q) noexcept {
  if constexpr (vector_elements)
    return to_euler_lanes<I>(q);
  else
    return orient::to_euler(q, euler_orders[I]);
}

/// Calls f(std::integral_constant<std::size_t, order.index()>) once: the convention becomes a
/// template argument, so the loop inside f has no per-element dispatch. false for an invalid order.
template <class F, std::size_t... I> inline bool with_order(const euler_order& order, F&& f, std::index_sequence<I...>) noexcept {
  const std::size_t idx = order.index();
  return ((idx == I ? (f(std::integral_constant<std::size_t, I>{}), true) : false) || ...);
}

template <class Out> inline void fill_nan(const Out& out) noexcept {
  using V = value_t<Out>;
  using S = typename V::value_type;
  constexpr S nan = std::numeric_limits<S>::quiet_NaN();
  V value{};
  if constexpr (std::is_same<V, quat<S>>::value)
    value = {nan, nan, nan, nan};
  else
    value = {nan, nan, nan};
  for (std::size_t i = 0; i < out.size; ++i) access<Out>::store(out, i, value);
}

}  // namespace detail
}  // namespace batch
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
