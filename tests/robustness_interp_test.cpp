// Bad-input contract, part 3 (docs/robustness.md): slerp.hpp, bezier.hpp, squad.hpp, bspline.hpp,
// arc_length.hpp, curve_support.hpp (checked_keys) and kernels.hpp.
//
// Some rows are precondition violations (non-unit or zero quaternions into slerp) whose release
// behaviour the contract documents; debug builds report them through ORIENT_ASSERT (tested in
// tests/assert_test.cpp). This file tests the release behaviour in every build:
#define ORIENT_ENABLE_ASSERTS 0
#include "robustness_support.hpp"

#include <vector>

namespace {

using orient::quat;
using orient::status;
using orient::vec3;

template <class T> class RobustInterp : public ::testing::Test {};
TYPED_TEST_SUITE(RobustInterp, ft::AllScalars, ft::ScalarNames);

template <class T> quat<T> qa() { return orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)}); }
template <class T> quat<T> qb() { return orient::normalize(quat<T>{T(0.2), T(0.7), T(-0.5), T(0.1)}); }

// ---- slerp.hpp -----------------------------------------------------------------------------------

TYPED_TEST(RobustInterp, SlerpFamilyNaNAndInfiniteT) {
  using T = TypeParam;
  const quat<T> a = qa<T>(), b = qb<T>(), n{rb::nan<T>, T(0), T(0), T(0)};
  for (const T t : {rb::nan<T>, rb::inf<T>, -rb::inf<T>}) {
    EXPECT_TRUE(rb::any_nan(orient::slerp(a, b, t))) << t;
    EXPECT_TRUE(rb::any_nan(orient::slerp_as_given(a, b, t))) << t;
    EXPECT_TRUE(rb::any_nan(orient::nlerp(a, b, t))) << t;
    EXPECT_TRUE(rb::any_nan(orient::slerp_fast(a, b, t))) << t;
  }
  EXPECT_TRUE(rb::any_nan(orient::slerp(n, b, T(0.5))));
  EXPECT_TRUE(rb::any_nan(orient::slerp(a, n, T(0.5))));
  EXPECT_TRUE(rb::any_nan(orient::nlerp(n, b, T(0.5))));
  EXPECT_TRUE(rb::any_nan(orient::slerp_fast(a, n, T(0.5))));
}

TYPED_TEST(RobustInterp, SlerpOutsideUnitIntervalStaysUnit) {
  using T = TypeParam;
  const quat<T> a = qa<T>(), b = qb<T>();
  // slerp / slerp_as_given extrapolate along the great circle: unit for any finite t, also far out
  // (the kernels fall back to std:: beyond their domain).
  // The unit defect grows with |t|: the rounding of t A (A <= pi/2 here; <= pi for slerp_as_given's
  // long arc) is up to |t| A eps / 2, which enters the coefficients; so the bound is 8 eps (the
  // t in [-1, 3] contract, slerp.hpp) plus |t| eps (>= pi/2 |t| eps / 2). Measured: at most
  // 0.26 |t| eps for |t| >= 100 (float, double, long double).
  for (const T t : {T(-1), T(2), T(3), T(-100), T(1e4), T(1e7)}) {
    const long double bound = 8.0L + std::fabs(static_cast<long double>(t));
    EXPECT_LE(rb::unit_defect_eps(orient::slerp(a, b, t)), bound) << t;
    EXPECT_LE(rb::unit_defect_eps(orient::slerp_as_given(a, b, t)), bound) << t;
    // nlerp normalises, so it stays unit for every t (its speed degrades, documented).
    EXPECT_LE(rb::unit_defect_eps(orient::nlerp(a, b, t)), 4.0L) << t;
  }
  // slerp_fast extrapolates its polynomial: finite and unit to a few eps at t = -1, 2, 3 (measured
  // 2-4 eps), but not held to slerp's path there (documented: use slerp to extrapolate).
  for (const T t : {T(-1), T(2), T(3)}) {
    const quat<T> f = orient::slerp_fast(a, b, t);
    EXPECT_TRUE(ft::all_finite(f));
    EXPECT_LE(rb::unit_defect_eps(f), 8.0L) << t;
  }
}

TYPED_TEST(RobustInterp, SlerpNonUnitAndZeroInput) {
  using T = TypeParam;
  const quat<T> a = qa<T>(), b = qb<T>(), z{T(0), T(0), T(0), T(0)};
  // Precondition violation (debug-asserted): a zero input gives a finite quaternion that is not
  // unit (e.g. slerp(0, b, t) = sin(t pi/2) b). Never UB; detectable with checked_unit().
  const quat<T> s = orient::slerp(z, b, T(0.5));
  EXPECT_TRUE(ft::all_finite(s));
  EXPECT_FALSE(orient::checked_unit(s));
  // Antipodal inputs (a . b = -1 for slerp_as_given): ill-conditioned great circle, but finite.
  EXPECT_TRUE(ft::all_finite(orient::slerp_as_given(a, -a, T(0.5))));
  // Non-unit by a scale k: slerp's result is scaled like its inputs (not normalised), nlerp
  // normalises.
  EXPECT_NEAR(static_cast<double>(orient::norm(orient::slerp(T(2) * a, T(2) * b, T(0.5)))), 2.0, 1e-3);
  EXPECT_LE(rb::unit_defect_eps(orient::nlerp(T(2) * a, T(3) * b, T(0.5))), 2.0L);
}

// ---- curves --------------------------------------------------------------------------------------

template <class T> std::vector<quat<T>> some_keys() {
  return {qa<T>(), qb<T>(), orient::normalize(quat<T>{T(0.5), T(0.5), T(0.5), T(-0.5)}),
          orient::normalize(quat<T>{T(-0.1), T(0.3), T(0.9), T(0.2)})};
}

TYPED_TEST(RobustInterp, CurvesRefuseBadTimes) {
  using T = TypeParam;
  const std::vector<quat<T>> keys = some_keys<T>();
  const std::vector<std::vector<T>> bad_times = {
      {},                              // empty
      {T(0), T(1), T(2)},              // count differs
      {T(0), T(2), T(1), T(3)},        // unsorted
      {T(0), T(1), T(1), T(2)},        // repeated
      {T(0), rb::nan<T>, T(2), T(3)},  // NaN
      {T(0), T(1), T(2), rb::inf<T>},  // infinite
  };
  for (const auto& times : bad_times) {
    const orient::bezier_spline<T> bz(times, keys);
    const orient::squad_spline<T> sq(times, keys);
    const auto bs = orient::cumulative_bspline<T>::interpolate(times, keys);
    EXPECT_FALSE(bz.valid() || sq.valid() || bs.valid()) << times.size();
    EXPECT_TRUE(ft::all_nan(bz.evaluate(T(0.5))));
    EXPECT_TRUE(ft::all_nan(sq.evaluate(T(0.5))));
    EXPECT_TRUE(ft::all_nan(bs.evaluate(T(0.5))));
    EXPECT_EQ(orient::checked_keys(times, keys).error, status::bad_times);
  }
  // Fewer than two keys; default-constructed curves.
  const std::vector<quat<T>> one{qa<T>()};
  EXPECT_FALSE(orient::bezier_spline<T>(one).valid());
  EXPECT_FALSE(orient::squad_spline<T>(std::vector<quat<T>>{}).valid());
  EXPECT_FALSE(orient::cumulative_bspline<T>::uniform({qa<T>(), qb<T>(), qa<T>()}).valid());  // < 4 control points
  EXPECT_TRUE(ft::all_nan(orient::bezier_spline<T>().evaluate(T(0))));
  // B-spline knots: decreasing or NaN knots are refused.
  std::vector<T> knots{T(0), T(1), T(2), T(3), T(5), T(4), T(6), T(7)};
  EXPECT_FALSE(orient::cumulative_bspline<T>(knots, keys).valid());
  knots[4] = rb::nan<T>;
  EXPECT_FALSE(orient::cumulative_bspline<T>(knots, keys).valid());
}

TYPED_TEST(RobustInterp, CurvesWithBadKeysAndCheckedKeys) {
  using T = TypeParam;
  const std::vector<T> times{T(0), T(1), T(2), T(3)};
  std::vector<quat<T>> keys = some_keys<T>();
  ASSERT_TRUE(orient::checked_keys(times, keys));
  EXPECT_EQ(orient::checked_keys(times, keys).value, keys.size());
  // A NaN key: the curve is built (only the times are checked) and is NaN near that key;
  // checked_keys refuses it and says which key.
  keys[2].y = rb::nan<T>;
  const orient::bezier_spline<T> bz(times, keys);
  EXPECT_TRUE(bz.valid());
  EXPECT_TRUE(rb::any_nan(bz.evaluate(T(2))));
  const auto c = orient::checked_keys(times, keys);
  EXPECT_EQ(c.error, status::not_finite);
  EXPECT_EQ(c.value, 2u);
  keys = some_keys<T>();
  keys[1] = quat<T>{T(0), T(0), T(0), T(0)};
  EXPECT_EQ(orient::checked_keys(times, keys).error, status::zero_norm);
  keys[1] = T(1.5) * qb<T>();
  const auto nu = orient::checked_keys(times, keys);
  EXPECT_EQ(nu.error, status::not_unit);
  EXPECT_EQ(nu.value, 1u);
  // Evaluation outside the key range is clamped to the end keys; NaN t gives NaN.
  const orient::squad_spline<T> sq(times, some_keys<T>());
  ASSERT_TRUE(sq.valid());
  EXPECT_TRUE(ft::rot_dist(sq.evaluate(T(-10)), some_keys<T>().front()) <= T(2) * ft::eps<T>);
  EXPECT_TRUE(ft::rot_dist(sq.evaluate(T(1e6)), some_keys<T>().back()) <= T(2) * ft::eps<T>);
  EXPECT_TRUE(rb::any_nan(sq.evaluate(rb::nan<T>)));
  const auto bs = orient::cumulative_bspline<T>::interpolate(times, some_keys<T>());
  ASSERT_TRUE(bs.valid());
  EXPECT_TRUE(rb::any_nan(bs.evaluate(rb::nan<T>)));
  EXPECT_TRUE(ft::all_finite(bs.evaluate(T(-1e6))));
}

TYPED_TEST(RobustInterp, ArcLengthOfBadCurves) {
  using T = TypeParam;
  // An invalid curve (no times): the parametrisation is empty, lengths are 0 and evaluation NaN.
  const orient::bezier_spline<T> none;
  const orient::arc_length_parametrization<orient::bezier_spline<T>> a(none);
  EXPECT_EQ(a.total_length(), T(0));
  EXPECT_EQ(a.length_at(T(1)), T(0));
  EXPECT_TRUE(rb::any_nan(a.evaluate(T(0))));
  // A valid curve: s outside [0, total] is clamped, NaN s gives NaN.
  const orient::bezier_spline<T> c(std::vector<T>{T(0), T(1), T(2), T(3)}, some_keys<T>());
  const orient::arc_length_parametrization<orient::bezier_spline<T>> b(c);
  EXPECT_GT(b.total_length(), T(0));
  EXPECT_TRUE(ft::all_finite(b.evaluate(T(-5))));
  EXPECT_TRUE(ft::all_finite(b.evaluate(b.total_length() * T(10))));
  // NaN s and t give NaN (fixed in this change: parameter_at(NaN) returned the start time, so
  // evaluate(NaN) was the first key).
  EXPECT_TRUE(std::isnan(b.parameter_at(rb::nan<T>)));
  EXPECT_TRUE(std::isnan(b.length_at(rb::nan<T>)));
  EXPECT_TRUE(rb::any_nan(b.evaluate(rb::nan<T>)));
}

// ---- kernels.hpp ---------------------------------------------------------------------------------

TYPED_TEST(RobustInterp, KernelsSpecialValues) {
  using T = TypeParam;
  namespace k = orient::kernels;
  for (const T x : {rb::nan<T>, rb::inf<T>, -rb::inf<T>}) {
    EXPECT_TRUE(std::isnan(k::sin(x)) && std::isnan(k::cos(x))) << x;
    EXPECT_TRUE(std::isnan(k::sincos(x).sin) && std::isnan(k::sincos(x).cos)) << x;
  }
  EXPECT_TRUE(std::isnan(k::sinc(rb::nan<T>)));
  EXPECT_EQ(k::sinc(rb::inf<T>), T(0));
  EXPECT_EQ(k::sinc(T(0)), T(1));
  EXPECT_EQ(k::sinc(rb::subnormal<T>), T(1));
  EXPECT_EQ(k::sin(rb::subnormal<T>), rb::subnormal<T>);
  EXPECT_TRUE(std::isnan(k::atan2(rb::nan<T>, T(1))) && std::isnan(k::atan2(T(1), rb::nan<T>)));
  EXPECT_EQ(k::atan2(rb::inf<T>, rb::inf<T>), orient::pi_v<T> / T(4));
  EXPECT_EQ(k::atan2(T(0), T(-1)), orient::pi_v<T>);
  EXPECT_EQ(k::atan2(T(0), T(0)), T(0));
  EXPECT_EQ(k::atan(rb::inf<T>), orient::pi_v<T> / T(2));
  EXPECT_TRUE(std::isnan(k::atan(rb::nan<T>)));
  // Huge finite arguments: the checked functions fall back to std:: (finite, in [-1, 1]).
  const T big = std::numeric_limits<T>::max();
  EXPECT_LE(std::abs(k::sin(big)), T(1));
  EXPECT_LE(std::abs(k::cos(big)), T(1));
  EXPECT_LE(std::abs(k::sinc(big)), T(1));
  EXPECT_EQ(k::atan2(big, big), orient::pi_v<T> / T(4));
  EXPECT_EQ(k::atan2(rb::subnormal<T>, rb::subnormal<T>), orient::pi_v<T> / T(4));
}

}  // namespace
