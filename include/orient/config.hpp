// orient: configuration, assertions and small shared helpers.
//
// Debug assertions. ORIENT_ASSERT(cond, msg) checks preconditions of the unchecked fast paths (unit
// quaternions for slerp / nlerp / slerp_fast, unit axes for from_axis_angle); docs/robustness.md lists
// them. Configuration, decided once, when config.hpp is first included:
//   - ORIENT_DISABLE_ASSERTS defined (any value): off.
//   - else ORIENT_ENABLE_ASSERTS defined to 0 or 1: off / on.
//   - else on exactly when NDEBUG is not defined (Debug builds), off in Release builds.
// When off, ORIENT_ASSERT expands to ((void)0): the condition is not evaluated and costs nothing.
// When on, a failed condition calls ORIENT_ASSERT_HANDLER(cond_text, msg, file, line) if the user
// defined that macro before including orient (it may log, count, throw or abort; if it returns, the
// function continues with the bad input and its documented behaviour), else prints the message to
// stderr and calls std::abort(). Conditions are written so that NaN input does not fire them (NaN in
// gives NaN out is documented behaviour, not a precondition violation).
// Checked entry points (checked.hpp, checked_*) are the way to validate untrusted data in every build.
#pragma once

#include <limits>
#include <type_traits>

#if defined(ORIENT_DISABLE_ASSERTS)
#undef ORIENT_ENABLE_ASSERTS
#define ORIENT_ENABLE_ASSERTS 0
#elif !defined(ORIENT_ENABLE_ASSERTS)
#ifdef NDEBUG
#define ORIENT_ENABLE_ASSERTS 0
#else
#define ORIENT_ENABLE_ASSERTS 1
#endif
#endif

#if ORIENT_ENABLE_ASSERTS
#ifdef ORIENT_ASSERT_HANDLER
#define ORIENT_ASSERT(cond, msg) ((cond) ? (void)0 : ORIENT_ASSERT_HANDLER(#cond, msg, __FILE__, __LINE__))
#else
#include <cstdio>
#include <cstdlib>
#define ORIENT_ASSERT(cond, msg) ((cond) ? (void)0 : ::orient::detail::assert_fail(#cond, msg, __FILE__, __LINE__))
namespace orient {
namespace detail {
/// The default handler of a failed ORIENT_ASSERT: message to stderr, then abort.
[[noreturn]] inline void assert_fail(const char* cond, const char* msg, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: orient assertion failed: %s (%s)\n", file, line, msg, cond);
  std::abort();
}
}  // namespace detail
}  // namespace orient
#endif
#else
#define ORIENT_ASSERT(cond, msg) ((void)0)
#endif

namespace orient {

/// Every orient type is templated on a floating-point scalar: float, double or long double.
template <class T> inline constexpr bool is_scalar_v = std::is_floating_point_v<T>;

#define ORIENT_REQUIRE_FLOATING_POINT(T) \
  static_assert(::orient::is_scalar_v<T>, "orient types need a floating-point scalar (float, double, long double)")

/// Machine epsilon of T (2^-23 for float, 2^-52 for double), the unit of every error bound.
template <class T> inline constexpr T eps_v = std::numeric_limits<T>::epsilon();

/// pi rounded to T.
template <class T> inline constexpr T pi_v = static_cast<T>(3.141592653589793238462643383279502884L);

namespace detail {

/// -1 for x < 0, else +1 (so +1 for both zeros and for NaN). Used to pick a hemisphere.
template <class T> constexpr T sign_or_one(T x) noexcept { return x < T(0) ? T(-1) : T(1); }

/// The |q|^2 (or |axis|^2) distance from 1 beyond which the debug assertions of the unchecked fast
/// paths report a non-unit input: 64 eps, the orthonormality tolerance of checked_to_quat (a product
/// of a few dozen exact rotations stays inside it; a quaternion that was never normalised does not).
template <class T> inline constexpr T assert_unit_tolerance = T(64) * std::numeric_limits<T>::epsilon();

template <class T> constexpr T square(T x) noexcept { return x * x; }

}  // namespace detail
}  // namespace orient
