/// \file
/// orient: camera orientation and projection matrices.
///
///       look_rotation(forward, up)      the rotation taking -z to forward, +y towards up (right-handed,
///                                       the OpenGL camera; GLM quatLookAtRH)
///       look_rotation_lh(forward, up)   the rotation taking +z to forward, +y towards up (left-handed
///                                       tools: Unity's Quaternion.LookRotation, DirectX; GLM quatLookAtLH)
///       look_at(eye, target, up)        the view matrix, world to camera (gluLookAt, glm::lookAtRH)
///       look_at_lh(eye, target, up)     its left-handed form (glm::lookAtLH, XMMatrixLookAtLH)
///       perspective(fovy, aspect, z_near, z_far[, clip])     perspective projection
///       perspective_infinite(fovy, aspect, z_near[, clip])   the same with the far plane at infinity
///       perspective_reversed_z(...), perspective_reversed_z_infinite(...)   depth 1 at the near plane
///       orthographic(left, right, bottom, top, z_near, z_far[, clip]), frustum(...[, clip])
///       checked_perspective(...), checked_orthographic(...), checked_frustum(...)   with a status
///
/// Conventions. Matrices act on column vectors (clip = P V p, p a point with w = 1), element (row, col)
/// as everywhere in orient, column-major in memory (glUniformMatrix4fv with transpose = GL_FALSE).
/// The camera looks along its -z axis (right-handed view space, OpenGL, GLM's default) or, with the
/// _lh functions and the left-handed clip spaces, along +z (DirectX, Unity). Distances z_near and
/// z_far are positive, measured along the viewing direction. The clip space is a clip_space value:
///
///       clip_opengl     right-handed view, depth -1 at the near plane, +1 at the far plane (default;
///                       glm::perspectiveRH_NO, OpenGL's glFrustum / gluPerspective)
///       clip_vulkan     right-handed view, depth 0 .. 1 (glm::perspectiveRH_ZO; Vulkan, Metal, WebGPU,
///                       Direct3D with a right-handed view). Vulkan's clip-space y points down, the
///                       opposite of OpenGL's: negate element (1, 1) of the projection (or use a viewport
///                       of negative height) to keep +y up on screen
///       clip_directx    left-handed view, depth 0 .. 1 (glm::perspectiveLH_ZO, XMMatrixPerspectiveFovLH)
///       clip_opengl_lh  left-handed view, depth -1 .. 1 (glm::perspectiveLH_NO)
///
/// Reversed Z maps the near plane to depth 1 and the far plane (or infinity) to 0, which spreads
/// floating-point depth resolution evenly over distance with a [0, 1] depth buffer; it is the
/// standard projection with z_near and z_far exchanged, so it takes the same clip spaces.
///
/// Accuracy (tests/view_test.cpp, against the 113-bit reference of the rounded inputs):
///
///       look_rotation, look_rotation_lh   <= 3 eps (rotation angle) for up 0.3 .. 2.8 rad from forward
///                                         (measured 1.90 float, 2.02 double, 1.67 long double). Nearer
///                                         to (anti)parallel the roll is ill-conditioned (up's
///                                         perpendicular part is what determines it): <= 3 eps /
///                                         sin(angle) (measured 1.72 / sin); the frame stays orthonormal
///                                         and the viewing axis exact to a few eps at every angle.
///       look_at, look_at_lh               elements <= 5 eps (translation relative to 1 + |eye|;
///                                         measured 2.05)
///       projections                       the corners of the view volume land on the clip cube's
///                                         faces to <= 4 eps (measured 1.94); depth relative to its
///                                         condition number c = (f + n) / (f - n) (depth [-1, 1]) or
///                                         f / (f - n) ([0, 1]), which is that of the matrix form itself
///
/// Against GLM 0.9.9.8: within 5.5 eps of its perspective, infinitePerspective, frustum, ortho,
/// lookAt and quatLookAt in every clip space, except glm::frustumLH_* of an asymmetric frustum,
/// where GLM uses the right-handed sign of the off-centre terms (tests: GlmDefectLeftHandedOffCentreFrustum).
///
/// Bad input (docs/robustness.md): a zero or non-finite forward (target == eye) gives NaN; up zero,
/// parallel or antiparallel to forward gives a valid rotation whose right axis is
/// any_perpendicular(forward) (two_vectors.hpp) -- no roll is better than another there, and the
/// result is never NaN for finite non-zero forward; non-finite up gives NaN. Projections outside
/// their domain (fovy not in (0, pi), aspect <= 0, z_near <= 0 or z_near == z_far for perspective
/// and frustum, an empty box for orthographic and frustum, any non-finite argument) give a matrix of
/// NaN; the checked_ forms say why (status::out_of_domain, status::not_finite).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
#include "two_vectors.hpp"
#include "vector.hpp"

namespace orient {

/// Where a projection maps the view volume: handedness of the view space (left_handed: the camera
/// looks along +z) and the depth range of clip space ([0, 1] or [-1, 1]).
struct clip_space {
  /// true: left-handed view space, the camera looks along +z (DirectX, Unity); false: right-handed,
  /// along -z (OpenGL, GLM's default).
  bool left_handed;
  /// true: depth 0 at the near plane, 1 at the far plane; false: depth -1 .. 1.
  bool zero_to_one;
};
/// Right-handed view, depth -1 at the near plane, +1 at the far plane (the default;
/// glm::perspectiveRH_NO, OpenGL's glFrustum / gluPerspective).
inline constexpr clip_space clip_opengl{false, false};
/// Right-handed view, depth 0 .. 1 (glm::perspectiveRH_ZO; Vulkan, Metal, WebGPU, Direct3D with a
/// right-handed view). Vulkan's clip-space y points down, the opposite of OpenGL's: negate element
/// (1, 1) of the projection (or use a viewport of negative height) to keep +y up on screen.
inline constexpr clip_space clip_vulkan{false, true};
/// Left-handed view, depth 0 .. 1 (glm::perspectiveLH_ZO, XMMatrixPerspectiveFovLH).
inline constexpr clip_space clip_directx{true, true};
/// Left-handed view, depth -1 .. 1 (glm::perspectiveLH_NO).
inline constexpr clip_space clip_opengl_lh{true, false};

inline namespace ORIENT_ISA_NAMESPACE {

/// The rotation taking the camera's -z axis to forward / |forward| and +y into the half plane of
/// forward and up on up's side (right-handed view space, OpenGL; GLM's quatLookAtRH). Equivalently:
/// to_mat3 of the result has the columns (right, true up, -forward) with right = forward x up
/// normalised. up need not be unit or perpendicular to forward.
///
/// Accuracy (tests/view_test.cpp, against the 113-bit reference of the rounded inputs): <= 3 eps
/// (rotation angle) for up 0.3 .. 2.8 rad from forward (measured 1.90 float, 2.02 double, 1.67 long
/// double). Nearer to (anti)parallel the roll is ill-conditioned (up's perpendicular part is what
/// determines it): <= 3 eps / sin(angle) (measured 1.72 / sin); the frame stays orthonormal and the
/// viewing axis exact to a few eps at every angle. Within 5.5 eps of GLM 0.9.9.8's quatLookAt.
///
/// Bad input (docs/robustness.md): a zero or non-finite forward gives NaN; up zero, parallel or
/// antiparallel to forward gives a valid rotation whose right axis is any_perpendicular(forward)
/// (two_vectors.hpp) -- no roll is better than another there, and the result is never NaN for finite
/// non-zero forward; non-finite up gives NaN.
/// \param forward the viewing direction (any non-zero length)
/// \param up the direction that should point up on screen (any non-zero length)
/// \return the unit quaternion of the camera-to-world rotation
template <class T> inline quat<T> look_rotation(const vec3<T>& forward, const vec3<T>& up) noexcept;

/// The rotation taking +z to forward / |forward| and +y towards up (left-handed tools: Unity's
/// Quaternion.LookRotation, DirectX; GLM's quatLookAtLH): columns (up x forward normalised, true up,
/// forward). Same domain and error as look_rotation.
/// \param forward the viewing direction (any non-zero length)
/// \param up the direction that should point up on screen (any non-zero length)
/// \return the unit quaternion of the camera-to-world rotation
template <class T> inline quat<T> look_rotation_lh(const vec3<T>& forward, const vec3<T>& up) noexcept;

/// The view matrix of a camera at eye looking at target (right-handed: the camera looks along its -z;
/// gluLookAt, glm::lookAtRH): rows (right, true up, -forward) of look_rotation(target - eye, up), and
/// the translation -R^T eye. target == eye gives NaN; up as for look_rotation.
/// Accuracy: elements <= 5 eps (translation relative to 1 + |eye|; measured 2.05); within 5.5 eps
/// of GLM 0.9.9.8's lookAt.
/// \param eye the camera's position
/// \param target the point the camera looks at (!= eye)
/// \param up the direction that should point up on screen (any non-zero length)
/// \return the view matrix, world to camera
template <class T> inline mat4<T> look_at(const vec3<T>& eye, const vec3<T>& target, const vec3<T>& up) noexcept;

/// look_at for a left-handed view space (the camera looks along +z; glm::lookAtLH, XMMatrixLookAtLH).
/// Same domain and error as look_at.
/// \param eye the camera's position
/// \param target the point the camera looks at (!= eye)
/// \param up the direction that should point up on screen (any non-zero length)
/// \return the view matrix, world to camera
template <class T> inline mat4<T> look_at_lh(const vec3<T>& eye, const vec3<T>& target, const vec3<T>& up) noexcept;

/// \name Perspective projection
///@{

/// Perspective projection with vertical field of view fovy (radians, in (0, pi)), aspect = width /
/// height, near and far distances z_near, z_far > 0, z_near != z_far (z_far < z_near reverses the
/// depth, as perspective_reversed_z does), in clip space `clip` (default OpenGL: right-handed,
/// depth [-1, 1], glm::perspectiveRH_NO):
///
///     cot = 1 / tan(fovy / 2);  m(0, 0) = cot / aspect,  m(1, 1) = cot,
///     depth rows: clip w = distance along the view axis, depth(z_near) = -1 or 0, depth(z_far) = 1.
///
/// Outside the domain: all NaN (checked_perspective says why).
///
/// Accuracy (tests/view_test.cpp, against the 113-bit reference of the rounded inputs), for this and
/// every other projection: the corners of the view volume land on the clip cube's faces to <= 4 eps
/// (measured 1.94); depth relative to its condition number c = (f + n) / (f - n) (depth [-1, 1]) or
/// f / (f - n) ([0, 1]), which is that of the matrix form itself. Within 5.5 eps of GLM 0.9.9.8's
/// perspective, infinitePerspective, frustum and ortho in every clip space (but see frustum).
/// \param fovy vertical field of view, radians, in (0, pi)
/// \param aspect width / height, > 0
/// \param z_near distance to the near plane, > 0
/// \param z_far distance to the far plane, > 0 and != z_near
/// \param clip the clip space (default clip_opengl)
/// \return the projection matrix, all NaN outside the domain; checked_perspective returns it with
/// status::ok, or the NaN matrix with status::not_finite or status::out_of_domain
template <class T>
inline checked<mat4<T>> checked_perspective(T fovy, T aspect, T z_near, T z_far, const clip_space& clip = clip_opengl) noexcept;
template <class T>
inline mat4<T> perspective(T fovy, T aspect, T z_near, T z_far, const clip_space& clip = clip_opengl) noexcept {
  return checked_perspective(fovy, aspect, z_near, z_far, clip).value;
}
///@}

/// \name Perspective projection, far plane at infinity
///@{

/// perspective with the far plane at infinity (the limit z_far -> inf: depth 1 at infinity):
/// depth -1 (or 0) at z_near, m(2, 2) = s (-1 right-handed, +1 left-handed), m(3, 2) = s,
/// m(2, 3) = -2 z_near (or -z_near). Domain as
/// perspective without z_far.
/// \param fovy vertical field of view, radians, in (0, pi)
/// \param aspect width / height, > 0
/// \param z_near distance to the near plane, > 0
/// \param clip the clip space (default clip_opengl)
/// \return the projection matrix, all NaN outside the domain; checked_perspective_infinite returns
/// it with status::ok, or the NaN matrix with status::not_finite or status::out_of_domain
template <class T>
inline checked<mat4<T>> checked_perspective_infinite(T fovy, T aspect, T z_near, const clip_space& clip = clip_opengl) noexcept;
template <class T>
inline mat4<T> perspective_infinite(T fovy, T aspect, T z_near, const clip_space& clip = clip_opengl) noexcept {
  return checked_perspective_infinite(fovy, aspect, z_near, clip).value;
}
///@}

/// Reversed-Z perspective: depth 1 at z_near and 0 (or -1) at z_far, i.e.\ perspective(fovy, aspect,
/// z_far, z_near, clip) (default clip space clip_vulkan, depth [0, 1], where reversed Z pays off).
/// \param fovy vertical field of view, radians, in (0, pi)
/// \param aspect width / height, > 0
/// \param z_near distance to the near plane (depth 1), > 0
/// \param z_far distance to the far plane (depth 0, or -1), > 0 and != z_near
/// \param clip the clip space (default clip_vulkan)
/// \return the projection matrix, all NaN outside the domain (checked_perspective(fovy, aspect,
/// z_far, z_near, clip) says why)
template <class T>
inline mat4<T> perspective_reversed_z(T fovy, T aspect, T z_near, T z_far, const clip_space& clip = clip_vulkan) noexcept {
  return checked_perspective(fovy, aspect, z_far, z_near, clip).value;
}

/// \name Reversed-Z perspective projection, far plane at infinity
///@{

/// Reversed-Z perspective with the far plane at infinity: depth 1 at z_near, 0 at infinity
/// (m(2, 2) = 0, m(2, 3) = z_near for depth [0, 1]; for [-1, 1]: m(2, 2) = -s, m(2, 3) = 2 z_near,
/// with s = -1 right-handed, +1 left-handed). Domain as perspective_infinite.
/// \param fovy vertical field of view, radians, in (0, pi)
/// \param aspect width / height, > 0
/// \param z_near distance to the near plane (depth 1), > 0
/// \param clip the clip space (default clip_vulkan)
/// \return the projection matrix, all NaN outside the domain; checked_perspective_reversed_z_infinite
/// returns it with status::ok, or the NaN matrix with status::not_finite or status::out_of_domain
template <class T>
inline checked<mat4<T>> checked_perspective_reversed_z_infinite(T fovy, T aspect, T z_near,
                                                                const clip_space& clip = clip_vulkan) noexcept {
  checked<mat4<T>> r = checked_perspective_infinite(fovy, aspect, z_near, clip);
  if (!r) return r;
  const T s = clip.left_handed ? T(1) : T(-1);
  r.value(2, 2) = clip.zero_to_one ? T(0) : -s;
  r.value(2, 3) = clip.zero_to_one ? z_near : T(2) * z_near;
  return r;
}
template <class T>
inline mat4<T> perspective_reversed_z_infinite(T fovy, T aspect, T z_near, const clip_space& clip = clip_vulkan) noexcept {
  return checked_perspective_reversed_z_infinite(fovy, aspect, z_near, clip).value;
}
///@}

/// \name Perspective projection of a frustum
///@{

/// Perspective projection of the view frustum whose near rectangle is [left, right] x [bottom, top]
/// at distance z_near (glFrustum, glm::frustumRH_NO for the default clip space):
///
///     m(0, 0) = 2 n / (r - l), m(1, 1) = 2 n / (t - b), m(0, 2) = -s (r + l) / (r - l),
///     m(1, 2) = -s (t + b) / (t - b), s = -1 right-handed, +1 left-handed; depth rows as perspective.
///
/// Domain: finite, left != right, bottom != top, 0 < z_near != z_far > 0.
/// Accuracy as perspective. glm::frustumLH_* of an asymmetric frustum differs: GLM uses the
/// right-handed sign of the off-centre terms (tests: GlmDefectLeftHandedOffCentreFrustum).
/// \param left x of the near rectangle's left edge, != right
/// \param right x of the near rectangle's right edge
/// \param bottom y of the near rectangle's bottom edge, != top
/// \param top y of the near rectangle's top edge
/// \param z_near distance to the near plane, > 0
/// \param z_far distance to the far plane, > 0 and != z_near
/// \param clip the clip space (default clip_opengl)
/// \return the projection matrix, all NaN outside the domain; checked_frustum returns it with
/// status::ok, or the NaN matrix with status::not_finite or status::out_of_domain
template <class T>
inline checked<mat4<T>> checked_frustum(T left, T right, T bottom, T top, T z_near, T z_far,
                                        const clip_space& clip = clip_opengl) noexcept;
template <class T>
inline mat4<T> frustum(T left, T right, T bottom, T top, T z_near, T z_far, const clip_space& clip = clip_opengl) noexcept {
  return checked_frustum(left, right, bottom, top, z_near, z_far, clip).value;
}
///@}

/// \name Orthographic projection
///@{

/// Orthographic (parallel) projection of the box [left, right] x [bottom, top] x [z_near, z_far]
/// (distances along the viewing direction, which may be negative or zero here; glOrtho,
/// glm::orthoRH_NO for the default clip space):
///
///     m(0, 0) = 2 / (r - l), m(0, 3) = -(r + l) / (r - l), the same for y, m(3, 3) = 1;
///     depth = -1 (or 0) at distance z_near, 1 at z_far, linear.
///
/// Domain: finite, left != right, bottom != top, z_near != z_far. Accuracy as perspective.
/// \param left x of the box's left side, != right
/// \param right x of the box's right side
/// \param bottom y of the box's bottom side, != top
/// \param top y of the box's top side
/// \param z_near distance of the near side along the viewing direction (any finite value)
/// \param z_far distance of the far side along the viewing direction, != z_near
/// \param clip the clip space (default clip_opengl)
/// \return the projection matrix, all NaN outside the domain; checked_orthographic returns it with
/// status::ok, or the NaN matrix with status::not_finite or status::out_of_domain
template <class T>
inline checked<mat4<T>> checked_orthographic(T left, T right, T bottom, T top, T z_near, T z_far,
                                             const clip_space& clip = clip_opengl) noexcept;
template <class T>
inline mat4<T> orthographic(T left, T right, T bottom, T top, T z_near, T z_far, const clip_space& clip = clip_opengl) noexcept {
  return checked_orthographic(left, right, bottom, top, z_near, z_far, clip).value;
}
///@}

namespace detail {

/// Whether every value is finite (bit classification, as quaternion.hpp's all_finite(q)).
template <class T> inline bool all_finite(std::initializer_list<T> values) noexcept {
  return std::all_of(values.begin(), values.end(), [](T v) { return detail::is_finite(v); });
}

/// The camera frame's axes in world coordinates, the columns of the camera-to-world rotation.
template <class T> struct camera_frame { vec3<T> x, y, z; };

/// The frame whose viewing axis (-z right-handed, +z left-handed) is forward and whose +y is in the
/// half plane of forward and up on up's side: z = -f (or f), x = normalize(up x z), y = z x x.
template <class T> inline camera_frame<T> look_frame(const vec3<T>& forward, const vec3<T>& up, bool left_handed) noexcept {
  const vec3<T> f = normalize(forward);  // NaN for zero or non-finite forward
  const vec3<T> z = left_handed ? f : -f;
  if (!all_finite({up.x, up.y, up.z})) return {nan_vec3<T>(), nan_vec3<T>(), nan_vec3<T>()};
  // up / |up|: only its direction matters, and normalising first keeps the cross product from
  // overflowing or underflowing for huge or tiny up (normalize rescales; zero up stays zero).
  const bool up_zero = up.x == T(0) && up.y == T(0) && up.z == T(0);
  const vec3<T> u = up_zero ? up : normalize(up);
  vec3<T> x = cross(u, z);
  // For up nearly parallel to forward, up x z is short and its rounding error (~eps absolute) is a
  // large part of it, possibly along z. Two Gram-Schmidt steps make it perpendicular to z to
  // rounding again (one is not enough when that error dominates: x nearly parallel to z, and the
  // step's own subtraction cancels; after it x . z was 2e-6 in float, the view axis 10 eps off),
  // so the frame stays orthonormal and the viewing axis exact; only the roll, which up no longer
  // determines well, carries the error (eps / sin(angle)).
  x = x - dot(x, z) * z;
  x = x - dot(x, z) * z;
  // Parallel (or zero) up: no right axis is determined; any_perpendicular(z) is unit-length to 2 eps
  // and perpendicular to z to 0.6 eps, a valid frame for every finite non-zero forward.
  if (!(dot(x, x) > T(0))) x = any_perpendicular(z);
  x = normalize(x);
  return {x, cross(z, x), z};
}

/// The depth rows of a projection, for the view-space distance d = -z (right-handed) or z (left):
/// clip z = a z + b w and clip w = sign z, with a and b chosen so that depth = clip z / clip w is
/// `low` (-1 or 0) at d = n and 1 at d = f.
template <class T> inline void set_depth(mat4<T>& m, T n, T f, const clip_space& c) noexcept {
  const T s = c.left_handed ? T(1) : T(-1);  // clip w = s z = d
  const T range = f - n;
  const T q = f / range;  // f n / (f - n) as n q: two roundings, and no overflow of f n
  if (c.zero_to_one) {
    // depth = f (d - n) / (d (f - n)):  a z = s f / (f - n) z,  b = -f n / (f - n).
    m(2, 2) = s * q;
    m(2, 3) = -n * q;
  } else {
    // depth = ((f + n) d - 2 f n) / (d (f - n)).
    m(2, 2) = s * ((f + n) / range);
    m(2, 3) = -(n * q) * T(2);  // not (2 n) q: 2 n may overflow where q = 0 (n q is then 0, not inf 0)
  }
  m(3, 2) = s;
}

template <class T> inline mat4<T> view_matrix(const vec3<T>& eye, const camera_frame<T>& c) noexcept {
  // The inverse of the camera-to-world transform [R | eye]: [R^T | -R^T eye].
  mat4<T> m = mat4<T>::identity();
  const vec3<T> axes[3] = {c.x, c.y, c.z};
  for (std::size_t r = 0; r < 3; ++r) {
    m(r, 0) = axes[r].x;
    m(r, 1) = axes[r].y;
    m(r, 2) = axes[r].z;
    m(r, 3) = -dot(axes[r], eye);
  }
  return m;
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T> inline quat<T> look_rotation(const vec3<T>& forward, const vec3<T>& up) noexcept {
  const detail::camera_frame<T> c = detail::look_frame(forward, up, false);
  return to_quat(mat3<T>::from_columns(c.x, c.y, c.z));
}

template <class T> inline quat<T> look_rotation_lh(const vec3<T>& forward, const vec3<T>& up) noexcept {
  const detail::camera_frame<T> c = detail::look_frame(forward, up, true);
  return to_quat(mat3<T>::from_columns(c.x, c.y, c.z));
}

template <class T> inline mat4<T> look_at(const vec3<T>& eye, const vec3<T>& target, const vec3<T>& up) noexcept {
  return detail::view_matrix(eye, detail::look_frame(target - eye, up, false));
}

template <class T> inline mat4<T> look_at_lh(const vec3<T>& eye, const vec3<T>& target, const vec3<T>& up) noexcept {
  return detail::view_matrix(eye, detail::look_frame(target - eye, up, true));
}

template <class T>
inline checked<mat4<T>> checked_perspective(T fovy, T aspect, T z_near, T z_far, const clip_space& clip) noexcept {
  if (!detail::all_finite({fovy, aspect, z_near, z_far})) return {detail::nan_mat4<T>(), status::not_finite};
  if (!(fovy > T(0) && fovy < pi_v<T> && aspect > T(0) && z_near > T(0) && z_far > T(0) && z_near != z_far))
    return {detail::nan_mat4<T>(), status::out_of_domain};
  const T cot = T(1) / std::tan(fovy / T(2));
  mat4<T> m{};
  m(0, 0) = cot / aspect;
  m(1, 1) = cot;
  detail::set_depth(m, z_near, z_far, clip);
  return {m, status::ok};
}

template <class T>
inline checked<mat4<T>> checked_perspective_infinite(T fovy, T aspect, T z_near, const clip_space& clip) noexcept {
  if (!detail::all_finite({fovy, aspect, z_near})) return {detail::nan_mat4<T>(), status::not_finite};
  if (!(fovy > T(0) && fovy < pi_v<T> && aspect > T(0) && z_near > T(0))) return {detail::nan_mat4<T>(), status::out_of_domain};
  const T cot = T(1) / std::tan(fovy / T(2));
  const T s = clip.left_handed ? T(1) : T(-1);
  mat4<T> m{};
  m(0, 0) = cot / aspect;
  m(1, 1) = cot;
  m(2, 2) = s;
  m(2, 3) = clip.zero_to_one ? -z_near : T(-2) * z_near;  // -inf for z_near > max / 2: the exact value overflows
  m(3, 2) = s;
  return {m, status::ok};
}

template <class T>
inline checked<mat4<T>> checked_frustum(T left, T right, T bottom, T top, T z_near, T z_far, const clip_space& clip) noexcept {
  if (!detail::all_finite({left, right, bottom, top, z_near, z_far})) return {detail::nan_mat4<T>(), status::not_finite};
  if (!(left != right && bottom != top && z_near > T(0) && z_far > T(0) && z_near != z_far))
    return {detail::nan_mat4<T>(), status::out_of_domain};
  const T s = clip.left_handed ? T(1) : T(-1);
  const T w = right - left, h = top - bottom;
  mat4<T> m{};
  m(0, 0) = (z_near / w) * T(2);  // (the same bits as 2 n / w, without overflowing 2 n)
  m(1, 1) = (z_near / h) * T(2);
  // x_clip = m00 x + m02 z: at the near plane (z = s n, clip w = n) x = l maps to -1, x = r to +1.
  m(0, 2) = -s * ((right + left) / w);
  m(1, 2) = -s * ((top + bottom) / h);
  detail::set_depth(m, z_near, z_far, clip);
  return {m, status::ok};
}

template <class T>
inline checked<mat4<T>> checked_orthographic(T left, T right, T bottom, T top, T z_near, T z_far,
                                             const clip_space& clip) noexcept {
  if (!detail::all_finite({left, right, bottom, top, z_near, z_far})) return {detail::nan_mat4<T>(), status::not_finite};
  if (!(left != right && bottom != top && z_near != z_far)) return {detail::nan_mat4<T>(), status::out_of_domain};
  const T s = clip.left_handed ? T(1) : T(-1);  // distance d = s z
  const T w = right - left, h = top - bottom, range = z_far - z_near;
  mat4<T> m{};
  m(0, 0) = T(2) / w;
  m(1, 1) = T(2) / h;
  m(0, 3) = -((right + left) / w);
  m(1, 3) = -((top + bottom) / h);
  if (clip.zero_to_one) {
    m(2, 2) = s / range;  // depth = (d - n) / (f - n)
    m(2, 3) = -(z_near / range);
  } else {
    m(2, 2) = s * (T(2) / range);  // depth = (2 d - (f + n)) / (f - n)
    m(2, 3) = -((z_far + z_near) / range);
  }
  m(3, 3) = T(1);
  return {m, status::ok};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
