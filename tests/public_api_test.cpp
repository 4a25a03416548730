// The public names that docs/design.md fixes ("Public names that must exist"), checked for existence
// and return type at compile time, and once at run time so that the check is a ctest test too.
// Code outside this repository relies on these: a rename or a changed return type breaks this
// file first. Behaviour is tested elsewhere; here only the shape of the API.
#include <gtest/gtest.h>

#include <orient/orient.hpp>

#include <string>
#include <type_traits>
#include <vector>

#include "scalar_names.hpp"

namespace {

template <class T> class PublicApi : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(PublicApi, Scalars, ft::ScalarNames);

template <class A, class B> constexpr bool same = std::is_same_v<A, B>;

TYPED_TEST(PublicApi, TypesAndMembers) {
  using T = TypeParam;
  using namespace orient;
  constexpr vec3<T> v{T(1), T(2), T(3)};
  constexpr vec4<T> v4{T(1), T(2), T(3), T(4)};
  constexpr quat<T> q{T(1), T(0), T(0), T(0)};
  static_assert(v.x == T(1) && v.y == T(2) && v.z == T(3), "vec3<T>{x, y, z}");
  static_assert(v4.w == T(4), "vec4<T>{x, y, z, w}");
  static_assert(q.w == T(1) && q.x == T(0) && q.y == T(0) && q.z == T(0), "quat<T>{w, x, y, z}");
  static_assert(same<decltype(quat<T>::identity()), quat<T>>, "quat<T>::identity()");
  static_assert(same<decltype(mat3<T>::identity()), mat3<T>>, "mat3<T>::identity()");
  static_assert(same<decltype(mat4<T>::identity()), mat4<T>>, "mat4<T>::identity()");
  mat3<T> m3 = mat3<T>::identity();
  mat4<T> m4 = mat4<T>::identity();
  m3(0, 1) = T(0);  // m(row, col) read and write
  m4(3, 2) = T(0);
  static_assert(same<decltype(m3(0, 1)), T&>, "mat3 m(row, col) writable");
  static_assert(same<decltype(static_cast<const mat4<T>&>(m4)(0, 1)), const T&>, "mat4 m(row, col) readable");
  EXPECT_EQ(m3(2, 2), T(1));
}

TYPED_TEST(PublicApi, QuaternionOperationsAndFunctions) {
  using T = TypeParam;
  using namespace orient;
  const quat<T> q = quat<T>::identity(), p = quat<T>::identity();
  const vec3<T> v{T(1), T(0), T(0)};
  static_assert(same<decltype(q * p), quat<T>>, "quat * quat");
  static_assert(same<decltype(q + p), quat<T>>, "quat + quat");
  static_assert(same<decltype(q - p), quat<T>>, "quat - quat");
  static_assert(same<decltype(T(2) * q), quat<T>>, "scalar * quat");
  static_assert(same<decltype(-q), quat<T>>, "-quat");
  static_assert(same<decltype(dot(q, p)), T>, "dot(q, p)");
  static_assert(same<decltype(norm(q)), T>, "norm(q)");
  static_assert(same<decltype(normalize(q)), quat<T>>, "normalize(q)");
  static_assert(same<decltype(conjugate(q)), quat<T>>, "conjugate(q)");
  static_assert(same<decltype(inverse(q)), quat<T>>, "inverse(q)");
  static_assert(same<decltype(rotate(q, v)), vec3<T>>, "rotate(q, v) -> vec3");
  static_assert(same<decltype(from_axis_angle(v, T(1))), quat<T>>, "from_axis_angle(axis, angle) -> quat");
  static_assert(same<decltype(from_rotation_vector(v)), quat<T>>, "from_rotation_vector(r)");
  static_assert(same<decltype(to_rotation_vector(q)), vec3<T>>, "to_rotation_vector(q)");
  static_assert(same<decltype(angle_between(q, p)), T>, "angle_between(q, p) -> T");
  static_assert(same<decltype(from_two_vectors(v, v)), quat<T>>, "from_two_vectors(a, b) -> quat");
  EXPECT_EQ(rotate(q, v), v);
}

TYPED_TEST(PublicApi, MatricesAndTransforms) {
  using T = TypeParam;
  using namespace orient;
  const quat<T> q = quat<T>::identity();
  const mat3<T> m3 = mat3<T>::identity();
  const mat4<T> m4 = mat4<T>::identity();
  const vec3<T> v{T(1), T(2), T(3)};
  static_assert(same<decltype(to_mat3(q)), mat3<T>>, "to_mat3(q)");
  static_assert(same<decltype(to_mat4(q)), mat4<T>>, "to_mat4(q)");
  static_assert(same<decltype(to_quat(m3)), quat<T>>, "to_quat(const mat3&)");
  static_assert(same<decltype(to_quat(m4)), quat<T>>, "to_quat(const mat4&)");
  static_assert(same<decltype(translation(v)), mat4<T>>, "translation(vec3)");
  static_assert(same<decltype(scaling(v)), mat4<T>>, "scaling(vec3)");
  static_assert(same<decltype(rotation_x(T(1))), mat4<T>>, "rotation_x(angle)");
  static_assert(same<decltype(rotation_y(T(1))), mat4<T>>, "rotation_y(angle)");
  static_assert(same<decltype(rotation_z(T(1))), mat4<T>>, "rotation_z(angle)");
  static_assert(same<decltype(m3 * m3), mat3<T>>, "mat3 * mat3");
  static_assert(same<decltype(m4 * m4), mat4<T>>, "mat4 * mat4");
  static_assert(same<decltype(m3 * v), vec3<T>>, "mat3 * vec3");
  static_assert(same<decltype(m4 * vec4<T>{}), vec4<T>>, "mat4 * vec4");
  static_assert(same<decltype(transform_point(m4, v)), vec3<T>>, "transform_point(mat4, vec3)");
  static_assert(same<decltype(transform_vector(m4, v)), vec3<T>>, "transform_vector(mat4, vec3)");
  EXPECT_EQ(transform_point(translation(v), vec3<T>{T(0), T(0), T(0)}), v);
}

TYPED_TEST(PublicApi, EulerAndInterpolation) {
  using T = TypeParam;
  using namespace orient;
  const quat<T> q = quat<T>::identity();
  const euler<T> e{T(0.1), T(0.2), T(0.3)};
  static_assert(same<decltype(e[0]), const T&>, "e[i] reads angle i");
  // Every one of the 24 conventions is named.
  const euler_order orders[] = {intrinsic::xyz, intrinsic::xzy, intrinsic::yxz, intrinsic::yzx, intrinsic::zxy, intrinsic::zyx,
                                intrinsic::xyx, intrinsic::xzx, intrinsic::yxy, intrinsic::yzy, intrinsic::zxz, intrinsic::zyz,
                                extrinsic::xyz, extrinsic::xzy, extrinsic::yxz, extrinsic::yzx, extrinsic::zxy, extrinsic::zyx,
                                extrinsic::xyx, extrinsic::xzx, extrinsic::yxy, extrinsic::yzy, extrinsic::zxz, extrinsic::zyz};
  static_assert(same<decltype(from_euler(e, intrinsic::xyz)), quat<T>>, "from_euler(euler, order) -> quat");
  static_assert(same<decltype(to_euler(q, intrinsic::xyz)), euler<T>>, "to_euler(quat, order) -> euler");
  static_assert(same<decltype(slerp(q, q, T(0.5))), quat<T>>, "slerp(a, b, t)");
  static_assert(same<decltype(nlerp(q, q, T(0.5))), quat<T>>, "nlerp(a, b, t)");
  EXPECT_EQ(sizeof(orders) / sizeof(orders[0]), 24u);
  EXPECT_EQ(e[1], T(0.2));
}

// The names of earlier versions (deprecated, kept for one version) still compile and give the
// renamed functions' results, bit for bit.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
TYPED_TEST(PublicApi, DeprecatedNamesForwardToTheRenamedFunctions) {
  using T = TypeParam;
  using namespace orient;
  const euler<T> e{T(0.3), T(-1.1), T(2.5)};
  const quat<T> q = from_euler(e, intrinsic::zyx);
  EXPECT_EQ(euler_to_mat3(e, intrinsic::zyx), to_mat3(e, intrinsic::zyx));
  EXPECT_EQ(euler_to_mat4(e, intrinsic::zyx), to_mat4(e, intrinsic::zyx));
  EXPECT_EQ(to_euler_ex(q, extrinsic::xyz).angles, to_euler_decomposition(q, extrinsic::xyz).angles);
  EXPECT_EQ(to_euler_ex(to_mat3(q), extrinsic::zxz, T(0.01)).angles,
            to_euler_decomposition(to_mat3(q), extrinsic::zxz, T(0.01)).angles);
  mat4<T> m = to_mat4(q);
  m(0, 3) = T(2);
  EXPECT_EQ(decompose_trs(m).value.rotation, checked_decompose_trs(m).value.rotation);
  const std::vector<T> knots{T(0), T(0), T(0), T(0), T(1), T(1), T(1), T(1)};
  const std::vector<quat<T>> control{quat<T>::identity(), q, q, quat<T>::identity()};
  const cumulative_bspline<T> old_form(knots, control);
  const auto new_form = cumulative_bspline<T>::from_knots(knots, control);
  ASSERT_TRUE(new_form.valid());
  EXPECT_EQ(old_form.evaluate(T(0.25)), new_form.evaluate(T(0.25)));
}
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

}  // namespace
