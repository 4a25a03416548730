// Debug assertions (config.hpp, docs/robustness.md "Debug assertions"): a user-defined
// ORIENT_ASSERT_HANDLER, defined before the first orient include, receives every failed
// precondition of the unchecked fast paths, in any build type once ORIENT_ENABLE_ASSERTS is 1.
// Here the handler counts the failure and keeps the message, then returns, so the function continues
// with its documented release behaviour (ReturningHandlerLetsTheFunctionContinue). It must not
// throw: the functions are noexcept, so an exception would end in std::terminate (config.hpp).
#include <string>

namespace assert_capture {
inline int failures = 0;
inline std::string last_message;
inline std::string last_where;
inline void report(const char* cond, const char* msg, const char* file, int line) {
  ++failures;
  last_message = msg;
  last_where = std::string(file) + ":" + std::to_string(line) + " " + cond;
}
}  // namespace assert_capture

#define ORIENT_ENABLE_ASSERTS 1
#define ORIENT_ASSERT_HANDLER(cond, msg, file, line) ::assert_capture::report(cond, msg, file, line)
#include "functional_support.hpp"

namespace {

using orient::quat;
using orient::vec3;

template <class T> class Asserts : public ::testing::Test {
 protected:
  void SetUp() override { assert_capture::failures = 0; }
};
TYPED_TEST_SUITE(Asserts, ft::AllScalars, ft::ScalarNames);

TYPED_TEST(Asserts, HandlerIsTheOneConfigured) {
  static_assert(ORIENT_ENABLE_ASSERTS == 1, "this test enables the assertions");
  SUCCEED();
}

TYPED_TEST(Asserts, NonUnitAxisIsReported) {
  using T = TypeParam;
  (void)orient::from_axis_angle(vec3<T>{T(1), T(1), T(0)}, T(0.5));
  EXPECT_EQ(assert_capture::failures, 1);
  EXPECT_NE(assert_capture::last_message.find("from_axis_angle"), std::string::npos);
  EXPECT_NE(assert_capture::last_where.find("exp_log.hpp"), std::string::npos) << assert_capture::last_where;
  (void)orient::from_axis_angle(vec3<T>{T(0), T(0), T(0)}, T(0.5));
  EXPECT_EQ(assert_capture::failures, 2);
}

TYPED_TEST(Asserts, NonUnitSlerpInputsAreReported) {
  using T = TypeParam;
  const quat<T> a = quat<T>::identity(), z{T(0), T(0), T(0), T(0)}, two{T(2), T(0), T(0), T(0)};
  const quat<T> b = orient::normalize(quat<T>{T(1), T(2), T(3), T(4)});
  (void)orient::slerp(z, b, T(0.5));
  (void)orient::slerp(a, two, T(0.5));
  (void)orient::slerp_as_given(two, b, T(0.5));
  (void)orient::nlerp(a, z, T(0.5));
  (void)orient::slerp_fast(two, b, T(0.5));
  EXPECT_EQ(assert_capture::failures, 5);
  EXPECT_NE(assert_capture::last_message.find("slerp_fast"), std::string::npos);
}

TYPED_TEST(Asserts, ValidAndNaNInputsAreNotReported) {
  using T = TypeParam;
  const quat<T> a = quat<T>::identity(), b = orient::normalize(quat<T>{T(1), T(2), T(3), T(4)});
  // Unit to 16 eps (far within the tolerance, config.hpp: assert_unit_tolerance, 2^-10 of |q|^2).
  const quat<T> nearly = (T(1) + T(8) * ft::eps<T>)*b;
  (void)orient::slerp(a, nearly, T(0.3));
  (void)orient::nlerp(a, b, T(2));
  (void)orient::slerp_fast(a, b, T(0.7));
  (void)orient::from_axis_angle(orient::normalize(vec3<T>{T(1), T(2), T(3)}), T(4));
  // NaN in gives NaN out: documented behaviour, not a precondition violation.
  const quat<T> n{std::numeric_limits<T>::quiet_NaN(), T(0), T(0), T(0)};
  (void)orient::slerp(n, b, T(0.5));
  (void)orient::from_axis_angle(vec3<T>{std::numeric_limits<T>::quiet_NaN(), T(0), T(0)}, T(1));
  // Curves built from unit keys never trip the assertions of the slerps inside them.
  const orient::bezier_spline<T> c(std::vector<quat<T>>{a, b, orient::normalize(quat<T>{T(-1), T(0.5), T(2), T(0)})});
  ASSERT_TRUE(c.valid());
  for (int i = 0; i <= 20; ++i) EXPECT_TRUE(ft::all_finite(c.evaluate(static_cast<T>(i) / T(10))));
  EXPECT_EQ(assert_capture::failures, 0);
}

// The tolerance (config.hpp, detail::assert_unit_tolerance): 2^-10 of |q|^2 for every type, so that
// quantised data passes and data that was never normalised does not. Regression: a float slerp on
// |q| = 1 + 9e-6 (usual for 16-bit quantised animation data) aborted debug builds under the old
// 64-eps tolerance.
TYPED_TEST(Asserts, QuantisedInputIsNotReported) {
  using T = TypeParam;
  EXPECT_EQ(orient::detail::assert_unit_tolerance<T>, T(0x1p-10));  // the default (ORIENT_ASSERT_UNIT_TOLERANCE unset)
  const quat<T> a = orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)});
  const quat<T> b = orient::normalize(quat<T>{T(0.2), T(0.7), T(-0.5), T(0.1)});
  // The case as reported: |q| = 1 + 9e-6.
  const quat<T> off = (T(1) + T(9e-6)) * b;
  (void)orient::slerp(a, off, T(0.5));
  (void)orient::slerp_as_given(off, a, T(0.25));
  (void)orient::nlerp(a, off, T(0.5));
  (void)orient::slerp_fast(off, a, T(0.5));
  // 16-bit quantisation (components rounded to multiples of 1/32767, as snorm16 stores them):
  // |q| within ~3e-5 of 1.
  ref::rng r(5);
  for (int i = 0; i < 200; ++i) {
    const quat<T> u = r.unit_quat_of<T>();
    const auto q16 = [](T c) { return std::nearbyint(c * T(32767)) / T(32767); };
    const quat<T> q{q16(u.w), q16(u.x), q16(u.y), q16(u.z)};
    (void)orient::slerp(a, q, T(0.3));
    (void)orient::slerp_as_given(q, b, T(0.7));
  }
  // Just inside the tolerance: |q|^2 = 1 + 0.9 * 2^-10.
  (void)orient::slerp(a, std::sqrt(T(1) + T(0.9) * T(0x1p-10)) * b, T(0.5));
  (void)orient::slerp(a, std::sqrt(T(1) - T(0.9) * T(0x1p-10)) * b, T(0.5));
  EXPECT_EQ(assert_capture::failures, 0) << assert_capture::last_where;
}

TYPED_TEST(Asserts, NeverNormalisedInputIsReported) {
  using T = TypeParam;
  const quat<T> a = quat<T>::identity(), b = orient::normalize(quat<T>{T(1), T(2), T(3), T(4)});
  // |q| = 1.01 (|q|^2 - 1 = 0.0201, 20x the tolerance) and |q| = 0.5.
  (void)orient::slerp(a, T(1.01) * b, T(0.5));
  EXPECT_EQ(assert_capture::failures, 1);
  (void)orient::slerp(T(0.5) * a, b, T(0.5));
  EXPECT_EQ(assert_capture::failures, 2);
  (void)orient::nlerp(a, T(1.01) * b, T(0.5));
  (void)orient::slerp_fast(T(0.5) * a, b, T(0.5));
  (void)orient::slerp_as_given(a, T(1.01) * b, T(0.5));
  EXPECT_EQ(assert_capture::failures, 5);
  // Just outside the tolerance: |q|^2 = 1 +- 1.1 * 2^-10.
  (void)orient::slerp(a, std::sqrt(T(1) + T(1.1) * T(0x1p-10)) * b, T(0.5));
  (void)orient::slerp(a, std::sqrt(T(1) - T(1.1) * T(0x1p-10)) * b, T(0.5));
  EXPECT_EQ(assert_capture::failures, 7);
}

// A handler that returns: it is called with the condition, message, file and line, and the function
// goes on to its documented release result for the bad input (the same as with the assertions off,
// tests/assert_off_test.cpp).
TYPED_TEST(Asserts, ReturningHandlerLetsTheFunctionContinue) {
  using T = TypeParam;
  // nlerp with a zero b: normalize((1 - t) a + t 0) = a.
  const quat<T> a = orient::normalize(quat<T>{T(1), T(-2), T(0.5), T(3)}), z{T(0), T(0), T(0), T(0)};
  const quat<T> n = orient::nlerp(a, z, T(0.5));
  EXPECT_EQ(assert_capture::failures, 1);
  EXPECT_NE(assert_capture::last_message.find("nlerp"), std::string::npos);
  EXPECT_NE(assert_capture::last_where.find("slerp.hpp"), std::string::npos) << assert_capture::last_where;
  EXPECT_NE(assert_capture::last_where.find("unit_or_nan"), std::string::npos) << assert_capture::last_where;
  EXPECT_LE(ft::dist(n, a), ft::n_eps<T>(2));
  // from_axis_angle with a zero axis: (cos(angle / 2), 0, 0, 0).
  const quat<T> f = orient::from_axis_angle(vec3<T>{T(0), T(0), T(0)}, T(1));
  EXPECT_EQ(assert_capture::failures, 2);
  EXPECT_LE(std::abs(f.w - std::cos(T(0.5))), ft::eps<T>);
  EXPECT_EQ(f.x, T(0));
  // slerp with a doubled b: the result scales with the inputs (slerp(a, 2b, 1) = 2b exactly).
  const quat<T> b = orient::normalize(quat<T>{T(0.2), T(0.7), T(-0.5), T(0.1)});
  EXPECT_EQ(orient::slerp_as_given(a, T(2) * b, T(1)), T(2) * b);
  EXPECT_EQ(assert_capture::failures, 3);
}

}  // namespace
