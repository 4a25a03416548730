/// \file
/// orient: homogeneous 4x4 transforms: translation, scaling, rotations about the coordinate axes,
/// applying a transform to points and vectors, rigid inverse, and translation-rotation-scale (TRS)
/// composition and decomposition.
///
/// All matrices act on column vectors (p' = M p) with the translation in the last column:
///
///       translation(t) = [[1,0,0,tx],[0,1,0,ty],[0,0,1,tz],[0,0,0,1]]
///       scaling(s)     = diag(sx, sy, sz, 1)
///       rotation_x(a)  = [[1,0,0,0],[0,c,-s,0],[0,s,c,0],[0,0,0,1]]  (c = cos a, s = sin a; right-handed,
///       rotation_y(a)  = [[c,0,s,0],[0,1,0,0],[-s,0,c,0],[0,0,0,1]]   counter-clockwise looking down
///       rotation_z(a)  = [[c,-s,0,0],[s,c,0,0],[0,0,1,0],[0,0,0,1]]   the axis towards the origin)
///
/// Bad input (docs/robustness.md): NaN propagates; project_point with w = 0 gives inf / NaN;
/// checked_decompose_trs reports not_finite, not_affine, singular and reflection.
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The translation by t:
///
///     translation(t) = [[1,0,0,tx],[0,1,0,ty],[0,0,1,tz],[0,0,0,1]]
///
/// (rows; the matrix acts on column vectors, p' = M p).
/// \param t the translation
/// \return the homogeneous 4x4 matrix
template <class T> constexpr mat4<T> translation(const vec3<T>& t) noexcept {
  mat4<T> m = mat4<T>::identity();
  m(0, 3) = t.x;
  m(1, 3) = t.y;
  m(2, 3) = t.z;
  return m;
}

/// The per-axis scaling by s: diag(sx, sy, sz, 1).
/// \param s the scale factor of each axis
/// \return the homogeneous 4x4 matrix
template <class T> constexpr mat4<T> scaling(const vec3<T>& s) noexcept {
  mat4<T> m = mat4<T>::identity();
  m(0, 0) = s.x;
  m(1, 1) = s.y;
  m(2, 2) = s.z;
  return m;
}

namespace detail {
/// The 4x4 rotation by `angle` about coordinate axis `axis` (0 = x, 1 = y, 2 = z).
template <class T> inline mat4<T> axis_rotation(std::size_t axis, T angle) noexcept {
  return to_mat4(axis_mat3(axis, std::cos(angle), std::sin(angle)));
}
}  // namespace detail

/// The rotation by angle about the x axis (right-handed, counter-clockwise looking down the axis
/// towards the origin), c = cos a, s = sin a:
///
///     rotation_x(a) = [[1,0,0,0],[0,c,-s,0],[0,s,c,0],[0,0,0,1]]
///
/// \param angle the rotation angle, radians
/// \return the homogeneous 4x4 matrix
template <class T> inline mat4<T> rotation_x(T angle) noexcept { return detail::axis_rotation<T>(0, angle); }
/// The rotation by angle about the y axis (right-handed, counter-clockwise looking down the axis
/// towards the origin), c = cos a, s = sin a:
///
///     rotation_y(a) = [[c,0,s,0],[0,1,0,0],[-s,0,c,0],[0,0,0,1]]
///
/// \param angle the rotation angle, radians
/// \return the homogeneous 4x4 matrix
template <class T> inline mat4<T> rotation_y(T angle) noexcept { return detail::axis_rotation<T>(1, angle); }
/// The rotation by angle about the z axis (right-handed, counter-clockwise looking down the axis
/// towards the origin), c = cos a, s = sin a:
///
///     rotation_z(a) = [[c,-s,0,0],[s,c,0,0],[0,0,1,0],[0,0,0,1]]
///
/// \param angle the rotation angle, radians
/// \return the homogeneous 4x4 matrix
template <class T> inline mat4<T> rotation_z(T angle) noexcept { return detail::axis_rotation<T>(2, angle); }

/// M (p, 1): the point p moved by the affine transform M (translation applied). The last row of M
/// is ignored, so no projective divide: use project_point() for perspective matrices. NaN propagates.
/// \param m the affine transform
/// \param p the point
/// \return the transformed point
template <class T> constexpr vec3<T> transform_point(const mat4<T>& m, const vec3<T>& p) noexcept {
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2) * p.z + m(0, 3), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2) * p.z + m(1, 3),
          m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2) * p.z + m(2, 3)};
}

/// M (v, 0): the direction v transformed by M's upper-left block (translation not applied).
/// \param m the transform
/// \param v the direction
/// \return the transformed direction
template <class T> constexpr vec3<T> transform_vector(const mat4<T>& m, const vec3<T>& v) noexcept {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

/// M (p, 1) followed by the divide by its fourth component: for projection matrices. A fourth
/// component w = 0 gives inf / NaN.
/// \param m the (projective) transform
/// \param p the point
/// \return the transformed point after the divide
template <class T> constexpr vec3<T> project_point(const mat4<T>& m, const vec3<T>& p) noexcept {
  const vec4<T> h = m * vec4<T>{p.x, p.y, p.z, T(1)};
  return vec3<T>{h.x, h.y, h.z} / h.w;
}

/// The inverse of a rigid transform [R t; 0 1] (R a rotation): [R^T, -R^T t; 0 1]. Exact apart from
/// the rounding of R^T t, and much cheaper than inverse(); wrong for matrices with scale or shear.
/// \param m the rigid transform (rotation and translation only)
/// \return its inverse
template <class T> constexpr mat4<T> rigid_inverse(const mat4<T>& m) noexcept {
  mat4<T> r = mat4<T>::identity();
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = m(c, i);
  for (std::size_t i = 0; i < 3; ++i) r(i, 3) = -(m(0, i) * m(0, 3) + m(1, i) * m(1, 3) + m(2, i) * m(2, 3));
  return r;
}

}  // namespace ORIENT_ISA_NAMESPACE

/// A translation, a rotation and a per-axis scale, composed as M = T(translation) R(rotation) S(scale):
/// scale first, then rotate, then translate.
template <class T> struct trs {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The translation t, applied last.
  vec3<T> translation;
  /// The rotation R, applied after the scale.
  quat<T> rotation;
  /// The per-axis scale S, applied first.
  vec3<T> scale;
};

inline namespace ORIENT_ISA_NAMESPACE {

/// The transform with every component converted to U (cast of its vectors and quaternion,
/// quaternion.hpp / vector.hpp: widening exact, narrowing one rounding per component).
/// \param x the transform
/// \return the transform in U
template <class U, class T> constexpr trs<U> cast(const trs<T>& x) noexcept {
  return {cast<U>(x.translation), cast<U>(x.rotation), cast<U>(x.scale)};
}

/// T(t) R(q) S(s) as one homogeneous matrix.
/// \param x the translation t, rotation q and scale s
/// \return the homogeneous 4x4 matrix
template <class T> constexpr mat4<T> compose_trs(const trs<T>& x) noexcept {
  const mat3<T> r = to_mat3(x.rotation);
  mat4<T> m = mat4<T>::identity();
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) m(i, c) = r(i, c) * x.scale[c];
  m(0, 3) = x.translation.x;
  m(1, 3) = x.translation.y;
  m(2, 3) = x.translation.z;
  return m;
}

/// Splits an affine M = T R S into translation, rotation and positive per-axis scale.
/// The scales are the column norms of M's upper-left block A (computed scaled by the largest
/// component, so columns whose squared norm over- or underflows T still give their norm); the
/// rotation is that of the normalised columns (through to_quat_nearest(), so a little shear or
/// rounding is absorbed).
/// Refused: not_finite (an element, or a column norm beyond the largest finite T); not_affine (last
/// row not 0 0 0 1, within 16 eps); singular (a zero scale, or |det R| <= eps for the normalised
/// columns R = A diag(1/s), i.e. |det A| <= eps sx sy sz without the underflow of that product: found
/// by fuzz_transform, float columns of norm 2e-22 whose det passed an underflowed bound);
/// reflection (det < 0: no positive scale and rotation can produce it, and guessing which axis to
/// negate would silently return a wrong rotation). Shear is not detected beyond the rotation's
/// nearest-rotation fit.
/// \param m the affine transform
/// \return the translation, rotation and scale with status::ok, or NaN components with not_finite,
/// not_affine, singular or reflection
template <class T> inline checked<trs<T>> checked_decompose_trs(const mat4<T>& m) noexcept {
  const trs<T> bad{detail::nan_vec3<T>(), detail::nan_quat<T>(), detail::nan_vec3<T>()};
  for (std::size_t i = 0; i < 16; ++i)
    if (!detail::is_finite(m.elements[i])) return {bad, status::not_finite};
  const T affine_tolerance = T(16) * eps_v<T>;
  if (!(std::abs(m(3, 0)) <= affine_tolerance && std::abs(m(3, 1)) <= affine_tolerance && std::abs(m(3, 2)) <= affine_tolerance &&
        std::abs(m(3, 3) - T(1)) <= affine_tolerance))
    return {bad, status::not_affine};
  const mat3<T> a = upper_left(m);
  vec3<T> s{}, u[3];
  for (std::size_t c = 0; c < 3; ++c) {
    // |col| = big |col / big| with big its largest |component|: no over- or underflow of the squares.
    const vec3<T> col = a.column(c);
    const T big = std::fmax(std::abs(col.x), std::fmax(std::abs(col.y), std::abs(col.z)));
    if (!(big > T(0))) return {bad, status::singular};
    const vec3<T> p = col / big;
    const T n = std::sqrt(dot(p, p));
    s[c] = big * n;
    if (!detail::is_finite(s[c])) return {bad, status::not_finite};
    u[c] = p / n;
  }
  const mat3<T> r = mat3<T>::from_columns(u[0], u[1], u[2]);
  const T det = determinant(r);
  if (!(std::abs(det) > eps_v<T>)) return {bad, status::singular};
  if (det < T(0)) return {bad, status::reflection};
  return {{{m(0, 3), m(1, 3), m(2, 3)}, to_quat_nearest(r), s}, status::ok};
}

/// Renamed checked_decompose_trs (it returns a `checked<>`, like every checked_ function).
/// \deprecated Use checked_decompose_trs.
/// \param m the affine transform
/// \return checked_decompose_trs(m)
template <class T>
[[deprecated("orient: renamed checked_decompose_trs")]] inline checked<trs<T>> decompose_trs(const mat4<T>& m) noexcept {
  return checked_decompose_trs(m);
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
