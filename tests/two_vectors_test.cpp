// Functional tests of from_two_vectors and any_perpendicular (two_vectors.hpp): the result maps a
// to b's direction, is the shortest arc (axis perpendicular to both, angle = angle between them),
// is unit, and behaves at the edges: identical, nearly parallel, nearly and exactly antipodal,
// non-unit and zero inputs. Expected values come from the 113-bit reference.
#include "functional_support.hpp"

#include <vector>

namespace {

using orient::quat;
using orient::vec3;

template <class T> class TwoVectors : public ::testing::Test {};
TYPED_TEST_SUITE(TwoVectors, ft::AllScalars, ft::ScalarNames);

/// The exact shortest-arc rotation from a / |a| to b / |b| (Melax's normalize(|a||b| + a.b, a x b),
/// in 113-bit arithmetic; not for exactly antipodal inputs).
inline ref::quat exact_arc(const ref::vec3& a, const ref::vec3& b) {
  const ref::vec3 c = ref::cross(a, b);
  return ref::normalize(ref::quat{ref::norm(a) * ref::norm(b) + ref::dot(a, b), c.x, c.y, c.z});
}

/// The exact angle between two vectors.
inline ref::real exact_angle(const ref::vec3& a, const ref::vec3& b) {
  return atan2(ref::norm(ref::cross(a, b)), ref::dot(a, b));
}

/// b: the unit vector at angle `angle` from the unit a, in a random plane, exact then rounded to T.
template <class T> vec3<T> at_angle_from(ref::rng& r, const vec3<T>& a, double angle) {
  const ref::vec3 ea = ref::normalize(ref::from(a));
  const ref::vec3 axis = ref::normalize(ref::cross(ea, r.unit_vec3()));
  return ref::to<T>(ref::rotate(ref::from_axis_angle(axis, ref::real(angle)), ea));
}

TYPED_TEST(TwoVectors, MapsAToBForRandomUnitPairs) {
  using T = TypeParam;
  ref::rng r(71);
  for (int n = 0; n < 2000; ++n) {
    const vec3<T> a = r.unit_vec3_of<T>(), b = r.unit_vec3_of<T>();
    const quat<T> q = orient::from_two_vectors(a, b);
    // Documented: direction residual <= 3 eps, unit to 2 eps.
    EXPECT_LE(ft::dist(orient::rotate(q, a), b), ft::n_eps<T>(4));
    EXPECT_LE(ft::unit_error_eps(q), 2.0);
    EXPECT_GE(q.w, T(0));  // the shortest arc has angle <= pi, so w = cos(angle / 2) >= 0
  }
}

TYPED_TEST(TwoVectors, IsTheExactShortestArc) {
  using T = TypeParam;
  ref::rng r(72);
  for (int n = 0; n < 2000; ++n) {
    const vec3<T> a = r.unit_vec3_of<T>(), b = r.unit_vec3_of<T>();
    const quat<T> q = orient::from_two_vectors(a, b);
    const ref::vec3 ea = ref::from(a), eb = ref::from(b);
    // Rotation error against the exact shortest arc of these (rounded, ~1-eps-from-unit) inputs;
    // the condition number grows like 1 / |a + b|, so stay away from antipodal here.
    if (ref::norm(ea + eb) < ref::real(0.1)) continue;
    EXPECT_LE(ft::angle_error_eps(q, exact_arc(ea, eb)), 8.0);
  }
}

TYPED_TEST(TwoVectors, AxisIsPerpendicularAndAngleIsTheAngleBetween) {
  using T = TypeParam;
  ref::rng r(73);
  for (int n = 0; n < 1000; ++n) {
    const vec3<T> a = r.unit_vec3_of<T>(), b = r.unit_vec3_of<T>();
    const quat<T> q = orient::from_two_vectors(a, b);
    const orient::axis_angle<T> aa = orient::to_axis_angle(q);
    // Perpendicular to both (the shortest arc turns in the plane of a and b).
    EXPECT_LE(std::abs(dot(q.vec(), a)), ft::n_eps<T>(4));
    EXPECT_LE(std::abs(dot(q.vec(), b)), ft::n_eps<T>(4));
    const double exact = static_cast<double>(exact_angle(ref::from(a), ref::from(b)));
    EXPECT_LE(std::abs(static_cast<double>(aa.angle) - exact), 8 * static_cast<double>(ft::eps<T>)) << exact;
    // The axis has the direction of a x b.
    EXPECT_GT(dot(aa.axis, cross(a, b)), T(0));
  }
}

TYPED_TEST(TwoVectors, IdenticalVectorsGiveIdentity) {
  using T = TypeParam;
  ref::rng r(74);
  for (int n = 0; n < 500; ++n) {
    const vec3<T> a = r.unit_vec3_of<T>();
    const quat<T> q = orient::from_two_vectors(a, a);
    EXPECT_EQ(q.vec(), (vec3<T>{T(0), T(0), T(0)}));  // a x 2a is exactly zero
    EXPECT_LE(std::abs(q.w - T(1)), ft::n_eps<T>(1));
    // Also for a scaled copy of a.
    EXPECT_TRUE(orient::same_rotation(orient::from_two_vectors(a, T(8) * a), quat<T>::identity()));
  }
}

TYPED_TEST(TwoVectors, NearlyParallelIsNotSnappedToIdentity) {
  using T = TypeParam;
  ref::rng r(75);
  for (const double angle : {1e-12, 1e-9, 1e-6, 1e-4, 1e-2}) {
    if (angle < 8 * static_cast<double>(ft::eps<T>)) continue;  // below eps the input rounding dominates
    for (int n = 0; n < 200; ++n) {
      const vec3<T> a = r.unit_vec3_of<T>();
      const vec3<T> b = at_angle_from(r, a, angle);
      const quat<T> q = orient::from_two_vectors(a, b);
      const double exact = static_cast<double>(exact_angle(ref::from(a), ref::from(b)));
      const double got = static_cast<double>(orient::to_axis_angle(q).angle);
      // Absolute angle error a few eps: GLM returns the identity here (error = angle).
      EXPECT_LE(std::abs(got - exact), 4 * static_cast<double>(ft::eps<T>)) << angle;
      EXPECT_LE(ft::dist(orient::rotate(q, a), b), ft::n_eps<T>(4)) << angle;
    }
  }
}

TYPED_TEST(TwoVectors, NearlyAntipodalHasSmallResidual) {
  using T = TypeParam;
  ref::rng r(76);
  for (const double delta : {1e-1, 1e-3, 1e-5, 1e-7, 1e-10, 1e-14, 1e-17}) {
    for (int n = 0; n < 200; ++n) {
      const vec3<T> a = r.unit_vec3_of<T>();
      const vec3<T> b = at_angle_from(r, a, 3.141592653589793238 - delta);
      const quat<T> q = orient::from_two_vectors(a, b);
      // Documented: residual <= 3 eps at every distance from antipodal (no sqrt(eps) floor, no
      // snap to an arbitrary half turn).
      EXPECT_LE(ft::dist(orient::rotate(q, a), b), ft::n_eps<T>(4)) << delta;
      EXPECT_LE(ft::unit_error_eps(q), 2.0) << delta;
    }
  }
}

TYPED_TEST(TwoVectors, ExactlyAntipodalIsHalfTurnAboutPerpendicular) {
  using T = TypeParam;
  ref::rng r(77);
  std::vector<vec3<T>> inputs;
  inputs.reserve(500 + 8);
  for (int n = 0; n < 500; ++n) inputs.push_back(r.unit_vec3_of<T>());
  // The coordinate axes, both signs, are the classic trouble makers (cross with a fixed axis = 0).
  for (std::size_t i = 0; i < 3; ++i) {
    vec3<T> e{T(0), T(0), T(0)};
    e[i] = T(1);
    inputs.push_back(e);
    inputs.push_back(-e);
  }
  for (const vec3<T>& a : inputs) {
    const quat<T> q = orient::from_two_vectors(a, -a);
    EXPECT_EQ(q.w, T(0));
    EXPECT_LE(std::abs(dot(q.vec(), a)), ft::n_eps<T>(4));  // a half turn about an axis perpendicular to a
    EXPECT_LE(ft::unit_error_eps(q), 3.0);
    EXPECT_LE(ft::dist(orient::rotate(q, a), -a), ft::n_eps<T>(4));
  }
}

TYPED_TEST(TwoVectors, NonUnitInputsAreNormalised) {
  using T = TypeParam;
  ref::rng r(78);
  for (int n = 0; n < 1000; ++n) {
    const vec3<T> a = r.unit_vec3_of<T>(), b = r.unit_vec3_of<T>();
    if (norm(a + b) < T(0.1)) continue;  // away from antipodal, where renormalising costs eps / |a + b|
    const T sa = std::exp(ft::uniform<T>(r, -5, 5)), sb = std::exp(ft::uniform<T>(r, -5, 5));
    const quat<T> q = orient::from_two_vectors(sa * a, sb * b);
    const quat<T> u = orient::from_two_vectors(a, b);
    EXPECT_LE(orient::angle_between(q, u), ft::n_eps<T>(16));
    EXPECT_LE(ft::dist(orient::rotate(q, a), b), ft::n_eps<T>(16));
    EXPECT_LE(ft::unit_error_eps(q), 2.0);
  }
}

TYPED_TEST(TwoVectors, NonUnitAntipodalStillHalfTurn) {
  using T = TypeParam;
  const vec3<T> a{T(3), T(0), T(4)};  // length 5
  const quat<T> q = orient::from_two_vectors(a, T(-0.5) * a);
  EXPECT_EQ(q.w, T(0));
  EXPECT_LE(ft::dist(orient::rotate(q, a), -a), ft::n_eps<T>(32));
}

TYPED_TEST(TwoVectors, ZeroOrNaNInputGivesNaN) {
  using T = TypeParam;
  const vec3<T> zero{T(0), T(0), T(0)}, x{T(1), T(0), T(0)};
  const T nan = std::numeric_limits<T>::quiet_NaN();
  // Documented: a zero or non-finite input gives NaN, not an arbitrary rotation.
  EXPECT_FALSE(ft::all_finite(orient::from_two_vectors(zero, x)));
  EXPECT_FALSE(ft::all_finite(orient::from_two_vectors(x, zero)));
  EXPECT_FALSE(ft::all_finite(orient::from_two_vectors(zero, zero)));
  EXPECT_FALSE(ft::all_finite(orient::from_two_vectors(vec3<T>{nan, T(0), T(0)}, x)));
}

TYPED_TEST(TwoVectors, ComposesAlongAGreatCircle) {
  using T = TypeParam;
  ref::rng r(79);
  for (int n = 0; n < 500; ++n) {
    // a, b, c on one great circle with b between a and c: arc(b, c) arc(a, b) = arc(a, c).
    const vec3<T> a = r.unit_vec3_of<T>();
    const ref::vec3 ea = ref::normalize(ref::from(a));
    const ref::vec3 axis = ref::normalize(ref::cross(ea, r.unit_vec3()));
    const vec3<T> b = ref::to<T>(ref::rotate(ref::from_axis_angle(axis, ref::real(0.7)), ea));
    const vec3<T> c = ref::to<T>(ref::rotate(ref::from_axis_angle(axis, ref::real(1.9)), ea));
    const quat<T> ab = orient::from_two_vectors(a, b), bc = orient::from_two_vectors(b, c), ac = orient::from_two_vectors(a, c);
    EXPECT_LE(orient::angle_between(bc * ab, ac), ft::n_eps<T>(16));
  }
}

/// any_perpendicular's accuracy (two_vectors.hpp, 113-bit reference): |p . n| <= 0.58 eps for any
/// n near unit length (p . n = 0 is an identity of the formula, only three roundings remain), and
/// |p| within 2 eps of its exact-arithmetic length sqrt(|n|^2 + (|n|^2 - 1) y^2 / (1 + |z|)^2).
template <class T> void expect_perpendicular_within_bounds(const vec3<T>& n) {
  const vec3<T> p = orient::any_perpendicular(n);
  const ref::vec3 en = ref::from(n), ep = ref::from(p);
  const ref::real n2 = ref::dot(en, en), k = ref::real(1) / (ref::real(1) + abs(en.z));
  const ref::real length = sqrt(n2 + (n2 - 1) * en.y * en.y * k * k);
  EXPECT_LE(ref::in_eps<T>(abs(ref::dot(ep, en))), 0.58) << n.x << " " << n.y << " " << n.z;
  EXPECT_LE(ref::in_eps<T>(abs(ref::norm(ep) - length)), 2.0) << n.x << " " << n.y << " " << n.z;
  // For unit n that is a unit p; n here is unit to ~1.5 eps, which p's length can double.
  EXPECT_LE(ref::in_eps<T>(abs(ref::norm(ep) - 1)), 2.0 + 2.0 * ref::in_eps<T>(abs(sqrt(n2) - 1)))
      << n.x << " " << n.y << " " << n.z;
}

TYPED_TEST(TwoVectors, AnyPerpendicularIsUnitAndPerpendicular) {
  using T = TypeParam;
  ref::rng r(80);
  std::vector<vec3<T>> inputs;
  inputs.reserve(8000 + 8);
  for (int n = 0; n < 2000; ++n) inputs.push_back(r.unit_vec3_of<T>());
  // Near +-x and +-y (where Duff's 1 - x^2 / (1 + |z|) cancelled) and near the z = 0 seam, each
  // normalised in T (unit to rounding only).
  for (int n = 0; n < 2000; ++n) {
    const vec3<T> u = r.unit_vec3_of<T>();
    inputs.push_back(normalize(vec3<T>{u.x, u.y * T(1e-3), u.z * T(1e-5)}));
    inputs.push_back(normalize(vec3<T>{u.x * T(1e-3), u.y, u.z * T(1e-4)}));
    inputs.push_back(normalize(vec3<T>{u.x, u.y, u.z * T(1e-6)}));
  }
  for (const T s : {T(1), T(-1)}) {
    inputs.push_back(vec3<T>{T(0), T(0), s});
    inputs.push_back(vec3<T>{s, T(0), T(0)});
    inputs.push_back(vec3<T>{T(0), s, T(0)});
    inputs.push_back(normalize(vec3<T>{T(1e-3), T(2e-3), s}));
  }
  for (const vec3<T>& n : inputs) expect_perpendicular_within_bounds(n);
}

/// Inputs off unit length by the 4-eps tolerance of from_two_vectors: still perpendicular to
/// rounding (the identity holds for every n); the length follows |n| as documented.
TYPED_TEST(TwoVectors, AnyPerpendicularOfNearlyUnitInputIsPerpendicular) {
  using T = TypeParam;
  ref::rng r(81);
  for (int n = 0; n < 2000; ++n) {
    const vec3<T> u = r.unit_vec3_of<T>();
    const T scale = n % 2 == 0 ? T(1) + T(2) * ft::eps<T> : T(1) - T(2) * ft::eps<T>;
    expect_perpendicular_within_bounds(vec3<T>{u.x * scale, u.y * scale, u.z * scale});
  }
}

}  // namespace
