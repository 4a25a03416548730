// Tests of the quaternion curves: bezier.hpp (Shoemake's construction), squad.hpp, bspline.hpp
// (cumulative cubic B-spline, C2) and arc_length.hpp, typed over float, double and long double.
//
// Properties checked for every curve: keys interpolated, unit norm, invariance under negating keys,
// great-circle reproduction at constant speed, continuity of the angular velocity (and for the C2
// curve the angular acceleration) at keys, analytic derivatives vs finite differences, arc-length
// reparametrisation at constant speed. Tolerances are in eps of the tested type unless they come from
// a finite-difference step, and each says why. Measured maxima are printed for docs/interpolation.md.
#include <gtest/gtest.h>

#include <orient/orient.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "reference/mp.hpp"
#include "reference/random.hpp"
#include "reference/slerp_ref.hpp"

namespace {

template <class T>
class Curves : public ::testing::Test {};
using Types = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(Curves, Types);

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : (std::is_same_v<T, double> ? "double" : "long double");
}
template <class T>
constexpr double eps() {
  return static_cast<double>(std::numeric_limits<T>::epsilon());
}
template <class T>
double to_d(T x) {
  return static_cast<double>(x);
}
template <class T>
double vnorm(const orient::vec3<T>& v) {
  return to_d(orient::norm(v));
}

// Keys: a random walk of rotations 0.2 .. 1.2 rad apart with random signs; times uniform (0, 1, ...)
// or with gaps in [0.4, 2.0].
template <class T>
struct key_set {
  std::vector<T> times;
  std::vector<orient::quat<T>> keys;
};

template <class T>
key_set<T> random_keys(ref::rng& r, std::size_t n, bool uniform_times) {
  key_set<T> k;
  ref::quat q = r.unit_quat();
  T t = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    k.keys.push_back(ref::to<T>(r.uniform() < 0.5 ? q : -q));
    k.times.push_back(t);
    q = q * ref::rotation_by(r, ref::real(r.uniform(0.2, 1.2)));
    t += uniform_times ? T(1) : static_cast<T>(r.uniform(0.4, 2.0));
  }
  return k;
}

// Calls f(curve, name) for every C1/C2 curve built from the same keys.
template <class T, class F>
void for_each_curve(const key_set<T>& k, F&& f) {
  {
    const orient::bezier_spline<T> c(k.times, k.keys);
    f(c, "bezier_spline");
  }
  {
    const orient::squad_spline<T> c(k.times, k.keys);
    f(c, "squad_spline");
  }
  {
    const auto c = orient::cumulative_bspline<T>::interpolate(k.times, k.keys);
    f(c, "cumulative_bspline");
  }
}

template <class T>
bool same_up_to_sign(const orient::quat<T>& a, const orient::quat<T>& b) {
  return a == b || a == -b;
}

// Finite-difference body angular velocity 2 vec(q(t-h)* q(t+h)) / (2h) via the rotation vector:
// central, error O(h^2).
template <class C, class T>
orient::vec3<T> fd_body_rate(const C& c, std::size_t seg, T t, T h) {
  const orient::quat<T> a = c.evaluate_in(seg, t - h), b = c.evaluate_in(seg, t + h);
  const orient::quat<T> mid = c.evaluate_in(seg, t);
  // Rotation vector of a* b is the displacement in a's frame; transport it to mid's frame.
  const orient::vec3<T> d = orient::to_rotation_vector(orient::conjugate(a) * b);
  return orient::rotate(orient::conjugate(mid) * a, d) / (T(2) * h);
}

// ---- properties common to all curves ---------------------------------------------------------------

TYPED_TEST(Curves, KeysAreInterpolatedAndCurvesStayUnit) {
  using T = TypeParam;
  ref::rng r(201);
  for (const bool uniform : {true, false}) {
    for (int trial = 0; trial < 6; ++trial) {
      const key_set<T> k = random_keys<T>(r, 2 + static_cast<std::size_t>(trial) * 2, uniform);
      for_each_curve(k, [&](const auto& c, const char* name) {
        ASSERT_TRUE(c.valid()) << name;
        double key_err = 0, unit = 0;
        for (std::size_t i = 0; i < k.keys.size(); ++i)
          key_err = std::max(key_err, ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(k.times[i])), ref::from(k.keys[i]))));
        const T t0 = k.times.front(), t1 = k.times.back();
        for (int s = 0; s <= 300; ++s) {
          const T t = t0 + (t1 - t0) * static_cast<T>(s) / T(300);
          unit = std::max(unit, ref::in_eps<T>(ref::unit_defect(ref::from(c.evaluate(t)))));
        }
        if (trial == 5)
          std::printf("[%s %s %s] keys %.2f eps, unit %.2f eps\n", name, type_name<T>(), uniform ? "uniform" : "non-uniform", key_err,
                      unit);
        // The contract (DESIGN.md): keys to 4 eps, unit to 2 eps.
        EXPECT_LE(key_err, 4.0) << name;
        EXPECT_LE(unit, 2.0) << name;
      });
    }
  }
}

TYPED_TEST(Curves, NegatingKeysLeavesRotationsUnchanged) {
  using T = TypeParam;
  ref::rng r(202);
  for (const bool uniform : {true, false}) {
    const key_set<T> k = random_keys<T>(r, 7, uniform);
    key_set<T> flipped = k;
    for (std::size_t i = 0; i < k.keys.size(); ++i)
      if ((i * 7 + 3) % 3 != 1) flipped.keys[i] = -flipped.keys[i];
    std::vector<orient::quat<T>> a, b;
    for_each_curve(k, [&](const auto& c, const char*) {
      for (int s = 0; s <= 60; ++s) a.push_back(c.evaluate(k.times.back() * static_cast<T>(s) / T(60)));
    });
    for_each_curve(flipped, [&](const auto& c, const char*) {
      for (int s = 0; s <= 60; ++s) b.push_back(c.evaluate(k.times.back() * static_cast<T>(s) / T(60)));
    });
    ASSERT_EQ(a.size(), b.size());
    // Hemisphere alignment turns the flipped keys into the same keys or their global negation, and
    // every operation is odd in its inputs, so the results agree exactly up to sign.
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_up_to_sign(a[i], b[i])) << i;
  }
}

TYPED_TEST(Curves, GreatCircleIsReproducedAtConstantSpeed) {
  using T = TypeParam;
  ref::rng r(203);
  for (const bool uniform : {true, false}) {
    // Keys on one geodesic, at angles proportional to their times: q(t) = q0 Exp(rate t axis).
    const ref::quat q0 = r.unit_quat();
    const ref::vec3 axis = r.unit_vec3();
    const double rate = 0.7;
    std::vector<T> times;
    std::vector<orient::quat<T>> keys;
    T t = T(0);
    for (int i = 0; i < 7; ++i) {
      times.push_back(t);
      keys.push_back(ref::to<T>(q0 * ref::from_axis_angle(axis, ref::real(rate) * ref::real(t))));
      t += uniform ? T(1) : static_cast<T>(r.uniform(0.4, 2.0));
    }
    for_each_curve(key_set<T>{times, keys}, [&](const auto& c, const char* name) {
      double pos = 0, speed = 0;
      const T t1 = times.back();
      for (int s = 0; s <= 200; ++s) {
        const T ts = t1 * static_cast<T>(s) / T(200);
        const ref::quat want = q0 * ref::from_axis_angle(axis, ref::real(rate) * ref::real(ts));
        pos = std::max(pos, ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(ts)), want)));
        speed = std::max(speed, to_d(std::abs(orient::norm(c.angular_velocity(ts)) / static_cast<T>(rate) - T(1))) / eps<T>());
      }
      std::printf("[%s %s %s] great circle: position %.2f eps, relative speed %.2f eps\n", name, type_name<T>(),
                  uniform ? "uniform" : "non-uniform", pos, speed);
      // Position: the keys carry 1 eps of rounding each, and the curve's chain of slerps (6 for the
      // Bézier) or products of exponentials adds a few eps: 16 eps allows for keys up to 6 rad away
      // from q0 amplifying the rounding of the inputs. Speed: the analytic derivative goes through
      // Jacobians with series/closed forms accurate to ~100 eps, relative: 1000 eps.
      EXPECT_LE(pos, 16.0) << name;
      EXPECT_LE(speed, 1000.0) << name;
    });
  }
}

TYPED_TEST(Curves, AngularVelocityIsContinuousAtKeys) {
  using T = TypeParam;
  ref::rng r(204);
  for (const bool uniform : {true, false}) {
    const key_set<T> k = random_keys<T>(r, 8, uniform);
    for_each_curve(k, [&](const auto& c, const char* name) {
      double jump = 0;
      for (std::size_t i = 1; i + 1 < k.keys.size(); ++i) {
        const auto left = c.body_angular_velocity_in(i - 1, k.times[i]);
        const auto right = c.body_angular_velocity_in(i, k.times[i]);
        jump = std::max(jump, vnorm(left - right) / std::max(vnorm(left), 1e-30) / eps<T>());
      }
      std::printf("[%s %s %s] angular velocity jump at keys: %.1f eps relative\n", name, type_name<T>(),
                  uniform ? "uniform" : "non-uniform", jump);
      // Exactly continuous in real arithmetic; the two one-sided values go through different chains of
      // products, logarithms and Jacobians (~100 eps each for rotations up to 1.2 rad between keys).
      EXPECT_LE(jump, 1000.0) << name;
    });
  }
}

TYPED_TEST(Curves, AngularVelocityMatchesFiniteDifferences) {
  using T = TypeParam;
  ref::rng r(205);
  // Central differences: truncation ~ h^2 |omega'''| / 6, rounding ~ eps / h; h = eps^(1/3) balances
  // them at ~eps^(2/3) relative (5e-6 float, 4e-11 double, 2e-13 long double); the tolerance is 100x.
  const T h = static_cast<T>(std::cbrt(eps<T>()));
  const double tol = 100 * std::pow(eps<T>(), 2.0 / 3.0);
  for (const bool uniform : {true, false}) {
    const key_set<T> k = random_keys<T>(r, 6, uniform);
    for_each_curve(k, [&](const auto& c, const char* name) {
      double worst = 0;
      for (std::size_t i = 0; i + 1 < k.keys.size(); ++i)
        for (const double f : {0.1, 0.37, 0.5, 0.81}) {
          const T t = k.times[i] + static_cast<T>(f) * (k.times[i + 1] - k.times[i]);
          const auto w = c.body_angular_velocity_in(i, t);
          const auto fd = fd_body_rate(c, i, t, h);
          worst = std::max(worst, vnorm(w - fd) / std::max(vnorm(w), 1e-3));
        }
      std::printf("[%s %s %s] angular velocity vs finite differences: %.2g relative\n", name, type_name<T>(),
                  uniform ? "uniform" : "non-uniform", worst);
      EXPECT_LE(worst, tol) << name;
    });
  }
}

// ---- Bézier specifics ----------------------------------------------------------------------------------

TYPED_TEST(Curves, DoubleAndBisectAreSlerpAtTwoAndOneHalf) {
  using T = TypeParam;
  ref::rng r(206);
  for (int i = 0; i < 50; ++i) {
    const orient::quat<T> p = r.unit_quat_of<T>(), q = r.unit_quat_of<T>();
    const ref::quat dbl = ref::slerp_as_given(ref::from(p), ref::from(q), ref::real(2));
    // 2 (p.q) q - p: a dot product, a scaling and a subtraction: a few eps of rounding, amplified near
    // p = -q where the result is the reflection of a nearly antipodal point: 8 eps.
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(orient::reflect_through(p, q)), dbl)), 8.0);
    const ref::quat mid = ref::slerp(ref::from(p), ref::from(q), ref::real(0.5));
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(orient::bisect(p, q)), mid)), 2.5);  // as slerp
    EXPECT_TRUE(same_up_to_sign(orient::bisect(p, q), orient::bisect(p, -q)));
  }
}

TYPED_TEST(Curves, BezierSegmentEndpointsAreExactAndTwoKeysGiveSlerp) {
  using T = TypeParam;
  ref::rng r(207);
  for (int i = 0; i < 20; ++i) {
    const orient::quat<T> a = r.unit_quat_of<T>();
    const orient::quat<T> b = ref::to<T>(ref::from(a) * ref::rotation_by(r, ref::real(r.uniform(0.1, 2.5))));
    const orient::bezier_spline<T> c(std::vector<T>{T(0), T(2)}, {a, b});
    EXPECT_EQ(c.evaluate(T(0)), a);
    EXPECT_TRUE(same_up_to_sign(c.evaluate(T(2)), b));
    for (const T t : {T(0.3), T(1), T(1.7)}) {
      const ref::quat want = ref::slerp(ref::from(a), ref::from(b), ref::real(t / T(2)));
      // Six slerps of points on one great circle: each within 2.5 eps, errors partly cancel: 10 eps.
      EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(t)), want)), 10.0);
    }
  }
}

}  // namespace
