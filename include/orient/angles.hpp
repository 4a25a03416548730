/// \file
/// orient: plain angle helpers: degree <-> radian conversion and wrapping to [-pi, pi].
///
/// Everything in orient takes radians. deg_to_rad / rad_to_deg are for the edges of a program
/// (user interfaces, file formats); they are constexpr so that constants can be written in degrees:
///
///       constexpr double yaw = orient::deg_to_rad(90.0);
///
/// Bad input (docs/robustness.md): NaN and infinity give NaN from wrap_angle; deg_to_rad and
/// rad_to_deg pass NaN and infinity through (rad_to_deg overflows to inf near the largest finite value).
#pragma once

#include <cmath>
#include <limits>

#include "config.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

namespace detail {
/// pi / 180 and 180 / pi in long double (64-bit significand on x86, else at least double): the
/// product is formed in long double and rounded to T once, so for float and (on x86) double the
/// result is the correctly rounded value in all but rare double-rounding cases, and
/// deg_to_rad(180) == pi_v<T>, deg_to_rad(90) == pi_v<T> / 2 exactly (tested).
inline constexpr long double rad_per_deg = 3.141592653589793238462643383279502884L / 180.0L;
inline constexpr long double deg_per_rad = 180.0L / 3.141592653589793238462643383279502884L;
}  // namespace detail

/// degrees * pi / 180, rounded once to T (see detail::rad_per_deg). constexpr, exact-ish: <= 0.5 ulp
/// plus a possible double rounding (<= 1 ulp in all).
/// \param degrees an angle in degrees (NaN and infinity pass through)
/// \return the angle in radians
template <class T> constexpr T deg_to_rad(T degrees) noexcept {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  return static_cast<T>(static_cast<long double>(degrees) * detail::rad_per_deg);
}

/// radians * 180 / pi, rounded once to T. constexpr, <= 1 ulp.
/// \param radians an angle in radians (NaN and infinity pass through; overflows to inf near the
///        largest finite value)
/// \return the angle in degrees
template <class T> constexpr T rad_to_deg(T radians) noexcept {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  return static_cast<T>(static_cast<long double>(radians) * detail::deg_per_rad);
}

/// The angle congruent to x (mod 2 pi) in [-pi, pi]: x - 2 pi round(x / 2 pi), with 2 pi split in a
/// high and a low part (Cody & Waite) and the high product fused (fma), so the reduction adds no
/// more than about one ulp of the result for |x| up to many thousand turns. wrap_angle(x) == x
/// exactly when |x| <= pi (the T-rounded pi).
/// \param x an angle in radians, any finite value
/// \return the angle in [-pi, pi] congruent to x; NaN for NaN or infinite x
template <class T> inline T wrap_angle(T x) noexcept {
  ORIENT_EXACT_ARITHMETIC  // the Cody-Waite reduction below must round as written
      ORIENT_REQUIRE_FLOATING_POINT(T);
  constexpr long double two_pi_ld = 6.283185307179586476925286766559005768L;
  // 2 pi = hi + lo to about twice T's precision. For 53- and 64-bit significands both parts are
  // literals: lo derived from the 64-bit long double 2 pi had only 11 correct bits, which cost
  // 9 ulp at 2e4 turns (fuzz/fuzz_euler: wrap_angle(-131071.78)).
  constexpr int digits = std::numeric_limits<T>::digits;
  constexpr T two_pi_hi = digits == 53 ? static_cast<T>(0x1.921fb54442d18p+2) : static_cast<T>(two_pi_ld);
  constexpr T two_pi_lo = digits == 53   ? static_cast<T>(0x1.1a62633145c07p-52)
                          : digits == 64 ? static_cast<T>(-0xece675d1fc8f8cbbp-127L)
                                         : static_cast<T>(two_pi_ld - static_cast<long double>(two_pi_hi));
  if (std::abs(x) <= pi_v<T>) return x;
  const T k = std::nearbyint(x / two_pi_hi);
  T r = std::fma(-k, two_pi_hi, x) - k * two_pi_lo;
  // The rounded quotient x / 2pi can cross a half-integer that the exact one does not (its error is
  // half an ulp of |x| / 2pi, 1/128 at 1.4e5 turns in float), making k one off and r up to that many
  // turns beyond +-pi (found by fuzz_euler: float wrap_angle(-886183.625) returned -pi for
  // pi - 0.028). One more period fixes it; r - 2pi_hi is exact (Sterbenz: pi < r < 2 pi_hi).
  if (r > pi_v<T>) r = (r - two_pi_hi) - two_pi_lo;
  if (r < -pi_v<T>) r = (r + two_pi_hi) + two_pi_lo;
  // Rounding can still leave r a hair outside [-pi, pi] when x is an odd multiple of pi.
  if (r > pi_v<T>) r = pi_v<T>;
  if (r < -pi_v<T>) r = -pi_v<T>;
  return r;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
