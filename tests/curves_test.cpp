// Tests of the quaternion curves: bezier.hpp (Shoemake's construction), squad.hpp, bspline.hpp
// (cumulative cubic B-spline, C2) and arc_length.hpp, typed over float, double and long double.
//
// Properties checked for every curve: keys interpolated, unit norm, invariance under negating keys,
// great-circle reproduction at constant speed, continuity of the angular velocity (and for the C2
// curve the angular acceleration) at keys, analytic derivatives vs finite differences, arc-length
// reparametrisation at constant speed. Tolerances are in eps of the tested type unless they come from
// a finite-difference step, and each says why. Measured maxima are printed for docs/interpolation.md.
#include <gtest/gtest.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <orient/orient.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "curve_keys.hpp"
#include "fp_mode.hpp"
#include "matchers.hpp"
#include "reference/mp.hpp"
#include "reference/random.hpp"
#include "reference/slerp_ref.hpp"
#include "scalar_names.hpp"

namespace {

template <class T> class Curves : public ::testing::Test {};
using Types = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(Curves, Types, ft::ScalarNames);

template <class T> constexpr double eps() { return static_cast<double>(std::numeric_limits<T>::epsilon()); }
template <class T> double to_d(T x) { return static_cast<double>(x); }
template <class T> double vnorm(const orient::vec3<T>& v) { return to_d(orient::norm(v)); }

// Keys: random walks and adversarial sequences (tests/curve_keys.hpp).
using curve_keys::adversarial_keys;
using curve_keys::key_set;
using curve_keys::random_keys;

// Calls f(curve, name) for every C1/C2 curve built from the same keys.
template <class T, class F> void for_each_curve(const key_set<T>& k, F&& f) {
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

// Bit for bit in IEEE builds (every step of the curves is odd in the keys' signs); under -ffast-math
// the compiler may contract the two computations differently: within 4 eps there (measured: bisect,
// float, last bits).
template <class T> bool same_up_to_sign(const orient::quat<T>& a, const orient::quat<T>& b) {
  if (a == b || a == -b) return true;
  const T d = std::min(orient::norm(a - b), orient::norm(a + b));
  return orient_test::fast_math && d <= T(4) * std::numeric_limits<T>::epsilon();
}
// a == b in IEEE builds; within 4 eps under -ffast-math (clang -O3 -ffast-math: float slerp(a, b, 0)
// is 1 ulp off a, slerp.hpp).
template <class T> bool same_or_fast_math_close(const orient::quat<T>& a, const orient::quat<T>& b) {
  return a == b || (orient_test::fast_math && orient::norm(a - b) <= T(4) * std::numeric_limits<T>::epsilon());
}

// Finite-difference body angular velocity 2 vec(q(t-h)* q(t+h)) / (2h) via the rotation vector:
// central, error O(h^2).
template <class C, class T> orient::vec3<T> fd_body_rate(const C& c, std::size_t seg, T t, T h) {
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
  std::map<std::string, std::pair<double, double>> worst;  // per curve: keys, unit
  for (const bool uniform : {true, false}) {
    for (int trial = 0; trial < 6; ++trial) {
      const key_set<T> k = random_keys<T>(r, 2 + static_cast<std::size_t>(trial) * 2, uniform);
      for_each_curve(k, [&](const auto& c, const char* name) {
        ASSERT_TRUE(c.valid()) << name;
        const auto key_set_name = [&] {
          return ft::describe("trial", trial, uniform ? "(uniform," : "(non-uniform,", k.keys.size(), "keys)");
        };
        ft::worst_case key_err, unit;
        for (std::size_t i = 0; i < k.keys.size(); ++i)
          key_err.add(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(k.times[i])), ref::from(k.keys[i]))),
                      [&] { return key_set_name() + " " + ft::describe("key", i, "at t", k.times[i]); });
        const T t0 = k.times.front(), t1 = k.times.back();
        for (int s = 0; s <= 300; ++s) {
          const T t = t0 + (t1 - t0) * static_cast<T>(s) / T(300);
          unit.add(ref::in_eps<T>(ref::unit_defect(ref::from(c.evaluate(t)))),
                   [&] { return key_set_name() + " " + ft::describe("t", t); });
        }
        auto& w = worst[name];
        w.first = std::max(w.first, key_err.error);
        w.second = std::max(w.second, unit.error);
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, orient::cumulative_bspline<T>>) {
          // The fitted formula itself at the key times (evaluate() returns the keys there): Newton's
          // residual at rounding level plus two exponentials and two products. Measured <= 3.8 eps on
          // these sets and <= 7.5 eps (float) over 2658 random keys with gap ratios up to 10: 8 eps.
          ASSERT_TRUE(c.converged()) << c.residual();
          ft::worst_case formula;
          for (std::size_t i = 0; i < k.keys.size(); ++i) {
            const std::size_t seg = std::min(i, k.keys.size() - 2);
            formula.add(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate_in(seg, k.times[i])), ref::from(k.keys[i]))),
                        [&] { return key_set_name() + " " + ft::describe("key", i, "at t", k.times[i], "in segment", seg); });
          }
          worst["cumulative_bspline (formula at keys)"].first =
              std::max(worst["cumulative_bspline (formula at keys)"].first, formula.error);
          EXPECT_LE(formula.error, 8.0) << formula;
        }
        // The contract (docs/design.md): keys to 4 eps, unit to 2 eps.
        EXPECT_LE(key_err.error, 4.0) << name << ": " << key_err;
        EXPECT_LE(unit.error, 2.0) << name << ": " << unit;
      });
    }
  }
  for (const auto& [name, w] : worst)
    std::printf("[%s %s] 2-12 keys, uniform and non-uniform times: keys %.2f eps, unit %.2f eps\n", name.c_str(),
                ft::type_name<T>(), w.first, w.second);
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
      ft::worst_case pos, speed;
      const T t1 = times.back();
      for (int s = 0; s <= 200; ++s) {
        const T ts = t1 * static_cast<T>(s) / T(200);
        const ref::quat want = q0 * ref::from_axis_angle(axis, ref::real(rate) * ref::real(ts));
        const auto input = [&] { return ft::describe("t", ts); };
        pos.add(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(ts)), want)), input);
        speed.add(to_d(std::abs(orient::norm(c.angular_velocity(ts)) / static_cast<T>(rate) - T(1))) / eps<T>(), input);
      }
      std::printf("[%s %s %s] great circle: position %.2f eps, relative speed %.2f eps\n", name, ft::type_name<T>(),
                  uniform ? "uniform" : "non-uniform", pos.error, speed.error);
      // Position: the keys carry 1 eps of rounding each, and the curve's chain of slerps (6 for the
      // Bézier) or products of exponentials adds a few eps: 16 eps allows for keys up to 6 rad away
      // from q0 amplifying the rounding of the inputs. Speed: the analytic derivative goes through
      // Jacobians with series/closed forms accurate to ~100 eps, relative: 1000 eps.
      EXPECT_LE(pos.error, 16.0) << name << ": " << pos;
      EXPECT_LE(speed.error, 1000.0) << name << ": " << speed;
    });
  }
}

TYPED_TEST(Curves, AngularVelocityIsContinuousAtKeys) {
  using T = TypeParam;
  ref::rng r(204);
  for (const bool uniform : {true, false}) {
    const key_set<T> k = random_keys<T>(r, 8, uniform);
    for_each_curve(k, [&](const auto& c, const char* name) {
      ft::worst_case jump;
      for (std::size_t i = 1; i + 1 < k.keys.size(); ++i) {
        const auto left = c.body_angular_velocity_in(i - 1, k.times[i]);
        const auto right = c.body_angular_velocity_in(i, k.times[i]);
        jump.add(vnorm(left - right) / std::max(vnorm(left), 1e-30) / eps<T>(),
                 [&] { return ft::describe("key", i, "at t", k.times[i]); });
      }
      std::printf("[%s %s %s] angular velocity jump at keys: %.1f eps relative\n", name, ft::type_name<T>(),
                  uniform ? "uniform" : "non-uniform", jump.error);
      // Exactly continuous in real arithmetic; the two one-sided values go through different chains of
      // products, logarithms and Jacobians (~100 eps each for rotations up to 1.2 rad between keys).
      EXPECT_LE(jump.error, 1000.0) << name << ": " << jump;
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
      ft::worst_case worst;
      for (std::size_t i = 0; i + 1 < k.keys.size(); ++i)
        for (const double f : {0.1, 0.37, 0.5, 0.81}) {
          const T t = k.times[i] + static_cast<T>(f) * (k.times[i + 1] - k.times[i]);
          const auto w = c.body_angular_velocity_in(i, t);
          const auto fd = fd_body_rate(c, i, t, h);
          worst.add(vnorm(w - fd) / std::max(vnorm(w), 1e-3), [&] { return ft::describe("segment", i, "t", t); });
        }
      std::printf("[%s %s %s] angular velocity vs finite differences: %.2g relative\n", name, ft::type_name<T>(),
                  uniform ? "uniform" : "non-uniform", worst.error);
      EXPECT_LE(worst.error, tol) << name << ": " << worst;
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
    EXPECT_TRUE(same_or_fast_math_close(c.evaluate(T(0)), a));
    EXPECT_TRUE(same_up_to_sign(c.evaluate(T(2)), b));
    for (const T t : {T(0.3), T(1), T(1.7)}) {
      const ref::quat want = ref::slerp(ref::from(a), ref::from(b), ref::real(t / T(2)));
      // Six slerps of points on one great circle: each within 2.5 eps, errors partly cancel: 10 eps.
      EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(t)), want)), 10.0);
    }
  }
}

// ---- C2 curve specifics ----------------------------------------------------------------------------

TYPED_TEST(Curves, BsplineAngularAccelerationIsContinuousAndMatchesFiniteDifferences) {
  using T = TypeParam;
  ref::rng r(208);
  const T h = static_cast<T>(std::cbrt(eps<T>()));
  for (const bool uniform : {true, false}) {
    const key_set<T> k = random_keys<T>(r, 8, uniform);
    const auto c = orient::cumulative_bspline<T>::interpolate(k.times, k.keys);
    ASSERT_TRUE(c.valid());
    EXPECT_TRUE(c.converged()) << c.residual();
    double scale = 0;
    ft::worst_case jump, fd;
    for (std::size_t i = 0; i + 1 < k.keys.size(); ++i)
      scale = std::max(scale, vnorm(c.body_angular_acceleration_in(i, k.times[i])));
    for (std::size_t i = 1; i + 1 < k.keys.size(); ++i) {
      const auto left = c.body_angular_acceleration_in(i - 1, k.times[i]);
      const auto right = c.body_angular_acceleration_in(i, k.times[i]);
      jump.add(vnorm(left - right) / scale / eps<T>(), [&] { return ft::describe("key", i, "at t", k.times[i]); });
    }
    for (std::size_t i = 0; i + 1 < k.keys.size(); ++i)
      for (const double f : {0.2, 0.5, 0.7}) {
        const T t = k.times[i] + static_cast<T>(f) * (k.times[i + 1] - k.times[i]);
        // The body acceleration is the time derivative of the body angular velocity.
        const auto d = (c.body_angular_velocity_in(i, t + h) - c.body_angular_velocity_in(i, t - h)) / (T(2) * h);
        fd.add(vnorm(d - c.body_angular_acceleration_in(i, t)) / scale, [&] { return ft::describe("segment", i, "t", t); });
      }
    // Natural end conditions: zero angular acceleration at both ends (Newton's residual ~ eps / gap^2).
    const double end0 = vnorm(c.angular_acceleration(k.times.front())) / scale / eps<T>();
    const double end1 = vnorm(c.angular_acceleration(k.times.back())) / scale / eps<T>();
    std::printf(
        "[cumulative_bspline %s %s] acceleration jump at keys %.1f eps, vs finite differences %.2g, ends %.1f %.1f eps "
        "(relative to max |alpha|), %d Newton iterations\n",
        ft::type_name<T>(), uniform ? "uniform" : "non-uniform", jump.error, fd.error, end0, end1, c.iterations());
    // C2: the one-sided accelerations at a knot come from different spans' basis derivatives and
    // products; exactly equal in real arithmetic, ~10-100 eps apart in floating point.
    EXPECT_LE(jump.error, 1000.0) << jump;
    EXPECT_LE(fd.error, 100 * std::pow(eps<T>(), 2.0 / 3.0)) << fd;  // as for the velocity (central differences)
    EXPECT_LE(end0, 1000.0);
    EXPECT_LE(end1, 1000.0);
  }
}

TYPED_TEST(Curves, BsplineFitOnHarderKeySetsConvergesOrSaysSo) {
  using T = TypeParam;
  // Wider than the other tests: 2-16 keys 0.05-1.5 rad apart, gaps 0.3-3.0 (ratios up to 10).
  int converged = 0, total = 0;
  ft::worst_case formula;
  for (int seed = 0; seed < 60; ++seed) {
    ref::rng r(1000 + static_cast<std::uint64_t>(seed));
    const std::size_t n = 2 + static_cast<std::size_t>(seed % 15);
    const bool uniform = seed % 2 != 0;
    key_set<T> k;
    ref::quat q = r.unit_quat();
    T t = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      k.keys.push_back(ref::to<T>(r.uniform() < 0.5 ? q : -q));
      k.times.push_back(t);
      q = q * ref::rotation_by(r, ref::real(r.uniform(0.05, 1.5)));
      t += uniform ? T(1) : static_cast<T>(r.uniform(0.3, 3.0));
    }
    const auto c = orient::cumulative_bspline<T>::interpolate(k.times, k.keys);
    ++total;
    // converged() must agree with the residual it reports (64 eps is its threshold).
    EXPECT_EQ(c.converged(), c.residual() <= T(64) * std::numeric_limits<T>::epsilon());
    if (!c.converged()) continue;
    ++converged;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t seg = std::min(i, n - 2);
      formula.add(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate_in(seg, k.times[i])), ref::from(k.keys[i]))),
                  [&] { return ft::describe("seed", seed, "key", i, "of", n, "at t", k.times[i]); });
      EXPECT_TRUE(same_up_to_sign(c.evaluate(k.times[i]), k.keys[i]));  // keys returned at the key times
    }
  }
  std::printf("[cumulative_bspline %s] harder key sets: %d of %d fits converged; formula at keys <= %.2f eps\n",
              ft::type_name<T>(), converged, total, formula.error);
  // Measured 297 of 300 over a larger sweep (docs/interpolation.md); 57 of 60 allows for this subset.
  EXPECT_GE(converged, 57);
  // Not the 8 eps of KeysAreInterpolatedAndCurvesStayUnit: with gap ratios up to 10 the fit's Newton
  // system is ill-conditioned, and where it stops at rounding level moves with the last bit of every
  // product and rotation in the residual. Over 900 of these sets (seeds 0-899), four equally accurate
  // roundings of quat_mul and rotate gave worst cases (float / double / long double) 6.4 / 7.2 / 6.5,
  // 7.9 / 8.9 / 6.0, 7.2 / 10.6 / 10.2 and 6.7 / 6.8 / 10.2 eps: 12 eps covers that spread. Still far
  // below the 64 eps of converged(), and evaluate() returns the keys exactly.
  EXPECT_LE(formula.error, 12.0) << formula;
}

TYPED_TEST(Curves, C1CurvesHaveAccelerationJumpsTheC2CurveDoesNot) {
  using T = TypeParam;
  if constexpr (std::is_same_v<T, double>) {
    // A documented contrast, not a defect: Bézier and squad splines are C1; their angular acceleration
    // (finite differences of the analytic velocity on each side of a key) jumps by O(1).
    ref::rng r(209);
    const key_set<T> k = random_keys<T>(r, 6, true);
    const T h = T(1e-5);
    const orient::bezier_spline<T> bz(k.times, k.keys);
    const orient::squad_spline<T> sq(k.times, k.keys);
    const auto bs = orient::cumulative_bspline<T>::interpolate(k.times, k.keys);
    const auto acc_jump = [&](const auto& c, std::size_t i) {
      const auto left = (c.body_angular_velocity_in(i - 1, k.times[i]) - c.body_angular_velocity_in(i - 1, k.times[i] - h)) / h;
      const auto right = (c.body_angular_velocity_in(i, k.times[i] + h) - c.body_angular_velocity_in(i, k.times[i])) / h;
      return vnorm(left - right);
    };
    for (std::size_t i = 1; i + 1 < k.keys.size(); ++i) {
      EXPECT_GT(acc_jump(bz, i), 1e-2);
      EXPECT_GT(acc_jump(sq, i), 1e-2);
      EXPECT_LT(acc_jump(bs, i), 1e-3);  // one-sided differences: O(h) = 1e-5 x |jerk|
    }
  }
}

TYPED_TEST(Curves, UniformBsplineMatchesKimKimShinClosedForm) {
  using T = TypeParam;
  ref::rng r(210);
  std::vector<orient::quat<T>> ctrl;
  ctrl.reserve(6);
  for (int i = 0; i < 6; ++i) ctrl.push_back(r.unit_quat_of<T>());
  const auto c = orient::cumulative_bspline<T>::uniform(ctrl, T(0), T(1));
  ASSERT_TRUE(c.valid());
  ASSERT_EQ(c.segment_count(), 3u);
  ft::worst_case worst;
  for (std::size_t seg = 0; seg < 3; ++seg)
    for (const T u : {T(0), T(0.25), T(0.5), T(0.9)}) {
      // q(u) = p_i Exp(B1 d_{i+1}) Exp(B2 d_{i+2}) Exp(B3 d_{i+3}), docs/algorithms.md.
      const T b1 = (T(5) + T(3) * u - T(3) * u * u + u * u * u) / T(6);
      const T b2 = (T(1) + T(3) * u + T(3) * u * u - T(2) * u * u * u) / T(6);
      const T b3 = u * u * u / T(6);
      const auto d = [&](std::size_t j) { return orient::to_rotation_vector(orient::conjugate(ctrl[j - 1]) * ctrl[j]); };
      const orient::quat<T> want = ctrl[seg] * orient::from_rotation_vector(b1 * d(seg + 1)) *
                                   orient::from_rotation_vector(b2 * d(seg + 2)) * orient::from_rotation_vector(b3 * d(seg + 3));
      worst.add(ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate(static_cast<T>(seg) + u)), ref::from(want))),
                [&] { return ft::describe("segment", seg, "u", u); });
    }
  // Two evaluations of the same product with differently rounded basis values: a few eps each.
  EXPECT_LE(worst.error, 16.0) << worst;
  // Sign of control points is irrelevant (canonical logarithms).
  std::vector<orient::quat<T>> flipped = ctrl;
  flipped[2] = -flipped[2];
  flipped[5] = -flipped[5];
  const auto cf = orient::cumulative_bspline<T>::uniform(flipped, T(0), T(1));
  for (const T t : {T(0), T(0.7), T(1.5), T(2.99)}) EXPECT_TRUE(same_up_to_sign(c.evaluate(t), cf.evaluate(t)));
}

// evaluate() takes the cumulative basis from per-span cubics where they are as accurate as Cox-de
// Boor's recursion, which evaluate_state() still runs: both against the 113-bit value of the same
// formula, p_{k-3} Exp(B~_{k-2} d_{k-2}) Exp(B~_{k-1} d_{k-1}) Exp(B~_k d_k) with the basis by the
// recursion in 113 bits and the d_j from the stored control points, on uniform knots, random
// non-uniform knots, knots with gap ratios of 1e5 and interpolate()'s clamped knots.
TYPED_TEST(Curves, BsplineValueMatchesThe113BitFormula) {
  using T = TypeParam;
  ref::rng r(241);
  std::map<std::string, std::pair<ft::worst_case, ft::worst_case>> worst;  // value path, state path
  const auto check = [&](const orient::cumulative_bspline<T>& c, const std::string& kind) {
    ASSERT_TRUE(c.valid()) << kind;
    const std::vector<T>& u = c.knots();
    const std::vector<orient::quat<T>>& p = c.control_points();
    std::vector<ref::vec3> d(p.size(), ref::vec3{ref::real(0), ref::real(0), ref::real(0)});
    for (std::size_t j = 1; j < p.size(); ++j) {  // the principal (not canonicalised) arc vector, as stored
      const ref::quat g = ref::normalize(ref::conjugate(ref::from(p[j - 1])) * ref::from(p[j]));
      const ref::vec3 v{g.x, g.y, g.z};
      const ref::real vn = ref::norm(v);
      if (vn > 0) d[j] = (2 * atan2(vn, g.w) / vn) * v;  // ref's atan2, by argument-dependent lookup
    }
    const auto exp_of = [](const ref::vec3& v) {  // Exp of a rotation vector, exactly
      const ref::real a = ref::norm(v);
      if (a == 0) return ref::quat{ref::real(1), ref::real(0), ref::real(0), ref::real(0)};
      const ref::real f = sin(a / 2) / a;
      return ref::quat{cos(a / 2), f * v.x, f * v.y, f * v.z};
    };
    const std::vector<T>& times = c.times();
    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
      std::size_t k = 3;
      while (!(u[k] == times[i] && u[k + 1] > u[k])) ++k;
      std::vector<T> ts{times[i], times[i] + (times[i + 1] - times[i]) / T(2)};
      for (int n = 0; n < 12; ++n) ts.push_back(times[i] + (times[i + 1] - times[i]) * static_cast<T>(r.uniform()));
      // Outside the segment (evaluate_in extrapolates its polynomial basis): half angles beyond the
      // short sincos's range take the general one.
      for (const T w : {T(-1.5), T(-0.25), T(1.25), T(2.5)}) ts.push_back(times[i] + (times[i + 1] - times[i]) * w);
      for (const T t : ts) {
        const auto ur = [&](std::size_t m) { return ref::real(u[m]); };
        const ref::real tr(t);
        ref::real nb[4][5];
        for (auto& row : nb)
          for (ref::real& v : row) v = ref::real(0);
        nb[0][3] = ref::real(1);
        for (std::size_t deg = 1; deg <= 3; ++deg)
          for (std::size_t m = k - deg; m <= k; ++m) {
            const std::size_t x = m + 3 - k;
            const ref::real den1 = ur(m + deg) - ur(m), den2 = ur(m + deg + 1) - ur(m + 1);
            nb[deg][x] = (den1 > 0 ? (tr - ur(m)) / den1 * nb[deg - 1][x] : ref::real(0)) +
                         (den2 > 0 ? (ur(m + deg + 1) - tr) / den2 * nb[deg - 1][x + 1] : ref::real(0));
          }
        const ref::real c3 = nb[3][3], c2 = c3 + nb[3][2], c1 = c2 + nb[3][1];
        const ref::quat want = ref::from(p[k - 3]) * exp_of(c1 * d[k - 2]) * exp_of(c2 * d[k - 1]) * exp_of(c3 * d[k]);
        const auto input = [&] { return ft::describe(kind, "segment", i, "t", t); };
        const double e_value = ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate_in(i, t)), want));
        const double e_state = ref::in_eps<T>(ref::rotation_angle(ref::from(c.state_in(i, t).q), want));
        if (t >= times[i] && t <= times[i + 1]) {
          worst[kind].first.add(e_value, input);
          worst[kind].second.add(e_state, input);
        } else {
          // Extrapolated, the basis values grow (|B~| up to ~30 at u = 2.5), and so do the factors'
          // angles and their rounding: in units of eps (1 + sum |B~_j| |d_j|).
          const double size = 1.0 + static_cast<double>(abs(c1) * ref::norm(d[k - 2]) + abs(c2) * ref::norm(d[k - 1]) +
                                                        abs(c3) * ref::norm(d[k]));
          worst["extrapolated"].first.add(e_value / size, input);
          worst["extrapolated"].second.add(e_state / size, input);
        }
      }
    }
  };
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<orient::quat<T>> ctrl;
    ctrl.reserve(9);
    for (int n = 0; n < 9; ++n) ctrl.push_back(r.unit_quat_of<T>());
    check(orient::cumulative_bspline<T>::uniform(ctrl, T(-2), T(0.75)), "uniform knots");
    std::vector<T> knots{T(0)};
    for (std::size_t n = 1; n < ctrl.size() + 4; ++n) knots.push_back(knots.back() + static_cast<T>(r.uniform(0.3, 3.0)));
    check(orient::cumulative_bspline<T>::from_knots(knots, ctrl), "non-uniform knots");
    std::vector<T> wide{T(0)};
    for (std::size_t n = 1; n < ctrl.size() + 4; ++n) wide.push_back(wide.back() + (n % 2 == 0 ? T(1) : T(1e-5)));
    check(orient::cumulative_bspline<T>::from_knots(wide, ctrl), "gap ratios 1e5");
    const key_set<T> k = random_keys<T>(r, 8, trial % 2 == 0);
    check(orient::cumulative_bspline<T>::interpolate(k.times, k.keys), "interpolate (clamped knots)");
  }
  for (auto& [kind, w] : worst) {
    std::printf("[cumulative_bspline %s] %s: evaluate %.2f eps, evaluate_state %.2f eps from the 113-bit formula\n",
                ft::type_name<T>(), kind.c_str(), w.first.error, w.second.error);
    // Measured, evaluate / evaluate_state, worst over the four kinds (float, double, long double):
    // 4.65 / 6.33, 6.09 / 6.14, 5.89 / 5.93 eps: the product of three Exp factors, each within an eps
    // or two, and the basis' rounding; extrapolated, in units of eps (1 + sum |B~_j| |d_j|): 1.86 /
    // 1.93, 3.20 / 2.35, 2.00 / 1.98. Bound 8 (x4 under fast-math) for all.
    EXPECT_LE(w.first.error, 8.0 * orient_test::bound_scale) << kind << ": " << w.first;
    EXPECT_LE(w.second.error, 8.0 * orient_test::bound_scale) << kind << ": " << w.second;
  }
}

// ---- evaluation outside the range, invalid input ---------------------------------------------------------

TYPED_TEST(Curves, OutsideTheKeyRangeEvaluationIsClampedAndBadInputIsReported) {
  using T = TypeParam;
  ref::rng r(211);
  const key_set<T> k = random_keys<T>(r, 5, false);
  for_each_curve(k, [&](const auto& c, const char* name) {
    EXPECT_EQ(c.evaluate(k.times.front() - T(3)), c.evaluate(k.times.front())) << name;
    EXPECT_EQ(c.evaluate(k.times.back() + T(3)), c.evaluate(k.times.back())) << name;
  });
  key_set<T> bad = k;
  bad.times[2] = bad.times[1];  // not strictly increasing
  for_each_curve(bad, [&](const auto& c, const char* name) {
    EXPECT_FALSE(c.valid()) << name;
    EXPECT_TRUE(orient::detail::is_nan(c.evaluate(T(0.5)).w)) << name;  // bits: also under -ffast-math
  });
  key_set<T> one{{T(0)}, {k.keys[0]}};
  for_each_curve(one, [&](const auto& c, const char* name) { EXPECT_FALSE(c.valid()) << name; });
}

TYPED_TEST(Curves, RestingAndRepeatedKeysGiveFiniteCurves) {
  using T = TypeParam;
  ref::rng r(216);
  const orient::quat<T> a = r.unit_quat_of<T>(), b = ref::to<T>(ref::from(a) * ref::rotation_by(r, ref::real(0.8)));
  const std::vector<T> times{T(0), T(1), T(2), T(3), T(4)};
  for (const auto& keys : {std::vector<orient::quat<T>>{a, a, a, a, a}, std::vector<orient::quat<T>>{a, a, b, -b, a}}) {
    const bool resting = keys[2] == a;
    for_each_curve(key_set<T>{times, keys}, [&](const auto& c, const char* name) {
      ASSERT_TRUE(c.valid()) << name;
      for (int s = 0; s <= 40; ++s) {
        const T t = T(4) * static_cast<T>(s) / T(40);
        const orient::quat<T> q = c.evaluate(t);
        const orient::vec3<T> w = c.angular_velocity(t);
        ASSERT_TRUE(orient::detail::is_finite(q.w) && orient::detail::is_finite(w.x) && orient::detail::is_finite(w.y) &&
                    orient::detail::is_finite(w.z))
            << name << " t=" << to_d(t);
        // Keys at rest: the curve stays at the key and the speed is rounding-level. (The Bézier's control
        // points are bisect()/slerp() of equal keys, normalised, so they may differ from the key by ~1 eps:
        // speeds up to ~3 x 3 eps per unit time; squad and the B-spline have exactly zero logarithms.)
        if (resting) {
          EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(q), ref::from(a))), 4.0) << name;
          EXPECT_LE(to_d(orient::norm(w)), 16 * eps<T>()) << name;
        }
      }
      const orient::arc_length_parametrization<std::decay_t<decltype(c)>> al(c);
      if (resting) {
        // The integral of a rounding-level speed over 4 time units.
        EXPECT_LE(to_d(al.total_length()), 64 * eps<T>()) << name;
        EXPECT_EQ(al.parameter_at(T(0.5)), T(4)) << name;  // s beyond the (near-zero) length clamps to the end
      } else {
        EXPECT_GT(al.total_length(), T(1.6)) << name;  // at least 2 x 0.8 rad
      }
    });
  }
}

// ---- arc length ----------------------------------------------------------------------------------------

TYPED_TEST(Curves, ArcLengthReparametrisationHasUnitSpeed) {
  using T = TypeParam;
  ref::rng r(212);
  const key_set<T> k = random_keys<T>(r, 6, false);
  for_each_curve(k, [&](const auto& c, const char* name) {
    const orient::arc_length_parametrization<std::decay_t<decltype(c)>> a(c);
    const T total = a.total_length();
    // Reference length: the sum of rotation angles over many small steps (chords), in 113 bits; chord
    // vs arc differs by O(step^2) relative, ~2e-7 at 5000 steps for these curves.
    ref::real chords = 0;
    const int steps = 5000;
    ref::quat prev = ref::from(c.evaluate(k.times.front()));
    for (int s = 1; s <= steps; ++s) {
      const T t = k.times.front() + (k.times.back() - k.times.front()) * static_cast<T>(s) / static_cast<T>(steps);
      const ref::quat cur = ref::from(c.evaluate(t));
      chords += ref::rotation_angle(prev, cur);
      prev = cur;
    }
    const double length_err = std::abs(static_cast<double>(chords) / to_d(total) - 1);
    // Unit speed follows from (1) s'(t) = sigma(t) and (2) t(s) inverting s(t). (1) by central
    // differences of length_at (smooth in t, unlike t(s), which is steep where the curve is slow);
    // (2) directly. (3) the reparametrised curve turns by ds over a small step ds.
    ft::worst_case deriv_err, inverse_err, step_err;
    const T h = static_cast<T>(std::cbrt(eps<T>()));
    const T ds = total * T(1e-4);
    for (int j = 1; j < 40; ++j) {
      const T s = total * static_cast<T>(j) / T(40);
      const T t = a.parameter_at(s);
      const T sigma = orient::norm(c.angular_velocity(t));
      const T dsdt = (a.length_at(t + h) - a.length_at(t - h)) / (T(2) * h);
      const auto input = [&] { return ft::describe("s", s, "t", t); };
      deriv_err.add(to_d(std::abs(dsdt - sigma) / std::fmax(sigma, T(1))), input);
      inverse_err.add(to_d(std::abs(a.length_at(t) - s)) / to_d(total) / eps<T>(), input);
      const T turned = orient::angle_between(a.evaluate(s), a.evaluate(s + ds));
      step_err.add(to_d(std::abs(turned / ds - T(1))), input);
    }
    std::printf(
        "[%s %s] arc length %.6g rad: vs chord sum %.2g relative; s'(t) - sigma %.2g; s(t(s)) - s %.1f eps; "
        "angle/ds - 1 %.2g\n",
        name, ft::type_name<T>(), to_d(total), length_err, deriv_err.error, inverse_err.error, step_err.error);
    // Chord sum: 2e-7 from the chords, plus float's rounding of the 5000 sampled points: 1e-4 float.
    const double length_tolerance = std::is_same_v<T, float> ? 1e-4 : 1e-6;
    EXPECT_LE(length_err, length_tolerance) << name;
    // Central differences: eps^(2/3) relative, x100.
    EXPECT_LE(deriv_err.error, 100 * std::pow(eps<T>(), 2.0 / 3.0)) << name << ": " << deriv_err;
    // Newton stops within 2 eps of the target length; the quadrature adds its rounding: 16 eps.
    EXPECT_LE(inverse_err.error, 16.0) << name << ": " << inverse_err;
    // The composition: over ds = 1e-4 of the total the chord is shorter than the arc by (ds kappa)^2 / 24
    // relative; near-stops of these random curves have geodesic curvature kappa up to ~50 rad^-1 (measured
    // 1.6e-3 at ds = 1e-3 total), so <= 2e-5: 1e-4. In float the two evaluated points carry ~2 eps of
    // rounding each, i.e. 4 eps / ds ~ 1.3e-3 relative: 3e-3.
    const double step_tolerance = std::is_same_v<T, float> ? 3e-3 : 1e-4;
    EXPECT_LE(step_err.error, step_tolerance) << name << ": " << step_err;
    EXPECT_EQ(a.parameter_at(T(0)), k.times.front());
    EXPECT_EQ(a.parameter_at(total * T(2)), k.times.back());
  });
}

// ---- squad and GLM ---------------------------------------------------------------------------------------

TYPED_TEST(Curves, SquadIntermediateOfConstantAngularVelocityKeysIsTheKeyItself) {
  using T = TypeParam;
  ref::rng r(213);
  for (int i = 0; i < 20; ++i) {
    const ref::quat q0 = r.unit_quat();
    const ref::quat step = ref::rotation_by(r, ref::real(r.uniform(0.1, 1.5)));
    const orient::quat<T> a = ref::to<T>(q0), b = ref::to<T>(q0 * step), c = ref::to<T>(q0 * step * step);
    const orient::quat<T> s = orient::squad_intermediate(a, b, -c);  // sign of a neighbour is irrelevant
    // Log(b* a) + Log(b* c) cancels up to the keys' rounding (1 eps each, amplified by Log): 8 eps.
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(s), ref::from(b))), 8.0);
    EXPECT_LE(ref::in_eps<T>(ref::unit_defect(ref::from(s))), 2.0);
    if constexpr (!std::is_same_v<T, long double>) {
      // GLM 0.9.9.8: intermediate() = exp(-(log(next q^-1) + log(prev q^-1))/4) q, and GLM's exp of the
      // zero quaternion is 0 (not 1), so it returns the zero quaternion exactly (docs/peers.md).
      using G = glm::qua<T, glm::defaultp>;
      const G ga(a.w, a.x, a.y, a.z), gb(b.w, b.x, b.y, b.z), gc(c.w, c.x, c.y, c.z);
      const G gs = glm::intermediate(ga, gb, gc);
      const T glm_norm = glm::length(gs);
      if (i == 0)
        std::printf("[glm::intermediate %s] constant angular velocity keys: |result| = %g\n", ft::type_name<T>(), to_d(glm_norm));
      // Rounding of the keys leaves a log sum of ~eps, whose GLM exp is ~eps-sized: far from unit.
      EXPECT_LT(glm_norm, T(0.5));
    }
  }
}

TYPED_TEST(Curves, SquadIsSignInvariantWhereGlmSquadIsNot) {
  using T = TypeParam;
  ref::rng r(214);
  ft::worst_case glm_worst_mixed, glm_worst_aligned, orient_mixed;
  for (int trial = 0; trial < 30; ++trial) {
    const key_set<T> k = random_keys<T>(r, 4, true);
    const std::vector<orient::quat<T>> q = orient::detail::align_hemispheres(k.keys);
    const orient::quat<T> s1 = orient::squad_intermediate(q[0], q[1], q[2]);
    const orient::quat<T> s2 = orient::squad_intermediate(q[1], q[2], q[3]);
    // Mixed signs: the second key negated (the same rotation).
    const orient::quat<T> q2m = -q[2];
    for (const T h : {T(0.2), T(0.5), T(0.8)}) {
      const orient::quat<T> want = orient::squad(q[1], q[2], s1, s2, h);
      const auto input = [&] { return ft::describe("keys", q[1], q[2], "h", h); };
      orient_mixed.add(to_d(orient::angle_between(orient::squad(q[1], q2m, s1, -s2, h), want)), input);
      if constexpr (!std::is_same_v<T, long double>) {
        using G = glm::qua<T, glm::defaultp>;
        const auto g = [](const orient::quat<T>& x) { return G(x.w, x.x, x.y, x.z); };
        const auto back = [](const G& x) { return orient::quat<T>{x.w, x.x, x.y, x.z}; };
        glm_worst_aligned.add(to_d(orient::angle_between(back(glm::squad(g(q[1]), g(q[2]), g(s1), g(s2), h)), want)), input);
        glm_worst_mixed.add(to_d(orient::angle_between(back(glm::squad(g(q[1]), g(q2m), g(s1), g(s2), h)), want)), input);
      }
    }
  }
  if (!std::is_same_v<T, long double>)
    std::printf("[squad %s] mixed-sign keys: orient %.2g rad; glm::squad aligned %.2g rad, mixed %.3g rad\n", ft::type_name<T>(),
                orient_mixed.error, glm_worst_aligned.error, glm_worst_mixed.error);
  // orient: every slerp is shortest-arc and exactly odd in its inputs: the same rotation bit for bit
  // (under -ffast-math within 4 eps: the compiler may contract the two chains differently).
  if (orient_test::fast_math)
    EXPECT_LE(orient_mixed.error, 4 * eps<T>()) << orient_mixed;
  else
    EXPECT_EQ(orient_mixed.error, 0.0) << orient_mixed;
  if constexpr (!std::is_same_v<T, long double>) {
    EXPECT_LE(glm_worst_aligned.error, 64 * eps<T>()) << glm_worst_aligned;  // GLM agrees when the caller aligned the keys
    EXPECT_GT(glm_worst_mixed.error, 1.0) << glm_worst_mixed;  // and takes the long way round when not (docs/peers.md)
  }
}

TYPED_TEST(Curves, SquadSplineWithUniformTimesUsesShoemakesIntermediates) {
  using T = TypeParam;
  ref::rng r(215);
  const key_set<T> k = random_keys<T>(r, 6, true);
  const orient::squad_spline<T> c(k.times, k.keys);
  const std::vector<orient::quat<T>> q = orient::detail::align_hemispheres(k.keys);
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    const orient::quat<T> s = orient::squad_intermediate(q[i - 1], q[i], q[i + 1]);
    // Equal gaps: both one-sided control points reduce to Shoemake's; different rounding paths: 16 eps.
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(c.control_after(i)), ref::from(s))), 16.0);
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(c.control_before(i)), ref::from(s))), 16.0);
  }
}

// ---- precomputed fixed-end slerps (bezier_spline / squad_spline evaluation) ------------------------

// Key sets for the precomputed evaluation: random walks, and adversarial sequences (identical
// consecutive keys, keys negated and 1e-7 rad apart, 180-degree segments, 1e-8 rad segments).
template <class T> std::vector<key_set<T>> precompute_key_sets(ref::rng& r) {
  std::vector<key_set<T>> sets;
  for (const bool uniform : {true, false})
    for (int trial = 0; trial < 4; ++trial) sets.push_back(random_keys<T>(r, 3 + static_cast<std::size_t>(trial) * 3, uniform));
  for (int trial = 0; trial < 8; ++trial) sets.push_back(adversarial_keys<T>(r, trial));
  return sets;
}

// The 113-bit value of a slerp chain link: the fixed-end slerps take the end's sign as orient does
// (same_hemisphere in T: at 180 degrees both arcs are shortest, and the curve takes that one).
template <class T> ref::quat ref_fixed_slerp(const orient::quat<T>& a, const orient::quat<T>& b, const ref::real& u) {
  return ref::slerp_as_given(ref::from(a), ref::from(orient::same_hemisphere(a, b)), u);
}

// evaluate() (precomputed level-1 slerps) against the previous evaluation (bezier_point / squad of
// the same control points, six / three full slerps) and against the 113-bit chain of the same
// control points, at segment ends and inside; and the endpoint and NaN rules.
TYPED_TEST(Curves, PrecomputedEvaluationMatchesTheFullChain) {
  using T = TypeParam;
  ref::rng r(231);
  std::map<std::string, ft::worst_case> vs_old, vs_ref_new, vs_ref_old, unit;
  // Whether a and b are within rounding of 180 degrees apart (|a . b| <= 8 eps).
  const auto at_tie = [](const orient::quat<T>& a, const orient::quat<T>& b) {
    return std::fabs(orient::dot(a, b)) <= T(8) * std::numeric_limits<T>::epsilon();
  };
  int ties_skipped = 0;
  for (const key_set<T>& k : precompute_key_sets<T>(r)) {
    const orient::bezier_spline<T> bz(k.times, k.keys);
    const orient::squad_spline<T> sq(k.times, k.keys);
    ASSERT_TRUE(bz.valid() && sq.valid());
    // The aligned keys (at exactly 180 degrees, dot == 0, the sign of the start decides the arc).
    const std::vector<orient::quat<T>>& kk = sq.keys();
    for (std::size_t i = 0; i + 1 < k.times.size(); ++i) {
      const T t0 = k.times[i], t1 = k.times[i + 1];
      std::vector<T> ts{t0, t1};
      for (int j = 0; j < 24; ++j) ts.push_back(t0 + (t1 - t0) * static_cast<T>(r.uniform()));
      for (const T t : ts) {
        const T u = orient::detail::segment_fraction(t, t0, t1);
        const auto input = [&] { return ft::describe("segment", i, "of", k.keys.size() - 1, "u", u, "keys", kk[i], kk[i + 1]); };
        const orient::bezier_segment<T> s = bz.segment(i);
        const orient::quat<T> b_new = bz.evaluate_in(i, t), b_old = s.evaluate(u);
        const ref::real ur(u);
        const ref::quat b01 = ref_fixed_slerp(s.p0, s.p1, ur), b12 = ref_fixed_slerp(s.p1, s.p2, ur),
                        b23 = ref_fixed_slerp(s.p2, s.p3, ur);
        const ref::quat b_ref = ref::slerp(ref::slerp(b01, b12, ur), ref::slerp(b12, b23, ur), ur);
        const orient::quat<T> c1 = sq.control_after(i), c2 = sq.control_before(i + 1);
        const orient::quat<T> q_new = sq.evaluate_in(i, t), q_old = orient::squad(kk[i], kk[i + 1], c1, c2, u);
        const ref::quat q_ref = ref::slerp(ref_fixed_slerp(kk[i], kk[i + 1], ur), ref_fixed_slerp(c1, c2, ur), 2 * ur * (1 - ur));
        vs_ref_new["bezier_spline"].add(ref::in_eps<T>(ref::rotation_angle(ref::from(b_new), b_ref)), input);
        vs_ref_new["squad_spline"].add(ref::in_eps<T>(ref::rotation_angle(ref::from(q_new), q_ref)), input);
        vs_old["bezier_spline"].add(ref::in_eps<T>(ref::rotation_angle(ref::from(b_new), ref::from(b_old))), input);
        vs_ref_old["bezier_spline"].add(ref::in_eps<T>(ref::rotation_angle(ref::from(b_old), b_ref)), input);
        // The full squad chain at a 180-degree segment (keys or inner controls with a . b == 0, both
        // arcs equally short): its slerps pick the arc by the sign of a dot product that rounds to
        // zero, which -ffast-math may evaluate with another rounding or sign of zero (clang -O3
        // -march=native -ffast-math, double: the other arc, ~1.7 rad away, on one such segment).
        // There it is not compared under fast-math; the precomputed path, which fixes the arc at
        // construction in wider precision, is compared with the 113-bit chain everywhere.
        if (!(orient_test::fast_math && (at_tie(kk[i], kk[i + 1]) || at_tie(c1, c2)))) {
          vs_old["squad_spline"].add(ref::in_eps<T>(ref::rotation_angle(ref::from(q_new), ref::from(q_old))), input);
          vs_ref_old["squad_spline"].add(ref::in_eps<T>(ref::rotation_angle(ref::from(q_old), q_ref)), input);
        } else {
          ++ties_skipped;
        }
        unit["bezier_spline"].add(ref::in_eps<T>(ref::unit_defect(ref::from(b_new))), input);
        unit["squad_spline"].add(ref::in_eps<T>(ref::unit_defect(ref::from(q_new))), input);
        // The segment's ends, bit for bit as the full chain: its first key at u = 0, its last (up to
        // sign) at u = 1.
        if (u == T(0)) {
          EXPECT_TRUE(same_or_fast_math_close(b_new, b_old)) << input();
          EXPECT_TRUE(same_or_fast_math_close(q_new, q_old)) << input();
          EXPECT_TRUE(same_or_fast_math_close(b_new, kk[i])) << input();
        }
        if (u == T(1)) {
          EXPECT_TRUE(same_up_to_sign(b_new, b_old)) << input();
          EXPECT_TRUE(same_up_to_sign(q_new, q_old)) << input();
          EXPECT_TRUE(same_up_to_sign(b_new, k.keys[i + 1])) << input();
        }
      }
    }
    // Through evaluate(): the keys themselves at the key times (segment boundaries).
    for (std::size_t i = 0; i < k.keys.size(); ++i) {
      EXPECT_TRUE(same_up_to_sign(bz.evaluate(k.times[i]), k.keys[i])) << i;
      EXPECT_TRUE(same_up_to_sign(sq.evaluate(k.times[i]), k.keys[i])) << i;
    }
    if (!orient_test::finite_math_only) {
      EXPECT_TRUE(orient::detail::is_nan(bz.evaluate(std::numeric_limits<T>::quiet_NaN()).w));
      EXPECT_TRUE(orient::detail::is_nan(sq.evaluate(std::numeric_limits<T>::quiet_NaN()).w));
    }
  }
  for (const char* name : {"bezier_spline", "squad_spline"})
    std::printf(
        "[%s %s] precomputed vs full chain %.2f eps; vs 113-bit chain: precomputed %.2f, full chain %.2f eps; unit %.2f eps\n",
        name, ft::type_name<T>(), vs_old[name].error, vs_ref_new[name].error, vs_ref_old[name].error, unit[name].error);
  if (orient_test::fast_math)
    std::printf("[%s] full squad chain not compared at %d samples of 180-degree segments\n", ft::type_name<T>(), ties_skipped);
  for (const char* name : {"bezier_spline", "squad_spline"}) {
    // The 113-bit chain of the same control points: the full chain measured 1.67 / 2.01 / 2.30 eps
    // (Bezier, float / double / long double) and 1.33 / 2.92 / 2.10 (squad), the precomputed one
    // 1.67 / 2.19 / 2.34 and 1.33 / 2.92 / 2.97 (-ffast-math: 2.97 / 3.22 / 2.91, 2.13 / 3.24 / 2.94):
    // one bound for both, 4 eps (x4 under fast-math).
    // Between the two: the sum, 8 eps.
    EXPECT_LE(vs_ref_new[name].error, 4.0 * orient_test::bound_scale) << name << ": " << vs_ref_new[name];
    EXPECT_LE(vs_ref_old[name].error, 4.0 * orient_test::bound_scale) << name << ": " << vs_ref_old[name];
    EXPECT_LE(vs_old[name].error, 8.0 * orient_test::bound_scale) << name << ": " << vs_old[name];
    EXPECT_LE(unit[name].error, 2.0) << name << ": " << unit[name];
  }
}

// evaluate_in outside the segment (u < 0, u > 1) extrapolates: the precomputed arcs take their
// sincos form there, the full chain slerp's extrapolation; both against the 113-bit chain.
TYPED_TEST(Curves, PrecomputedEvaluationExtrapolatesLikeTheFullChain) {
  using T = TypeParam;
  ref::rng r(233);
  ft::worst_case b_new, b_old, q_new, q_old;
  for (int trial = 0; trial < 6; ++trial) {
    const key_set<T> k = random_keys<T>(r, 6, trial % 2 == 0);
    const orient::bezier_spline<T> bz(k.times, k.keys);
    const orient::squad_spline<T> sq(k.times, k.keys);
    const std::vector<orient::quat<T>>& kk = sq.keys();
    for (std::size_t i = 0; i + 1 < kk.size(); ++i)
      for (const T u : {T(-0.5), T(-0.125), T(1.125), T(1.5), T(2)}) {
        const T t = k.times[i] + u * (k.times[i + 1] - k.times[i]);
        const T uu = orient::detail::segment_fraction(t, k.times[i], k.times[i + 1]);
        const ref::real ur(uu);
        const auto input = [&] { return ft::describe("trial", trial, "segment", i, "u", uu); };
        const orient::bezier_segment<T> s = bz.segment(i);
        const ref::quat b01 = ref_fixed_slerp(s.p0, s.p1, ur), b12 = ref_fixed_slerp(s.p1, s.p2, ur),
                        b23 = ref_fixed_slerp(s.p2, s.p3, ur);
        const ref::quat b_ref = ref::slerp(ref::slerp(b01, b12, ur), ref::slerp(b12, b23, ur), ur);
        const orient::quat<T> c1 = sq.control_after(i), c2 = sq.control_before(i + 1);
        const ref::quat q_ref = ref::slerp(ref_fixed_slerp(kk[i], kk[i + 1], ur), ref_fixed_slerp(c1, c2, ur), 2 * ur * (1 - ur));
        // Per unit of slerp's extrapolation bound (4 + 8 |u|) eps.
        const double scale = 4.0 + 8.0 * std::abs(to_d(uu));
        b_new.add(ref::in_eps<T>(ref::rotation_angle(ref::from(bz.evaluate_in(i, t)), b_ref)) / scale, input);
        b_old.add(ref::in_eps<T>(ref::rotation_angle(ref::from(s.evaluate(uu)), b_ref)) / scale, input);
        q_new.add(ref::in_eps<T>(ref::rotation_angle(ref::from(sq.evaluate_in(i, t)), q_ref)) / scale, input);
        q_old.add(ref::in_eps<T>(ref::rotation_angle(ref::from(orient::squad(kk[i], kk[i + 1], c1, c2, uu)), q_ref)) / scale,
                  input);
      }
  }
  std::printf("[%s] extrapolation, in units of (4 + 8|u|) eps: bezier precomputed %.3f, full chain %.3f; squad %.3f, %.3f\n",
              ft::type_name<T>(), b_new.error, b_old.error, q_new.error, q_old.error);
  // Measured: precomputed 0.38 / 0.50 / 0.48 (Bezier, float / double / long double) and 0.26 / 0.51 /
  // 0.82 (squad); full chain 0.58 / 1.44 / 1.04 and 0.24 / 0.92 / 1.03 (a chain of slerps, each within
  // one unit): one bound for both, 2 units (x4 under fast-math).
  for (const ft::worst_case* w : {&b_new, &b_old, &q_new, &q_old}) EXPECT_LE(w->error, 2.0 * orient_test::bound_scale) << *w;
}

// A NaN key: the segments next to it are NaN at every t (as the full chain), also at their ends.
TYPED_TEST(Curves, PrecomputedEvaluationOfNaNKeysIsNaN) {
  using T = TypeParam;
  if (orient_test::finite_math_only) GTEST_SKIP() << "NaN input is unspecified under -ffinite-math-only";
  ref::rng r(232);
  key_set<T> k = random_keys<T>(r, 5, false);
  k.keys[2].y = std::numeric_limits<T>::quiet_NaN();
  const orient::bezier_spline<T> bz(k.times, k.keys);
  const orient::squad_spline<T> sq(k.times, k.keys);
  for (std::size_t i = 1; i < 3; ++i)
    for (const T u : {T(0), T(0.25), T(1)}) {
      const T t = k.times[i] + u * (k.times[i + 1] - k.times[i]);
      const bool old_nan = orient::detail::is_nan(bz.segment(i).evaluate(u).w);
      EXPECT_EQ(orient::detail::is_nan(bz.evaluate_in(i, t).w), old_nan) << i << " " << u;
      EXPECT_TRUE(orient::detail::is_nan(sq.evaluate_in(i, t).w) || orient::detail::is_nan(sq.evaluate_in(i, t).x))
          << i << " " << u;
    }
}

}  // namespace
