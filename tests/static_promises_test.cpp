// Compile-time promises of the public headers (docs/robustness.md "Static promises"):
//  1. every function declared constexpr is evaluated in a constant expression (static_assert on its
//     exact result, for float, double and long double), so a change that makes it non-constexpr, or
//     wrong in constant evaluation, fails to compile;
//  2. static_assert(noexcept(...)) on every noexcept function family (evaluation functions of the
//     curves included; their constructors allocate and are not noexcept);
//  3. the type traits the layout and interop promises rely on: the value types are trivially
//     copyable, standard layout, aggregates, and exactly n scalars in size (no padding).
// The results are exact: every input is a small integer or a power of two, so no rounding happens.
#include <gtest/gtest.h>

#include <orient/orient.hpp>

#include <string_view>
#include <type_traits>
#include <vector>

namespace {

using namespace orient;

// ---- 1. constexpr ---------------------------------------------------------------------------------

template <class T> constexpr bool eq(const quat<T>& a, T w, T x, T y, T z) {
  return a.w == w && a.x == x && a.y == y && a.z == z;
}
template <class T> constexpr bool eq(const vec3<T>& a, T x, T y, T z) { return a.x == x && a.y == y && a.z == z; }

template <class T> constexpr bool vector_promises() {
  constexpr vec3<T> a{T(1), T(2), T(3)}, b{T(4), T(5), T(6)};
  vec3<T> c = a;
  c += b;
  c -= a;
  c *= T(2);
  c /= T(2);
  constexpr vec4<T> p{T(1), T(2), T(3), T(4)};
  return eq(a + b, T(5), T(7), T(9)) && eq(a - b, T(-3), T(-3), T(-3)) && eq(-a, T(-1), T(-2), T(-3)) &&
         eq(T(2) * a, T(2), T(4), T(6)) && eq(a * T(2), T(2), T(4), T(6)) && eq(a / T(2), T(0.5), T(1), T(1.5)) && c == b &&
         !(c != b) && dot(a, b) == T(32) && eq(cross(a, b), T(-3), T(6), T(-3)) && a[1] == T(2) && dot(p, p) == T(30) &&
         (p + p) == (T(2) * p) && (p - p) == (p * T(0)) && (-p)[3] == T(-4) && (p / T(1)) == p && !(p != p);
}

template <class T> constexpr bool quaternion_promises() {
  constexpr quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)};
  constexpr quat<T> q{T(1), T(2), T(3), T(4)};
  quat<T> r = q;
  r += q;
  r -= q;
  r *= T(2);
  r /= T(2);
  r *= quat<T>::identity();
  const quat<T> half_turn_z{T(0), T(0), T(0), T(1)};  // rotate (1, 0, 0) by pi about z: (-1, 0, 0)
  return eq(i * j, T(0), T(0), T(0), T(1)) && eq(j * i, T(0), T(0), T(0), T(-1)) && r == q && !(r != q) &&
         eq(q + q, T(2), T(4), T(6), T(8)) && eq(q - q, T(0), T(0), T(0), T(0)) && eq(-q, T(-1), T(-2), T(-3), T(-4)) &&
         eq(T(2) * q, T(2), T(4), T(6), T(8)) && eq(q * T(2), T(2), T(4), T(6), T(8)) &&
         eq(q / T(2), T(0.5), T(1), T(1.5), T(2)) && dot(q, q) == T(30) && norm_squared(q) == T(30) &&
         eq(conjugate(q), T(1), T(-2), T(-3), T(-4)) && eq(inverse(T(2) * quat<T>::identity()), T(0.5), T(0), T(0), T(0)) &&
         eq(canonical(-q), T(1), T(2), T(3), T(4)) && eq(canonical(quat<T>{T(0), T(-1), T(0), T(0)}), T(0), T(1), T(0), T(0)) &&
         eq(make_quat(T(1), vec3<T>{T(2), T(3), T(4)}), T(1), T(2), T(3), T(4)) && eq(q.vec(), T(2), T(3), T(4)) &&
         eq(quat<T>::identity(), T(1), T(0), T(0), T(0)) &&
         eq(rotate(half_turn_z, vec3<T>{T(1), T(0), T(0)}), T(-1), T(0), T(0)) &&
         renormalize(quat<T>::identity()) == quat<T>::identity() &&
         // |q|^2 = 1.25 -> q (3 - 1.25) / 2 = 0.875 q: exact in binary.
         eq(renormalize(quat<T>{T(1), T(0.5), T(0), T(0)}), T(0.875), T(0.4375), T(0), T(0)) &&
         eq(reflect_through(quat<T>::identity(), quat<T>::identity()), T(1), T(0), T(0), T(0));
}

template <class T> constexpr bool matrix_promises() {
  constexpr mat3<T> id = mat3<T>::identity();
  constexpr mat3<T> m = mat3<T>::from_rows(T(2), T(0), T(0), T(0), T(4), T(0), T(0), T(0), T(8));
  constexpr mat3<T> c = mat3<T>::from_columns({T(1), T(2), T(3)}, {T(4), T(5), T(6)}, {T(7), T(8), T(10)});
  mat3<T> w = id;
  w(0, 1) = T(3);
  const mat4<T> id4 = mat4<T>::identity();
  const mat3<T> inv = inverse(m);
  const mat4<T> t = translation(vec3<T>{T(1), T(2), T(3)});
  const mat4<T> s = scaling(vec3<T>{T(2), T(2), T(2)});
  const mat4<T> ts = t * s;
  const mat4<T> it = inverse(t);
  const mat4<T> ri = rigid_inverse(t);
  const trs<T> x{{T(1), T(2), T(3)}, quat<T>{T(0), T(0), T(0), T(1)}, {T(1), T(2), T(1)}};
  const mat4<T> xm = compose_trs(x);
  return m(1, 1) == T(4) && *m.data() == T(2) && w(0, 1) == T(3) && w.data()[3] == T(3) && c.column(1)[2] == T(6) &&
         c.row(0)[1] == T(4) && id == id && !(id != id) && (m * id) == m && eq(m * vec3<T>{T(1), T(1), T(1)}, T(2), T(4), T(8)) &&
         (T(2) * id)(2, 2) == T(2) && (id + id)(0, 0) == T(2) && (id - id)(0, 0) == T(0) && transpose(c)(0, 1) == T(2) &&
         determinant(m) == T(64) && determinant(c) == T(-3) && inv(2, 2) == T(0.125) && determinant(id4) == T(1) &&
         (id4 * id4) == id4 && transpose(id4) == id4 && (id4 * vec4<T>{T(1), T(2), T(3), T(1)}).y == T(2) &&
         upper_left(id4) == id && to_mat4(id) == id4 && id4.column(3).w == T(1) && id4.row(3).w == T(1) &&
         eq(transform_point(ts, vec3<T>{T(1), T(1), T(1)}), T(3), T(4), T(5)) &&
         eq(transform_vector(ts, vec3<T>{T(1), T(1), T(1)}), T(2), T(2), T(2)) &&
         eq(project_point(s, vec3<T>{T(1), T(0), T(0)}), T(2), T(0), T(0)) && it == ri && ri(0, 3) == T(-1) &&
         // R(z half turn) = diag(-1, -1, 1), exact; scaled column 1 by 2.
         to_mat3(quat<T>{T(0), T(0), T(0), T(1)})(0, 0) == T(-1) && to_mat4(quat<T>::identity()) == id4 && xm(1, 1) == T(-2) &&
         xm(0, 3) == T(1) && xm(2, 2) == T(1);
}

template <class T> constexpr bool angle_and_euler_promises() {
  constexpr euler<T> e{T(180), T(90), T(0)};
  const euler<T> r = deg_to_rad(e);
  euler<T> f = e;
  f[2] = T(1);
  return deg_to_rad(T(180)) == pi_v<T> && rad_to_deg(T(0)) == T(0) && r.a0 == pi_v<T> && r.a1 == pi_v<T> / T(2) &&
         rad_to_deg(euler<T>{T(0), T(0), T(0)}) == euler<T>{T(0), T(0), T(0)} && f != e && f[2] == T(1) && e == e;
}

constexpr bool euler_order_promises() {
  constexpr euler_order o = intrinsic::zyx;
  constexpr auto parsed = parse_euler_order("ZYX");
  constexpr auto bad = parse_euler_order("ZZX");
  return o.axis(0) == 2 && o.frame() == euler_frame::intrinsic && o.is_intrinsic() && !o.is_extrinsic() && o.is_tait_bryan() &&
         !o.is_proper_euler() && o.valid() && o.reversed() == extrinsic::xyz && o.index() == 17 &&
         std::string_view(o.name()) == "ZYX" && std::string_view(to_string(extrinsic::zxz)) == "zxz" && parsed && parsed.ok() &&
         parsed.value == o && !bad && bad.error == status::unknown_name && euler_orders[0] == extrinsic::xyz &&
         !euler_order(0, 0, 1, euler_frame::extrinsic).valid() && euler_order(3, 0, 1, euler_frame::extrinsic).index() == 24 &&
         std::string_view(to_string(status::zero_norm)) == "zero length" &&
         !std::string_view(to_string(status::bad_times)).empty();
}

static_assert(vector_promises<float>() && vector_promises<double>() && vector_promises<long double>(), "vector.hpp constexpr");
static_assert(quaternion_promises<float>() && quaternion_promises<double>() && quaternion_promises<long double>(),
              "quaternion.hpp / bezier.hpp constexpr");
static_assert(matrix_promises<float>() && matrix_promises<double>() && matrix_promises<long double>(),
              "matrix.hpp / rotation_matrix.hpp / transform.hpp constexpr");
static_assert(angle_and_euler_promises<float>() && angle_and_euler_promises<double>() && angle_and_euler_promises<long double>(),
              "angles.hpp / euler.hpp constexpr");
static_assert(euler_order_promises(), "euler_order, parse_euler_order, to_string constexpr");
static_assert(eps_v<float> == 0x1p-23f && eps_v<double> == 0x1p-52 && pi_v<double> == 3.141592653589793, "config.hpp constants");

// ---- 2. noexcept ----------------------------------------------------------------------------------

template <class T> bool noexcept_promises() {
  const quat<T> q{};
  const vec3<T> v{};
  const vec4<T> v4{};
  const mat3<T> m{};
  const mat4<T> m4{};
  const euler<T> e{};
  const T t{};
  const trs<T> x{};
  const std::vector<T> times;
  const std::vector<quat<T>> keys;
  const bezier_spline<T> bz;
  const squad_spline<T> sq;
  const cumulative_bspline<T> bs;
  const bezier_segment<T> seg{q, q, q, q};
  const arc_length_parametrization<bezier_spline<T>> al(bz);
  constexpr bool all =
      // quaternion.hpp, vector.hpp
      noexcept(q * q)&& noexcept(q + q)&& noexcept(t * q)&& noexcept(q / t)&& noexcept(dot(q, q))&& noexcept(norm(q))&& noexcept(
          normalize(
              q))&& noexcept(renormalize(q))&& noexcept(conjugate(q))&& noexcept(inverse(q))&& noexcept(canonical(q))&& noexcept(rotate(q,
                                                                                                                                        v))&& noexcept(angle_between(q,
                                                                                                                                                                     q))&& noexcept(same_rotation(q, q))&& noexcept(checked_normalize(q))&& noexcept(checked_unit(q))&& noexcept(v +
                                                                                                                                                                                                                                                                                 v)&& noexcept(cross(v, v))&& noexcept(norm(v))&& noexcept(normalize(v))&& noexcept(normalize(v4))&& noexcept(norm(v4))&&
      // exp_log.hpp, two_vectors.hpp
      noexcept(from_axis_angle(v, t))&& noexcept(to_axis_angle(q))&& noexcept(
          from_rotation_vector(v))&& noexcept(to_rotation_vector(q))&& noexcept(orient::
                                                                                    exp(q))&& noexcept(orient::
                                                                                                           log(q))&& noexcept(orient::pow(q,
                                                                                                                                          t))&& noexcept(checked_from_axis_angle(v,
                                                                                                                                                                                 t))&& noexcept(from_two_vectors(v,
                                                                                                                                                                                                                 v))&& noexcept(any_perpendicular(v))&& noexcept(checked_from_two_vectors(v,
                                                                                                                                                                                                                                                                                          v))&&
      // matrix.hpp, rotation_matrix.hpp, transform.hpp
      noexcept(m * m)&& noexcept(inverse(m))&& noexcept(inverse(m4))&& noexcept(determinant(m4))&& noexcept(checked_inverse(
          m))&& noexcept(to_mat3(q))&& noexcept(to_mat4(q))&& noexcept(to_quat(m))&& noexcept(to_quat(m4))&& noexcept(nearest_rotation(m))&& noexcept(to_quat_nearest(m))&& noexcept(checked_to_quat(m))&& noexcept(checked_to_quat_nearest(m))&& noexcept(rotation_x(t))&& noexcept(rotation_y(t))&& noexcept(rotation_z(t))&& noexcept(translation(v))&& noexcept(scaling(v))&& noexcept(transform_point(m4,
                                                                                                                                                                                                                                                                                                                                                                                                           v))&& noexcept(rigid_inverse(m4))&& noexcept(compose_trs(x))&& noexcept(checked_decompose_trs(m4))&&
      // euler.hpp, angles.hpp
      noexcept(from_euler(e, intrinsic::xyz))&& noexcept(to_mat3(e, intrinsic::xyz))&& noexcept(to_mat4(e, intrinsic::xyz))&& noexcept(to_euler(q, intrinsic::xyz))&& noexcept(to_euler(m, intrinsic::xyz))&& noexcept(
          to_euler_decomposition(
              q,
              intrinsic::
                  xyz))&& noexcept(to_euler_decomposition(m,
                                                          intrinsic::
                                                              xyz))&& noexcept(to_euler(q, intrinsic::xyz,
                                                                                        e))&& noexcept(to_euler(m, intrinsic::xyz,
                                                                                                                e))&& noexcept(parse_euler_order("xyz"))&& noexcept(wrap_angle(t))&& noexcept(deg_to_rad(t))&& noexcept(rad_to_deg(e))&&
      // slerp.hpp, kernels.hpp
      noexcept(slerp(q, q, t))&& noexcept(slerp_as_given(q, q, t))&& noexcept(nlerp(q, q, t))&& noexcept(slerp_fast(q, q, t))&& noexcept(
          kernels::sincos(
              t))&& noexcept(kernels::
                                 sin(t))&& noexcept(kernels::
                                                        cos(t))&& noexcept(kernels::
                                                                               sinc(t))&& noexcept(kernels::
                                                                                                       atan2(t,
                                                                                                             t))&& noexcept(kernels::atan(t))&& noexcept(kernels::sincos_bounded(t))&& noexcept(kernels::
                                                                                                                                                                                                    sinc_bounded(
                                                                                                                                                                                                        t))&&
      // curves: evaluation and queries (construction allocates and may throw std::bad_alloc)
      noexcept(bisect(q, q))&& noexcept(
          bezier_point(q, q, q,
                       q, t))&& noexcept(seg.evaluate(t))&& noexcept(seg.angular_velocity(t))&& noexcept(bz.evaluate(t))&& noexcept(bz
                                                                                                                                        .valid())&& noexcept(bz
                                                                                                                                                                 .angular_velocity(t))&& noexcept(bz
                                                                                                                                                                                                      .body_angular_velocity(t))&& noexcept(sq
                                                                                                                                                                                                                                                .evaluate(t))&& noexcept(sq
                                                                                                                                                                                                                                                                             .angular_velocity(t))&& noexcept(squad(q,
                                                                                                                                                                                                                                                                                                                    q,
                                                                                                                                                                                                                                                                                                                    q, q, t))&& noexcept(squad_intermediate(q, q, q))&& noexcept(bs
                                                                                                                                                                                                                                                                                                                                                                                     .evaluate(t))&& noexcept(bs
                                                                                                                                                                                                                                                                                                                                                                                                                  .valid())&& noexcept(al
                                                                                                                                                                                                                                                                                                                                                                                                                                           .total_length())&& noexcept(al
                                                                                                                                                                                                                                                                                                                                                                                                                                                                           .length_at(
                                                                                                                                                                                                                                                                                                                                                                                                                                                                               t))&& noexcept(al
                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                  .parameter_at(
                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                      t))&& noexcept(al
                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                         .evaluate(t))&& noexcept(checked_keys(times,
                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                                               keys)) &&
      !noexcept(bezier_spline<T>(times, keys));
  static_assert(all, "noexcept promises");  // noexcept(...) is unevaluated: a compile-time check
  return all;
}

// ---- 3. type traits -------------------------------------------------------------------------------

template <class V, std::size_t N> constexpr bool value_type_promises() {
  using T = typename V::value_type;
  return std::is_trivially_copyable_v<V> && std::is_standard_layout_v<V> && std::is_aggregate_v<V> &&
         std::is_trivially_default_constructible_v<V> && sizeof(V) == N * sizeof(T) && alignof(V) == alignof(T);
}

template <class T> constexpr bool type_promises() {
  return value_type_promises<quat<T>, 4>() && value_type_promises<vec3<T>, 3>() && value_type_promises<vec4<T>, 4>() &&
         value_type_promises<mat3<T>, 9>() && value_type_promises<mat4<T>, 16>() && value_type_promises<euler<T>, 3>() &&
         std::is_trivially_copyable_v<trs<T>> && sizeof(trs<T>) == 10 * sizeof(T) &&
         std::is_trivially_copyable_v<axis_angle<T>> && std::is_trivially_copyable_v<checked<quat<T>>> &&
         std::is_trivially_copyable_v<euler_decomposition<T>>;
}

static_assert(type_promises<float>() && type_promises<double>() && type_promises<long double>(), "layout promises");
static_assert(std::is_trivially_copyable_v<euler_order> && sizeof(euler_order) == 4, "euler_order is a 4-byte literal value");

TEST(StaticPromises, NoexceptFamilies) {
  // The static_assert inside noexcept_promises fires at compile time; instantiating it here is what
  // makes the compiler check it for each scalar.
  EXPECT_TRUE(noexcept_promises<float>());
  EXPECT_TRUE(noexcept_promises<double>());
  EXPECT_TRUE(noexcept_promises<long double>());
}

TEST(StaticPromises, CompileTimeChecksHold) {
  // Everything else in this file is a static_assert: reaching this line means it compiled.
  SUCCEED();
}

}  // namespace
