// orient: configuration, assertions and small shared helpers.
//
// ORIENT_ASSERT(cond, msg) checks preconditions of the unchecked fast paths (unit quaternions,
// unit axes). It is active when ORIENT_ENABLE_ASSERTS is defined to 1, and by default in builds
// without NDEBUG; define ORIENT_ENABLE_ASSERTS to 0 to silence it. Release builds pay nothing.
// Checked entry points (checked.hpp) are the way to validate untrusted data in every build.
#pragma once

#include <limits>
#include <type_traits>

#ifndef ORIENT_ENABLE_ASSERTS
#  ifdef NDEBUG
#    define ORIENT_ENABLE_ASSERTS 0
#  else
#    define ORIENT_ENABLE_ASSERTS 1
#  endif
#endif

#if ORIENT_ENABLE_ASSERTS
#  include <cassert>
#  define ORIENT_ASSERT(cond, msg) assert((cond) && (msg))
#else
#  define ORIENT_ASSERT(cond, msg) ((void)0)
#endif

namespace orient {

/// Every orient type is templated on a floating-point scalar: float, double or long double.
template <class T>
inline constexpr bool is_scalar_v = std::is_floating_point_v<T>;

#define ORIENT_REQUIRE_FLOATING_POINT(T) \
  static_assert(::orient::is_scalar_v<T>, "orient types need a floating-point scalar (float, double, long double)")

/// Machine epsilon of T (2^-23 for float, 2^-52 for double), the unit of every error bound.
template <class T>
inline constexpr T eps_v = std::numeric_limits<T>::epsilon();

/// pi rounded to T.
template <class T>
inline constexpr T pi_v = static_cast<T>(3.141592653589793238462643383279502884L);

namespace detail {

/// -1 for x < 0, else +1 (so +1 for both zeros and for NaN). Used to pick a hemisphere.
template <class T>
constexpr T sign_or_one(T x) noexcept {
  return x < T(0) ? T(-1) : T(1);
}

template <class T>
constexpr T square(T x) noexcept {
  return x * x;
}

}  // namespace detail
}  // namespace orient
