/// \file
/// orient: fast, accurate scalar kernels for the transcendental functions rotation math needs:
/// sin, cos, sincos, sinc, atan2, atan (namespace orient::kernels).
///
/// Why: libm's sin/atan2 dominate the cost of slerp and quaternion <-> Euler conversions (measured here:
/// atan2 ~40 ns, sin 7-16 ns per call here). These kernels are range-reduced polynomials, written
/// with selects instead of branches so that loops over arrays vectorise (GCC and clang, -O3
/// -march=native), and they keep to about one ulp over a stated domain. They are exact as written under
/// IEEE round-to-nearest (the default mode); fast-math builds: see "Fast-math builds" below. No FMA is assumed; with
/// GCC's default contraction under -march=native (FMA) the bounds hold as well (the test suite was run
/// both ways, and with clang).
///
/// API (overloads for float, double and long double; long double forwards to std::):
///
///       sincos(x) -> sincos_result<T>{sin, cos}   sin(x)   cos(x)   sinc(x) = sin(x)/x (sinc(0) = 1)
///       sincos_bounded(x), sin_bounded(x), cos_bounded(x), sinc_bounded(x)
///       atan2(y, x)   atan(x)
///       sqrt(x)       (correctly rounded like std::sqrt, but without its errno call: vectorises)
///
/// Domains and measured maximum errors (tests/kernels_test.cpp asserts them against a 113-bit
/// reference; "ulp" is the ulp of the correctly rounded result, i.e. |computed - exact| / ulp(exact)):
///
///       function        float                          double
///       sin, cos        |x| <= 2^20: 0.5004 ulp        |x| <= 2^14: 0.81 ulp (sin), 0.83 ulp (cos)
///       sinc            |x| <= 2^20: 0.5004 ulp        |x| <= 2^14: 1.02 ulp (sin(x)/x beyond pi/4)
///       atan2           all inputs:  0.5004 ulp        all inputs:  1.505 ulp (bound 1.52, see atan2_d)
///       atan            all inputs:  0.5004 ulp        all inputs:  1.03 ulp
///
/// (Measured worst cases over the test sets and a 2e7-point random search for sinc; the tests
/// assert 0.52 for float and 0.9 / 1.1 / 1.52 / 1.5 for double.) Float kernels are essentially correctly rounded: the double result they
/// round is accurate to 2^-35 relative or better.
///
/// Speed (bench/kernels_bench.cpp, arrays of 4096, ns per element, ratio to libm; g++ 12, shared
/// 2-core EPYC VM, best of 7 -- expect +-30% noise):
///
///       -O3 -march=native (loops vectorise): sincos_bounded f32 0.59 ns (0.11x libm), f64 0.97 (0.07x);
///         sin/cos_bounded 0.22x / 0.10x; sinc_bounded 0.24x / 0.11x; atan2 0.13x / 0.10x; atan
///         0.25x / 0.16x. The checked sin/cos/sincos/sinc do not vectorise (libm fallback call):
///         f32 1.0-1.9x libm, f64 0.6-0.9x.
///       -O2 (scalar): double sincos 0.7x libm, sin/cos 0.75-0.8x, atan2 0.6x; float atan2 0.9x; double
///         sinc 1.36x libm's sin(x)/x without FMA (its division residual takes Dekker's product; with
///         -mfma 0.93x); but
///         glibc's float sinf/cosf/atanf are faster than these kernels in scalar code (sincos f32 1.7x,
///         sin/cos f32 1-2.7x, atan 2x) -- the float kernels pay for their double evaluation and the
///         bit-mask selects that make them vectorise.
///
/// Beyond the sin/cos domain the checked functions (sincos, sin, cos, sinc) fall back to std::sin
/// and std::cos -- one well-predicted branch, so they stay exact everywhere, but a loop containing
/// the fallback call does not vectorise. The *_bounded twins have no fallback (branch-free, they
/// vectorise); outside the domain their result is unspecified (inaccurate, for huge |x| even NaN),
/// and they are only meant for arguments known to be small (half-angles, slerp angles, Euler angles).
///
/// Special values, as C/IEEE specify: sin(+-0) = +-0, cos(+-0) = 1, sin/cos(+-inf) = NaN,
/// NaN -> NaN; atan2 follows C's atan2 for every combination of signed zeros, infinities and NaN;
/// atan(+-inf) = +-pi/2; sinc(+-inf) = 0 (the limit), sinc(NaN) = NaN.
/// Subnormal inputs are handled (sin x = x, atan x = x for them).
///
/// How (details at each function):
///
///       float kernels evaluate in double: one double Cody-Waite step (pi/2 in 33 + 53 bits) and short
///       minimax polynomials accurate to 2^-37; the only float rounding is the final one, so float
///       results are essentially correctly rounded (<= 0.5 ulp + 2^-12 ulp). (batch::slerp uses
///       detail::sincos_in_float, evaluated in float: about 1 eps, absolute, but twice the vector
///       lanes; and detail::atan_unit_d / _f, atan on [0, 1] without octant reduction: 1.2 / 1.3 ulp.)
///       double sin/cos: n = round(x 2/pi), r = x - n pi/2 with pi/2 in three parts (39 + 39 + 53 bits;
///       the first two products are exact for |n| < 2^14) carried as a double-double r_hi + r_lo, then
///       sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2), degree-5 minimax S and C.
///       atan2: octant reduction to t = min/max in [0, 1], then t > tan(pi/8) is mapped to
///       (t - 1)/(t + 1) in [-tan(pi/8), 0] (computed as (min - max)/(min + max): one division);
///       atan t = t + t^3 A(t^2); the angle is assembled as k pi/4 +- atan t, k in 0..4, with pi/4 in two
///       parts so that k pi/4 is exact.
///
/// No asin/acos: built on atan2 and sqrt(1 - x^2) they measured 1.9-2.0 ulp (double) but 5-7x
/// slower than glibc's asin/acos in scalar code, and sqrt's errno path keeps GCC from vectorising
/// them without -fno-math-errno. Rotation code uses atan2 of the two quantities it has instead.
/// Coefficients: tools/kernels/remez.cpp (weighted Remez exchange in 50-digit arithmetic; rerun it
/// to reproduce them -- the command is at its top).
/// Bad input (docs/robustness.md): NaN and +-inf give NaN from sin/cos/sincos, sinc(+-inf) = 0,
/// atan2 / atan follow IEEE atan2 at infinities and zeros; huge arguments take the std:: fallback.
///
/// Fast-math builds (-ffast-math, -Ofast; detail/platform.hpp's ORIENT_ASSOCIATIVE_MATH and
/// ORIENT_FINITE_MATH_ONLY). For finite arguments in the domains above every kernel stays within 4x
/// its bound, relative also near the zeros of sin and cos (the reductions keep their relative
/// accuracy); what NaN, infinite or subnormal arguments give is unspecified, signed zeros are not
/// kept, and no argument causes undefined behaviour. How:
///
///   - rounding to the quadrant index: reassociation folds (v + 1.5 2^52) - 1.5 2^52 to v; there the
///     sum's bits are OR'ed with its binade's exponent field before the subtraction
///     (detail::round_to_index: the same value, but an integer operation the optimiser cannot
///     cancel; no float -> integer conversion anywhere, so NaN is never undefined behaviour);
///   - clang: the functions whose rounding is part of the algorithm begin with
///     ORIENT_EXACT_ARITHMETIC (`#pragma clang fp reassociate(off)`), so they compute as written,
///     also when inlined and vectorised; only contraction and reciprocals (x / y -> x (1 / y)) remain;
///   - GCC, which has no such scope (ORIENT_UNSCOPED_REASSOCIATION): the Cody-Waite steps of the
///     reductions pass through detail::kept (a minimum with a bound the value never reaches, which
///     the optimiser cannot see), so x - k c1 - k c2 is not merged into x - k (c1 + c2); the
///     double reduction is a three-part
///     Cody-Waite one with a Fast2Sum tail (relative error 2^-53 of r instead of 2^-116). The other
///     compensations (atan2's TwoSum, the double-double k pi/4 + t, sqrt's Dekker product without
///     FMA) fold to zero, which costs about one ulp.
/// Measured worst cases (tests/kernels_test.cpp and tests/fast_math_test.cpp, 113- and 240-bit
/// references, the suites assert 4x the bounds above), in ulp:
///
///                                  g++ 12 -O2 / -O3 -ffast-math      clang++ 14 -O3 -march=native -ffast-math
///       float sin cos sinc atan2 atan     0.5001 (unchanged)                0.5001 (unchanged)
///       double sin / cos / sincos         1.47 / 1.48                       0.81 / 0.83 (unchanged)
///       double sinc                       2.35                              0.94
///       double atan2 / atan               2.32 / 2.14                       2.14 / 1.42
///       double sqrt                       1.0 from std::sqrt (no FMA)       correctly rounded
///       detail::atan_first_octant<false>  2.38                              2.15
///       detail::sinc_taylor<false>        1.51                              1.42
///       detail::sincos_in_float           0.87 eps rel, 0.76 eps abs        0.70, 0.65
///       detail::atan_unit_d / _f          1.03 / 1.10                       1.03 / 1.10
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "config.hpp"
#include "detail/lanes.hpp"

/// Every kernel is forced inline (GCC at -O2 otherwise keeps atan2's body out of line, which loses
/// the constant folding of atan(x) = atan2(x, 1) and costs a factor 2-3 in scalar loops).
#define ORIENT_KERNELS_INLINE ORIENT_FORCE_INLINE

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
/// Fast, accurate scalar kernels for the transcendental functions rotation math needs: sin, cos,
/// sincos, sinc, atan2, atan and sqrt, range-reduced polynomials that vectorise and keep to about one
/// ulp over a stated domain (kernels.hpp).
namespace kernels {

/// Both results of sincos(x).
template <class T> struct sincos_result {
  /// sin(x).
  T sin;
  /// cos(x).
  T cos;
};

/// \name sincos_domain
///@{

/// The largest |x| for which sin/cos/sincos/sinc (and their _bounded twins) meet the error bound
/// without falling back to std::: 2^20 for float, 2^14 for double (long double: always std::).
template <class T> inline constexpr T sincos_domain = std::numeric_limits<T>::infinity();
template <> inline constexpr float sincos_domain<float> = 1048576.0f;  // 2^20
template <> inline constexpr double sincos_domain<double> = 16384.0;   // 2^14
///@}

// ---- public API ----------------------------------------------------------------------------------

/// \name sincos_bounded
///@{

/// sin and cos of x, |x| <= `sincos_domain<T>`, no fallback: branch-free, vectorisable. Formula and
/// error: see the header comment of kernels.hpp (float 0.5004 ulp, double 0.83 ulp). Outside the
/// domain the result is unspecified (inaccurate, possibly NaN); +-inf and NaN give NaN. Long double:
/// std::sin and std::cos.
/// \param x the argument, radians
/// \return {sin(x), cos(x)}
ORIENT_KERNELS_INLINE sincos_result<float> sincos_bounded(float x) noexcept;
ORIENT_KERNELS_INLINE sincos_result<double> sincos_bounded(double x) noexcept;
ORIENT_KERNELS_INLINE sincos_result<long double> sincos_bounded(long double x) noexcept { return {std::sin(x), std::cos(x)}; }
///@}

/// \name sin_bounded
///@{

/// sin(x) alone, as sincos_bounded(x).sin: |x| <= `sincos_domain<T>`, no fallback, branch-free
/// (float 0.5004 ulp, double 0.81 ulp); outside the domain unspecified. Long double: std::sin.
/// \param x the argument, radians
/// \return sin(x)
ORIENT_KERNELS_INLINE float sin_bounded(float x) noexcept;
ORIENT_KERNELS_INLINE double sin_bounded(double x) noexcept;
ORIENT_KERNELS_INLINE long double sin_bounded(long double x) noexcept { return std::sin(x); }
///@}

/// \name cos_bounded
///@{

/// cos(x) alone, as sincos_bounded(x).cos: |x| <= `sincos_domain<T>`, no fallback, branch-free
/// (float 0.5004 ulp, double 0.83 ulp); outside the domain unspecified. Long double: std::cos.
/// \param x the argument, radians
/// \return cos(x)
ORIENT_KERNELS_INLINE float cos_bounded(float x) noexcept;
ORIENT_KERNELS_INLINE double cos_bounded(double x) noexcept;
ORIENT_KERNELS_INLINE long double cos_bounded(long double x) noexcept { return std::cos(x); }
///@}

/// \name sincos
///@{

/// sin and cos of any x: the kernel for |x| <= `sincos_domain<T>` (2^20 float, 2^14 double), std::sin
/// and std::cos beyond it (one branch, taken only for huge |x|). Long double: std::sin and std::cos.
/// \param x the argument, radians
/// \return {sin(x), cos(x)}
ORIENT_KERNELS_INLINE sincos_result<float> sincos(float x) noexcept;
ORIENT_KERNELS_INLINE sincos_result<double> sincos(double x) noexcept;
ORIENT_KERNELS_INLINE sincos_result<long double> sincos(long double x) noexcept { return {std::sin(x), std::cos(x)}; }
///@}

/// \name sin
///@{

/// sin of any x, as sincos(x).sin: the kernel for |x| <= `sincos_domain<T>` (float 0.5004 ulp,
/// double 0.81 ulp), std::sin beyond it. Long double: std::sin.
/// \param x the argument, radians
/// \return sin(x)
ORIENT_KERNELS_INLINE float sin(float x) noexcept;
ORIENT_KERNELS_INLINE double sin(double x) noexcept;
ORIENT_KERNELS_INLINE long double sin(long double x) noexcept { return std::sin(x); }
///@}

/// \name cos
///@{

/// cos of any x, as sincos(x).cos: the kernel for |x| <= `sincos_domain<T>` (float 0.5004 ulp,
/// double 0.83 ulp), std::cos beyond it. Long double: std::cos.
/// \param x the argument, radians
/// \return cos(x)
ORIENT_KERNELS_INLINE float cos(float x) noexcept;
ORIENT_KERNELS_INLINE double cos(double x) noexcept;
ORIENT_KERNELS_INLINE long double cos(long double x) noexcept { return std::cos(x); }
///@}

/// \name sinc_bounded
///@{

/// sinc(x) = sin(x)/x with sinc(0) = 1, |x| <= `sincos_domain<T>`, no fallback. For |x| < pi/4 it is
/// the sin polynomial without its leading r, 1 + x^2 S(x^2) (no cancellation, no division); beyond,
/// sin(x)/x: in double without rounding sin x first (its head and tail are divided, with the
/// division's residual formed exactly), since a rounded sin x costs up to 2x its own error in the
/// quotient (1.61 ulp found by fuzz_kernels). sinc(+-inf) = 0, NaN -> NaN.
/// Error: float 0.5004 ulp, double 1.02 ulp. Long double: std::sin(x) / x.
/// \param xf the argument, radians
/// \return sin(x)/x, 1 at x = 0
ORIENT_KERNELS_INLINE float sinc_bounded(float xf) noexcept;
/// sinc_bounded for double, as for float above: |x| <= 2^14, no fallback, error 1.02 ulp.
/// \param x the argument, radians
/// \return sin(x)/x, 1 at x = 0
ORIENT_KERNELS_INLINE double sinc_bounded(double x) noexcept;
/// sinc_bounded for long double: std::sin(x) / x, with sinc(0) = 1 and sinc(+-inf) = 0.
/// \param x the argument, radians
/// \return sin(x)/x, 1 at x = 0
ORIENT_KERNELS_INLINE long double sinc_bounded(long double x) noexcept;
///@}

/// \name sinc
///@{

/// sinc(x) for any x: the kernel inside the domain, sin(x)/x (libm) beyond it.
/// \param x the argument, radians
/// \return sin(x)/x, 1 at x = 0
ORIENT_KERNELS_INLINE float sinc(float x) noexcept {
  const float ax = std::fabs(x);
  if (ax > sincos_domain<float> && ax < std::numeric_limits<float>::infinity()) return std::sin(x) / x;
  return sinc_bounded(x);
}
ORIENT_KERNELS_INLINE double sinc(double x) noexcept {
  const double ax = std::fabs(x);
  if (ax > sincos_domain<double> && ax < std::numeric_limits<double>::infinity()) return std::sin(x) / x;
  return sinc_bounded(x);
}
ORIENT_KERNELS_INLINE long double sinc(long double x) noexcept { return sinc_bounded(x); }
///@}

/// \name atan2
///@{

/// atan2(y, x) in (-pi, pi], every input (C's atan2 for signed zeros, infinities and NaN).
/// Octant reduction and k pi/4 +- atan(t), |t| <= tan(pi/8) (header comment). Branch-free.
/// Error: float 0.5004 ulp, double 1.52 ulp (measured 1.505; atan2_d says why it exceeds 1.5).
/// Long double: std::atan2.
/// \param y the ordinate
/// \param x the abscissa
/// \return the angle of (x, y) from the +x axis, radians, in (-pi, pi]
ORIENT_KERNELS_INLINE float atan2(float y, float x) noexcept;
ORIENT_KERNELS_INLINE double atan2(double y, double x) noexcept;
ORIENT_KERNELS_INLINE long double atan2(long double y, long double x) noexcept { return std::atan2(y, x); }
///@}

/// \name sqrt
///@{

/// sqrt(x), branch-free and without libm (detail::sqrt_newton), so that loops containing it vectorise
/// without -fno-math-errno. Float is computed in double (3 Newton steps), double with 4, each with one
/// exact-residual correction. Special values as std::sqrt (x < 0 -> NaN). Measured
/// (tests/kernels_test.cpp, against std::sqrt): correctly rounded for every tested float and double.
/// In scalar code std::sqrt is faster (one instruction); use this where a loop must vectorise.
/// Long double: std::sqrt.
/// \param x the argument
/// \return the square root of x, correctly rounded
ORIENT_KERNELS_INLINE float sqrt(float x) noexcept;
ORIENT_KERNELS_INLINE double sqrt(double x) noexcept;
ORIENT_KERNELS_INLINE long double sqrt(long double x) noexcept { return std::sqrt(x); }
///@}

/// \name atan
///@{

/// atan(x) = atan2(x, 1), in [-pi/2, pi/2]. Error as atan2 (measured float 0.5004 ulp, double 1.03
/// ulp). Long double: std::atan.
/// \param x the argument
/// \return atan(x), radians, in [-pi/2, pi/2]
ORIENT_KERNELS_INLINE float atan(float x) noexcept;
ORIENT_KERNELS_INLINE double atan(double x) noexcept;
ORIENT_KERNELS_INLINE long double atan(long double x) noexcept { return std::atan(x); }
///@}

namespace detail {

/// 1.5 * 2^52: (v + magic) - magic rounds |v| < 2^51 to the nearest integer (round-to-nearest mode),
/// and the low bits of v + magic's significand are that integer, two's complement.
inline constexpr double round_magic = 0x1.8p52;
inline constexpr double two_over_pi = 0x1.45f306dc9c883p-1;

ORIENT_KERNELS_INLINE std::uint64_t low_bits(double v) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
ORIENT_KERNELS_INLINE double from_bits(std::uint64_t b) noexcept {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

/// k = round(x c) and its integer bits n (the low bits of t = x c + round_magic, two's complement),
/// for |x c| < 2^31. t is one expression, so that a compiler contracting x c + magic into an FMA
/// does it in every build. Where the compiler may reassociate (ORIENT_ASSOCIATIVE_MATH) it would
/// fold t - magic to x c, a non-integer k. There k = t' - magic with t' = t's bits OR'ed with the
/// exponent field of [2^52, 2^53): the same value, since t lies in that binade for |x c| < 2^51,
/// but an integer operation on t's bits, which the optimiser does not see through (an absolute
/// value, |t| - magic, is not enough: where x is known to be one of a few non-negative constants,
/// GCC 12 proves t >= 0, drops the absolute value and folds again; tests/fast_math_test.cpp,
/// FastMath.ConstantAnglesInlined). One OR in the floating-point registers, vectorisable. No double
/// is ever converted to an integer (NaN in gives NaN out, never UB).
ORIENT_KERNELS_INLINE double round_to_index(double x, double c, std::uint64_t& n) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double t = x * c + round_magic;
  n = low_bits(t);
#if ORIENT_ASSOCIATIVE_MATH
  return from_bits(n | 0x4330000000000000u) - round_magic;
#else
  return t - round_magic;
#endif
}

/// v with its rounding kept where the compiler reassociates regardless of ORIENT_EXACT_ARITHMETIC
/// (ORIENT_UNSCOPED_REASSOCIATION, GCC's -fassociative-math): min(t, v), where t is the reduction's
/// t = x c + magic (~1.5 2^52 in double, 1.5 2^23 in float), which v (|v| <= pi/4 + a few ulp) never
/// reaches, but which the optimiser cannot bound, so the additions on either side of the minimum
/// are not merged (a Cody-Waite step x - k c1 - k c2 would otherwise become x - k (c1 + c2), the
/// rounded pi/2 that the split exists to avoid). One minsd / minps in the floating-point registers,
/// kept by the vectoriser (GCC 12's __builtin_assoc_barrier is lost when the loop vectorises).
/// NaN v gives NaN (the comparison is false).
ORIENT_KERNELS_INLINE double kept(double v, double t) noexcept { return t < v ? t : v; }
ORIENT_KERNELS_INLINE float kept(float v, float t) noexcept { return t < v ? t : v; }

/// Branch-free select (detail/lanes.hpp).
using orient::detail::pick;
/// v with its sign flipped where bit 1 of q is set (q & 2 shifted to the sign bit).
ORIENT_KERNELS_INLINE double flip_if_bit1(double v, std::uint64_t q) noexcept {
  return from_bits(low_bits(v) ^ ((q & 2u) << 62));
}
/// The same with a 32-bit index (sincos_d_lanes32).
ORIENT_KERNELS_INLINE double flip_if_bit1(double v, std::uint32_t q) noexcept {
  return from_bits(low_bits(v) ^ (static_cast<std::uint64_t>(q & 2u) << 62));
}

// ---- sin/cos -------------------------------------------------------------------------------------

/// Quadrant assembly: x = n pi/2 + r, s = sin r, c = cos r (N: the index type, 64 or 32 bits).
template <class T, class N = std::uint64_t> ORIENT_KERNELS_INLINE sincos_result<T> quadrant(N n, double s, double c) noexcept {
  const bool odd = (n & 1u) != 0;
  const double sin_v = flip_if_bit1(pick(odd, c, s), n);
  const double cos_v = flip_if_bit1(pick(odd, s, c), n + 1u);
  return {static_cast<T>(sin_v), static_cast<T>(cos_v)};
}

/// Float sin r and cos r for |r| <= pi/4 (1 + 1/64), evaluated in double: S and C are minimax for
/// the relative error, 2^-37.3 (sin) and 2^-43.4 (cos) with the rounded coefficients.
/// (The polynomials are evaluated by Estrin's scheme -- pairs c_i + c_{i+1} u combined with powers
/// u^2, u^4, ... -- which halves the dependency chain against Horner's rule; on these small u the
/// rounding is the same to within the measured bounds.)
ORIENT_KERNELS_INLINE double sin_s_f(double u) noexcept {
  const double u2 = u * u;
  return (-0x1.5555554b4385cp-3 + u * 0x1.11110791a7fbfp-7) + u2 * (-0x1.a00ed2c00baddp-13 + u * 0x1.6ca94e45697d8p-19);
}
ORIENT_KERNELS_INLINE double sin_poly_f(double r, double u) noexcept {
  return r * (1.0 + u * sin_s_f(u));  // r * (...) keeps the sign of r = -0
}
ORIENT_KERNELS_INLINE double cos_poly_f(double u) noexcept {
  const double u2 = u * u;
  const double c = (-0x1.ffffffffe5ae1p-2 + u * 0x1.55555543abdc4p-5) +
                   u2 * ((-0x1.6c16b1e1ca2d2p-10 + u * 0x1.a00dfe6029ebbp-16) + u2 * -0x1.23a80f705ca24p-22);
  return 1.0 + u * c;
}
/// sinc on |r| <= pi/4 (1 + 1/64) for float: the same S as sin_poly_f.
ORIENT_KERNELS_INLINE double sinc_poly_f(double u) noexcept { return 1.0 + u * sin_s_f(u); }

/// Float reduction in double: n = round(x 2/pi), r = (x - n c1) - n c2, c1 = pi/2 to 33 bits (so
/// n c1 and x - n c1 are exact for |n| < 2^20), c2 the next 53 bits. The pi/2 representation error
/// (2e-43) and the rounding of n c2 give |r error| < 2^-66 for |x| <= 2^20, against a smallest
/// |r| of 2^-27.8 over all floats there (tools/kernels/remez.cpp prints both).
ORIENT_KERNELS_INLINE double reduce_f(double x, std::uint64_t& n) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double k = round_to_index(x, two_over_pi, n);
#if ORIENT_UNSCOPED_REASSOCIATION
  return kept(x - k * 0x1.921fb544p+0, from_bits(n)) - k * 0x1.0b4611a626331p-34;
#else
  return (x - k * 0x1.921fb544p+0) - k * 0x1.0b4611a626331p-34;
#endif
}

ORIENT_KERNELS_INLINE sincos_result<float> sincos_f(float xf) noexcept {
  const double x = static_cast<double>(xf);
  std::uint64_t n;
  const double r = reduce_f(x, n);
  const double u = r * r;
  return quadrant<float>(n, sin_poly_f(r, u), cos_poly_f(u));
}

/// Double reduction: n = round(x 2/pi) for |x| <= 2^14 (so |n| < 2^14), pi/2 = c1 + c2 + c3 with c1,
/// c2 of 39 bits (n c1, n c2 and x - n c1 exact), c3 rounded to 53 bits (representation error
/// 2e-40). x - n c1 - n c2 is formed exactly as a double-double (TwoSum), n c3 is subtracted from
/// its low part: |error of r_hi + r_lo| < 2^-116, against a smallest |r| of 2^-60.5 over all
/// doubles of the domain, so the reduction costs < 2^-55 relative even in the worst case.
ORIENT_KERNELS_INLINE double reduce_d(double x, double& lo, std::uint64_t& n) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double k = round_to_index(x, two_over_pi, n);
#if ORIENT_UNSCOPED_REASSOCIATION
  // The TwoSum below would fold to zero: a three-part Cody-Waite reduction instead, each step kept
  // (x - k c1 exact, a - k c2 rounded relative to r), and hi's rounding error as lo. |error of
  // hi + lo| <= 2^-53 |r| + 2^-78 |k|: relative to r, so sin/cos stay accurate near their zeros.
  const double z = from_bits(n);  // t
  const double a0 = kept(x - k * 0x1.921fb5444p+0, z);
  const double s0 = kept(a0 - k * 0x1.68c234c4c4p-39, z);
  const double h0 = s0 - k * 0x1.3145c06e0e689p-78;
  lo = kept(s0 - h0, z) - k * 0x1.3145c06e0e689p-78;
  return h0;
#else
  const double a = x - k * 0x1.921fb5444p+0;  // exact
  const double b = k * 0x1.68c234c4c4p-39;    // exact
  const double s = a - b;                     // TwoSum(a, -b)
  const double bb = s - a;
  const double e = (a - (s - bb)) + (-b - bb);
  const double l = e - k * 0x1.3145c06e0e689p-78;
  const double hi = s + l;  // Fast2Sum, |s| >= |l|
  lo = (s - hi) + l;
  return hi;
#endif
}

/// S(u) for double: sin r = r + r^3 S(r^2), relative error 2^-56.5 on |r| <= pi/4 (1 + 1/64).
ORIENT_KERNELS_INLINE double sin_s_d(double u) noexcept {
  const double u2 = u * u;
  return (-0x1.5555555555546p-3 + u * 0x1.111111110f38fp-7) +
         u2 * ((-0x1.a01a019b728e1p-13 + u * 0x1.71de34ec9211ep-19) + u2 * (-0x1.ae5df879462bcp-26 + u * 0x1.5d72fcabfe9d3p-33));
}
/// C(u) for double: cos r = 1 - r^2/2 + r^4 C(r^2), relative error 2^-58.7.
ORIENT_KERNELS_INLINE double cos_c_d(double u) noexcept {
  const double u2 = u * u;
  return (0x1.5555555555548p-5 + u * -0x1.6c16c16c14ab6p-10) +
         u2 * ((0x1.a01a019c09798p-16 + u * -0x1.27e4f79123332p-22) + u2 * (0x1.1ee99a411ad1ep-29 + u * -0x1.8f848bf933ccbp-37));
}

/// sin and cos of the reduced argument r_hi + r_lo, each as an unrounded sum head + tail:
///   sin(r_hi + r_lo) ~ r_hi + (r_hi u S(u) + r_lo (1 - u/2)),
///   cos(r_hi + r_lo) ~ w + (((1 - w) - u/2) + (u^2 C(u) - r_hi r_lo)),  w = 1 - u/2,
/// the rounding error of w recovered exactly (1 - w is exact for w in [0.69, 1]); |tail| <= 0.11 |head|.
struct sincos_parts_d {
  double sin_head, sin_tail, cos_head, cos_tail;
};
ORIENT_KERNELS_INLINE sincos_parts_d sincos_parts_reduced_d(double x, std::uint64_t& n) noexcept {
  ORIENT_EXACT_ARITHMETIC
  double lo;
  const double r = reduce_d(x, lo, n);
  const double u = r * r;
  const double h = 0.5 * u;
  const double w = 1.0 - h;
  return {r, r * u * sin_s_d(u) + lo * (1.0 - 0.5 * u), w, ((1.0 - w) - h) + (u * u * cos_c_d(u) - r * lo)};
}
/// sincos_d without its quadrant assembly: sin and cos of the reduced argument, and n. The sums of
/// sincos_parts_reduced_d's terms, written out: summed from that struct, GCC -ffast-math compiled
/// them differently, double sin 1.57 ulp instead of 1.47.
ORIENT_KERNELS_INLINE sincos_result<double> sincos_reduced_d(double x, std::uint64_t& n) noexcept {
  ORIENT_EXACT_ARITHMETIC
  double lo;
  const double r = reduce_d(x, lo, n);
  const double u = r * r;
  double s = r + (r * u * sin_s_d(u) + lo * (1.0 - 0.5 * u));
  // sin x = x (correctly rounded) for |x| < 2^-27; this also keeps sin(-0) = -0.
  s = pick(std::fabs(x) < 0x1p-27, x, s);
  const double h = 0.5 * u;
  const double w = 1.0 - h;
  const double c = w + (((1.0 - w) - h) + (u * u * cos_c_d(u) - r * lo));
  return {s, c};
}
ORIENT_KERNELS_INLINE sincos_result<double> sincos_d(double x) noexcept {
  std::uint64_t n;
  const sincos_result<double> r = sincos_reduced_d(x, n);
  return quadrant<double>(n, r.sin, r.cos);
}
/// sincos_d, bit for bit, with the quadrant index n carried in 32 bits (its low bits are all the
/// assembly reads). For batch::slerp: a 32-bit lane type in the loop makes GCC 12 vectorise it 16
/// doubles per iteration with 512-bit registers (8 with 256-bit ones), i.e. two registers per value
/// and two independent dependency chains interleaved, and that loop is latency-bound: 1.45x faster
/// than with the 64-bit index (g++ 12 -O3 -march=native, AVX-512; docs/batch.md).
ORIENT_KERNELS_INLINE sincos_result<double> sincos_d_lanes32(double x) noexcept {
  std::uint64_t n;
  const sincos_result<double> r = sincos_reduced_d(x, n);
  return quadrant<double>(static_cast<std::uint32_t>(n), r.sin, r.cos);
}

/// The argument range of sincos_short: [-pi/4, 3pi/4] (a little inside both ends).
inline constexpr double sincos_short_min = -0.785, sincos_short_max = 2.356;
/// sin and cos of x in [sincos_short_min, sincos_short_max] (the half angles of rotations up to 270
/// degrees, e.g. the B-spline's factors cos(c |d| / 2), sin(c |d| / 2) with |d| <= pi), with one
/// fixed reduction step instead of the general one: r = x for x <= pi/4, else r = (x - c1) - c2 =
/// x - pi/2 (x - c1 exact by Sterbenz's lemma, c1 + c2 = pi/2 to 2^-92), and sin x = cos r,
/// cos x = -sin r there; the polynomials and the cos head-tail sum of sincos_reduced_d (double) or
/// sincos_f (float, in double), selected by bit masks: no rounding to an index, no quadrant
/// arithmetic, about half the instructions of sincos. Error: the reduction's, absolute (2^-92
/// near x = pi/2, where cos x = -sin r is small), then the polynomials' (tests/kernels_test.cpp,
/// SincosShortMatchesTheReference). Outside the range: not meaningful (callers check the range).
ORIENT_KERNELS_INLINE sincos_result<double> sincos_short_d(double x) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const bool turned = x > 0.78539816339744828;  // pi/4 rounded down: either branch is accurate there
  const double r = pick(turned, (x - 0x1.921fb5444p+0) - 0x1.68c234c4c6629p-39, x);
  const double u = r * r;
  const double s = r + r * u * sin_s_d(u);
  const double h = 0.5 * u;
  const double w = 1.0 - h;
  const double c = w + (((1.0 - w) - h) + u * u * cos_c_d(u));
  return {pick(turned, c, s), pick(turned, -s, c)};
}
/// sincos_short_d for float: the float polynomials of sincos_f, in double, rounded once.
ORIENT_KERNELS_INLINE sincos_result<float> sincos_short_f(float xf) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double x = static_cast<double>(xf);
  const bool turned = x > 0.78539816339744828;
  const double r = pick(turned, (x - 0x1.921fb544p+0) - 0x1.0b4611a626331p-34, x);
  const double u = r * r;
  const double s = sin_poly_f(r, u), c = cos_poly_f(u);
  return {static_cast<float>(pick(turned, c, s)), static_cast<float>(pick(turned, -s, c))};
}
/// sincos_short_f / _d by argument type, for templates. long double has no short kernel: its
/// overload is the general std:: sincos, and sincos_short_covers is false for it.
ORIENT_KERNELS_INLINE sincos_result<float> sincos_short(float x) noexcept { return sincos_short_f(x); }
ORIENT_KERNELS_INLINE sincos_result<double> sincos_short(double x) noexcept { return sincos_short_d(x); }
ORIENT_KERNELS_INLINE sincos_result<long double> sincos_short(long double x) noexcept { return {std::sin(x), std::cos(x)}; }
/// Whether x lies in [sincos_short_min, sincos_short_max] (NaN: false); always false for long double.
template <class T> constexpr bool sincos_short_covers(T x) noexcept {
  if constexpr (std::is_same<T, long double>::value) {
    return false;
  } else {
    return (x >= T(sincos_short_min)) & (x <= T(sincos_short_max));
  }
}
/// Whether a, b and c all do, as one branch for the three (comparisons joined by &: clang warns on &
/// between bool calls).
template <class T> constexpr bool sincos_short_covers(T a, T b, T c) noexcept {
  if constexpr (std::is_same<T, long double>::value) {
    return false;
  } else {
    constexpr T lo = T(sincos_short_min), hi = T(sincos_short_max);
    return (a >= lo) & (a <= hi) & (b >= lo) & (b <= hi) & (c >= lo) & (c <= hi);
  }
}

// ---- atan2 ---------------------------------------------------------------------------------------

/// A(u) for double: atan t = t + t^3 A(t^2), relative error 2^-57.0 on |t| <= tan(pi/8) (1 + 1/64).
ORIENT_KERNELS_INLINE double atan_a_d(double u) noexcept {
  const double u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const double e0 = -0x1.5555555555534p-2 + u * 0x1.999999999424dp-3;
  const double e1 = -0x1.249249221e6bbp-3 + u * 0x1.c71c70ad0686ep-4;
  const double e2 = -0x1.745cf2589c13p-4 + u * 0x1.3b10a3afb2997p-4;
  const double e3 = -0x1.10e673b78e326p-4 + u * 0x1.dec206313a0ap-5;
  const double e4 = -0x1.9b747be811fb8p-5 + u * 0x1.3457dba8938bp-5;
  const double f0 = e0 + u2 * e1, f1 = e2 + u2 * e3, f2 = e4 + u2 * -0x1.1dbee1d151cc2p-6;
  return (f0 + u4 * f1) + u8 * f2;
}
/// A(u) for float (evaluated in double): relative error 2^-35.1.
ORIENT_KERNELS_INLINE double atan_a_f(double u) noexcept {
  const double u2 = u * u;
  return (-0x1.555554ab5e018p-2 + u * 0x1.9999053de187ep-3) +
         u2 * ((-0x1.247c99935ea59p-3 + u * 0x1.c42a380c7957fp-4) + u2 * (-0x1.59e35adf77af3p-4 + u * 0x1.7f1b91f24c159p-5));
}

/// pi/4 = pi4_hi + pi4_lo, pi4_hi with 50 significant bits so that k pi4_hi is exact for k <= 4.
inline constexpr double pi4_hi = 0x1.921fb54442d18p-1;
inline constexpr double pi4_lo = 0x1.1a62633145c07p-55;
inline constexpr double tan_pi_8 = 0x1.a827999fcef32p-2;  // sqrt(2) - 1, rounded

/// atan2 in double arithmetic. `Float` selects the float polynomial (float accuracy, evaluated in
/// double, where no scaling is needed because float inputs cannot overflow double, and no error
/// compensation either). For double, the rounding errors of min - max and min + max are recovered
/// (TwoSum) and fed into atan's first-order term, and k pi/4 + sg t is summed as a double-double,
/// so that the result carries about one rounding of t and one final rounding: the rounding of the
/// division itself is not recovered. Bound, derived: 0.5 ulp for the final rounding, plus t's
/// rounding, 0.5 ulp(t) / (1 + t^2), which is up to 1 ulp of the result where t is just above a
/// power of two and atan t just below it (ulp(t) = 2 ulp(atan t); t in [2^k, 2^k (1 + 4^k / 3))),
/// plus < 0.02 ulp from the polynomial and the double-double sum: 1.52 ulp. Measured 1.47 ulp on
/// the random test sets; fuzz/fuzz_kernels found 1.505 at atan2(-0.0625005273..., 0.99999...9)
/// (t just above 1/16; fuzz/corpus/kernels/repro-atan2-d-1.50488). Recovering the division's
/// rounding as well (its residual by fma or Dekker's product) would remove that term at the cost
/// of a product residual per call.
///
/// Branch-free by construction: min/max (minsd/maxsd), octant bits combined in integers, the
/// mid-range choice as a 0/1 factor (m * v is exact), and one final select for infinities/NaN,
/// whose results are exact multiples of pi/4 computed apart.
template <bool Float> ORIENT_KERNELS_INLINE double atan2_d(double y, double x) noexcept {
  ORIENT_EXACT_ARITHMETIC
  constexpr double inf = std::numeric_limits<double>::infinity();
  double ax = std::fabs(x), ay = std::fabs(y);
  if constexpr (!Float) {
    // Both tiny: the octant tests below would round in the subnormal range (atan2(4, 2 denorm_min)
    // took the wrong reduction, 3400 ulp; fuzz/fuzz_kernels). atan2 is scale-invariant, so such
    // pairs are scaled up by 2^600 (exact). Float inputs are never subnormal in double.
    const double up = pick((ax < 0x1p-900) & (ay < 0x1p-900), 0x1p600, 1.0);
    ax *= up;
    ay *= up;
  }
  const bool swap = ay > ax;                  // octant: angle of (ax, ay) above pi/4
  const double mn = ay < ax ? ay : ax;        // minsd
  const double mx = ay < ax ? ax : ay;        // maxsd
  const bool mid = mn > tan_pi_8 * mx;        // t = mn/mx in (tan(pi/8), 1]: use (t - 1)/(t + 1)
  const bool neg = (low_bits(x) >> 63) != 0;  // signbit(x); std::signbit does not vectorise (GCC 12)
  // angle(ax, ay) = k pi/4 + sg atan(t): (base, sg) = (0, +), (2, -), (2, +), (4, -) below/above the
  // diagonal in the right/left half plane; k = base + (mid ? sg : 0) for the mid shift by pi/4.
  // Small integers, formed without branches and converted once.
  const int sw = static_cast<int>(swap), ng = static_cast<int>(neg), md = static_cast<int>(mid);
  const int sgi = 1 - 2 * (sw ^ ng);
  const int base = 2 * sw + 4 * (ng & (1 - sw));
  const double sg = static_cast<double>(sgi);
  const double k = static_cast<double>(base + md * sgi);
  const double m = static_cast<double>(md);
  const double zero_fix = static_cast<double>(mx == 0.0);  // atan2(+-0, +-0): den = 1, t = 0
  double angle;
  if constexpr (Float) {
    const double num = mn - m * mx;  // mid: mn - mx; else mn
    const double den = mx + m * mn + zero_fix;
    const double t = num / den;
    const double u = t * t;
    const double p = t * u * atan_a_f(u);  // atan t - t
    angle = k * pi4_hi + (sg * t + (sg * p + k * pi4_lo));
  } else {
    // mn + mx must not overflow. A select, not 1 - 0.5 (mx > 2^1020): GCC 12 turns that bool-to-double
    // conversion into a branch for AVX2 targets (not AVX-512), and the loop does not vectorise.
    const double sc = pick(mx > 0x1p1020, 0.5, 1.0);
    const double a = mn * sc, b = mx * sc;
    // a - b = dn + en and a + b = dd + ed exactly (TwoSum).
    const double dn = a - b, dd = a + b;
    const double vn = dn - a, vd = dd - a;
    const double en = (a - (dn - vn)) + (-b - vn);
    const double ed = (a - (dd - vd)) + (b - vd);
    const double num = a - m * b;  // mid: dn; else a
    const double den = b + m * a + zero_fix;
    const double t = num / den;
    const double u = t * t;
    // exact t = t + dt to first order (apart from the division's own rounding); atan' = 1/(1+u).
    const double dt = m * ((en - t * ed) / den * (1.0 - u));
    const double p = t * u * atan_a_d(u) + dt;  // atan(exact t) - t
    const double kh = k * pi4_hi;
    const double st = sg * t;
    const double hi = kh + st;  // Fast2Sum: |kh| >= |st| whenever k != 0
    const double lo = (kh - hi) + st;
    angle = hi + (lo + (sg * p + k * pi4_lo));
  }
  // Infinite or NaN input: both infinite -> the diagonal (k = base + sg), one infinite -> its axis
  // (t = 0, k = base); NaN -> NaN.
  const bool both_inf = mn == inf;
  const double ks = static_cast<double>(base + static_cast<int>(both_inf) * sgi);
  const double special = pick((x != x) | (y != y), x + y, ks * pi4_hi + ks * pi4_lo);
  return std::copysign(pick(!(mx < inf), special, angle), y);
}

// ---- exact products --------------------------------------------------------------------------------

/// c - a b with a b formed exactly: one fma, or without FMA Dekker's product (Veltkamp split of a
/// and b into 26-bit halves; valid for |a|, |b| < 2^995). Where c is within a few ulp of a b, c - p
/// is exact (Sterbenz) and the result is the residual rounded once.
ORIENT_KERNELS_INLINE double product_residual(double c, double a, double b) noexcept {
  ORIENT_EXACT_ARITHMETIC
#if ORIENT_HAS_FMA
  return std::fma(-a, b, c);
#else
  const double ca = 0x1p27 * a + a, cb = 0x1p27 * b + b;
  const double ah = ca - (ca - a), al = a - ah;
  const double bh = cb - (cb - b), bl = b - bh;
  const double p = a * b;
  const double err = ((ah * bh - p) + (ah * bl + al * bh)) + al * bl;
  return (c - p) - err;
#endif
}

// ---- sqrt ----------------------------------------------------------------------------------------

/// sqrt for x >= 0 by Newton's iteration on 1/sqrt, without libm: std::sqrt keeps a call to libm on
/// its errno path (x < 0), which stops GCC and clang from vectorising any loop containing it unless
/// the caller compiles with -fno-math-errno. Branch-free:
///   x is scaled by 2^+-1000 outside [2^-960, 2^960] (exact), y0 = 1/sqrt(x) to 3.4 % by the
///   exponent-halving bit trick (Lomont's constant for double), then Newton y <- y (3/2 - (x/2) y^2),
///   whose relative error e becomes ~(3/2) e^2: 3.4e-2, 1.7e-3, 4.5e-6, 3e-11 after 3 steps (enough for
///   a float input), and 1.4e-21 after 4 (rounding-limited, ~1 ulp). s = x y is then corrected once,
///   s + (y/2)(x - s^2), with x - s^2 formed exactly (fma, or Dekker's product without FMA), which
///   squares the remaining relative error: the double result is then correctly rounded in all of
///   the 2e7 random tests, and so is the float one (a correctly rounded double sqrt rounded to float
///   is the correctly rounded float sqrt: 53 >= 2 * 24 + 2, Figueroa 1995).
/// Special values as IEEE sqrt: +-0 -> +-0, +inf -> +inf, x < 0 or NaN -> NaN.
template <int Steps, bool Correct> ORIENT_KERNELS_INLINE double sqrt_newton(double x) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const bool tiny = x<0x1p-960, huge = x> 0x1p960;
  const double xs = x * pick(tiny, 0x1p1000, pick(huge, 0x1p-1000, 1.0));
  const double back = pick(tiny, 0x1p-500, pick(huge, 0x1p500, 1.0));
  const double hx = 0.5 * xs;
  double y = from_bits(std::uint64_t{0x5fe6eb50c7b537a9} - (low_bits(xs) >> 1));
  for (int i = 0; i < Steps; ++i) y = y * (1.5 - hx * y * y);
  double s = xs * y;
  if constexpr (Correct) s = s + (0.5 * y) * product_residual(xs, s, s);
  const double r = s * back;
  // +-0 (keeps the sign), +inf (Newton gives NaN there), x < 0 -> NaN, NaN -> itself.
  const double special = pick(x < 0.0, std::numeric_limits<double>::quiet_NaN(), x);
  return pick((!(x > 0.0)) | (!(x < std::numeric_limits<double>::infinity())), special, r);
}

/// The square root for code written to vectorise (slerp, to_euler): kernels::sqrt where the target has
/// AVX (-march=native and similar: there the loops vectorise, and std::sqrt's errno call would stop
/// that), std::sqrt otherwise (scalar SSE2 code: one instruction, ~4x faster than the Newton chain).
/// Both are correctly rounded (tests/kernels_test.cpp), so the choice never changes a result.
template <class T> ORIENT_KERNELS_INLINE T loop_sqrt(T x) noexcept {
#if ORIENT_HAS_AVX
  return kernels::sqrt(x);
#else
  return std::sqrt(x);
#endif
}

/// 1.0, as a variable the optimiser cannot see through: atan(x) = atan2(x, one). With a literal 1,
/// GCC threads the constant through the min/max comparison into a branch that blocks vectorisation.
inline double atan_one = 1.0;

// ---- scalar helpers for callers that know their octant / range (slerp's scalar path) ------------

/// tan(pi/8)^2 = 3 - 2 sqrt 2, rounded.
inline constexpr double tan_pi_8_sq = 0x1.5f619980c4337p-3;

/// The reduction choice of atan_first_octant from the squares y2 = y^2, x2 = x^2 (so that it is ready
/// before the square roots are): m = 1 if y2 >= tan(pi/8)^2 x2 (t = y/x in [tan(pi/8), 1]: use
/// (t - 1)/(t + 1)), else 0. Near the tie either choice keeps the reduced argument inside the
/// polynomials' range (tan(pi/8) (1 + 1/64)), so the rounding of the squares does not matter.
/// Formed as arithmetic on the sign of y2 - tan(pi/8)^2 x2: a 0/1 made from a comparison lets GCC 12
/// see m's two values and split the code into a branch, which mispredicts on random angles.
ORIENT_KERNELS_INLINE double first_octant_mid(double y2, double x2) noexcept {
  return 0.5 * (1.0 + std::copysign(1.0, y2 - tan_pi_8_sq * x2));
}

/// atan(y / x) for 0 <= y <= x, 0 < x < 2^1020 (the first octant), in [0, pi/4], with m =
/// first_octant_mid(y^2, x^2): atan2_d with everything the octant fixes removed -- k = m, sg = +1, no
/// sign, swap, zero, infinity or scaling logic. Same reduction, polynomials and (for double) TwoSum
/// compensation as atan2_d, so the same error: float 0.5004 ulp, double 1.52 ulp (atan2_d)
/// (tests/kernels_test.cpp asserts it against the 113-bit reference). Outside that domain the
/// result is unspecified (NaN in gives NaN). For scalar code: about half of atan2_d's instructions.
template <bool Float> ORIENT_KERNELS_INLINE double atan_first_octant(double y, double x, double m) noexcept {
  ORIENT_EXACT_ARITHMETIC
  if constexpr (Float) {
    const double t = (y - m * x) / (x + m * y);
    const double u = t * t;
    return m * pi4_hi + (t + (t * u * atan_a_f(u) + m * pi4_lo));
  } else {
    const double dn = y - x, dd = y + x;  // y - x = dn + en, y + x = dd + ed exactly (TwoSum)
    const double vn = dn - y, vd = dd - y;
    const double en = (y - (dn - vn)) + (-x - vn);
    const double ed = (y - (dd - vd)) + (x - vd);
    const double num = y - m * x, den = x + m * y;
    const double t = num / den;
    const double u = t * t;
    const double dt = m * ((en - t * ed) / den * (1.0 - u));
    const double p = t * u * atan_a_d(u) + dt;
    const double kh = m * pi4_hi;
    const double hi = kh + t;  // Fast2Sum: t in [-tan(pi/8), 0] when kh = pi/4, else kh = 0
    const double lo = (kh - hi) + t;
    return hi + (lo + (p + m * pi4_lo));
  }
}

/// sinc(x) = sin(x)/x for |x| <= sinc_taylor_domain = 1.5708 (pi/2 and a few ulp) by its Taylor series
/// in u = x^2, without range reduction or division: 1 + sum_{k=1..N} (-1)^k u^k / (2k+1)!, the
/// coefficients correctly rounded to double (Python's Fraction -> float), N = 7 for float results,
/// N = 10 for double, evaluated in double by Estrin's scheme (short dependency chains).
/// Truncation: the series alternates with decreasing terms (u <= 2.47 < (2k+2)(2k+3)), so the error
/// is below the first omitted term, u^(N+1)/(2N+3)!: for u <= (pi/2)^2 (1 + 2^-50), 3.9e-12 (float
/// variant: 2^-37.3 relative, 1e-4 ulp of a float) and 8.0e-19 (double: 0.007 ulp of sinc >= 2/pi).
/// Measured (tests/kernels_test.cpp, against long double sin(x)/x): double 1.39 ulp (the rounding of
/// the leading terms, see below), float variant 2^-37.3 relative. For scalar code: one polynomial
/// against sinc_bounded's reduction, quadrant selects and division.
inline constexpr double sinc_taylor_domain = 1.5708;
template <bool Float> ORIENT_KERNELS_INLINE double sinc_taylor(double x) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double u = x * x, u2 = u * u, u4 = u2 * u2;
  if constexpr (Float) {
    const double e0 = -0x1.5555555555555p-3 + u * 0x1.1111111111111p-7;
    const double e1 = -0x1.a01a01a01a01ap-13 + u * 0x1.71de3a556c734p-19;
    const double e2 = -0x1.ae64567f544e4p-26 + u * 0x1.6124613a86d09p-33;
    return 1.0 + u * ((e0 + u2 * e1) + u4 * (e2 + u2 * -0x1.ae7f3e733b81fp-41));
  } else {
    // 1 + (c1 u + u^2 R(u)): the leading terms are summed last, so that only the rounding of c1 u,
    // of the sum and of 1 + sum (together <= 1.05 ulp with c1's own representation error) reach
    // the result; R's rounding is scaled by u^2 R / sinc <= 0.08.
    const double e1 = 0x1.1111111111111p-7 + u * -0x1.a01a01a01a01ap-13;
    const double e2 = 0x1.71de3a556c734p-19 + u * -0x1.ae64567f544e4p-26;
    const double e3 = 0x1.6124613a86d09p-33 + u * -0x1.ae7f3e733b81fp-41;
    const double e4 = 0x1.952c77030ad4ap-49 + u * -0x1.2f49b46814157p-57;
    const double r = ((e1 + u2 * e2) + u4 * (e3 + u2 * e4)) + (u4 * u4) * 0x1.71b8ef6dcf572p-66;
    return 1.0 + (u * -0x1.5555555555555p-3 + u2 * r);
  }
}

// ---- float kernels evaluated in float (batch loops) ----------------------------------------------
// The float kernels above evaluate in double, which halves the lanes of a vectorised loop. These
// two evaluate in float and are for loops whose accuracy statement is an absolute error of a few
// float eps (batch::slerp's weights); each states its own error. Scalar code has no use for them.

/// pi/2 = pi2_c1_f + pi2_c2_f + 6.1e-11: c1 = 1.5625 has 6 significant bits, so n c1 is exact for
/// |n| <= 2^18 and x - n c1 is exact (Sterbenz: x and n c1 differ by < 1%); c2 = pi/2 - c1 rounded.
inline constexpr float pi2_c1_f = 1.5625f;
inline constexpr float pi2_c2_f = 0x1.0fdaa2p-7f;

/// v with its sign flipped where bit 1 of q is set (float).
ORIENT_KERNELS_INLINE float flip_if_bit1(float v, std::uint32_t q) noexcept {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  b ^= (q & 2u) << 30;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

/// sin and cos of a float x, |x| <= 2^18 pi/2, in float arithmetic: n = round(x 2/pi) (by the
/// magic 1.5 2^23, valid for |n| < 2^22), r = (x - n c1) - n c2, then the float kernels' S and C
/// (sin_s_f, cos_poly_f) with their coefficients rounded to float, and the same quadrant logic.
/// Error: the reduction adds |n| (6.1e-11 + 2^-31) to r's half-ulp rounding, so the error is
/// absolute, not relative, near the zeros n pi/2 (n != 0) of the result. Measured (tests/
/// kernels_test.cpp, against double libm, in float eps = 2^-23): 0.87 eps relative for
/// |x| <= pi/4 (n = 0, r = x exactly), 0.77 eps absolute for |x| <= 3.5 (slerp's t A for t in
/// [0, 2]), 0.2 eps |x| beyond: below the rounding of the argument x itself. Beyond |x| = 2^16
/// the rounding of x 2/pi can leave |r| up to pi/4 (1 + 2^-5), slightly past the polynomials'
/// fitted range (1 + 2^-6), which that last figure includes. Outside the domain unspecified;
/// NaN and +-inf give NaN; sin(+-0) = +-0.
ORIENT_KERNELS_INLINE sincos_result<float> sincos_in_float(float x) noexcept {
  ORIENT_EXACT_ARITHMETIC
  constexpr float magic = 0x1.8p23f;
  const float t = x * 0x1.45f306p-1f + magic;
  std::uint32_t n;
  std::memcpy(&n, &t, sizeof n);
#if ORIENT_ASSOCIATIVE_MATH
  // (t - magic) would fold to x 2/pi: t's bits OR'ed with the exponent field of [2^23, 2^24), the
  // binade t lies in, then - magic (round_to_index says why).
  std::uint32_t tb = n | 0x4b000000u;
  float t_kept;
  std::memcpy(&t_kept, &tb, sizeof t_kept);
  const float k = t_kept - magic;
#else
  const float k = t - magic;
#endif
#if ORIENT_UNSCOPED_REASSOCIATION
  const float r = kept(x - k * pi2_c1_f, t) - k * pi2_c2_f;  // |x - k c1| < pi/4 (1 + 2^-5) < t
#else
  const float r = (x - k * pi2_c1_f) - k * pi2_c2_f;
#endif
  const float u = r * r, u2 = u * u;
  const float s_poly = (-0x1.555556p-3f + u * 0x1.111108p-7f) + u2 * (-0x1.a00ed2p-13f + u * 0x1.6ca94ep-19f);
  const float s = r * (1.0f + u * s_poly);  // r * (...) keeps the sign of r = -0
  const float c_poly = (-0.5f + u * 0x1.555556p-5f) + u2 * ((-0x1.6c16b2p-10f + u * 0x1.a00dfep-16f) + u2 * -0x1.23a810p-22f);
  const float c = 1.0f + u * c_poly;
  const bool odd = (n & 1u) != 0;
  return {flip_if_bit1(pick(odd, c, s), n), flip_if_bit1(pick(odd, s, c), n + 1u)};
}

/// atan t for t in [0, 1] (to 1 + 2^-21) without octant reduction, from t and u = t^2 as the caller
/// has them (batch::slerp forms u as a quotient of its own that runs beside t's; neither waits for
/// the other): atan t = t + t u A(u), A a Remez fit over all of u in [0, 1 + 2^-20] written as a
/// polynomial in v = u - 1/2 (tools/kernels/remez.cpp: in u the coefficients alternate in sign and
/// the evaluation measured 1.5 ulp): degree 20 for double, 2^-57.9 relative with the rounded
/// coefficients; degree 9 for float, evaluated in float, 2^-31.2 before rounding the coefficients
/// to float. Estrin's scheme. One polynomial instead of an octant reduction with a division: a
/// shorter dependency chain than atan2's. Measured against long double (tests/kernels_test.cpp,
/// u = t^2 rounded): double 1.21 ulp (1.09 with FMA contraction), float 1.32 ulp (1.17); t u A(u) is
/// at most 21.5 % of atan t, so a u off by a few ulp costs about a fifth of that (+1 ulp for 4 ulp,
/// asserted). NaN in gives NaN.
ORIENT_KERNELS_INLINE double atan_unit_d(double t, double u) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double v = u - 0.5;  // exact for u in [1/4, 1]; below, its rounding is multiplied by u
  const double v2 = v * v, v4 = v2 * v2, v8 = v4 * v4, v16 = v8 * v8;
  const double e0 = -0x1.09615e90afcd2p-2 + v * 0x1.c5e5c41d92f2dp-4;
  const double e1 = -0x1.c10b0d776d024p-5 + v * 0x1.dd5caa4ced335p-6;
  const double e2 = -0x1.08fa5f922aa5p-6 + v * 0x1.2ee0b5ffd8b7fp-7;
  const double e3 = -0x1.618d99ecdcc7p-8 + v * 0x1.a352816b48469p-9;
  const double e4 = -0x1.f7903494cac24p-10 + v * 0x1.316a3a0b56718p-10;
  const double e5 = -0x1.758d07eb6cabfp-11 + v * 0x1.cc132f9cd51d3p-12;
  const double e6 = -0x1.1ced0c6630024p-12 + v * 0x1.6279c8f18ea3cp-13;
  const double e7 = -0x1.bcc884c953f33p-14 + v * 0x1.1ada6b0b1df51p-14;
  const double e8 = -0x1.59650f65603c4p-15 + v * 0x1.7f53db65faecfp-16;
  const double e9 = -0x1.2051819ee5b69p-16 + v * 0x1.22be7c201aa94p-16;
  const double f0 = e0 + v2 * e1, f1 = e2 + v2 * e3, f2 = e4 + v2 * e5, f3 = e6 + v2 * e7, f4 = e8 + v2 * e9;
  const double a = ((f0 + v4 * f1) + v8 * (f2 + v4 * f3)) + v16 * (f4 + v4 * -0x1.2261e6b177975p-17);
  return t + t * u * a;
}
ORIENT_KERNELS_INLINE float atan_unit_f(float t, float u) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const float v = u - 0.5f;
  const float v2 = v * v, v4 = v2 * v2, v8 = v4 * v4;
  const float e0 = -0x1.09615ep-2f + v * 0x1.c5e5cp-4f, e1 = -0x1.c10ae6p-5f + v * 0x1.dd60ep-6f;
  const float e2 = -0x1.090abp-6f + v * 0x1.2e4ff2p-7f, e3 = -0x1.5d64b8p-8f + v * 0x1.af81e8p-9f;
  const float e4 = -0x1.2e3d66p-9f + v * 0x1.23f8fap-10f;
  const float a = ((e0 + v2 * e1) + v4 * (e2 + v2 * e3)) + v8 * e4;
  return t + t * u * a;
}

}  // namespace detail

// Definitions of the functions declared above.

ORIENT_KERNELS_INLINE sincos_result<float> sincos_bounded(float x) noexcept { return detail::sincos_f(x); }
ORIENT_KERNELS_INLINE sincos_result<double> sincos_bounded(double x) noexcept { return detail::sincos_d(x); }

ORIENT_KERNELS_INLINE float sin_bounded(float x) noexcept { return detail::sincos_f(x).sin; }
ORIENT_KERNELS_INLINE double sin_bounded(double x) noexcept { return detail::sincos_d(x).sin; }
ORIENT_KERNELS_INLINE float cos_bounded(float x) noexcept { return detail::sincos_f(x).cos; }
ORIENT_KERNELS_INLINE double cos_bounded(double x) noexcept { return detail::sincos_d(x).cos; }

ORIENT_KERNELS_INLINE sincos_result<float> sincos(float x) noexcept {
  if (!(std::fabs(x) <= sincos_domain<float>)) return {std::sin(x), std::cos(x)};
  return detail::sincos_f(x);
}
ORIENT_KERNELS_INLINE sincos_result<double> sincos(double x) noexcept {
  if (!(std::fabs(x) <= sincos_domain<double>)) return {std::sin(x), std::cos(x)};
  return detail::sincos_d(x);
}

ORIENT_KERNELS_INLINE float sin(float x) noexcept {
  return std::fabs(x) <= sincos_domain<float> ? detail::sincos_f(x).sin : std::sin(x);
}
ORIENT_KERNELS_INLINE double sin(double x) noexcept {
  return std::fabs(x) <= sincos_domain<double> ? detail::sincos_d(x).sin : std::sin(x);
}
ORIENT_KERNELS_INLINE float cos(float x) noexcept {
  return std::fabs(x) <= sincos_domain<float> ? detail::sincos_f(x).cos : std::cos(x);
}
ORIENT_KERNELS_INLINE double cos(double x) noexcept {
  return std::fabs(x) <= sincos_domain<double> ? detail::sincos_d(x).cos : std::cos(x);
}

ORIENT_KERNELS_INLINE float sinc_bounded(float xf) noexcept {
  const double x = static_cast<double>(xf);
  const double ax = std::fabs(x);
  const double small_value = detail::sinc_poly_f(x * x);
  std::uint64_t n;
  const double r = detail::reduce_f(x, n);
  const double u = r * r;
  const double s = detail::quadrant<double>(n, detail::sin_poly_f(r, u), detail::cos_poly_f(u)).sin;
  const double big = s / x;
  const double v = detail::pick(ax < 0.78125, small_value, big);  // 0.78125 < pi/4
  return static_cast<float>(detail::pick(ax == std::numeric_limits<double>::infinity(), 0.0, v));
}
ORIENT_KERNELS_INLINE double sinc_bounded(double x) noexcept {
  ORIENT_EXACT_ARITHMETIC
  const double ax = std::fabs(x);
  const double u = x * x;
  const double small_value = 1.0 + u * detail::sin_s_d(u);
  // Beyond: sin x = H + T unrounded (the quadrant's head and tail), divided without rounding
  // sin x first: q0 ~ H / x, then q0 + ((H - q0 x) + T) / x with H - q0 x formed exactly.
  std::uint64_t n;
  const detail::sincos_parts_d p = detail::sincos_parts_reduced_d(x, n);
  const double head = detail::quadrant<double>(n, p.sin_head, p.cos_head).sin;
  const double tail = detail::quadrant<double>(n, p.sin_tail, p.cos_tail).sin;
  const double inv = 1.0 / x;
  const double q0 = head * inv;
  const double big = q0 + (detail::product_residual(head, q0, x) + tail) * inv;
  const double v = detail::pick(ax < 0.78125, small_value, big);
  return detail::pick(ax == std::numeric_limits<double>::infinity(), 0.0, v);
}
ORIENT_KERNELS_INLINE long double sinc_bounded(long double x) noexcept {
  return x == 0 ? 1.0L : (::orient::detail::is_inf(x) ? 0.0L : std::sin(x) / x);
}

ORIENT_KERNELS_INLINE float atan2(float y, float x) noexcept {
  return static_cast<float>(detail::atan2_d<true>(static_cast<double>(y), static_cast<double>(x)));
}
ORIENT_KERNELS_INLINE double atan2(double y, double x) noexcept { return detail::atan2_d<false>(y, x); }

ORIENT_KERNELS_INLINE float sqrt(float x) noexcept {
  return static_cast<float>(detail::sqrt_newton<3, true>(static_cast<double>(x)));
}
ORIENT_KERNELS_INLINE double sqrt(double x) noexcept { return detail::sqrt_newton<4, true>(x); }

ORIENT_KERNELS_INLINE float atan(float x) noexcept {
  return static_cast<float>(detail::atan2_d<true>(static_cast<double>(x), detail::atan_one));
}
ORIENT_KERNELS_INLINE double atan(double x) noexcept { return detail::atan2_d<false>(x, detail::atan_one); }

}  // namespace kernels
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
