/// \file
/// orient: configuration, assertions and small shared helpers.
///
/// Debug assertions. ORIENT_ASSERT(cond, msg) checks preconditions of the unchecked fast paths (unit
/// quaternions for slerp / nlerp / slerp_fast, unit axes for from_axis_angle); docs/robustness.md lists
/// them. Configuration, decided once, when config.hpp is first included:
///
///   - ORIENT_DISABLE_ASSERTS defined (any value): off.
///   - else ORIENT_ENABLE_ASSERTS defined to 0 or 1: off / on.
///   - else on exactly when NDEBUG is not defined (Debug builds), off in Release builds.
/// When off, ORIENT_ASSERT expands to ((void)0): the condition is not evaluated and costs nothing.
/// When on, a failed condition calls ORIENT_ASSERT_HANDLER(cond_text, msg, file, line) if the user
/// defined that macro before including orient, else prints the message to stderr and calls
/// std::abort(). A user handler may log, count or abort. If it returns, the function continues with
/// the bad input and gives its documented release behaviour for it (tests/assert_test.cpp). It must
/// not throw: every orient function is noexcept, so an exception leaving the handler reaches the
/// noexcept boundary and the program ends in std::terminate (the exception is never seen by the
/// caller). Conditions are written so that NaN input does not fire them (NaN in gives NaN out is
/// documented behaviour, not a precondition violation).
/// ORIENT_ASSERT_UNIT_TOLERANCE (a number, default 2^-10) is the ||q|^2 - 1| beyond which the
/// unit-quaternion assertions fire; see detail::assert_unit_tolerance below.
/// Checked entry points (checked.hpp, checked_*) are the way to validate untrusted data in every build.
#pragma once

#include <limits>
#include <type_traits>

#include "detail/fp_bits.hpp"
#include "detail/platform.hpp"

#if defined(ORIENT_DISABLE_ASSERTS)
#undef ORIENT_ENABLE_ASSERTS
#define ORIENT_ENABLE_ASSERTS 0
#elif !defined(ORIENT_ENABLE_ASSERTS)
#ifdef NDEBUG
#define ORIENT_ENABLE_ASSERTS 0
#else
/// 1 when orient's debug assertions (ORIENT_ASSERT) are on, 0 when off: set by the user to 0 or 1
/// before including orient, else 0 with ORIENT_DISABLE_ASSERTS or NDEBUG defined and 1 otherwise.
#define ORIENT_ENABLE_ASSERTS 1
#endif
#endif

/// The ||q|^2 - 1| beyond which the unit-quaternion assertions fire (detail::assert_unit_tolerance).
#ifndef ORIENT_ASSERT_UNIT_TOLERANCE
#define ORIENT_ASSERT_UNIT_TOLERANCE 0x1p-10
#endif

#if ORIENT_ENABLE_ASSERTS
#ifdef ORIENT_ASSERT_HANDLER
#define ORIENT_ASSERT(cond, msg) ((cond) ? (void)0 : ORIENT_ASSERT_HANDLER(#cond, msg, __FILE__, __LINE__))
#else
#include <cstdio>
#include <cstdlib>
/// Debug assertion of a precondition: when ORIENT_ENABLE_ASSERTS is 1 and `cond` is false, calls
/// ORIENT_ASSERT_HANDLER(cond_text, msg, file, line) if the user defined it, else prints `msg` to
/// stderr and calls std::abort(); when assertions are off, ((void)0) (cond is not evaluated).
#define ORIENT_ASSERT(cond, msg) ((cond) ? (void)0 : ::orient::detail::assert_fail(#cond, msg, __FILE__, __LINE__))
namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace detail {
/// The default handler of a failed ORIENT_ASSERT: message to stderr, then abort.
[[noreturn]] inline void assert_fail(const char* cond, const char* msg, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: orient assertion failed: %s (%s)\n", file, line, msg, cond);
  std::abort();
}
}  // namespace detail
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
#endif
#else
#define ORIENT_ASSERT(cond, msg) ((void)0)
#endif

/// Everything orient declares: value types (vec3, quat, mat3, ...), conversions, interpolation and
/// estimation as free functions, the `checked_` entry points; `orient::batch` holds the
/// structure-of-arrays loops, `orient::kernels` the trigonometric kernels, `orient::tools` the
/// conventions of modelling tools and engines. Conventions: docs/conventions.md. (Every function is
/// declared in a per-build-configuration inline namespace, detail/platform.hpp, that the names here
/// leave out: `orient::slerp` is the name to write.)
namespace orient {

/// Every orient type is templated on a floating-point scalar: float, double or long double.
template <class T> inline constexpr bool is_scalar_v = std::is_floating_point_v<T>;

/// A static_assert, in every orient type, that its scalar T is float, double or long double.
#define ORIENT_REQUIRE_FLOATING_POINT(T) \
  static_assert(::orient::is_scalar_v<T>, "orient types need a floating-point scalar (float, double, long double)")

/// Machine epsilon of T (2^-23 for float, 2^-52 for double), the unit of every error bound.
template <class T> inline constexpr T eps_v = std::numeric_limits<T>::epsilon();

/// pi rounded to T.
template <class T> inline constexpr T pi_v = static_cast<T>(3.141592653589793238462643383279502884L);

inline namespace ORIENT_ISA_NAMESPACE {

/// The configuration this translation unit's orient code was compiled for, which is also the name
/// of its inline namespace (detail/platform.hpp), e.g. "isa_sse41_avx_avx2_fma_bv1". For logs and for checking
/// that translation units built with different flags run their own code. Out of line on purpose:
/// each configuration has its own copy, so a call returns the caller's configuration whatever the
/// link order.
/// \return a static, null-terminated string naming the configuration
ORIENT_NOINLINE inline const char* configuration_name() noexcept { return ORIENT_ISA_CONFIGURATION_STRING; }

namespace detail {

/// -1 for x < 0, else +1 (so +1 for both zeros and for NaN). Used to pick a hemisphere.
template <class T> constexpr T sign_or_one(T x) noexcept { return x < T(0) ? T(-1) : T(1); }

/// The ||q|^2 - 1| beyond which the debug assertions of the unchecked fast paths (slerp, nlerp,
/// slerp_fast) report a non-unit quaternion: ORIENT_ASSERT_UNIT_TOLERANCE, by default 2^-10 = 9.8e-4
/// (|q| within 4.9e-4 of 1), the same for every scalar type. Why that value: the assertion is there
/// to catch quaternions that were never normalised (|q| = 1.01 gives |q|^2 - 1 = 0.0201, |q| = 0.5
/// gives -0.75: 20x and more beyond it), not to demand full precision. Stored data is often
/// quantised: 16-bit components (step 2^-15) leave |q| up to ~3e-5 off 1 (|q|^2 ~6e-5; Magnum, for
/// one, accepts 1 + 5e-6 as normalised), and float data converted to double is up to ~1e-7 off
/// (~5e8 double eps). A tolerance of a few eps aborted debug builds on such data although slerp handles it
/// as documented (its result is then off unit by the same relative amount). Validate precision with
/// checked_unit() (64 eps by default), which is the check for untrusted data in every build.
/// Define ORIENT_ASSERT_UNIT_TOLERANCE before including orient for a different bound (e.g. 1e-6).
template <class T> inline constexpr T assert_unit_tolerance = static_cast<T>(ORIENT_ASSERT_UNIT_TOLERANCE);

template <class T> constexpr T square(T x) noexcept { return x * x; }

/// T itself, in a context where it is not deduced (C++20's std::type_identity). A public function
/// template that takes a value of T (quat<T>, vec3<T>, mat3<T>, euler<T>, ...) and a plain scalar
/// declares the scalar type_identity_t<T>: T then comes from the value alone and the scalar argument
/// converts to it (slerp(qd, qd, 0.5f), 2 * v, q * 2, from_axis_angle(axis_f, 0.5)), instead of a
/// deduction conflict. The conversion is the caller's (its -Wconversion warnings are the caller's).
template <class T> struct type_identity { using type = T; };
template <class T> using type_identity_t = typename type_identity<T>::type;

}  // namespace detail
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
