// orient: conversions between unit quaternions and rotation matrices.
//
//   R(q) = [[1-s(y^2+z^2), s(xy-wz),     s(xz+wy)    ],
//           [s(xy+wz),     1-s(x^2+z^2), s(yz-wx)    ],
//           [s(xz-wy),     s(yz+wx),     1-s(x^2+y^2)]],   s = 2 / |q|^2,
// the active rotation v' = R v = q v q*. Matrix -> quaternion uses the largest-of-four selection
// with whole-column normalisation (Shepperd 1978; Markley, J. Guidance 31(2), 2008), which is
// accurate over all of SO(3) including exactly 180 degrees, unlike the trace-only formula.
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"

namespace orient {

/// The rotation matrix of q (formula in the header comment). The 2/|q|^2 factor makes it exact in
/// real arithmetic for any non-zero q, so a q a few eps off unit length still gives an orthonormal
/// matrix. Measured <= 3.5 eps per element for q unit to 2 eps (docs/accuracy.md).
template <class T>
constexpr mat3<T> to_mat3(const quat<T>& q) noexcept {
  const T s = T(2) / norm_squared(q);
  const T xs = q.x * s, ys = q.y * s, zs = q.z * s;
  const T wx = q.w * xs, wy = q.w * ys, wz = q.w * zs;
  const T xx = q.x * xs, xy = q.x * ys, xz = q.x * zs;
  const T yy = q.y * ys, yz = q.y * zs, zz = q.z * zs;
  return mat3<T>::from_rows(T(1) - (yy + zz), xy - wz, xz + wy,
                            xy + wz, T(1) - (xx + zz), yz - wx,
                            xz - wy, yz + wx, T(1) - (xx + yy));
}

/// The homogeneous 4x4 rotation matrix of q: R(q) in the upper-left block, no translation.
template <class T>
constexpr mat4<T> to_mat4(const quat<T>& q) noexcept {
  return to_mat4(to_mat3(q));
}

/// The unit quaternion of a rotation matrix (orthonormal, det +1), with w >= 0.
///
/// The symmetric matrix K = 4 q q^T has columns that are linear in R's entries, e.g.
///   col_w = (1 + r00 + r11 + r22, r21 - r12, r02 - r20, r10 - r01) = 4w (w, x, y, z).
/// The column whose diagonal entry is largest (argmax of tr, r00, r11, r22) has |q_k| >= 1/2, so
/// q = col_k / |col_k| divides by nothing small, is unit by construction and has the right signs.
/// Measured <= 1.5 eps rotation error against the nearest rotation, unit to 1 eps, including
/// exactly 180 degrees (docs/accuracy.md). A non-orthonormal input gives the quaternion of a
/// nearby rotation to first order; use to_quat_nearest() when it may be far from orthonormal, and
/// checked_to_quat() for untrusted data (reflections, NaN).
template <class T>
inline quat<T> to_quat(const mat3<T>& m) noexcept {
  const T r00 = m(0, 0), r11 = m(1, 1), r22 = m(2, 2);
  const T tr = r00 + r11 + r22;
  quat<T> c;
  if (tr >= r00 && tr >= r11 && tr >= r22) {
    c = {T(1) + tr, m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)};
  } else if (r00 >= r11 && r00 >= r22) {
    c = {m(2, 1) - m(1, 2), T(1) + (r00 - r11 - r22), m(1, 0) + m(0, 1), m(0, 2) + m(2, 0)};
  } else if (r11 >= r22) {
    c = {m(0, 2) - m(2, 0), m(1, 0) + m(0, 1), T(1) + (r11 - r00 - r22), m(2, 1) + m(1, 2)};
  } else {
    c = {m(1, 0) - m(0, 1), m(0, 2) + m(2, 0), m(2, 1) + m(1, 2), T(1) + (r22 - r00 - r11)};
  }
  // Canonical sign w >= 0: exact, and keeps q_k > 0 when w == 0.
  const T scale = (c.w < T(0) ? T(-1) : T(1)) / norm(c);
  return c * scale;
}

/// The unit quaternion of the rotation part of a homogeneous matrix (its upper-left 3x3 block,
/// which must be a rotation: no scale or shear; use decompose_trs() otherwise).
template <class T>
inline quat<T> to_quat(const mat4<T>& m) noexcept {
  return to_quat(upper_left(m));
}

namespace detail {

template <class T>
inline T frobenius_norm(const mat3<T>& m) noexcept {
  T s = T(0);
  for (std::size_t i = 0; i < 9; ++i) s += m.data_[i] * m.data_[i];
  return std::sqrt(s);
}

template <class T>
inline bool all_finite(const mat3<T>& m) noexcept {
  for (std::size_t i = 0; i < 9; ++i)
    if (!std::isfinite(m.data_[i])) return false;
  return true;
}

/// max |(M^T M - I)_ij|, how far M is from orthonormal.
template <class T>
inline T orthonormality_defect(const mat3<T>& m) noexcept {
  const mat3<T> g = transpose(m) * m - mat3<T>::identity();
  T worst = T(0);
  for (std::size_t i = 0; i < 9; ++i) worst = std::fmax(worst, std::abs(g.data_[i]));
  return worst;
}

}  // namespace detail

/// The orthogonal polar factor of M: the rotation nearest to M in the Frobenius norm when
/// det M > 0 (Higham, "Computing the polar decomposition", SIAM J. Sci. Stat. Comput. 7(4), 1986),
/// by the scaled Newton iteration X <- (g X + X^-T / g) / 2, g = sqrt(|X^-1|_F / |X|_F), which
/// converges quadratically; a nearly orthonormal M needs 2-3 steps. For det M < 0 the result is
/// the nearest orthogonal matrix, itself a reflection; for a singular M it is NaN. Use
/// checked_to_quat_nearest() to have both reported.
template <class T>
inline mat3<T> nearest_rotation(const mat3<T>& m) noexcept {
  mat3<T> x = m;
  // Stop when a step changes X by less than a few eps (quadratic convergence: the step after that
  // would change it by ~eps^2); 30 steps bound the work for wildly non-orthonormal input.
  const T tolerance = T(8) * eps_v<T>;
  for (int step = 0; step < 30; ++step) {
    const mat3<T> xit = transpose(inverse(x));
    const T g = step < 6 ? std::sqrt(detail::frobenius_norm(xit) / detail::frobenius_norm(x)) : T(1);
    const mat3<T> next = T(0.5) * (g * x + (T(1) / g) * xit);
    const T change = detail::frobenius_norm(next - x);
    x = next;
    if (!(change > tolerance)) break;  // also stops on NaN
  }
  return x;
}

/// to_quat(nearest_rotation(M)): the quaternion of the rotation nearest to a matrix that is not
/// (or not exactly) orthonormal, e.g. a drifted product or a noisy measurement. det M must be > 0.
template <class T>
inline quat<T> to_quat_nearest(const mat3<T>& m) noexcept {
  return to_quat(nearest_rotation(m));
}

/// Validates M as a rotation before converting it: not_finite, singular (|det| below eps times
/// the cube of the matrix's scale), reflection (det < 0), not_orthonormal (max |M^T M - I| above
/// `tolerance`, by default 64 eps, which accepts any product of a few dozen exact rotations).
template <class T>
inline checked<quat<T>> checked_to_quat(const mat3<T>& m, T tolerance = T(64) * eps_v<T>) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const quat<T> bad{nan, nan, nan, nan};
  if (!detail::all_finite(m)) return {bad, status::not_finite};
  const T det = determinant(m);
  const T scale = detail::frobenius_norm(m);
  if (!(std::abs(det) > eps_v<T> * scale * scale * scale)) return {bad, status::singular};
  if (det < T(0)) return {bad, status::reflection};
  if (!(detail::orthonormality_defect(m) <= tolerance)) return {bad, status::not_orthonormal};
  return {to_quat(m), status::ok};
}

/// Like checked_to_quat(), but accepts any non-singular M with det > 0 and returns the quaternion
/// of the nearest rotation: not_finite, singular and reflection are still reported.
template <class T>
inline checked<quat<T>> checked_to_quat_nearest(const mat3<T>& m) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const quat<T> bad{nan, nan, nan, nan};
  if (!detail::all_finite(m)) return {bad, status::not_finite};
  const T det = determinant(m);
  const T scale = detail::frobenius_norm(m);
  if (!(std::abs(det) > eps_v<T> * scale * scale * scale)) return {bad, status::singular};
  if (det < T(0)) return {bad, status::reflection};
  return {to_quat_nearest(m), status::ok};
}

}  // namespace orient
