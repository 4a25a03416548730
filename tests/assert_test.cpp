// Debug assertions (config.hpp, docs/robustness.md "Debug assertions"): a user-defined
// ORIENT_ASSERT_HANDLER, defined before the first orient include, receives every failed
// precondition of the unchecked fast paths, in any build type once ORIENT_ENABLE_ASSERTS is 1.
// Here the handler counts the failure and keeps the message, then returns, so the function continues
// with its documented release behaviour. (It must not throw: the functions are noexcept, so an
// exception would end in std::terminate.)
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
  // Unit to 16 eps (well within the 64-eps tolerance, config.hpp: assert_unit_tolerance).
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

}  // namespace
