// Functional tests of the checked-result machinery (checked.hpp): every status has its own
// description, checked<V> converts to bool exactly when the status is ok, and the checked entry
// points of the foundation agree with their unchecked counterparts on valid input.
#include "functional_support.hpp"

#include <set>
#include <string>

namespace {

using orient::status;

constexpr status kAll[] = {
    status::ok,         status::not_finite, status::zero_norm,  status::not_unit,     status::not_orthonormal,
    status::reflection, status::singular,   status::not_affine, status::unknown_name, status::bad_times};

TEST(Checked, EveryStatusHasADistinctDescription) {
  std::set<std::string> seen;
  for (const status s : kAll) {
    const std::string text = orient::to_string(s);
    EXPECT_FALSE(text.empty());
    EXPECT_NE(text, "unknown status");  // the fallback is only for values outside the enum
    EXPECT_TRUE(seen.insert(text).second) << "duplicate description: " << text;
  }
  EXPECT_EQ(std::string(orient::to_string(status::ok)), "ok");
}

TEST(Checked, ToStringIsConstexpr) {
  constexpr const char* text = orient::to_string(status::reflection);
  static_assert(text[0] != '\0', "to_string must be usable in constant expressions");
  SUCCEED();
}

TEST(Checked, BoolConversionMeansOk) {
  for (const status s : kAll) {
    const orient::checked<int> c{42, s};
    EXPECT_EQ(static_cast<bool>(c), s == status::ok);
    EXPECT_EQ(c.ok(), s == status::ok);
  }
  // explicit operator bool: no accidental arithmetic with a checked value.
  static_assert(!std::is_convertible_v<orient::checked<int>, bool>, "operator bool must be explicit");
  static_assert(std::is_constructible_v<bool, orient::checked<int>>, "but usable in conditions");
}

template <class T> class CheckedEntryPoints : public ::testing::Test {};
TYPED_TEST_SUITE(CheckedEntryPoints, ft::AllScalars, ft::ScalarNames);

TYPED_TEST(CheckedEntryPoints, AgreeWithUncheckedOnValidInput) {
  using T = TypeParam;
  ref::rng r(501);
  for (int n = 0; n < 300; ++n) {
    const orient::quat<T> q = r.unit_quat_of<T>();
    const orient::mat3<T> m = orient::to_mat3(q);
    const auto cq = orient::checked_normalize(q);
    const auto cm = orient::checked_to_quat(m);
    const auto cn = orient::checked_to_quat_nearest(m);
    ASSERT_TRUE(cq && cm && cn);
    EXPECT_EQ(cq.value, orient::normalize(q));
    EXPECT_EQ(cm.value, orient::to_quat(m));
    EXPECT_EQ(cn.value, orient::to_quat_nearest(m));
    const orient::trs<T> x{ft::uniform_vec3<T>(r, -3, 3), q, ft::uniform_vec3<T>(r, 0.5, 2)};
    EXPECT_TRUE(orient::decompose_trs(orient::compose_trs(x)));
  }
}

TYPED_TEST(CheckedEntryPoints, RefusedValuesAreNaNFilled) {
  using T = TypeParam;
  // Documented: a refused value is NaN-filled, so it cannot pass for a valid result if the status
  // is ignored.
  EXPECT_TRUE(ft::all_nan(orient::checked_normalize(orient::quat<T>{T(0), T(0), T(0), T(0)}).value));
  EXPECT_TRUE(ft::all_nan(orient::checked_to_quat(orient::mat3<T>{}).value));
  EXPECT_TRUE(ft::all_nan(orient::checked_to_quat_nearest(T(-1) * orient::mat3<T>::identity()).value));
  const auto d = orient::decompose_trs(orient::mat4<T>{});
  EXPECT_FALSE(d);
  EXPECT_TRUE(std::isnan(d.value.translation.x) && std::isnan(d.value.scale.z) && ft::all_nan(d.value.rotation));
}

}  // namespace
