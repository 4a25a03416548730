// Functional tests of homogeneous transforms (transform.hpp): translation, scaling, rotations about
// the coordinate axes, points versus vectors, projection, rigid inverse, and TRS composition and
// decomposition with its refusals. Integer examples are by hand; rotations are checked against
// the quaternion path and the 113-bit reference.
#include "functional_support.hpp"

namespace {

using orient::mat3;
using orient::mat4;
using orient::quat;
using orient::vec3;
using orient::vec4;

template <class T> class Transform : public ::testing::Test {};
TYPED_TEST_SUITE(Transform, ft::AllScalars, ft::ScalarNames);

template <class T> vec3<T> e(std::size_t i) {
  vec3<T> v{T(0), T(0), T(0)};
  v[i] = T(1);
  return v;
}

TYPED_TEST(Transform, TranslationLayoutAndAction) {
  using T = TypeParam;
  const mat4<T> m = orient::translation(vec3<T>{T(1), T(-2), T(3)});
  EXPECT_EQ(m.column(3), (vec4<T>{T(1), T(-2), T(3), T(1)}));
  // Column-major: the translation is data()[12..14], as OpenGL expects.
  EXPECT_EQ(m.data()[12], T(1));
  EXPECT_EQ(m.data()[13], T(-2));
  EXPECT_EQ(m.data()[14], T(3));
  EXPECT_EQ(orient::upper_left(m), mat3<T>::identity());
  EXPECT_EQ(orient::transform_point(m, vec3<T>{T(4), T(5), T(6)}), (vec3<T>{T(5), T(3), T(9)}));
  EXPECT_EQ(orient::transform_vector(m, vec3<T>{T(4), T(5), T(6)}), (vec3<T>{T(4), T(5), T(6)}));
  // Translations compose by adding, exactly on integers.
  EXPECT_EQ(m * orient::translation(vec3<T>{T(10), T(20), T(30)}), orient::translation(vec3<T>{T(11), T(18), T(33)}));
}

TYPED_TEST(Transform, ScalingLayoutAndAction) {
  using T = TypeParam;
  const mat4<T> m = orient::scaling(vec3<T>{T(2), T(-3), T(0.5)});
  EXPECT_EQ(m(0, 0), T(2));
  EXPECT_EQ(m(1, 1), T(-3));
  EXPECT_EQ(m(2, 2), T(0.5));
  EXPECT_EQ(m(3, 3), T(1));
  EXPECT_EQ(m(0, 1), T(0));
  EXPECT_EQ(m(0, 3), T(0));
  EXPECT_EQ(orient::transform_point(m, vec3<T>{T(1), T(1), T(4)}), (vec3<T>{T(2), T(-3), T(2)}));
  EXPECT_EQ(orient::determinant(m), T(-3));
}

TYPED_TEST(Transform, AxisRotationsAreRightHanded) {
  using T = TypeParam;
  const T quarter = orient::pi_v<T> / T(2);
  // Counter-clockwise looking down the axis: x -> y about z, y -> z about x, z -> x about y.
  EXPECT_LE(ft::dist(orient::transform_vector(orient::rotation_z(quarter), e<T>(0)), e<T>(1)), ft::n_eps<T>(2));
  EXPECT_LE(ft::dist(orient::transform_vector(orient::rotation_x(quarter), e<T>(1)), e<T>(2)), ft::n_eps<T>(2));
  EXPECT_LE(ft::dist(orient::transform_vector(orient::rotation_y(quarter), e<T>(2)), e<T>(0)), ft::n_eps<T>(2));
  EXPECT_LE(ft::dist(orient::transform_vector(orient::rotation_z(quarter), e<T>(1)), -e<T>(0)), ft::n_eps<T>(2));
  // Each fixes its own axis exactly.
  EXPECT_EQ(orient::transform_vector(orient::rotation_x(T(0.7)), e<T>(0)), e<T>(0));
  EXPECT_EQ(orient::transform_vector(orient::rotation_y(T(0.7)), e<T>(1)), e<T>(1));
  EXPECT_EQ(orient::transform_vector(orient::rotation_z(T(0.7)), e<T>(2)), e<T>(2));
}

TYPED_TEST(Transform, AxisRotationsMatchQuaternionRotation) {
  using T = TypeParam;
  ref::rng r(81);
  for (int n = 0; n < 1000; ++n) {
    const T angle = ft::uniform<T>(r, -7, 7);
    const mat4<T> ms[3] = {orient::rotation_x(angle), orient::rotation_y(angle), orient::rotation_z(angle)};
    for (std::size_t i = 0; i < 3; ++i) {
      const mat4<T> from_q = orient::to_mat4(orient::from_axis_angle(e<T>(i), angle));
      // Both are a couple of eps from exact (cos / sin versus half-angle products).
      EXPECT_LE(ft::max_abs_diff(ms[i], from_q), ft::n_eps<T>(6)) << i << " " << angle;
      const mat3<T> exact = ref::to<T>(ref::to_mat3(ref::from_axis_angle(ref::from(e<T>(i)), ref::real(angle))));
      EXPECT_LE(ft::max_abs_diff(orient::upper_left(ms[i]), exact), ft::n_eps<T>(2)) << i << " " << angle;
      EXPECT_EQ(ms[i].row(3), (vec4<T>{T(0), T(0), T(0), T(1)}));
      EXPECT_EQ(ms[i].column(3), (vec4<T>{T(0), T(0), T(0), T(1)}));
    }
  }
}

TYPED_TEST(Transform, AxisRotationsComposeByAddingAngles) {
  using T = TypeParam;
  ref::rng r(82);
  for (int n = 0; n < 300; ++n) {
    const T a = ft::uniform<T>(r, -3, 3), b = ft::uniform<T>(r, -3, 3);
    EXPECT_LE(ft::max_abs_diff(orient::rotation_x(a) * orient::rotation_x(b), orient::rotation_x(a + b)), ft::n_eps<T>(8));
    EXPECT_LE(ft::max_abs_diff(orient::rotation_y(a) * orient::rotation_y(b), orient::rotation_y(a + b)), ft::n_eps<T>(8));
    EXPECT_LE(ft::max_abs_diff(orient::rotation_z(a) * orient::rotation_z(b), orient::rotation_z(a + b)), ft::n_eps<T>(8));
    EXPECT_LE(ft::max_abs_diff(orient::rotation_z(a) * orient::rotation_z(-a), mat4<T>::identity()), ft::n_eps<T>(4));
  }
}

TYPED_TEST(Transform, PointVersusVector) {
  using T = TypeParam;
  ref::rng r(83);
  for (int n = 0; n < 500; ++n) {
    const vec3<T> t = ft::uniform_vec3<T>(r, -10, 10), p = ft::uniform_vec3<T>(r, -10, 10);
    const mat4<T> m =
        orient::translation(t) * orient::to_mat4(r.unit_quat_of<T>()) * orient::scaling(ft::uniform_vec3<T>(r, 0.5, 2));
    const vec3<T> tp = orient::transform_point(m, p), tv = orient::transform_vector(m, p);
    // A point picks up the translation, a direction does not.
    EXPECT_LE(ft::dist(tp - tv, t), ft::n_eps<T>(64));
    // Both are the homogeneous product with w = 1 and w = 0.
    const vec4<T> hp = m * vec4<T>{p.x, p.y, p.z, T(1)}, hv = m * vec4<T>{p.x, p.y, p.z, T(0)};
    EXPECT_LE(ft::dist(tp, vec3<T>{hp.x, hp.y, hp.z}), ft::n_eps<T>(32));
    EXPECT_LE(ft::dist(tv, vec3<T>{hv.x, hv.y, hv.z}), ft::n_eps<T>(32));
    EXPECT_EQ(hp.w, T(1));
    EXPECT_EQ(hv.w, T(0));
  }
}

TYPED_TEST(Transform, ProjectPointDividesByW) {
  using T = TypeParam;
  // A minimal perspective matrix: w' = z, so the result is p / p.z (by hand: (2, 4, 2) -> (1, 2, 1)).
  mat4<T> m = mat4<T>::identity();
  m(3, 2) = T(1);
  m(3, 3) = T(0);
  EXPECT_EQ(orient::project_point(m, vec3<T>{T(2), T(4), T(2)}), (vec3<T>{T(1), T(2), T(1)}));
  EXPECT_EQ(orient::project_point(m, vec3<T>{T(-3), T(6), T(-3)}), (vec3<T>{T(1), T(-2), T(1)}));
  // For an affine matrix the divide is by 1: project_point == transform_point.
  ref::rng r(84);
  const mat4<T> a = orient::translation(ft::uniform_vec3<T>(r, -5, 5)) * orient::to_mat4(r.unit_quat_of<T>());
  const vec3<T> p = ft::uniform_vec3<T>(r, -5, 5);
  EXPECT_EQ(orient::project_point(a, p), orient::transform_point(a, p));
}

TYPED_TEST(Transform, RigidInverseInvertsRigidTransforms) {
  using T = TypeParam;
  ref::rng r(85);
  for (int n = 0; n < 1000; ++n) {
    const mat4<T> m = orient::translation(ft::uniform_vec3<T>(r, -10, 10)) * orient::to_mat4(r.unit_quat_of<T>());
    const mat4<T> mi = orient::rigid_inverse(m);
    // Translations up to 10 * sqrt(3): residuals scale with them.
    EXPECT_LE(ft::max_abs_diff(mi * m, mat4<T>::identity()), ft::n_eps<T>(64));
    EXPECT_LE(ft::max_abs_diff(m * mi, mat4<T>::identity()), ft::n_eps<T>(64));
    // It agrees with the general inverse, and its rotation block is exactly the transpose.
    EXPECT_LE(ft::max_abs_diff(mi, orient::inverse(m)), ft::n_eps<T>(64));
    EXPECT_EQ(orient::upper_left(mi), orient::transpose(orient::upper_left(m)));
    EXPECT_EQ(mi.row(3), (vec4<T>{T(0), T(0), T(0), T(1)}));
    const vec3<T> p = ft::uniform_vec3<T>(r, -10, 10);
    EXPECT_LE(ft::dist(orient::transform_point(mi, orient::transform_point(m, p)), p), ft::n_eps<T>(128));
  }
}

TYPED_TEST(Transform, RigidInverseOfPureTranslationIsExact) {
  using T = TypeParam;
  const vec3<T> t{T(1.5), T(-2.25), T(8)};
  EXPECT_EQ(orient::rigid_inverse(orient::translation(t)), orient::translation(-t));
}

TYPED_TEST(Transform, ComposeTrsIsTranslationRotationScale) {
  using T = TypeParam;
  ref::rng r(86);
  for (int n = 0; n < 500; ++n) {
    const orient::trs<T> x{ft::uniform_vec3<T>(r, -10, 10), r.unit_quat_of<T>(), ft::uniform_vec3<T>(r, 0.1, 4)};
    const mat4<T> m = orient::compose_trs(x);
    const mat4<T> expected = orient::translation(x.translation) * orient::to_mat4(x.rotation) * orient::scaling(x.scale);
    EXPECT_LE(ft::max_abs_diff(m, expected), ft::n_eps<T>(8));
    // Scale first, then rotate, then translate.
    const vec3<T> p = ft::uniform_vec3<T>(r, -1, 1);
    const vec3<T> s{x.scale.x * p.x, x.scale.y * p.y, x.scale.z * p.z};
    EXPECT_LE(ft::dist(orient::transform_point(m, p), orient::rotate(x.rotation, s) + x.translation), ft::n_eps<T>(64));
  }
}

TYPED_TEST(Transform, DecomposeTrsRoundTrip) {
  using T = TypeParam;
  ref::rng r(87);
  for (int n = 0; n < 1000; ++n) {
    const orient::trs<T> x{ft::uniform_vec3<T>(r, -10, 10), r.unit_quat_of<T>(), ft::uniform_vec3<T>(r, 0.1, 4)};
    const auto d = orient::checked_decompose_trs(orient::compose_trs(x));
    ASSERT_TRUE(d) << orient::to_string(d.error);
    EXPECT_EQ(d.value.translation, x.translation);  // copied, exact
    for (std::size_t i = 0; i < 3; ++i) EXPECT_LE(std::abs(d.value.scale[i] - x.scale[i]), ft::n_eps<T>(4) * x.scale[i]);
    EXPECT_LE(orient::angle_between(d.value.rotation, x.rotation), ft::n_eps<T>(16));
    EXPECT_LE(ft::unit_error_eps(d.value.rotation), 2.0);
  }
}

TYPED_TEST(Transform, DecomposeTrsOfTwoNegativeScalesIsAHalfTurn) {
  using T = TypeParam;
  // diag(-2, -3, 4) has det > 0: it is a half turn about z with scale (2, 3, 4), not a reflection.
  const auto d = orient::checked_decompose_trs(orient::scaling(vec3<T>{T(-2), T(-3), T(4)}));
  ASSERT_TRUE(d) << orient::to_string(d.error);
  EXPECT_EQ(d.value.scale, (vec3<T>{T(2), T(3), T(4)}));
  EXPECT_TRUE(orient::same_rotation(d.value.rotation, quat<T>{T(0), T(0), T(0), T(1)}));
}

TYPED_TEST(Transform, DecomposeTrsReportsReflection) {
  using T = TypeParam;
  ref::rng r(88);
  for (int n = 0; n < 100; ++n) {
    vec3<T> s = ft::uniform_vec3<T>(r, 0.5, 2);
    s[static_cast<std::size_t>(n % 3)] *= T(-1);
    const orient::trs<T> x{ft::uniform_vec3<T>(r, -1, 1), r.unit_quat_of<T>(), s};
    const auto d = orient::checked_decompose_trs(orient::compose_trs(x));
    EXPECT_FALSE(d);
    EXPECT_EQ(d.error, orient::status::reflection);
    EXPECT_TRUE(ft::all_nan(d.value.rotation));
  }
}

TYPED_TEST(Transform, DecomposeTrsReportsSingular) {
  using T = TypeParam;
  for (std::size_t i = 0; i < 3; ++i) {
    vec3<T> s{T(1), T(2), T(3)};
    s[i] = T(0);
    const auto d = orient::checked_decompose_trs(orient::scaling(s));
    EXPECT_EQ(d.error, orient::status::singular) << i;
  }
  // Rank 2 without a zero column: the third column is the sum of the first two.
  mat4<T> m = mat4<T>::identity();
  m(0, 2) = T(1);
  m(1, 2) = T(1);
  m(2, 2) = T(0);
  EXPECT_EQ(orient::checked_decompose_trs(m).error, orient::status::singular);
}

TYPED_TEST(Transform, DecomposeTrsReportsNotAffine) {
  using T = TypeParam;
  for (std::size_t c = 0; c < 4; ++c) {
    mat4<T> m = mat4<T>::identity();
    m(3, c) += T(0.5);
    const auto d = orient::checked_decompose_trs(m);
    EXPECT_EQ(d.error, orient::status::not_affine) << c;
  }
  // A perspective matrix is not affine either.
  mat4<T> p = mat4<T>::identity();
  p(3, 2) = T(-1);
  p(3, 3) = T(0);
  EXPECT_EQ(orient::checked_decompose_trs(p).error, orient::status::not_affine);
}

TYPED_TEST(Transform, DecomposeTrsReportsNotFinite) {
  using T = TypeParam;
  for (std::size_t i = 0; i < 16; ++i) {
    mat4<T> m = mat4<T>::identity();
    m.data()[i] = i % 2 ? std::numeric_limits<T>::infinity() : std::numeric_limits<T>::quiet_NaN();
    const auto d = orient::checked_decompose_trs(m);
    EXPECT_EQ(d.error, orient::status::not_finite) << i;
  }
}

TYPED_TEST(Transform, DecomposeTrsAbsorbsRoundingButKeepsRotation) {
  using T = TypeParam;
  ref::rng r(89);
  for (int n = 0; n < 200; ++n) {
    // A product of several TRS matrices with uniform scale is again TRS (rounding aside).
    mat4<T> m = mat4<T>::identity();
    quat<T> q = quat<T>::identity();
    T scale = T(1);
    for (int k = 0; k < 4; ++k) {
      const quat<T> qk = r.unit_quat_of<T>();
      const T sk = ft::uniform<T>(r, 0.5, 2);
      m = m * orient::compose_trs(orient::trs<T>{ft::uniform_vec3<T>(r, -1, 1), qk, vec3<T>{sk, sk, sk}});
      q = q * qk;
      scale *= sk;
    }
    const auto d = orient::checked_decompose_trs(m);
    ASSERT_TRUE(d) << orient::to_string(d.error);
    EXPECT_LE(orient::angle_between(d.value.rotation, q), ft::n_eps<T>(64));
    for (std::size_t i = 0; i < 3; ++i) EXPECT_LE(std::abs(d.value.scale[i] - scale), ft::n_eps<T>(64) * scale);
    EXPECT_LE(ft::max_abs_diff(orient::compose_trs(d.value), m), ft::n_eps<T>(64) * ft::max_abs(m));
  }
}

}  // namespace
