/// \file
/// orient: Davenport angles: three rotations about arbitrary axes n1, n2, n3 with n1 perpendicular to
/// n2 and n2 perpendicular to n3 (Euler angles are the case of coordinate axes).
///
///       from_davenport(axes, angles, frame)                  the rotation of three angles
///       to_davenport(q, axes, frame)                         canonical angles of a rotation
///       to_davenport_decomposition(q, axes, frame, tol)      the same with gimbal-lock information
///       checked_from_davenport / checked_to_davenport_decomposition   with a status for invalid axes
///
/// Convention (as orient's Euler angles, euler.hpp, and scipy's Rotation.from_davenport /
/// as_davenport): the angles euler<T>{a0, a1, a2} belong to n1, n2, n3; with q_n(a) = (cos(a/2),
/// sin(a/2) n) the active rotation by a about the unit axis n,
///
///       extrinsic (fixed axes):   q = q_n3(a2) q_n2(a1) q_n1(a0)     (n1 applied first)
///       intrinsic (moving axes):  q = q_n1(a0) q_n2(a1) q_n3(a2)
///
/// so axes (e_i, e_j, e_k) are exactly orient's Euler convention (i, j, k) in the same frame.
/// Axes need not be unit (they are normalised; any finite non-zero length); n1 and n3 may be any
/// directions perpendicular to n2 (equal: the "proper" case; perpendicular: the Tait-Bryan case).
/// n1 or n3 within the axis tolerance of perpendicular to n2 (|n1 . n2| / (|n1| |n2|) <= tol, default
/// davenport_axis_tolerance<T> = 8 eps, which accepts exactly perpendicular axes rounded to T) is made
/// exactly perpendicular by projection (Gram-Schmidt against n2); the angles are those of the projected
/// axes. Farther than that, zero or non-finite axes are invalid: NaN results, or status out_of_domain
/// (not perpendicular), zero_norm, not_finite from the checked_ functions.
///
/// Method (Shuster & Markley, "Generalization of Euler Angles", J. Astronautical Sciences 51(2), 2003;
/// the same reduction as scipy's as_davenport). Reduce to extrinsic: intrinsic (n1, n2, n3) with (a0,
/// a1, a2) is extrinsic (N1, N2, N3) = (n3, n2, n1) with (a2, a1, a0). The offset angle between N1
/// and N3 about N2 is lambda = atan2(N3 . (N1 x N2), N3 . N1); if it is negative, N2 is replaced by -N2
/// (sigma = -1: the middle angle changes sign), so lambda is in [0, pi] (an N3 within 4 eps of +-N1
/// or +-N1 x N2 counts as exactly that: lambda exactly 0, pi or pi/2). In the orthonormal frame C =
/// [N1, N2, N1 x N2] (sigma N2 as its second column), N3 is R_y(-lambda) e_x, and
///
///       q'' = conj(C) (q_{N2}(lambda) q) C = q_x(.) q_y(sigma a1 + lambda) q_x(.)
///
/// is a proper-Euler "xyx" rotation; its components are read off without a matrix: (p.w, p.v . N1,
/// p.v . N2, p.v . (N1 x N2)) with p = q_{N2}(lambda) q. For lambda = pi/2 (N3 = N1 x N2: the
/// Tait-Bryan case) no rotation by lambda is needed: conj(C) q C itself is the Tait-Bryan "xyz" rotation
/// (a0, sigma a1, a2) (intrinsic: "ZYX"), extracted as such (middle angle in [-pi/2, pi/2], no pi/2
/// subtracted); lambda = 0 and pi use the exact q_{N2}(lambda) = 1 and (0, N2). With coordinate axes
/// the reduced quaternion is then an exact signed permutation of q: to_davenport gives orient's Euler
/// angles to rounding and the same lock decisions. to_euler_decomposition(q'', xyx in the
/// caller's frame) gives the outer angles a0, a2 unchanged and the middle angle b'' in [0, pi];
/// a1 = sigma (b'' - lambda). Ranges: a0, a2 in [-pi, pi] and a1 in sigma [-lambda, pi - lambda] (scipy's
/// ranges: [-pi/2, pi/2] for Tait-Bryan axes, [0, pi] for proper ones, as orient's Euler angles).
/// Gimbal lock is the proper-Euler lock of q'' (b'' = 0 or pi: a1 = -sigma lambda or sigma (pi - lambda),
/// n3 parallel to where n1 goes): reported as euler_decomposition (gimbal_lock, lock_distance,
/// coupling, coupled_angle), with euler.hpp's rule (a2 = 0, a0 carries the determined combination) and
/// tolerance (euler_lock_tolerance<T>). from_davenport is the direct product of the three axis
/// quaternions (orient::kernels sincos of the half angles).
///
/// Accuracy. Computed in working_t<T> (double for float). to_davenport adds to to_euler's error (<= 3.4
/// eps, euler.hpp) the product with q_{N2}(lambda) and the projections onto the frame (each ~1-2 eps of
/// rotation, conjugation preserves rotation distances) and the rounding of lambda in the middle angle
/// (<= 1 eps of pi absolute); lock detection and the lock tolerance are euler.hpp's, on q''.
/// Measured (tests/davenport_test.cpp, rotation error of the returned angles against q, 113-bit
/// reference; random axes (random n2, n1 and n3 at random angles about it), coordinate axes, random
/// and locked rotations):
///
///                                       bound    measured  float    double   long double
///       to_davenport (rotation)         8                  2.29     4.24     4.83      (random axes, locked too)
///       from_davenport (rotation)       6                  1.84     3.49     3.65
///       from_davenport ||q| - 1|        4                  0.37     2.54     2.97
///       from_davenport(to_davenport(q)) 12                 2.02     5.11     5.40      (rotation)
///
/// The float figures are the rounding of the axes to float (the reference uses the axes as given, the
/// implementation their exactly perpendicular projection). With coordinate axes to_davenport returns
/// orient's Euler angles (measured: identical, all 24 conventions) and the same lock decisions.
/// from_davenport and from_euler agree to 2.8 eps.
/// -ffast-math: within 4x (docs/robustness.md); measured 5.84 (to_davenport, double, g++).
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "detail/fp_bits.hpp"
#include "detail/lanes.hpp"
#include "euler.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// The three axes of a Davenport-angle sequence: angle i of an euler<T> belongs to axis i. n1 and n2,
/// n2 and n3 must be perpendicular; lengths need not be 1.
template <class T> struct davenport_axes {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  vec3<T> n1, n2, n3;
  /// \var n1
  /// The axis of angle a0 (finite, non-zero, perpendicular to n2).
  //
  /// \var n2
  /// The axis of angle a1 (finite, non-zero).
  //
  /// \var n3
  /// The axis of angle a2 (finite, non-zero, perpendicular to n2).
};

inline namespace ORIENT_ISA_NAMESPACE {

/// How far from perpendicular consecutive axes may be, as |cos| of their angle: 8 eps (exactly
/// perpendicular axes rounded to T are within ~3 eps); within it the axes are projected to exactly
/// perpendicular, beyond it they are invalid.
template <class T> inline constexpr T davenport_axis_tolerance = T(8) * eps_v<T>;

/// The unit quaternion of Davenport angles e about `axes` (extrinsic: q_n3(a2) q_n2(a1) q_n1(a0);
/// intrinsic: q_n1(a0) q_n2(a1) q_n3(a2)). NaN for invalid axes (see the file comment) or non-finite
/// angles.
/// \param axes the three axes (any finite non-zero lengths; normalised)
/// \param e the angles a0, a1, a2 in radians, for n1, n2, n3
/// \param frame extrinsic (fixed axes) or intrinsic (moving axes)
/// \param axis_tolerance how far from perpendicular consecutive axes may be, as |cos| of their angle
/// \return the unit quaternion; NaN for invalid axes or non-finite angles
template <class T>
inline quat<T> from_davenport(const davenport_axes<T>& axes, const euler<T>& e, euler_frame frame,
                              T axis_tolerance = davenport_axis_tolerance<T>) noexcept;

/// from_davenport with the axes' status: not_finite, zero_norm or out_of_domain (consecutive axes not
/// perpendicular within axis_tolerance); then value is NaN.
/// \param axes the three axes (any finite non-zero lengths; normalised)
/// \param e the angles a0, a1, a2 in radians, for n1, n2, n3
/// \param frame extrinsic (fixed axes) or intrinsic (moving axes)
/// \param axis_tolerance how far from perpendicular consecutive axes may be, as |cos| of their angle
/// \return the unit quaternion and status::ok, or NaN and the axes' status
template <class T>
inline checked<quat<T>> checked_from_davenport(const davenport_axes<T>& axes, const euler<T>& e, euler_frame frame,
                                               T axis_tolerance = davenport_axis_tolerance<T>) noexcept;

/// Canonical Davenport angles of q (any finite non-zero quaternion) about `axes`, with gimbal-lock
/// information as to_euler_decomposition reports it (a2 = 0 at lock; lock_tolerance in radians of the
/// middle angle). Ranges: a0, a2 in [-pi, pi], a1 in sigma [-lambda, pi - lambda] (file comment).
/// NaN angles (gimbal_lock false, coupling 0) for invalid axes or a zero or non-finite q.
/// \param q the rotation, any finite non-zero quaternion
/// \param axes the three axes (any finite non-zero lengths; normalised)
/// \param frame extrinsic (fixed axes) or intrinsic (moving axes)
/// \param lock_tolerance radians of the middle angle within which the rotation counts as gimbal-locked
/// \param axis_tolerance how far from perpendicular consecutive axes may be, as |cos| of their angle
/// \return the angles with the gimbal-lock information (gimbal_lock, lock_distance, coupling, coupled_angle)
template <class T>
inline euler_decomposition<T> to_davenport_decomposition(const quat<T>& q, const davenport_axes<T>& axes, euler_frame frame,
                                                         T lock_tolerance = euler_lock_tolerance<T>,
                                                         T axis_tolerance = davenport_axis_tolerance<T>) noexcept;

/// to_davenport_decomposition with the status of the axes and of q (not_finite, zero_norm,
/// out_of_domain); then value's angles are NaN.
/// \param q the rotation, any finite non-zero quaternion
/// \param axes the three axes (any finite non-zero lengths; normalised)
/// \param frame extrinsic (fixed axes) or intrinsic (moving axes)
/// \param lock_tolerance radians of the middle angle within which the rotation counts as gimbal-locked
/// \param axis_tolerance how far from perpendicular consecutive axes may be, as |cos| of their angle
/// \return the decomposition and status::ok, or NaN angles and the status of the axes or of q
template <class T>
inline checked<euler_decomposition<T>> checked_to_davenport_decomposition(
    const quat<T>& q, const davenport_axes<T>& axes, euler_frame frame, T lock_tolerance = euler_lock_tolerance<T>,
    T axis_tolerance = davenport_axis_tolerance<T>) noexcept;

/// Canonical Davenport angles of q about `axes`: to_davenport_decomposition(q, axes, frame).angles.
/// \param q the rotation, any finite non-zero quaternion
/// \param axes the three axes (any finite non-zero lengths; normalised)
/// \param frame extrinsic (fixed axes) or intrinsic (moving axes)
/// \return the angles a0, a2 in [-pi, pi], a1 in sigma [-lambda, pi - lambda]; NaN for invalid axes or a
///         zero or non-finite q
template <class T> inline euler<T> to_davenport(const quat<T>& q, const davenport_axes<T>& axes, euler_frame frame) noexcept {
  return to_davenport_decomposition(q, axes, frame).angles;
}

namespace detail {

/// The validated, extrinsic-ordered, exactly perpendicular unit axes, in W.
template <class W> struct davenport_frame {
  vec3<W> n1, n2, n3;
  status error;
};

template <class T> inline bool finite3(const vec3<T>& v) noexcept { return is_finite(v.x) && is_finite(v.y) && is_finite(v.z); }

/// Normalises the axes (in W), checks them, projects n1 and n3 onto the plane perpendicular to n2.
template <class W, class T> inline davenport_frame<W> prepare_davenport_axes(const davenport_axes<T>& a, W tolerance) noexcept {
  davenport_frame<W> f{{}, {}, {}, status::ok};
  if (!finite3(a.n1) || !finite3(a.n2) || !finite3(a.n3)) {
    f.error = status::not_finite;
    return f;
  }
  const auto widen = [](const vec3<T>& v) { return vec3<W>{static_cast<W>(v.x), static_cast<W>(v.y), static_cast<W>(v.z)}; };
  const vec3<W> z{};
  if (widen(a.n1) == z || widen(a.n2) == z || widen(a.n3) == z) {
    f.error = status::zero_norm;
    return f;
  }
  const vec3<W> n1 = normalize(widen(a.n1)), n2 = normalize(widen(a.n2)), n3 = normalize(widen(a.n3));
  const W d12 = dot(n1, n2), d23 = dot(n2, n3);
  if (!(std::fabs(d12) <= tolerance) || !(std::fabs(d23) <= tolerance)) {
    f.error = status::out_of_domain;
    return f;
  }
  f.n1 = normalize(n1 - d12 * n2);
  f.n2 = n2;
  f.n3 = normalize(n3 - d23 * n2);
  return f;
}

/// The axis quaternion q_n(a) = (cos(a/2), sin(a/2) n), n unit.
template <class W> inline quat<W> axis_quat(const vec3<W>& n, W a) noexcept {
  const kernels::sincos_result<W> h = kernels::sincos(a / W(2));
  return {h.cos, h.sin * n.x, h.sin * n.y, h.sin * n.z};
}

template <class T> inline euler_decomposition<T> nan_decomposition() noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  return {{nan, nan, nan}, false, nan, 0, nan};
}

template <class T>
inline checked<quat<T>> davenport_to_quat(const davenport_axes<T>& axes, const euler<T>& e, euler_frame frame,
                                          T axis_tolerance) noexcept {
  using W = working_t<T>;
  const davenport_frame<W> f = prepare_davenport_axes<W>(axes, static_cast<W>(axis_tolerance));
  if (f.error != status::ok) return {nan_quat<T>(), f.error};
  const quat<W> q1 = axis_quat(f.n1, static_cast<W>(e.a0)), q2 = axis_quat(f.n2, static_cast<W>(e.a1)),
                q3 = axis_quat(f.n3, static_cast<W>(e.a2));
  const quat<W> q = frame == euler_frame::intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
  return {{static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)}, status::ok};
}

template <class T>
inline checked<euler_decomposition<T>> davenport_decompose(const quat<T>& q, const davenport_axes<T>& axes, euler_frame frame,
                                                           T lock_tolerance, T axis_tolerance) noexcept {
  using W = working_t<T>;
  const davenport_frame<W> f = prepare_davenport_axes<W>(axes, static_cast<W>(axis_tolerance));
  if (f.error != status::ok) return {nan_decomposition<T>(), f.error};
  if (!all_finite(q)) return {nan_decomposition<T>(), status::not_finite};
  if (q == quat<T>{}) return {nan_decomposition<T>(), status::zero_norm};
  const bool intrinsic = frame == euler_frame::intrinsic;
  const vec3<W> n1 = intrinsic ? f.n3 : f.n1, n3 = intrinsic ? f.n1 : f.n3;  // the extrinsic order
  vec3<W> n2 = f.n2;
  vec3<W> nc = cross(n1, n2);
  // n3 within 4 eps of +-n1 or of +-(n1 x n2) counts as exactly so: lambda exactly 0, pi or pi/2, so
  // that the rounding of the axes cannot flip the canonical range of the middle angle, and so that
  // for coordinate axes the reduced quaternion is an exact permutation of q's components.
  const W tiny = W(4) * std::numeric_limits<W>::epsilon();
  W sin_lambda = dot(n3, nc), cos_lambda = dot(n3, n1);
  if (std::fabs(sin_lambda) <= tiny) sin_lambda = W(0);
  if (std::fabs(cos_lambda) <= tiny) cos_lambda = W(0);
  const bool flipped = sin_lambda < W(0);
  if (flipped) {
    n2 = -n2;
    nc = -nc;
    sin_lambda = -sin_lambda;
  }
  quat<W> qw{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  if (!norm2_within(dot(qw, qw), (std::numeric_limits<W>::min)())) qw = times_power_of_two(qw, -scale_exponent(qw));  // rare
  const bool intrinsic_frame = frame == euler_frame::intrinsic;
  euler_decomposition<W> d;
  if (cos_lambda == W(0)) {
    // lambda = pi/2: n3 is n1 x n2, and conj(C) q C is the Tait-Bryan extrinsic "xyz" (a0, sigma a1,
    // a2), i.e. intrinsic "ZYX" (a0, sigma a1, a2) in the intrinsic case; no rotation by lambda.
    const vec3<W> v = qw.vec();
    const quat<W> t{qw.w, dot(v, n1), dot(v, n2), dot(v, nc)};
    const euler_order order = intrinsic_frame ? euler_order{2, 1, 0, frame} : euler_order{0, 1, 2, frame};
    d = to_euler_decomposition(t, order, static_cast<W>(lock_tolerance));
  } else {
    // q_{N2}(lambda): exactly (1, 0) for lambda = 0 and (0, N2) for lambda = pi.
    const W lambda = sin_lambda == W(0) ? (cos_lambda > W(0) ? W(0) : pi_v<W>) : kernels::atan2(sin_lambda, cos_lambda);
    const quat<W> ql =
        sin_lambda == W(0) ? (cos_lambda > W(0) ? quat<W>::identity() : quat<W>{W(0), n2.x, n2.y, n2.z}) : axis_quat(n2, lambda);
    const quat<W> p = ql * qw;
    const vec3<W> v = p.vec();
    const quat<W> t{p.w, dot(v, n1), dot(v, n2), dot(v, nc)};
    d = to_euler_decomposition(t, euler_order{0, 1, 0, frame}, static_cast<W>(lock_tolerance));
    d.angles.a1 -= lambda;
  }
  if (flipped) d.angles.a1 = -d.angles.a1;
  return {{{static_cast<T>(d.angles.a0), static_cast<T>(d.angles.a1), static_cast<T>(d.angles.a2)},
           d.gimbal_lock,
           static_cast<T>(d.lock_distance),
           d.coupling,
           static_cast<T>(d.coupled_angle)},
          status::ok};
}

}  // namespace detail

// Definitions of the functions declared above.
/// \cond ORIENT_DEFINITIONS

template <class T>
inline quat<T> from_davenport(const davenport_axes<T>& axes, const euler<T>& e, euler_frame frame, T axis_tolerance) noexcept {
  return detail::davenport_to_quat(axes, e, frame, axis_tolerance).value;
}

template <class T>
inline checked<quat<T>> checked_from_davenport(const davenport_axes<T>& axes, const euler<T>& e, euler_frame frame,
                                               T axis_tolerance) noexcept {
  return detail::davenport_to_quat(axes, e, frame, axis_tolerance);
}

template <class T>
inline euler_decomposition<T> to_davenport_decomposition(const quat<T>& q, const davenport_axes<T>& axes, euler_frame frame,
                                                         T lock_tolerance, T axis_tolerance) noexcept {
  return detail::davenport_decompose(q, axes, frame, lock_tolerance, axis_tolerance).value;
}

template <class T>
inline checked<euler_decomposition<T>> checked_to_davenport_decomposition(const quat<T>& q, const davenport_axes<T>& axes,
                                                                          euler_frame frame, T lock_tolerance,
                                                                          T axis_tolerance) noexcept {
  return detail::davenport_decompose(q, axes, frame, lock_tolerance, axis_tolerance);
}

/// \endcond
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
