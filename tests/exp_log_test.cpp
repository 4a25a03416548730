// Functional tests of axis-angle, rotation vectors and the quaternion exp / log / pow
// (exp_log.hpp). Expected values come from the 113-bit reference or from identities
// (exp(log q) = q, pow(q, 1/2)^2 = q, ...); no hand-typed transcendental constants.
// Every accuracy bound is multiplied by orient_test::bound_scale (4 under -ffast-math, the
// fast-math contract of docs/robustness.md), through tol() and the `* bound_scale` factors below.
#include "fp_mode.hpp"
#include "functional_support.hpp"
#include "matchers.hpp"

#include <cstdio>
#include <random>
#include <utility>
#include <vector>

namespace {

using orient::quat;
using orient::vec3;

template <class T> class ExpLog : public ::testing::Test {};
TYPED_TEST_SUITE(ExpLog, ft::AllScalars, ft::ScalarNames);

template <class T> T pi() { return orient::pi_v<T>; }

constexpr double bound_scale = orient_test::bound_scale;
/// n eps of T, times the build's bound scale: every tolerance of this file.
template <class T> T tol(double n) { return ft::n_eps<T>(n * bound_scale); }

TYPED_TEST(ExpLog, FromAxisAngleMatchesReference) {
  using T = TypeParam;
  ref::rng r(51);
  for (int n = 0; n < 1000; ++n) {
    const vec3<T> axis = r.unit_vec3_of<T>();
    const T angle = ft::uniform<T>(r, -7, 7);
    const quat<T> q = orient::from_axis_angle(axis, angle);
    const ref::quat exact = ref::from_axis_angle(ref::from(axis), ref::real(angle));
    // Documented: <= 1.5 eps plus the axis' own deviation from unit (~1 eps here).
    EXPECT_LE(ft::angle_error_eps(q, exact), 3.0 * bound_scale) << angle;
    EXPECT_LE(ft::unit_error_eps(q), 3.0 * bound_scale);
  }
}

TYPED_TEST(ExpLog, FromAxisAngleFixesAxisAndRotatesPerpendicular) {
  using T = TypeParam;
  ref::rng r(52);
  for (int n = 0; n < 500; ++n) {
    const vec3<T> axis = r.unit_vec3_of<T>();
    const T angle = ft::uniform<T>(r, -4, 4);
    const quat<T> q = orient::from_axis_angle(axis, angle);
    EXPECT_LE(ft::dist(orient::rotate(q, axis), axis), tol<T>(8));
    // A vector perpendicular to the axis turns by `angle`: cos = u . Ru, sin = (u x Ru) . axis.
    const vec3<T> u = normalize(orient::any_perpendicular(axis));
    const vec3<T> ru = orient::rotate(q, u);
    EXPECT_LE(std::abs(dot(u, ru) - std::cos(angle)), tol<T>(16));
    EXPECT_LE(std::abs(dot(cross(u, ru), axis) - std::sin(angle)), tol<T>(16));
  }
}

TYPED_TEST(ExpLog, FromAxisAngleAssertsANeverNormalisedAxisButAcceptsAQuantisedOne) {
  using T = TypeParam;
  // A 16-bit quantised axis (|a| ~ 1 + 3e-5) is within the tolerance, and the result is as unit as
  // the axis: |q|^2 - 1 = sin^2(angle/2) (|a|^2 - 1).
  const T s = T(1) + T(3e-5);
  const vec3<T> quantised{T(0.6) * s, T(0), T(0.8) * s};
  const quat<T> q = orient::from_axis_angle(quantised, T(2));
  const double expected = std::pow(std::sin(1.0), 2) * (static_cast<double>(dot(quantised, quantised)) - 1.0);
  EXPECT_NEAR(static_cast<double>(dot(q, q)) - 1.0, expected, 1e-6);
#if ORIENT_ENABLE_ASSERTS
  EXPECT_DEATH((void)orient::from_axis_angle(vec3<T>{T(1.01), T(0), T(0)}, T(1)), "from_axis_angle: axis must be unit length");
  EXPECT_DEATH((void)orient::from_axis_angle(vec3<T>{T(0), T(0.5), T(0)}, T(1)), "from_axis_angle: axis must be unit length");
#endif
}

TYPED_TEST(ExpLog, AxisAngleRoundTripOrdinaryAngles) {
  using T = TypeParam;
  ref::rng r(53);
  for (int n = 0; n < 1000; ++n) {
    const vec3<T> axis = r.unit_vec3_of<T>();
    const T angle = ft::uniform<T>(r, 1e-3, 3.14);
    const orient::axis_angle<T> back = orient::to_axis_angle(orient::from_axis_angle(axis, angle));
    EXPECT_LE(std::abs(back.angle - angle), tol<T>(4) * std::max(T(1), angle));
    EXPECT_LE(ft::dist(back.axis, axis), tol<T>(4) / std::min(T(1), angle));
  }
}

TYPED_TEST(ExpLog, AxisAngleOfIdentityIsZeroAboutX) {
  using T = TypeParam;
  // Documented: the identity gives axis (1, 0, 0) and angle 0.
  const orient::axis_angle<T> a = orient::to_axis_angle(quat<T>::identity());
  EXPECT_EQ(a.angle, T(0));
  EXPECT_EQ(a.axis, (vec3<T>{T(1), T(0), T(0)}));
  // The same for -1 (also the identity rotation) and for angle 0 from any axis.
  EXPECT_EQ(orient::to_axis_angle(-quat<T>::identity()).angle, T(0));
  const orient::axis_angle<T> b = orient::to_axis_angle(orient::from_axis_angle(vec3<T>{T(0), T(1), T(0)}, T(0)));
  EXPECT_EQ(b.angle, T(0));
}

TYPED_TEST(ExpLog, AxisAngleRoundTripTinyAngles) {
  using T = TypeParam;
  ref::rng r(54);
  for (const double angle : {1e-30, 1e-20, 1e-12, 1e-8, 1e-5}) {
    // norm() is not underflow-protected (vector.hpp): |v|^2 must stay a normal number, which rules
    // out 1e-20 and 1e-30 in float.
    if (angle < 1e3 * std::sqrt(static_cast<double>(std::numeric_limits<T>::min()))) continue;
    for (int n = 0; n < 100; ++n) {
      const vec3<T> axis = r.unit_vec3_of<T>();
      const T a = static_cast<T>(angle);
      const orient::axis_angle<T> back = orient::to_axis_angle(orient::from_axis_angle(axis, a));
      // atan2 keeps full relative accuracy at tiny angles (acos would return 0 here).
      EXPECT_LE(std::abs(back.angle - a), tol<T>(4) * a) << angle;
      EXPECT_LE(ft::dist(back.axis, axis), tol<T>(4)) << angle;
    }
  }
}

TYPED_TEST(ExpLog, AxisAngleAtPi) {
  using T = TypeParam;
  ref::rng r(55);
  for (int n = 0; n < 300; ++n) {
    const vec3<T> axis = r.unit_vec3_of<T>();
    const orient::axis_angle<T> back = orient::to_axis_angle(orient::from_axis_angle(axis, pi<T>()));
    EXPECT_LE(std::abs(back.angle - pi<T>()), tol<T>(8));
    // At pi the axis is determined up to sign.
    EXPECT_LE(std::min(ft::dist(back.axis, axis), ft::dist(back.axis, -axis)), tol<T>(4));
  }
}

TYPED_TEST(ExpLog, AxisAngleBeyondPiAndNegativeAreReducedToZeroPi) {
  using T = TypeParam;
  ref::rng r(56);
  for (int n = 0; n < 500; ++n) {
    const vec3<T> axis = r.unit_vec3_of<T>();
    const T angle = ft::uniform<T>(r, 0.1, 3.0);
    // A negative angle is the positive angle about the opposite axis.
    const orient::axis_angle<T> neg = orient::to_axis_angle(orient::from_axis_angle(axis, -angle));
    EXPECT_LE(std::abs(neg.angle - angle), tol<T>(8));
    EXPECT_LE(ft::dist(neg.axis, -axis), tol<T>(64));
    // 2 pi - angle about the axis is `angle` about the opposite axis.
    const T beyond = T(2) * pi<T>() - angle;
    const orient::axis_angle<T> big = orient::to_axis_angle(orient::from_axis_angle(axis, beyond));
    EXPECT_GE(big.angle, T(0));
    EXPECT_LE(big.angle, pi<T>());
    EXPECT_LE(std::abs(big.angle - angle), tol<T>(16));
    EXPECT_LE(ft::dist(big.axis, -axis), tol<T>(64));
  }
}

TYPED_TEST(ExpLog, FullTurnIsMinusOneAndIdentityRotation) {
  using T = TypeParam;
  const quat<T> q = orient::from_axis_angle(vec3<T>{T(0), T(0), T(1)}, T(2) * pi<T>());
  EXPECT_LE(ft::dist(q, -quat<T>::identity()), tol<T>(2));
  EXPECT_TRUE(orient::same_rotation(q, quat<T>::identity()));
}

TYPED_TEST(ExpLog, ToAxisAngleOfNonUnitQ) {
  using T = TypeParam;
  ref::rng r(57);
  for (int n = 0; n < 300; ++n) {
    const quat<T> u = r.unit_quat_of<T>();
    const orient::axis_angle<T> a = orient::to_axis_angle(u), b = orient::to_axis_angle(T(3.5) * u);
    EXPECT_LE(std::abs(a.angle - b.angle), tol<T>(8));
    EXPECT_LE(ft::dist(a.axis, b.axis), tol<T>(8) / std::min(T(1), a.angle));
  }
}

TYPED_TEST(ExpLog, RotationVectorOfZeroIsIdentity) {
  using T = TypeParam;
  EXPECT_EQ(orient::from_rotation_vector(vec3<T>{T(0), T(0), T(0)}), quat<T>::identity());
  EXPECT_EQ(orient::to_rotation_vector(quat<T>::identity()), (vec3<T>{T(0), T(0), T(0)}));
  // Documented: works for non-unit q; the identity scaled by 4 still has the zero rotation vector.
  EXPECT_EQ(orient::to_rotation_vector(T(4) * quat<T>::identity()), (vec3<T>{T(0), T(0), T(0)}));
}

TYPED_TEST(ExpLog, FromRotationVectorMatchesReference) {
  using T = TypeParam;
  ref::rng r(58);
  for (const double scale : {1e-10, 1e-5, 1e-2, 1.0, 3.0}) {
    for (int n = 0; n < 300; ++n) {
      const vec3<T> rv = static_cast<T>(scale) * r.unit_vec3_of<T>() * ft::uniform<T>(r, 0.5, 1.0);
      const quat<T> q = orient::from_rotation_vector(rv);
      const ref::vec3 er = ref::from(rv);
      const ref::quat exact = ref::from_axis_angle(er, ref::norm(er));
      EXPECT_LE(ft::angle_error_eps(q, exact), 3.0 * bound_scale) << scale;  // documented: <= 3 eps
      EXPECT_LE(ft::unit_error_eps(q), 2.0 * bound_scale) << scale;
    }
  }
}

TYPED_TEST(ExpLog, RotationVectorRoundTrip) {
  using T = TypeParam;
  ref::rng r(59);
  for (const double scale : {1e-10, 1e-5, 1e-2, 1.0, 3.0}) {
    for (int n = 0; n < 300; ++n) {
      const vec3<T> rv = static_cast<T>(scale) * r.unit_vec3_of<T>() * ft::uniform<T>(r, 0.5, 1.0);
      const vec3<T> back = orient::to_rotation_vector(orient::from_rotation_vector(rv));
      // Relative error: the two maps' contracts (3 eps and 2 eps) add.
      EXPECT_LE(ft::dist(back, rv), tol<T>(6) * norm(rv)) << scale;
    }
  }
}

TYPED_TEST(ExpLog, ToRotationVectorIsSignInsensitiveAndAtMostPi) {
  using T = TypeParam;
  ref::rng r(60);
  for (int n = 0; n < 1000; ++n) {
    const quat<T> q = r.unit_quat_of<T>();
    const vec3<T> a = orient::to_rotation_vector(q);
    EXPECT_LE(norm(a), pi<T>() * (T(1) + tol<T>(2)));
    if (q.w != T(0)) {
      EXPECT_EQ(orient::to_rotation_vector(-q), a);
    }
    // It is the same rotation.
    EXPECT_TRUE(orient::same_rotation(orient::from_rotation_vector(a), q, tol<T>(16)));
    // Non-unit q has the rotation vector of q / |q|.
    EXPECT_LE(ft::dist(orient::to_rotation_vector(T(0.125) * q), a), tol<T>(8) * (T(1) + norm(a)));
  }
}

// q whose |v|^2 overflows to infinity or underflows (finite components): the rescaled branch gives
// the rotation of q / |q|, in every build (under -ffinite-math-only the branch tests bit patterns).
TYPED_TEST(ExpLog, ToRotationVectorAndAxisAngleRescaleHugeAndTinyQ) {
  using T = TypeParam;
  const quat<T> unit{T(0.5), T(0.5), T(0.5), T(0.5)};  // 120 degrees about (1, 1, 1) / sqrt 3
  const vec3<T> expected = orient::to_rotation_vector(unit);
  const T big = (std::numeric_limits<T>::max)() / T(4), tiny = std::sqrt((std::numeric_limits<T>::min)()) / T(8);
  for (const T s : {big, tiny}) {
    const quat<T> q = s * unit;
    EXPECT_LE(ft::dist(orient::to_rotation_vector(q), expected), tol<T>(8)) << s;
    const orient::axis_angle<T> aa = orient::to_axis_angle(q);
    EXPECT_LE(ft::dist(aa.angle * aa.axis, expected), tol<T>(8)) << s;
  }
}

TYPED_TEST(ExpLog, ToRotationVectorMatchesReference) {
  using T = TypeParam;
  ref::rng r(61);
  for (const double angle : {1e-10, 1e-4, 0.5, 2.0, 3.1415}) {
    for (int n = 0; n < 200; ++n) {
      const quat<T> q = ref::to<T>(ref::rotation_by(r, ref::real(angle)));
      const ref::quat eq = ref::from(q);
      // Exact rotation vector of the rounded q: 2 atan2(|v|, w) v / |v| with w >= 0 here.
      const ref::vec3 v{eq.x, eq.y, eq.z};
      const ref::real vn = ref::norm(v);
      const ref::vec3 exact = (2 * atan2(vn, eq.w) / vn) * v;
      const vec3<T> got = orient::to_rotation_vector(q);
      const ref::real err = ref::norm(ref::from(got) - exact) / ref::norm(exact);
      EXPECT_LE(ref::in_eps<T>(err), 3.0 * bound_scale) << angle;  // documented: <= 2 eps relative (+ rounding to T)
    }
  }
}

TYPED_TEST(ExpLog, ExpOfPureQuaternionIsRotationVectorMap) {
  using T = TypeParam;
  ref::rng r(62);
  for (int n = 0; n < 500; ++n) {
    const vec3<T> rv = ft::uniform_vec3<T>(r, -2, 2);
    const quat<T> e = orient::exp(orient::make_quat(T(0), rv / T(2)));
    EXPECT_LE(ft::dist(e, orient::from_rotation_vector(rv)), tol<T>(4));
  }
}

TYPED_TEST(ExpLog, ExpOfRealsAndZero) {
  using T = TypeParam;
  EXPECT_EQ(orient::exp(quat<T>{T(0), T(0), T(0), T(0)}), quat<T>::identity());
  const quat<T> e1 = orient::exp(quat<T>{T(1), T(0), T(0), T(0)});
  // The scalar part is not dropped (GLM's exp drops it). One ulp of slack: the compiler may fold
  // std::exp of a constant with a correctly rounded value that the run-time libm differs from.
  EXPECT_LE(std::abs(e1.w - std::exp(T(1))), tol<T>(4));
  EXPECT_EQ(e1.x, T(0));
  const quat<T> e2 = orient::exp(quat<T>{T(-2), T(0), T(0), T(0)});
  EXPECT_LE(std::abs(e2.w - std::exp(T(-2))), tol<T>(1));
}

TYPED_TEST(ExpLog, ExpLogRoundTripForNonUnitQ) {
  using T = TypeParam;
  ref::rng r(63);
  for (int n = 0; n < 2000; ++n) {
    const T scale = std::exp(ft::uniform<T>(r, -3, 3));
    const quat<T> q = scale * r.unit_quat_of<T>();  // any sign of w, norms e^-3 .. e^3
    const quat<T> back = orient::exp(orient::log(q));
    // exp(log q) == q: relative error a few eps (e^(ln|q|) and atan2 round once or twice each).
    EXPECT_LE(ft::dist(back, q), tol<T>(16) * norm(q)) << scale;
  }
}

TYPED_TEST(ExpLog, ExpLogRoundTripForTinyAngles) {
  using T = TypeParam;
  ref::rng r(64);
  for (const double angle : {0.0, 1e-30, 1e-12, 1e-7}) {
    for (int n = 0; n < 100; ++n) {
      const quat<T> q = T(2) * ref::to<T>(ref::rotation_by(r, ref::real(angle)));
      const quat<T> back = orient::exp(orient::log(q));
      EXPECT_LE(ft::dist(back, q), tol<T>(16)) << angle;
      // In particular not the zero quaternion (GLM's exp(log(q)) for angles below eps).
      EXPECT_GT(norm(back), T(1));
    }
  }
}

TYPED_TEST(ExpLog, LogOfPositiveRealIsReal) {
  using T = TypeParam;
  const quat<T> l = orient::log(quat<T>{T(3), T(0), T(0), T(0)});
  EXPECT_LE(std::abs(l.w - std::log(T(3))), tol<T>(2));  // (constant folding may differ by an ulp)
  EXPECT_EQ(l.vec(), (vec3<T>{T(0), T(0), T(0)}));
  EXPECT_EQ(orient::log(quat<T>::identity()), (quat<T>{T(0), T(0), T(0), T(0)}));
}

TYPED_TEST(ExpLog, LogOfNegativeRealIsPiAboutX) {
  using T = TypeParam;
  // Documented: log(-a) = ln a + pi i (any unit imaginary would do; x is chosen).
  const quat<T> l = orient::log(quat<T>{T(-2), T(0), T(0), T(0)});
  EXPECT_LE(std::abs(l.w - std::log(T(2))), tol<T>(1));
  EXPECT_EQ(l.x, pi<T>());
  EXPECT_EQ(l.y, T(0));
  EXPECT_EQ(l.z, T(0));
  // And exp brings it back to -2 (the vector part is sin(pi) ~ eps, not exactly 0).
  const quat<T> back = orient::exp(l);
  EXPECT_LE(ft::dist(back, quat<T>{T(-2), T(0), T(0), T(0)}), tol<T>(8));
}

TYPED_TEST(ExpLog, LogOfUnitHasZeroScalarAndHalfRotationVector) {
  using T = TypeParam;
  ref::rng r(65);
  for (int n = 0; n < 500; ++n) {
    const quat<T> q = canonical(r.unit_quat_of<T>());
    const quat<T> l = orient::log(q);
    EXPECT_LE(std::abs(l.w), tol<T>(2));
    EXPECT_LE(ft::dist(T(2) * l.vec(), orient::to_rotation_vector(q)), tol<T>(8));
  }
}

TYPED_TEST(ExpLog, PowZeroIsOneAndPowOneIsQ) {
  using T = TypeParam;
  ref::rng r(66);
  for (int n = 0; n < 1000; ++n) {
    const quat<T> q = r.unit_quat_of<T>();  // both signs of w, including w < -0.878
    EXPECT_EQ(orient::pow(q, T(0)), quat<T>::identity());
    EXPECT_LE(ft::dist(orient::pow(q, T(1)), q), tol<T>(8));
  }
}

TYPED_TEST(ExpLog, PowHalfSquaredIsQ) {
  using T = TypeParam;
  ref::rng r(67);
  for (int n = 0; n < 1000; ++n) {
    const quat<T> q = r.unit_quat_of<T>();
    const quat<T> h = orient::pow(q, T(0.5));
    EXPECT_LE(ft::dist(h * h, q), tol<T>(16));
    // For a unit q the square root is unit.
    EXPECT_LE(ft::unit_error_eps(h), 4.0 * bound_scale);
  }
}

TYPED_TEST(ExpLog, PowAddsExponentsAndMinusOneIsInverse) {
  using T = TypeParam;
  ref::rng r(68);
  for (int n = 0; n < 500; ++n) {
    const quat<T> q = T(1.5) * r.unit_quat_of<T>();
    const T s = ft::uniform<T>(r, -2, 2), t = ft::uniform<T>(r, -2, 2);
    EXPECT_LE(ft::dist(orient::pow(q, s) * orient::pow(q, t), orient::pow(q, s + t)), tol<T>(64) * norm(orient::pow(q, s + t)));
    EXPECT_LE(ft::dist(orient::pow(q, T(-1)), inverse(q)), tol<T>(16));
    EXPECT_LE(ft::dist(orient::pow(q, T(2)), q * q), tol<T>(32));
  }
}

TYPED_TEST(ExpLog, PowOfCanonicalScalesTheRotationAngle) {
  using T = TypeParam;
  ref::rng r(69);
  int negative_w = 0;
  for (int n = 0; n < 1000; ++n) {
    const quat<T> q = r.unit_quat_of<T>();
    negative_w += q.w < T(0);
    const orient::axis_angle<T> aa = orient::to_axis_angle(q);  // angle in [0, pi]
    const T t = ft::uniform<T>(r, 0, 1);
    const quat<T> p = orient::pow(canonical(q), t);
    // Documented: for w >= 0, q^t is the rotation by t times q's angle about q's axis.
    const quat<T> expected = orient::from_axis_angle(aa.axis, t * aa.angle);
    EXPECT_TRUE(orient::same_rotation(p, expected, tol<T>(32))) << orient::angle_between(p, expected);
  }
  EXPECT_GT(negative_w, 300);  // the w < 0 inputs were really exercised
}

TYPED_TEST(ExpLog, PowOfNegativeWGoesTheLongWay) {
  using T = TypeParam;
  // Documented: log is not canonicalised, so for w < 0 pow follows the long way round: q^(1/2) of
  // q = -(rotation by 0.2 about z), i.e. the rotation by 2 pi - 0.2, is the rotation by pi - 0.1.
  const vec3<T> z{T(0), T(0), T(1)};
  const quat<T> q = -orient::from_axis_angle(z, T(0.2));
  const quat<T> h = orient::pow(q, T(0.5));
  EXPECT_LE(std::abs(orient::angle_between(h, quat<T>::identity()) - (pi<T>() - T(0.1))), tol<T>(16));
  // While the canonical representative gives the short way.
  EXPECT_TRUE(orient::same_rotation(orient::pow(canonical(q), T(0.5)), orient::from_axis_angle(z, T(0.1)), tol<T>(16)));
}

// detail::atan2_first_quadrant(vn, w), to_axis_angle's and to_rotation_vector's angle, against long
// double atan2 (a < 2^-10 ulp proxy for double): random pairs over the quadrant at several scales,
// the diagonal and its neighbours (where the select switches to pi/2 - atan), w = 0 (exactly pi)
// and w = +-tan(pi/8) vn (the kernel's reduction boundary). Error in ulp of the result.
TYPED_TEST(ExpLog, Atan2FirstQuadrantMatchesAtan2) {
  using T = TypeParam;
  if constexpr (std::is_same<T, long double>::value) {
    GTEST_SKIP() << "long double forwards to std::atan2";
  } else {
    std::mt19937_64 rng(53);
    std::uniform_real_distribution<double> angle(0.0, 1.5707963267948966), scale(0.25, 4.0);
    std::vector<std::pair<T, T>> in;
    for (int i = 0; i < 200000; ++i) {
      const double a = angle(rng), r = scale(rng);
      in.push_back({static_cast<T>(r * std::sin(a)), static_cast<T>(r * std::cos(a))});
    }
    for (int i = 0; i < 2000; ++i) {
      const T x = static_cast<T>(scale(rng));
      T y = x;
      for (int k = 0; k < i % 8; ++k) y = std::nextafter(y, T(0));
      in.push_back({x, y});  // vn = x >= w = y: above or on the diagonal
      in.push_back({y, x});
      const T b = static_cast<T>(static_cast<double>(x) * 0.41421356237309503);
      in.push_back({x, b});
      in.push_back({b, x});
    }
    in.push_back({T(1), T(0)});
    in.push_back({T(0.5), T(0)});
    ft::worst_case worst;
    for (const auto& [vn, w] : in) {
      if (vn < std::sqrt(std::numeric_limits<T>::min())) continue;  // outside the documented domain
      const long double e = std::atan2(static_cast<long double>(vn), static_cast<long double>(w));
      const long double ulp = std::ldexp(1.0L, std::ilogb(e) - std::numeric_limits<T>::digits + 1);
      const T got = orient::detail::atan2_first_quadrant(vn, w);
      worst.add(static_cast<double>(std::fabs(static_cast<long double>(got) - e) / ulp),
                [&, vn = vn, w = w] { return ft::describe("atan2_first_quadrant(", vn, ",", w, ") =", got); });
    }
    std::printf("[atan2_first_quadrant] %s %.3f ulp\n", ft::type_name<T>(), worst.error);
    // Documented: float correctly rounded to 2^-11 ulp (evaluated in double); double the octant
    // kernel's 1.52 ulp (kernels.hpp, atan2_d), or pi/2 - a with one more rounding, <= 1.52 ulp.
    const double bound = std::is_same<T, float>::value ? 0.502 : 1.52;
    EXPECT_LE(worst.error, bound * bound_scale) << worst;
    if (orient_test::fast_math) {  // pi/2 within 4 x its half-ulp rounding
      EXPECT_LE(std::fabs(static_cast<long double>(orient::detail::atan2_first_quadrant(T(1), T(0))) - std::atan2(1.0L, 0.0L)),
                2.0L * static_cast<long double>(std::numeric_limits<T>::epsilon()));
    } else {
      EXPECT_EQ(orient::detail::atan2_first_quadrant(T(1), T(0)), static_cast<T>(std::atan2(1.0L, 0.0L)));
    }
    if (!orient_test::finite_math_only) {  // NaN is unspecified under -ffinite-math-only
      EXPECT_TRUE(orient::detail::is_nan(orient::detail::atan2_first_quadrant(T(1), std::numeric_limits<T>::quiet_NaN())));
    }
  }
}

}  // namespace
