/// \file
/// orient/batch/ops.hpp: the batch operations (namespace orient::batch), each one loop over the
/// views of orient/batch/views.hpp; element i of the output is the scalar operation on element i of
/// the inputs. Free functions, noexcept, `out` last:
///
///       multiply(a, b, out)              out[i] = a[i] * b[i]            (Hamilton product)
///       rotate(q, v, out)                out[i] = rotate(q, v[i])        one quat<T> q for all vectors
///       rotate(qs, v, out)               out[i] = rotate(qs[i], v[i])    one quaternion per vector
///       to_mat3(q, out)                  quat -> mat3, out a mat3_view or span<mat3<T>>
///       to_quat(m, out)                  mat3 -> quat (w >= 0)
///       normalize(q, out)
///       slerp(a, b, t, out)              t a span<const T>, per element (shortest arc, as orient::slerp)
///       nlerp(a, b, t, out)
///       from_euler(e, order, out)        any of the 24 conventions; `order` is a runtime argument, the
///       to_euler(q, order, out)          dispatch is done once, outside the loop (24 loop instances)
///
/// Values: as the scalar ops (unit quaternions, rotation matrices, finite t in [0, 1] for the
/// accuracy statements). NaN elements give NaN in their own output element only. Argument ranges
/// of the bounded kernels: Euler angles |a| <= 2^21 (float) / 2^15 (double); slerp |t| <= 2^18
/// (float) / 2^12 (double); beyond, results are unspecified (not UB). An invalid euler_order gives
/// NaN everywhere, as the scalar functions do.
///
/// Accuracy (tests/batch_test.cpp compares every element with the scalar API, float and double,
/// random and adversarial batches): multiply, to_mat3, rotate (per quaternion) use the scalar
/// formulas -- they differ from the scalar API only by FMA contraction (<= 2 eps per component).
/// normalize / nlerp use a Newton reciprocal square root (<= 2 eps from the scalar result; huge,
/// tiny and subnormal quaternions, which the scalar normalize rescales, are finished by that scalar
/// normalize in a second pass, see detail::normalize_map); to_quat (2 eps), from_euler (4 eps) and
/// slerp (5 eps; the scalar branch-free formula, float evaluated in float, see slerp_lanes) use
/// orient's sqrt and kernels instead of libm; to_euler's
/// angles describe rotations within 12 eps of the scalar's (near gimbal lock the angles themselves
/// are ill-conditioned, so the test compares rotations; at lock the middle angle is the same exact
/// lock value). rotate with one quaternion applies its matrix (<= 8 eps |v| from the scalar rotate,
/// both being within 5 eps of the exact rotation).
/// Speed (bench/batch_bench.cpp): docs/batch.md.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

#include "elements.hpp"
#include "views.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace batch {

// ---- operations -----------------------------------------------------------------------------------

/// out[i] = a[i] * b[i], the Hamilton product (quaternion.hpp): 16 multiplications, 12 additions.
/// \param a the left factors, a quaternion view
/// \param b the right factors, a quaternion view
/// \param out the output quaternion view (written)
template <class A, class B, class Out> inline void multiply(const A& a, const B& b, const Out& out) noexcept {
  using Q = detail::value_t<Out>;
  static_assert(detail::holds_v<A, Q> && detail::holds_v<B, Q>, "multiply: quaternion views of one scalar type");
  detail::map([](const Q& p, const Q& q) ORIENT_BATCH_LAMBDA { return p * q; }, out, a, b);
}

/// out[i] = rotate(q, v[i]) for one quaternion q (non-zero, not necessarily unit): q's rotation
/// matrix R = to_mat3(q) is formed once and applied as R v (9 multiplications, 6 additions).
/// \param q the rotation, applied to every vector
/// \param v the vectors, a vector view
/// \param out the rotated vectors, a vector view (written)
template <class S, class V, class Out> inline void rotate(const quat<S>& q, const V& v, const Out& out) noexcept {
  static_assert(detail::holds_v<V, vec3<S>> && detail::holds_v<Out, vec3<S>>, "rotate: vector views of q's scalar type");
  const mat3<S> m = to_mat3(q);
  const S m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1),
          m22 = m(2, 2);
  detail::map(
      [=](const vec3<S>& a) ORIENT_BATCH_LAMBDA {
        return vec3<S>{m00 * a.x + m01 * a.y + m02 * a.z, m10 * a.x + m11 * a.y + m12 * a.z, m20 * a.x + m21 * a.y + m22 * a.z};
      },
      out, v);
}

/// out[i] = rotate(q[i], v[i]), orient::rotate's formula (t = s (u x v), v' = v + w t + u x t,
/// s = 2/|q|^2): one division and 36 multiply/add per element.
/// (Overload resolution picks the one-quaternion rotate above for a `quat<S>`: it is more specialised.)
/// \param q the rotations, a quaternion view (one per vector)
/// \param v the vectors, a vector view
/// \param out the rotated vectors, a vector view (written)
template <class Q, class V, class Out> inline void rotate(const Q& q, const V& v, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<V, vec3<S>> && detail::holds_v<Out, vec3<S>>,
                "rotate: a quaternion view and vector views of one scalar type");
  detail::map([](const quat<S>& p, const vec3<S>& a) ORIENT_BATCH_LAMBDA { return orient::rotate(p, a); }, out, q, v);
}

/// out[i] = to_mat3(q[i]) (rotation_matrix.hpp: homogeneous diagonal, 1/|q|^2 applied once), to a
/// mat3_view (nine arrays) or a `span<mat3<T>>`.
/// \param q the rotations, a quaternion view
/// \param out the rotation matrices, a matrix view (written)
template <class Q, class Out> inline void to_mat3(const Q& q, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<Out, mat3<S>>, "to_mat3: quaternion view in, matrix view out");
  detail::map([](const quat<S>& p) ORIENT_BATCH_LAMBDA { return orient::to_mat3(p); }, out, q);
}

/// out[i] = to_quat(m[i]) for rotation matrices: the scalar to_quat's method (Sarabandi-Thomas
/// magnitudes, signs from the largest component, w >= 0), with the choice of the largest
/// component made by selects and orient's branch-free sqrt. Same domain as the scalar (use the
/// scalar checked_to_quat for untrusted matrices).
/// \param m the rotation matrices, a matrix view
/// \param out the unit quaternions (w >= 0), a quaternion view (written)
template <class M, class Out> inline void to_quat(const M& m, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<M, mat3<S>> && detail::holds_v<Out, quat<S>>, "to_quat: matrix view in, quaternion view out");
  detail::map<vector_elements>([](const mat3<S>& a) ORIENT_BATCH_LAMBDA { return detail::to_quat_e(a); }, out, m);
}

/// out[i] = q[i] / |q[i]| by a Newton reciprocal square root (detail::normalize_map, <= 1.5 ulp);
/// like the scalar normalize, huge, tiny and subnormal quaternions give the unit result (a second,
/// scalar pass over the batch finishes them, only when there are any), a zero quaternion or an
/// infinite component NaN.
/// \param q the quaternions, a quaternion view
/// \param out the unit quaternions, a quaternion view (written; may be q itself)
template <class Q, class Out> inline void normalize(const Q& q, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<Out, quat<S>>, "normalize: quaternion views");
  if constexpr (detail::vector_normalize<S>)
    detail::normalize_map([](const quat<S>& p) ORIENT_BATCH_LAMBDA { return p; }, out, q);
  else
    detail::map<false>([](const quat<S>& p) { return orient::normalize(p); }, out, q);
}

/// out[i] = nlerp(a[i], b[i], t[i]) (shortest arc, slerp.hpp), t a `span<const T>`; the normalisation
/// as in normalize (so also for a huge t, where (1 - t) a + t b' overflows T when squared).
/// \param a the start rotations, a quaternion view
/// \param b the end rotations, a quaternion view
/// \param t the interpolation parameters, a `span<const T>` (0 gives a, 1 gives b)
/// \param out the output quaternion view (written)
template <class A, class B, class Tv, class Out> inline void nlerp(const A& a, const B& b, const Tv& t, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(
      detail::holds_v<A, quat<S>> && detail::holds_v<B, quat<S>> && detail::holds_v<Out, quat<S>> && detail::holds_v<Tv, S>,
      "nlerp: quaternion views and a span of parameters of one scalar type");
  if constexpr (detail::vector_normalize<S>)
    detail::normalize_map([](const quat<S>& p, const quat<S>& q, S u)
                              ORIENT_BATCH_LAMBDA { return detail::nlerp_sum_lanes(p, q, u); },
                          out, a, b, t);
  else
    detail::map<false>([](const quat<S>& p, const quat<S>& q, S u) { return orient::nlerp(p, q, u); }, out, a, b, t);
}

/// out[i] = slerp(a[i], b[i], t[i]) (shortest arc, as orient::slerp in slerp.hpp, and by the same
/// branch-free formula, detail::slerp_lanes). Where |t A| or |(1 - t) A| reaches 2^18 (float: the
/// float-evaluated sine's reduction) or slerp_argument_limit (double, 2^50), the element is NaN.
/// \param a the start rotations, a quaternion view
/// \param b the end rotations, a quaternion view
/// \param t the interpolation parameters, a `span<const T>` (0 gives a, 1 gives b)
/// \param out the output quaternion view (written)
template <class A, class B, class Tv, class Out> inline void slerp(const A& a, const B& b, const Tv& t, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(
      detail::holds_v<A, quat<S>> && detail::holds_v<B, quat<S>> && detail::holds_v<Out, quat<S>> && detail::holds_v<Tv, S>,
      "slerp: quaternion views and a span of parameters of one scalar type");
  detail::map<vector_elements>(
      [](const quat<S>& p, const quat<S>& q, S u) ORIENT_BATCH_LAMBDA { return detail::slerp_e(p, q, u); }, out, a, b, t);
}

/// out[i] = from_euler(e[i], order) (euler.hpp: product of the three elementary half-angle
/// quaternions), sin/cos by kernels::sincos_bounded: |angles| <= 2^21 (float) / 2^15 (double).
/// The convention is dispatched once (24 loop instantiations); an invalid order fills out with NaN.
/// \param e the Euler angles, radians, an Euler view
/// \param order the convention, the same for every element
/// \param out the unit quaternions, a quaternion view (written)
template <class E, class Out> inline void from_euler(const E& e, const euler_order& order, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<E, euler<S>> && detail::holds_v<Out, quat<S>>, "from_euler: Euler view in, quaternion view out");
  const bool done = detail::with_order(
      order,
      [&](auto index) {
        constexpr std::size_t I = decltype(index)::value;
        detail::map_outlined<vector_elements>([](const euler<S>& a) ORIENT_BATCH_LAMBDA { return detail::from_euler_e<I>(a); },
                                              out, e);
      },
      std::make_index_sequence<24>{});
  if (!done) detail::fill_nan(out);
}

/// out[i] = to_euler(q[i], order) (euler.hpp: Bernardes-Viollet with product-of-complex outer
/// angles, canonical ranges, gimbal lock at the default tolerance with a2 = 0), float computed in
/// double as the scalar does, atan2 by orient's kernel. Convention dispatched once; an invalid
/// order fills out with NaN.
/// \param q the rotations, a quaternion view
/// \param order the convention, the same for every element
/// \param out the Euler angles, radians, an Euler view (written)
template <class Q, class Out> inline void to_euler(const Q& q, const euler_order& order, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<Out, euler<S>>, "to_euler: quaternion view in, Euler view out");
  const bool done = detail::with_order(
      order,
      [&](auto index) {
        constexpr std::size_t I = decltype(index)::value;
        detail::map_outlined<vector_elements>([](const quat<S>& a) ORIENT_BATCH_LAMBDA { return detail::to_euler_e<I>(a); }, out,
                                              q);
      },
      std::make_index_sequence<24>{});
  if (!done) detail::fill_nan(out);
}

}  // namespace batch
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
