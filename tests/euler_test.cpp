// Functional tests of orient/euler.hpp: conventions and names, agreement with the elementary
// rotation matrices of transform.hpp, lock reporting, degenerate input, and the continuity-
// preserving extraction on sampled animation paths. Accuracy against the 113-bit reference is in
// euler_accuracy_test.cpp; these tests use it where they assert that a triple reproduces its
// rotation. Tolerances are in eps of the tested type, each with its reason.
#include <orient/orient.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "matchers.hpp"
#include "reference/euler_cases.hpp"
#include "reference/euler_ref.hpp"
#include "reference/random.hpp"

namespace {

using orient::euler;
using orient::euler_order;
using orient::quat;

// ---- conventions, names, constexpr ---------------------------------------------------------------

static_assert(orient::intrinsic::xyz != orient::extrinsic::xyz, "frames differ");
static_assert(orient::intrinsic::zyx.axis(0) == 2 && orient::intrinsic::zyx.axis(2) == 0, "axis order");
static_assert(orient::extrinsic::zxz.is_proper_euler() && orient::extrinsic::zyx.is_tait_bryan(), "classes");
static_assert(orient::intrinsic::xyz.reversed() == orient::extrinsic::zyx, "intrinsic XYZ = extrinsic zyx reversed");
static_assert(orient::parse_euler_order("ZYX").value == orient::intrinsic::zyx, "constexpr parsing");
static_assert(!orient::parse_euler_order("XyZ"), "mixed case is refused at compile time too");
static_assert(orient::deg_to_rad(180.0) == orient::pi_v<double>, "constexpr degrees");
static_assert(orient::euler_orders[13] == orient::intrinsic::xzy && orient::intrinsic::xzy.index() == 13, "index");

TEST(EulerOrder, TwentyFourDistinctValidConventionsWithScipyNames) {
  const char* expected[24] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
                              "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  for (std::size_t n = 0; n < 24; ++n) {
    const euler_order o = orient::euler_orders[n];
    EXPECT_TRUE(o.valid());
    EXPECT_EQ(o.index(), n);
    EXPECT_STREQ(o.name(), expected[n]);
    EXPECT_STREQ(orient::to_string(o), expected[n]);
    EXPECT_EQ(o.is_intrinsic(), n >= 12);
    EXPECT_EQ(o.is_proper_euler(), n % 12 >= 6);
    for (std::size_t m = 0; m < n; ++m) EXPECT_NE(o, orient::euler_orders[m]);
  }
}

TEST(EulerOrder, ParseRoundTripsAllNames) {
  for (const euler_order o : orient::euler_orders) {
    const auto parsed = orient::parse_euler_order(o.name());
    ASSERT_TRUE(parsed) << o.name();
    EXPECT_EQ(parsed.error, orient::status::ok);
    EXPECT_EQ(parsed.value, o) << o.name();
  }
}

TEST(EulerOrder, BadNamesAreRefusedWithUnknownName) {
  for (const char* bad : {"XyZ", "xYz", "xxy", "XXY", "xyy", "zzz", "ab", "", "xyzx", "abc", "x y", "XY Z", "123", "xyz "}) {
    const auto parsed = orient::parse_euler_order(bad);
    EXPECT_FALSE(parsed) << '"' << bad << '"';
    EXPECT_EQ(parsed.error, orient::status::unknown_name) << '"' << bad << '"';
  }
  EXPECT_STREQ(orient::to_string(orient::status::unknown_name), "unknown name");
}

TEST(EulerOrder, InvalidOrderGivesNaNNotGarbage) {
  const euler_order bad{0, 0, 1, orient::euler_frame::extrinsic};
  EXPECT_FALSE(bad.valid());
  EXPECT_EQ(bad.index(), 24u);
  EXPECT_STREQ(bad.name(), "invalid");
  const quat<double> q = orient::from_euler(euler<double>{0.1, 0.2, 0.3}, bad);
  EXPECT_TRUE(std::isnan(q.w));
  const euler<double> e = orient::to_euler(quat<double>::identity(), bad);
  EXPECT_TRUE(std::isnan(e.a0) && std::isnan(e.a1) && std::isnan(e.a2));
}

TEST(EulerOrder, WideAxisArgumentsSaturateInsteadOfWrapping) {
  // euler_order(256, 1, 2) was stored as (0, 1, 2): valid() and named "xyz".
  static_assert(!euler_order(256, 1, 2, orient::euler_frame::extrinsic).valid(), "256 is no axis");
  static_assert(euler_order(256, 1, 2, orient::euler_frame::extrinsic).axis(0) == 3, "saturated to 3");
  static_assert(euler_order(1, 258, 0, orient::euler_frame::intrinsic).axis(1) == 3, "saturated to 3");
  for (const std::size_t a : {std::size_t{3}, std::size_t{256}, std::size_t{257}, std::size_t{258}, std::size_t{1} << 40,
                              std::numeric_limits<std::size_t>::max()}) {
    const euler_order o0{a, 1, 2, orient::euler_frame::extrinsic}, o1{0, a, 2, orient::euler_frame::intrinsic},
        o2{0, 1, a, orient::euler_frame::extrinsic};
    for (const euler_order& o : {o0, o1, o2}) {
      EXPECT_FALSE(o.valid()) << a;
      EXPECT_STREQ(o.name(), "invalid") << a;
      EXPECT_EQ(o.index(), 24u) << a;
    }
    // The valid axes of the sequence are kept as given.
    EXPECT_EQ(o0.axis(1), 1u);
    EXPECT_EQ(o0.axis(2), 2u);
  }
}

template <class T> void euler_index_is_asserted_and_in_bounds() {
  euler<T> e{T(0.25), T(0.5), T(0.75)};
  const euler<T>& ce = e;
  const euler_order o = orient::intrinsic::zyx;
#if ORIENT_ENABLE_ASSERTS
  EXPECT_DEATH((void)o.axis(3), "euler_order::axis: index must be 0, 1 or 2");
  EXPECT_DEATH((void)ce[3], "euler::operator\\[\\]: index must be 0, 1 or 2");
  EXPECT_DEATH((void)e[7], "euler::operator\\[\\]: index must be 0, 1 or 2");
#else
  // Release: documented precondition; a larger index reads the last axis / angle, never past the
  // three stored bytes (axis(3) read the frame byte, 1 here) or the three angles.
  for (const std::size_t i : {std::size_t{3}, std::size_t{4}, std::size_t{255}, std::numeric_limits<std::size_t>::max()}) {
    EXPECT_EQ(o.axis(i), o.axis(2)) << i;
    EXPECT_EQ(&ce[i], &e.a2) << i;
    EXPECT_EQ(&e[i], &e.a2) << i;
  }
#endif
  EXPECT_EQ(o.axis(0), 2u);
  EXPECT_EQ(o.axis(2), 0u);
  EXPECT_EQ(&e[0], &e.a0);
  EXPECT_EQ(&e[1], &e.a1);
}
TEST(EulerOrder, AxisAndAngleIndicesAreAssertedAndInBounds) {
  euler_index_is_asserted_and_in_bounds<float>();
  euler_index_is_asserted_and_in_bounds<double>();
  euler_index_is_asserted_and_in_bounds<long double>();
}

TEST(EulerAngles, AggregateIndexingAndDegrees) {
  euler<float> e{0.25f, 0.5f, 0.75f};
  EXPECT_EQ(e[0], 0.25f);
  EXPECT_EQ(e[1], 0.5f);
  EXPECT_EQ(e[2], 0.75f);
  e[1] = 2.0f;
  EXPECT_EQ(e.a1, 2.0f);
  EXPECT_EQ(orient::deg_to_rad(90.0f), orient::pi_v<float> / 2);
  EXPECT_EQ(orient::deg_to_rad(-180.0), -orient::pi_v<double>);
  EXPECT_EQ(orient::rad_to_deg(orient::pi_v<double>), 180.0);
  EXPECT_EQ(orient::rad_to_deg(orient::pi_v<float> / 2), 90.0f);
  const euler<double> d = orient::deg_to_rad(euler<double>{90, -45, 180});
  EXPECT_EQ(d.a0, orient::pi_v<double> / 2);
  EXPECT_EQ(d.a2, orient::pi_v<double>);
  EXPECT_EQ(orient::rad_to_deg(d).a1, -45.0);
}

TEST(EulerAngles, WrapAngle) {
  EXPECT_EQ(orient::wrap_angle(1.0), 1.0);  // exact inside [-pi, pi]
  EXPECT_EQ(orient::wrap_angle(-orient::pi_v<double>), -orient::pi_v<double>);
  EXPECT_NEAR(orient::wrap_angle(1.0 + 2 * 3.141592653589793), 1.0, 4e-16);
  EXPECT_NEAR(orient::wrap_angle(-1.0 - 6 * 3.141592653589793), -1.0, 4e-15);
  EXPECT_LE(std::abs(orient::wrap_angle(3 * 3.141592653589793)), orient::pi_v<double>);
}

// ---- typed tests over (T, convention) ------------------------------------------------------------

template <class T> class Euler : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(Euler, Scalars, ft::ScalarNames);

template <class T> T uniform(ref::rng& r, double lo, double hi) { return static_cast<T>(r.uniform(lo, hi)); }

/// |a - b| in eps of T, computed in T (exact for nearby values): tolerances read as "n eps".
template <class T> double diff_eps(T a, T b) { return static_cast<double>(std::abs(a - b) / orient::eps_v<T>); }

/// The rotation error in eps of T of a triple against the exact rotation of q.
template <class T> double error_eps(const euler<T>& e, const euler_order& order, const quat<T>& q) {
  return ref::in_eps<T>(ref::euler_rotation_error(e, order, ref::from(q)));
}

/// The elementary 4x4 rotation of transform.hpp about axis n.
template <class T> orient::mat4<T> elementary(std::size_t n, T angle) {
  return n == 0 ? orient::rotation_x(angle) : (n == 1 ? orient::rotation_y(angle) : orient::rotation_z(angle));
}

TYPED_TEST(Euler, FromEulerIsTheProductOfElementaryRotationsInTheStatedOrder) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    ref::rng r(100 + index);
    for (int n = 0; n < 100; ++n) {
      const euler<T> e{uniform<T>(r, -3.5, 3.5), uniform<T>(r, -3.5, 3.5), uniform<T>(r, -3.5, 3.5)};
      const orient::mat4<T> m0 = elementary(order.axis(0), e.a0), m1 = elementary(order.axis(1), e.a1),
                            m2 = elementary(order.axis(2), e.a2);
      // docs/design.md: extrinsic xyz is Rz(a2) Ry(a1) Rx(a0), intrinsic xyz is Rx(a0) Ry(a1) Rz(a2).
      const orient::mat4<T> expected = order.is_intrinsic() ? m0 * m1 * m2 : m2 * m1 * m0;
      const orient::mat4<T> from_q = orient::to_mat4(orient::from_euler(e, order));
      const orient::mat4<T> direct = orient::to_mat4(e, order);
      for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
          // Each side is within ~4 eps per element of the exact matrix (from_euler 2.2 eps rotation
          // error + to_mat3 3.5 eps; the elementary product ~2 eps): 10 eps apart at most.
          ASSERT_LE(diff_eps(from_q(i, j), expected(i, j)), 10.0) << i << "," << j;
          ASSERT_LE(diff_eps(direct(i, j), expected(i, j)), 6.0) << i << "," << j;
        }
    }
  });
}

TYPED_TEST(Euler, RoundTripReturnsTheInputAnglesInsideTheCanonicalRanges) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    ref::rng r(200 + index);
    const double pi = 3.14159265358979;
    for (int n = 0; n < 200; ++n) {
      // Away from lock (|middle - lock| >= 0.1) the triple is unique and well conditioned:
      // the angles come back to a few eps / sin(0.1).
      const double lo = order.is_tait_bryan() ? -pi / 2 + 0.1 : 0.1, hi = order.is_tait_bryan() ? pi / 2 - 0.1 : pi - 0.1;
      const euler<T> e{uniform<T>(r, -pi, pi), uniform<T>(r, lo, hi), uniform<T>(r, -pi, pi)};
      const euler<T> back = orient::to_euler(orient::from_euler(e, order), order);
      ASSERT_LE(diff_eps(back.a0, e.a0), 64.0);
      ASSERT_LE(diff_eps(back.a1, e.a1), 64.0);
      ASSERT_LE(diff_eps(back.a2, e.a2), 64.0);
    }
  });
}

TYPED_TEST(Euler, AtExactLockTheThirdAngleIsZeroAndTheCombinationIsKept) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    ref::rng r(300 + index);
    for (const int lock : {-1, 1}) {
      for (int n = 0; n < 30; ++n) {
        const ref::real a0 = ref::real(r.uniform(-3.1, 3.1)), a2 = ref::real(r.uniform(-3.1, 3.1));
        const quat<T> q = ref::to<T>(ref::euler_quat(a0, ref::lock_value(order, lock), a2, order));
        const auto d = orient::to_euler_decomposition(q, order);
        ASSERT_TRUE(d.gimbal_lock);
        EXPECT_EQ(d.lock_distance, T(0));
        EXPECT_EQ(d.angles.a2, T(0));
        EXPECT_EQ(d.angles.a1, static_cast<T>(ref::lock_value(order, lock)));
        EXPECT_EQ(d.angles.a0, d.coupled_angle);
        // The rotation is right (contract: 4 eps).
        EXPECT_LE(error_eps(d.angles, order, q), 4.0);
      }
    }
  });
}

TYPED_TEST(Euler, NominalLockFromRoundedAnglesAndMatricesIsRecognised) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    // from_euler with the T-rounded lock value, or a rounded locked matrix, lands within a couple of
    // eps of lock; the default tolerance (2 eps) is chosen to recognise every such input.
    ref::rng r(350 + index);
    for (int n = 0; n < 200; ++n) {
      const T lock =
          order.is_tait_bryan() ? (n % 2 ? orient::pi_v<T> / 2 : -orient::pi_v<T> / 2) : (n % 2 ? orient::pi_v<T> : T(0));
      const euler<T> e{uniform<T>(r, -3, 3), lock, uniform<T>(r, -3, 3)};
      const auto dq = orient::to_euler_decomposition(orient::from_euler(e, order), order);
      ASSERT_TRUE(dq.gimbal_lock) << "lock distance " << dq.lock_distance / orient::eps_v<T> << " eps";
      EXPECT_EQ(dq.angles.a2, T(0));
      EXPECT_EQ(dq.angles.a1, lock);
      const auto dm = orient::to_euler_decomposition(orient::to_mat3(e, order), order);
      ASSERT_TRUE(dm.gimbal_lock) << "lock distance " << dm.lock_distance / orient::eps_v<T> << " eps";
    }
  });
}

TYPED_TEST(Euler, LargerLockToleranceSnapsNearLockAtTheStatedCost) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    ref::rng r(400 + index);
    const double tolerance = std::is_same<T, float>::value ? 1e-4 : 1e-9;
    for (int n = 0; n < 30; ++n) {
      const double delta = tolerance * r.uniform(0.05, 0.9);
      const ref::real middle = ref::lock_value(order, 1) - ref::real(delta);
      const quat<T> q = ref::to<T>(ref::euler_quat(ref::real(r.uniform(-3, 3)), middle, ref::real(r.uniform(-3, 3)), order));
      const auto loose = orient::to_euler_decomposition(q, order, static_cast<T>(tolerance));
      const auto strict = orient::to_euler_decomposition(q, order);
      ASSERT_TRUE(loose.gimbal_lock);
      ASSERT_FALSE(strict.gimbal_lock);
      EXPECT_EQ(loose.angles.a2, T(0));
      // Snapping costs exactly the lock distance in rotation (plus the few eps of the formulas).
      const double err = static_cast<double>(ref::euler_rotation_error(loose.angles, order, ref::from(q)));
      EXPECT_LE(err, delta * (1 + 1e-3) + 4 * static_cast<double>(orient::eps_v<T>));
      EXPECT_LE(error_eps(strict.angles, order, q), 4.0);
    }
  });
}

TYPED_TEST(Euler, ZeroAndNaNQuaternionsGiveNaN) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, std::size_t /*index*/) {
    const euler<T> z = orient::to_euler(quat<T>{0, 0, 0, 0}, order);
    EXPECT_TRUE(std::isnan(z.a0) && std::isnan(z.a1) && std::isnan(z.a2));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const euler<T> n = orient::to_euler(quat<T>{nan, 0, 0, 0}, order);
    EXPECT_TRUE(std::isnan(n.a0) || std::isnan(n.a1) || std::isnan(n.a2));
  });
}

TYPED_TEST(Euler, IdentityAndElementaryRotationsGiveExactAngles) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, std::size_t /*index*/) {
    if (order.is_tait_bryan()) {
      const euler<T> e = orient::to_euler(quat<T>::identity(), order);
      EXPECT_EQ(e.a0, T(0));
      EXPECT_EQ(e.a1, T(0));
      EXPECT_EQ(e.a2, T(0));
    } else {
      // The identity is a proper-Euler lock (middle angle 0): a2 = 0 and a0 = 0.
      const auto d = orient::to_euler_decomposition(quat<T>::identity(), order);
      EXPECT_TRUE(d.gimbal_lock);
      EXPECT_EQ(d.angles.a0, T(0));
      EXPECT_EQ(d.angles.a1, T(0));
      EXPECT_EQ(d.angles.a2, T(0));
    }
  });
}

// ---- continuity-preserving extraction ------------------------------------------------------------

TYPED_TEST(Euler, EveryTripleIsItsOwnNearestRepresentation) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    ref::rng r(500 + index);
    for (int n = 0; n < 200; ++n) {
      // Non-canonical triples too: outer angles past +-pi, middle past the canonical range.
      const euler<T> p{uniform<T>(r, -9, 9), uniform<T>(r, -4, 4), uniform<T>(r, -9, 9)};
      // Skip the neighbourhood of lock, where outer angles are individually ill-conditioned.
      const double s = std::sin(static_cast<double>(p.a1));
      const double c = std::cos(static_cast<double>(p.a1));
      if ((order.is_tait_bryan() ? std::abs(c) : std::abs(s)) < 0.05) continue;
      const quat<T> q = orient::from_euler(p, order);
      const euler<T> e = orient::to_euler(q, order, p);
      // Condition number <= 1 / 0.05 = 20, angle magnitudes up to 9 (ulp 8 eps): 1024 eps covers it.
      ASSERT_LE(diff_eps(e.a0, p.a0), 1024.0) << n;
      ASSERT_LE(diff_eps(e.a1, p.a1), 1024.0) << n;
      ASSERT_LE(diff_eps(e.a2, p.a2), 1024.0) << n;
    }
  });
}

TYPED_TEST(Euler, AtLockTheNearestPointOfTheFamilyIsChosen) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, const std::size_t index) {
    ref::rng r(600 + index);
    for (int n = 0; n < 40; ++n) {
      const ref::real a0 = ref::real(r.uniform(-3, 3)), a2 = ref::real(r.uniform(-3, 3));
      const quat<T> q = ref::to<T>(ref::euler_quat(a0, ref::lock_value(order, n % 2 ? 1 : -1), a2, order));
      const auto d = orient::to_euler_decomposition(q, order);
      ASSERT_TRUE(d.gimbal_lock);
      const euler<T> previous{uniform<T>(r, -5, 5), d.angles.a1 + uniform<T>(r, -0.2, 0.2), uniform<T>(r, -5, 5)};
      const euler<T> e = orient::to_euler(q, order, previous);
      // It describes q ...
      // Angles up to |5 + pi/2| < 8 carry half an ulp = 2 eps of rounding each, and at lock the two
      // outer errors add: 2 + 2 + to_euler's ~1 eps for the combination: 6 eps.
      EXPECT_LE(error_eps(e, order, q), 6.0);
      // ... the middle angle is the lock value nearest to previous.a1 ...
      EXPECT_EQ(e.a1, d.angles.a1);
      // ... and the move from previous is along the lost combination's normal: (e - p) is
      // proportional to (1, coupling), i.e. e0 - p0 == coupling * (e2 - p2), and at most pi/sqrt(2).
      const T c = T(d.coupling);
      EXPECT_LE(diff_eps(e.a0 - previous.a0, c * (e.a2 - previous.a2)), 16.0);
      EXPECT_LE(std::abs(e.a0 - previous.a0), orient::pi_v<T> / 2 + 16 * orient::eps_v<T>);
    }
  });
}

/// Samples a path given in exact (113-bit) Euler angles, extracts each sample with the previous
/// result as hint, and checks: no jump between consecutive triples larger than `max_jump`, every
/// triple reproduces its sample to `max_error_eps`, and the triples stay within `track` of the
/// path's own angles where the path is away from lock. Returns the largest jump of plain
/// (canonical) to_euler on the same samples, for comparison; *worst_error gets the largest rotation
/// error (eps) and its sample.
template <class T, class Path>
double check_path(const euler_order& order, Path path, int samples, double max_jump, double max_error_eps, double track,
                  ft::worst_case* worst_error = nullptr) {
  double canonical_jump = 0;
  ft::worst_case worst;
  euler<T> prev{}, prev_canonical{};
  for (int k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) / samples;
    ref::real a[3];
    bool near_lock = false;
    path(t, a, &near_lock);
    const quat<T> q = ref::to<T>(ref::euler_quat(a[0], a[1], a[2], order));
    const euler<T> canonical = orient::to_euler(q, order);
    const euler<T> e = k == 0 ? canonical : orient::to_euler(q, order, prev);
    const double err = error_eps(e, order, q);
    worst.add(err, [&] { return ft::describe("t", t, "q", q, "angles", e); });
    EXPECT_LE(err, max_error_eps) << "t = " << t;
    if (k > 0) {
      for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_LE(std::abs(static_cast<double>(e[i] - prev[i])), max_jump) << "angle " << i << " at t = " << t;
        canonical_jump = std::max(canonical_jump, std::abs(static_cast<double>(canonical[i] - prev_canonical[i])));
      }
    }
    if (!near_lock && k > 0) {
      for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(static_cast<double>(e[i]), static_cast<double>(a[i]), track) << i << " t = " << t;
    }
    prev = e;
    prev_canonical = canonical;
  }
  if (worst_error) *worst_error = worst;
  return canonical_jump;
}

TYPED_TEST(Euler, ContinuityAcrossPlusMinusPiHasNoTwoPiJump) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, std::size_t /*index*/) {
    const double mid = order.is_tait_bryan() ? 0.4 : 1.2;
    // a0 from 2.6 to 4.2 and a2 from -2.8 to -4.0: both cross +-pi; the middle angle wanders.
    auto path = [mid](double t, ref::real* a, bool* near_lock) {
      a[0] = ref::real(2.6 + 1.6 * t);
      a[1] = ref::real(mid + 0.3 * std::sin(6 * t));
      a[2] = ref::real(-2.8 - 1.2 * t);
      *near_lock = false;
    };
    // 400 steps: per-step change <= 1.6 / 400 * 1.1; 0.01 bounds it. Angles up to 4.2 carry
    // ulp(4.2) / 2 = 2 eps of rounding each: 6 eps for the rotation.
    const double jump = check_path<T>(order, path, 400, 0.01, 6.0, 1e-3);
    // Plain to_euler wraps at +-pi: that is the jump this API exists to avoid.
    EXPECT_GT(jump, 6.0);
  });
}

TYPED_TEST(Euler, ContinuityThroughGimbalLockHasNoFlip) {
  using T = TypeParam;
  ref::for_each_convention([&](const euler_order order, std::size_t /*index*/) {
    const ref::real lock = ref::lock_value(order, 1);
    // The middle angle crosses its lock value at t = 1/2 exactly (a sample), going beyond the
    // canonical range; the outer angles keep turning. Beyond the lock, the path's own triple is the
    // other solution (not canonical), and the extraction must follow it instead of flipping.
    auto path = [lock](double t, ref::real* a, bool* near_lock) {
      a[0] = ref::real(0.3 + 0.8 * t);
      a[1] = lock + ref::real(0.6 * (t - 0.5));
      a[2] = ref::real(-0.5 + 0.6 * t);
      *near_lock = std::abs(t - 0.5) < 0.02;
    };
    ft::worst_case worst;
    // 200 steps of 0.005: the outer angles move <= 0.004 per step; at the lock sample the lost
    // combination (rate 0.8 - c 0.6 <= 1.4) is spread over both angles: <= 0.005 * 1.4 / 2 + ...
    // 0.02 bounds every step. Away from lock the triples follow the path to 1e-3.
    const double jump = check_path<T>(order, path, 200, 0.02, 4.0, 1e-3, &worst);
    (void)jump;
    EXPECT_LE(worst.error, 4.0) << order.name() << ": " << worst;
  });
}

TEST(EulerContinuity, CanonicalExtractionFlipsThroughLockWhileContinuousDoesNot) {
  // Intrinsic ZYX (yaw, pitch, roll): pitch going over +90 degrees. Canonical to_euler must keep
  // pitch <= 90 degrees, so yaw and roll flip by pi; the continuous extraction keeps going.
  const euler_order order = orient::intrinsic::zyx;
  euler<double> prev = orient::to_euler(orient::from_euler(euler<double>{0.2, 1.4, 0.1}, order), order);
  double max_canonical_jump = 0;
  euler<double> prev_canonical = prev;
  for (int k = 1; k <= 100; ++k) {
    const euler<double> truth{0.2, 1.4 + 0.004 * k, 0.1};  // pitch 1.404 .. 1.8 (> pi/2)
    const quat<double> q = orient::from_euler(truth, order);
    const euler<double> e = orient::to_euler(q, order, prev);
    const euler<double> c = orient::to_euler(q, order);
    EXPECT_NEAR(e.a0, truth.a0, 1e-9);
    EXPECT_NEAR(e.a1, truth.a1, 1e-9);
    EXPECT_NEAR(e.a2, truth.a2, 1e-9);
    for (std::size_t i = 0; i < 3; ++i) max_canonical_jump = std::max(max_canonical_jump, std::abs(c[i] - prev_canonical[i]));
    prev = e;
    prev_canonical = c;
  }
  EXPECT_GT(max_canonical_jump, 3.0);  // the flip: yaw and roll jump by ~pi
}

template <class T> void near_lock_path(double closest, double max_jump) {
  // A path whose pitch comes within `closest` of +90 degrees (intrinsic zyx) without reaching it,
  // sampled 200 times, built and measured in the 113-bit reference. The exact triples' yaw and roll
  // carry noise ~eps / closest there; the extraction must not show it as jumps.
  const euler_order order = orient::intrinsic::zyx;
  euler<T> prev{};
  ft::worst_case jump, worst;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    const ref::real pitch = ref::pi() / 2 - ref::real(closest) - ref::real(0.4 * (t - 0.5) * (t - 0.5));
    const quat<T> q = ref::to<T>(ref::euler_quat(ref::real(0.3 + 0.5 * t), pitch, ref::real(0.2 - 0.3 * t), order));
    const euler<T> e = k == 0 ? orient::to_euler(q, order) : orient::to_euler(q, order, prev);
    worst.add(error_eps(e, order, q), [&] { return ft::describe("step", k, "q", q, "angles", e); });
    if (k > 0)
      for (std::size_t i = 0; i < 3; ++i)
        jump.add(static_cast<double>(std::abs(e[i] - prev[i])),
                 [&] { return ft::describe("step", k, "angle", i, "q", q, "angles", e); });
    prev = e;
  }
  std::printf("  closest approach %g: max jump %.3g rad, worst rotation error %.2f eps\n", closest, jump.error, worst.error);
  // The path's own motion is <= 0.5 / 200 = 0.0025 per step and per angle.
  EXPECT_LE(jump.error, max_jump) << "closest approach " << closest << ": " << jump;
  EXPECT_LE(worst.error, 4.0) << "closest approach " << closest << ": " << worst;
}

// docs/euler.md, "Frame 0": the canonical triple as the first previous gives the canonical triple
// back; a zero start asks for the triple nearest to zero, which can be the other solution; an
// authored first key keeps its winding (350 degrees, not -10). In degrees, as the docs show it.
TEST(EulerContinuity, FrameZero) {
  using orient::euler;
  const auto near = [](const euler<double>& a, const euler<double>& b) {
    return std::abs(a.a0 - b.a0) < 1e-9 && std::abs(a.a1 - b.a1) < 1e-9 && std::abs(a.a2 - b.a2) < 1e-9;
  };
  const orient::quat<double> q = orient::from_euler_deg(euler<double>{170, 10, 170}, "ZXY");
  const euler<double> canonical = orient::to_euler_deg(q, "ZXY");
  EXPECT_TRUE(near(canonical, euler<double>{170, 10, 170})) << ft::describe(canonical);
  EXPECT_TRUE(near(orient::to_euler_deg(q, "ZXY", canonical), canonical));
  const euler<double> from_zero = orient::to_euler_deg(q, "ZXY", euler<double>{0, 0, 0});
  EXPECT_TRUE(near(from_zero, euler<double>{-10, 170, -10})) << ft::describe(from_zero);
  const orient::quat<double> k = orient::from_euler_deg(euler<double>{350, 20, 0}, "ZXY");
  EXPECT_TRUE(near(orient::to_euler_deg(k, "ZXY", euler<double>{350, 20, 0}), euler<double>{350, 20, 0}));
  EXPECT_TRUE(near(orient::to_euler_deg(k, "ZXY"), euler<double>{-10, 20, 0}));
}

TEST(EulerContinuity, PathPassingJustOutsideTheLockToleranceHasNoNoiseJumps) {
  for (const double closest : {1e-3, 1e-10, 1e-14, 4e-16, 1e-16}) near_lock_path<double>(closest, 0.004);
  for (const double closest : {1e-3, 1e-6, 3e-7, 1e-7}) near_lock_path<float>(closest, 0.004);
}

}  // namespace

namespace {
// from_euler uses the branch-free kernels::sincos_bounded on the half angles (so loops vectorise):
// up to |a| = 2^51 the result is a rotation (unit to rounding), beyond it (and for infinite
// angles) NaN, since there ulp(a/2) >= 1/4 rad and no digit of sin/cos is left.
template <class T> void far_angles() {
  const T big = T(0x1p40);  // beyond sincos_domain, inside the reduction's range
  const orient::quat<T> q = orient::from_euler(orient::euler<T>{big, T(0.5), -big}, orient::intrinsic::zyx);
  EXPECT_NEAR(static_cast<double>(orient::norm(q)), 1.0, 4 * static_cast<double>(orient::eps_v<T>));
  for (const T a : {T(0x1p52), std::numeric_limits<T>::infinity(), -std::numeric_limits<T>::infinity()}) {
    const orient::quat<T> r = orient::from_euler(orient::euler<T>{T(0.25), a, T(1)}, orient::extrinsic::xyz);
    EXPECT_TRUE(std::isnan(r.w) && std::isnan(r.x) && std::isnan(r.y) && std::isnan(r.z)) << a;
  }
}
TEST(EulerFarAngles, FloatIsARotationUpTo2To51AndNaNBeyond) { far_angles<float>(); }
TEST(EulerFarAngles, DoubleIsARotationUpTo2To51AndNaNBeyond) { far_angles<double>(); }
}  // namespace

namespace {
// The typed suites above run each convention as a run-time value (ref::for_each_convention). Users
// also write the convention as a constant (from_euler(e, orient::intrinsic::zyx)), which the
// compiler folds into the inlined code: this suite, typed over every (type, convention) pair as a
// compile-time constant, checks that the folded code gives the run-time code's bits (float and
// double, whose kernels the compiler may contract and vectorise differently once the axes are
// constants; long double's std:: path has nothing to fold), for from_euler and to_euler, the two
// force-inlined bodies. These 48 instantiations are 60% of this file's compile time (g++ -O3: 61 s
// with them, 25 s without; 223 s when every suite here was instantiated per convention).
template <class C> class EulerConstantConvention : public ::testing::Test {};
using AllCases = ref::euler_cases<float, double>;
TYPED_TEST_SUITE(EulerConstantConvention, AllCases, ref::euler_case_names);

/// orient::euler_orders[i], read through a volatile so the optimiser cannot treat it as a constant.
euler_order run_time_order(std::size_t i) {
  volatile std::size_t opaque = i;
  return orient::euler_orders[opaque];
}

/// 64 triples for convention `order` (not a template: built once per type, not per instantiation):
/// random angles in [-3.5, 3.5], and every fourth middle angle at a lock value (rounded to double).
std::vector<euler<double>> constant_convention_inputs(const euler_order order, std::size_t index) {
  std::mt19937_64 engine(900 + index);
  std::uniform_real_distribution<double> angle(-3.5, 3.5);
  const double pi = 3.141592653589793;
  std::vector<euler<double>> out;
  for (int n = 0; n < 64; ++n) {
    const double lock = order.is_tait_bryan() ? (n % 8 == 0 ? pi / 2 : -pi / 2) : (n % 8 == 0 ? 0.0 : pi);
    const double a0 = angle(engine), a1 = angle(engine), a2 = angle(engine);
    out.push_back({a0, n % 4 == 0 ? lock : a1, a2});
  }
  return out;
}

template <class T> bool same_bits(T a, T b) { return std::signbit(a) == std::signbit(b) && (a == b || (a != a && b != b)); }
template <class T> bool same_bits(const euler<T>& a, const euler<T>& b) {
  return same_bits(a.a0, b.a0) && same_bits(a.a1, b.a1) && same_bits(a.a2, b.a2);
}
template <class T> bool same_bits(const quat<T>& a, const quat<T>& b) {
  return same_bits(a.w, b.w) && same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

TYPED_TEST(EulerConstantConvention, ConstantConventionEqualsRunTimeConvention) {
  using T = typename TypeParam::scalar;
  constexpr euler_order order = TypeParam::order;
  const euler_order dynamic = run_time_order(TypeParam::index);
  ASSERT_EQ(dynamic, order);
  int mismatches = 0;
  for (const euler<double>& in : constant_convention_inputs(order, TypeParam::index)) {
    const euler<T> e{static_cast<T>(in.a0), static_cast<T>(in.a1), static_cast<T>(in.a2)};
    const quat<T> q = orient::from_euler(e, order);
    const bool same =
        same_bits(q, orient::from_euler(e, dynamic)) && same_bits(orient::to_euler(q, order), orient::to_euler(q, dynamic));
    if (!same && ++mismatches <= 3) ADD_FAILURE() << "angles (" << in.a0 << ", " << in.a1 << ", " << in.a2 << ")";
  }
  EXPECT_EQ(mismatches, 0);
}
}  // namespace

// The order known only at run time (through a volatile, as when it is read from a file) takes the
// same arithmetic as the constant order the compiler folds: every order-dependent choice is a
// blend of operands (detail::axis_times, to_hopf, euler_core), so the results agree bit for bit.
template <class T, std::size_t... I>
void expect_runtime_order_matches_constant(const orient::euler<T>& e, std::index_sequence<I...>) {
  static volatile std::size_t index = 0;
  const auto one = [&](auto constant) {
    constexpr std::size_t k = decltype(constant)::value;
    index = k;
    const orient::euler_order runtime = orient::euler_orders[index];
    const orient::quat<T> q_const = orient::from_euler(e, orient::euler_orders[k]), q_run = orient::from_euler(e, runtime);
    EXPECT_TRUE(ft::same_bits(q_const, q_run)) << runtime.name() << " from_euler " << e.a0 << " " << e.a1 << " " << e.a2;
    const orient::euler<T> a_const = orient::to_euler(q_const, orient::euler_orders[k]),
                           a_run = orient::to_euler(q_const, runtime);
    EXPECT_TRUE(ft::same_bits(a_const, a_run)) << runtime.name() << " to_euler " << e.a0 << " " << e.a1 << " " << e.a2;
  };
  (one(std::integral_constant<std::size_t, I>{}), ...);
}

TYPED_TEST(Euler, RunTimeOrderGivesTheConstantOrdersBits) {
  using T = TypeParam;
  ref::rng r(900);
  std::vector<orient::euler<T>> cases{{T(0), T(0), T(0)}, {T(0.3), orient::pi_v<T> / 2, T(0.2)}, {T(-1), T(0), T(2)}};
  for (int i = 0; i < 200; ++i) cases.push_back({uniform<T>(r, -4, 4), uniform<T>(r, -4, 4), uniform<T>(r, -4, 4)});
  for (const orient::euler<T>& e : cases) expect_runtime_order_matches_constant(e, std::make_index_sequence<24>{});
}
