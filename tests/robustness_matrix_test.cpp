// Bad-input contract, part 2 (docs/robustness.md): matrix.hpp, rotation_matrix.hpp, transform.hpp,
// euler.hpp, angles.hpp.
#include "robustness_support.hpp"

namespace {

using orient::mat3;
using orient::mat4;
using orient::quat;
using orient::status;
using orient::vec3;

template <class T> class RobustMatrix : public ::testing::Test {};
TYPED_TEST_SUITE(RobustMatrix, ft::AllScalars, ft::ScalarNames);

template <class T> mat3<T> some_rotation() {
  return orient::to_mat3(orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)}));
}

// ---- matrix.hpp ----------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, InverseOfSingularAndCheckedInverse) {
  using T = TypeParam;
  const mat3<T> zero{};
  EXPECT_FALSE(ft::all_finite(orient::inverse(zero)));  // inf or NaN, never a finite fake
  const mat3<T> rank2 = mat3<T>::from_rows(T(1), T(2), T(3), T(2), T(4), T(6), T(0), T(1), T(1));
  EXPECT_EQ(orient::checked_inverse(rank2).error, status::singular);
  EXPECT_EQ(orient::checked_inverse(zero).error, status::singular);
  mat3<T> n = some_rotation<T>();
  n(1, 2) = rb::nan<T>;
  const auto cn = orient::checked_inverse(n);
  EXPECT_EQ(cn.error, status::not_finite);
  EXPECT_TRUE(rb::all_nan(cn.value));
  // Accepted: any well-conditioned matrix at any scale (the test is relative to |M|_F^3).
  const mat3<T> a = mat3<T>::from_rows(T(2), T(1), T(0), T(0), T(3), T(1), T(1), T(0), T(4));
  for (const T s : {T(1), T(1e-6), T(1e6)}) {
    const auto c = orient::checked_inverse(s * a);
    ASSERT_TRUE(c) << s;
    EXPECT_EQ(c.value, orient::inverse(s * a));
  }
  EXPECT_EQ(orient::checked_inverse(T(-1) * mat3<T>::identity()).error, status::ok);  // reflections invert fine
}

TYPED_TEST(RobustMatrix, MatrixArithmeticPropagatesNaN) {
  using T = TypeParam;
  mat3<T> m = mat3<T>::identity();
  m(0, 0) = rb::nan<T>;
  EXPECT_TRUE(std::isnan(orient::determinant(m)));
  EXPECT_TRUE(rb::any_nan(m * vec3<T>{T(1), T(0), T(0)}));
  EXPECT_FALSE(m == m);
}

// ---- rotation_matrix.hpp -------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, ToMat3BadQuaternion) {
  using T = TypeParam;
  EXPECT_FALSE(ft::all_finite(orient::to_mat3(quat<T>{T(0), T(0), T(0), T(0)})));  // 1/0: NaN / inf
  const mat3<T> n = orient::to_mat3(quat<T>{rb::nan<T>, T(0), T(0), T(0)});
  EXPECT_TRUE(std::isnan(n(0, 0)));
}

TYPED_TEST(RobustMatrix, ToQuatBadMatrices) {
  using T = TypeParam;
  // NaN element: NaN components, never a finite rotation.
  mat3<T> n = some_rotation<T>();
  n(2, 0) = rb::nan<T>;
  EXPECT_TRUE(rb::any_nan(orient::to_quat(n)));
  // The zero matrix is no rotation; the unchecked to_quat returns a quaternion that is far from
  // unit (documented: use checked_to_quat), the checked one refuses it.
  const quat<T> z = orient::to_quat(mat3<T>{});
  EXPECT_GT(rb::unit_defect_eps(z), 1e3L);
  EXPECT_EQ(orient::checked_to_quat(mat3<T>{}).error, status::singular);
  // A reflection: the unchecked result is not unit either (the magnitudes cannot all be
  // consistent), the checked ones say why.
  const mat3<T> refl = T(-1) * mat3<T>::identity();
  EXPECT_EQ(orient::checked_to_quat(refl).error, status::reflection);
  EXPECT_EQ(orient::checked_to_quat_nearest(refl).error, status::reflection);
  EXPECT_EQ(orient::checked_to_quat(n).error, status::not_finite);
  // Non-orthonormal (scaled by 1.01): checked_to_quat refuses, _nearest accepts and returns the
  // rotation's quaternion.
  const mat3<T> scaled = T(1.01) * some_rotation<T>();
  EXPECT_EQ(orient::checked_to_quat(scaled).error, status::not_orthonormal);
  const auto near = orient::checked_to_quat_nearest(scaled);
  ASSERT_TRUE(near);
  EXPECT_LE(ft::rot_dist(near.value, orient::to_quat(some_rotation<T>())), T(8) * ft::eps<T>);
  EXPECT_TRUE(orient::checked_to_quat(some_rotation<T>()));
  // A near-singular matrix (rank 2 plus rounding) is singular, not "a rotation".
  const mat3<T> flat = mat3<T>::from_rows(T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0));
  EXPECT_EQ(orient::checked_to_quat_nearest(flat).error, status::singular);
  // Huge-scaled rotation: singular test is relative, so accepted by _nearest.
  EXPECT_TRUE(orient::checked_to_quat_nearest(T(1e10) * some_rotation<T>()));
}

TYPED_TEST(RobustMatrix, NearestRotationOfReflectionAndSingular) {
  using T = TypeParam;
  // Documented: det < 0 gives the nearest orthogonal matrix (a reflection), singular gives NaN.
  const mat3<T> r = orient::nearest_rotation(T(-2) * mat3<T>::identity());
  EXPECT_LT(orient::determinant(r), T(0));
  EXPECT_FALSE(ft::all_finite(orient::nearest_rotation(mat3<T>{})));
}

// ---- transform.hpp -------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, DecomposeTrsRefusals) {
  using T = TypeParam;
  const orient::trs<T> x{{T(1), T(2), T(3)}, orient::normalize(quat<T>{T(1), T(2), T(3), T(4)}), {T(2), T(0.5), T(1)}};
  const mat4<T> m = orient::compose_trs(x);
  ASSERT_TRUE(orient::decompose_trs(m));
  mat4<T> bad = m;
  bad(3, 0) = T(0.5);
  EXPECT_EQ(orient::decompose_trs(bad).error, status::not_affine);
  bad = m;
  bad(0, 3) = rb::inf<T>;
  EXPECT_EQ(orient::decompose_trs(bad).error, status::not_finite);
  const orient::trs<T> flat{{T(0), T(0), T(0)}, quat<T>::identity(), {T(1), T(0), T(1)}};
  EXPECT_EQ(orient::decompose_trs(orient::compose_trs(flat)).error, status::singular);
  const orient::trs<T> mirror{{T(0), T(0), T(0)}, quat<T>::identity(), {T(-1), T(1), T(1)}};
  EXPECT_EQ(orient::decompose_trs(orient::compose_trs(mirror)).error, status::reflection);
  // project_point with w = 0 (a point at infinity) divides by zero: inf / NaN, documented.
  mat4<T> p = mat4<T>::identity();
  p(3, 3) = T(0);
  EXPECT_FALSE(ft::all_finite(orient::project_point(p, vec3<T>{T(0), T(0), T(0)})));
}

// ---- euler.hpp -----------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, EulerInvalidOrderAndBadQuaternion) {
  using T = TypeParam;
  const orient::euler_order invalid{0, 0, 1, orient::euler_frame::intrinsic};
  ASSERT_FALSE(invalid.valid());
  EXPECT_STREQ(invalid.name(), "invalid");
  const orient::euler<T> e{T(0.1), T(0.2), T(0.3)};
  EXPECT_TRUE(ft::all_nan(orient::from_euler(e, invalid)));
  EXPECT_TRUE(std::isnan(orient::euler_to_mat3(e, invalid)(0, 0)));
  const orient::euler<T> a = orient::to_euler(quat<T>::identity(), invalid);
  EXPECT_TRUE(std::isnan(a.a0) && std::isnan(a.a1) && std::isnan(a.a2));
  const orient::euler<T> b = orient::to_euler(quat<T>::identity(), invalid, e);
  EXPECT_TRUE(std::isnan(b.a0) && std::isnan(b.a1) && std::isnan(b.a2));
  for (const orient::euler_order& o : orient::euler_orders) {
    const orient::euler<T> z = orient::to_euler(quat<T>{T(0), T(0), T(0), T(0)}, o);
    EXPECT_TRUE(std::isnan(z.a0) && std::isnan(z.a1) && std::isnan(z.a2)) << o.name();
    const orient::euler<T> n = orient::to_euler(quat<T>{rb::nan<T>, T(0), T(0), T(0)}, o);
    EXPECT_TRUE(std::isnan(n.a0) && std::isnan(n.a1) && std::isnan(n.a2)) << o.name();
    EXPECT_TRUE(rb::any_nan(orient::from_euler(orient::euler<T>{rb::nan<T>, T(0), T(0)}, o))) << o.name();
    EXPECT_TRUE(rb::any_nan(orient::from_euler(orient::euler<T>{T(0), rb::inf<T>, T(0)}, o))) << o.name();
    // Non-unit q: angles of q / |q| (only ratios are used), also at huge scale for float.
    const quat<T> u = orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)});
    const orient::euler<T> ref = orient::to_euler(u, o);
    const orient::euler<T> s = orient::to_euler(T(1e3) * u, o);
    EXPECT_NEAR(static_cast<double>(s.a0), static_cast<double>(ref.a0), 8 * static_cast<double>(ft::eps<T>)) << o.name();
    EXPECT_NEAR(static_cast<double>(s.a1), static_cast<double>(ref.a1), 8 * static_cast<double>(ft::eps<T>)) << o.name();
  }
}

TEST(RobustEuler, ParseUnknownNames) {
  for (const char* bad : {"", "x", "xy", "xyzz", "XyZ", "xxy", "abc", "xYz", "XXY", " xyz", "xyz "}) {
    const auto p = orient::parse_euler_order(bad);
    EXPECT_EQ(p.error, status::unknown_name) << '"' << bad << '"';
    EXPECT_FALSE(p);
  }
  for (const orient::euler_order& o : orient::euler_orders) {
    const auto p = orient::parse_euler_order(o.name());
    ASSERT_TRUE(p) << o.name();
    EXPECT_EQ(p.value, o);
  }
}

// ---- angles.hpp ----------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, AngleHelpersBadInput) {
  using T = TypeParam;
  EXPECT_TRUE(std::isnan(orient::wrap_angle(rb::nan<T>)));
  EXPECT_TRUE(std::isnan(orient::wrap_angle(rb::inf<T>)));  // inf / 2pi -> nearbyint(inf) -> inf - inf
  EXPECT_TRUE(std::isnan(orient::deg_to_rad(rb::nan<T>)));
  EXPECT_EQ(orient::deg_to_rad(rb::inf<T>), rb::inf<T>);
  // Huge finite angles: wrapped into [-pi, pi] (the value is meaningless beyond ~1/eps turns, but
  // it is in range and finite).
  const T w = orient::wrap_angle(std::numeric_limits<T>::max());
  EXPECT_TRUE(std::abs(w) <= orient::pi_v<T>) << w;
  EXPECT_EQ(orient::wrap_angle(rb::subnormal<T>), rb::subnormal<T>);
  // rad_to_deg overflows to inf near max (the factor 57.3): documented.
  EXPECT_TRUE(std::isinf(orient::rad_to_deg(std::numeric_limits<T>::max())));
}

}  // namespace
