// Debug assertions switched off (config.hpp, docs/robustness.md "Debug assertions"): with
// ORIENT_DISABLE_ASSERTS defined, ORIENT_ASSERT expands to ((void)0) even when a handler is
// defined and NDEBUG is not: the condition is not evaluated and the handler never called, and the
// fast paths return their documented release behaviour for the violated precondition.
// ORIENT_ASSERT_UNIT_TOLERANCE is set here too (1e-6 instead of the default 2^-10): the tolerance is
// configurable whether or not the assertions are on (detail::unit_or_nan is what they evaluate).
namespace assert_capture {
inline int failures = 0;
inline void report(const char*, const char*, const char*, int) { ++failures; }
}  // namespace assert_capture

#define ORIENT_DISABLE_ASSERTS
#define ORIENT_ENABLE_ASSERTS 1  // ORIENT_DISABLE_ASSERTS wins over this
#define ORIENT_ASSERT_HANDLER(cond, msg, file, line) ::assert_capture::report(cond, msg, file, line)
#define ORIENT_ASSERT_UNIT_TOLERANCE 1e-6
#include "functional_support.hpp"

namespace {

static_assert(ORIENT_ENABLE_ASSERTS == 0, "ORIENT_DISABLE_ASSERTS forces the assertions off");

TEST(AssertsOff, ConditionIsNotEvaluated) {
  int evaluated = 0;
  ORIENT_ASSERT(++evaluated > 100, "never evaluated");
  EXPECT_EQ(evaluated, 0);
  EXPECT_EQ(assert_capture::failures, 0);
}

TEST(AssertsOff, ViolationsTakeTheReleasePath) {
  // A zero axis: the documented release result (cos(angle/2), 0, 0, 0), not unit; no report.
  const orient::quat<double> q = orient::from_axis_angle(orient::vec3<double>{0, 0, 0}, 1.0);
  EXPECT_EQ(q.w, std::cos(0.5));
  EXPECT_EQ(q.x, 0.0);
  const orient::quat<float> s = orient::slerp(orient::quat<float>{0, 0, 0, 0}, orient::quat<float>::identity(), 0.5f);
  EXPECT_TRUE(ft::all_finite(s));
  EXPECT_EQ(assert_capture::failures, 0);
}

TEST(AssertsOff, UnitToleranceIsConfigurable) {
  static_assert(orient::detail::assert_unit_tolerance<double> == 1e-6, "ORIENT_ASSERT_UNIT_TOLERANCE sets it");
  static_assert(orient::detail::assert_unit_tolerance<float> == 1e-6f, "for every scalar type");
  const orient::quat<double> u = orient::normalize(orient::quat<double>{1, 2, 3, 4});
  EXPECT_TRUE(orient::detail::unit_or_nan(std::sqrt(1 + 0.9e-6) * u));
  EXPECT_FALSE(orient::detail::unit_or_nan(std::sqrt(1 + 1.1e-6) * u));
  EXPECT_FALSE(orient::detail::unit_or_nan(std::sqrt(1 - 1.1e-6) * u));
  // 16-bit quantised data (|q| ~ 1 + 2e-5) would be reported with this stricter setting.
  EXPECT_FALSE(orient::detail::unit_or_nan((1 + 2e-5) * u));
}

}  // namespace
