/// \file
/// orient: conversions between unit quaternions and rotation matrices.
///
///       R(q) = [[1-s(y^2+z^2), s(xy-wz),     s(xz+wy)    ],
///               [s(xy+wz),     1-s(x^2+z^2), s(yz-wx)    ],
///               [s(xz-wy),     s(yz+wx),     1-s(x^2+y^2)]],   s = 2 / |q|^2,
///
/// the active rotation v' = R v = q v q*. Matrix -> quaternion computes each magnitude on its own
/// (Sarabandi & Thomas 2018) with the signs taken from the largest component (Shepperd 1978's
/// selection), which is accurate over all of SO(3) including exactly 180 degrees, unlike the
/// trace-only formula and unlike the published Sarabandi/Cayley sign rule.
/// Bad input (docs/robustness.md): NaN in gives NaN out; to_quat assumes a rotation (a zero,
/// reflected or far-from-orthonormal matrix gives a non-unit result): validate untrusted matrices with
/// checked_to_quat / checked_to_quat_nearest, which report not_finite, singular, reflection, not_orthonormal.
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The rotation matrix of q, the active rotation v' = R v = q v q*:
///
///     R(q) = [[1-s(y^2+z^2), s(xy-wz),     s(xz+wy)    ],
///             [s(xy+wz),     1-s(x^2+z^2), s(yz-wx)    ],
///             [s(xz-wy),     s(yz+wx),     1-s(x^2+y^2)]],   s = 2 / |q|^2
///
/// The 1/|q|^2 factor makes it exact in
/// real arithmetic for any non-zero q, so a q a few eps off unit length still gives an orthonormal
/// matrix. The diagonal is evaluated in the homogeneous form r00 = (w^2 + x^2 - y^2 - z^2) / |q|^2
/// rather than 1 - s (y^2 + z^2), and the off-diagonal entries as (xy - wz) s with s = 2 / |q|^2
/// applied once after the difference: fewer roundings are amplified by s ~ 2. Measured worst 1.65
/// eps per element (the formula 1 - s (y^2 + z^2) with q pre-scaled by s measured 3.54 eps, GLM's
/// 1 - 2 (y^2 + z^2) 2.2 eps for unit q and 8.6 eps for q 2 eps off unit), docs/accuracy.md.
/// The factor 2 of s is taken into the products instead (2x y = (x + x) y, exact): (2xy - 2wz) h is
/// the same real number as (xy - wz) 2h, so every element rounds to the same result, but all nine
/// now wait only for h = 1 / |q|^2 itself, not for s = h + h after it (one addition less on the
/// critical path, which is what limits this latency-bound function; docs/performance.md has the
/// measurement).
/// Bit-identical to the (xy - wz) s form (checked on 2e6 random unit and non-unit q, -O2 and -O3
/// -march=native) except where a product is subnormal: 2 round(xy) and round(2xy) may then differ
/// by one subnormal ulp. A near-unit shortcut 1 / |q|^2 ~ 2 - |q|^2 behind a predictable branch
/// was measured too and is not used: no faster, slower at -O2 (docs/performance.md).
/// |q|^2 must be in the normal range, [min, max / 2] of T (components below ~9e18 float, 6.7e153
/// double, and not all below ~1.1e-19 float, 1.5e-154 double): outside it every entry is NaN
/// (detail::nan_if_norm2_out_of_range, no branch: loops over to_mat3
/// vectorise). Before, a |q|^2 that overflowed
/// gave h = 0, the zero matrix, and a subnormal one a matrix of rounding noise. normalize()
/// rescales such a q first. A zero q gives NaN entries, NaN in NaN out; under -ffinite-math-only
/// NaN results are unspecified (tests/fp_mode.hpp).
/// \param q the rotation (any non-zero quaternion with |q|^2 in the normal range)
/// \return the 3x3 rotation matrix
template <class T> constexpr mat3<T> to_mat3(const quat<T>& q) noexcept;

/// The homogeneous 4x4 rotation matrix of q: R(q) in the upper-left block, no translation.
/// \param q the rotation (as for to_mat3)
/// \return the homogeneous 4x4 matrix
template <class T> constexpr mat4<T> to_mat4(const quat<T>& q) noexcept { return to_mat4(to_mat3(q)); }

/// The unit quaternion of a rotation matrix (orthonormal, det +1), with w >= 0.
///
/// The symmetric matrix K = 4 q q^T has entries that are linear in R's entries:
///
///     diagonal      4w^2 = 1 + d_w, 4x^2 = 1 + d_x, ...   d_w = r00 + r11 + r22, d_x = r00 - r11 - r22,
///                                                         d_y = r11 - r00 - r22, d_z = r22 - r00 - r11
///     off-diagonal  4wx = r21 - r12, 4wy = r02 - r20, 4wz = r10 - r01,
///                   4xy = r10 + r01, 4xz = r02 + r20, 4yz = r21 + r12.
///
/// Each magnitude is computed on its own (Sarabandi & Thomas, "Accurate Computation of Quaternions
/// from Rotation Matrices", ARK 2018): |q_i| = sqrt(1 + d_i) / 2 when d_i > 0, otherwise, where
/// 1 + d_i would cancel, |q_i| = sqrt(N_i / (3 - d_i)) / 2 with N_i the sum of the squares of the
/// three off-diagonal entries of K in row i (N_i = 16 q_i^2 (1 - q_i^2) and 3 - d_i = 4 (1 - q_i^2)).
/// The signs are NOT the published ones (sign of r21 - r12 etc.), which are rounding noise when
/// w ~ 0 and flip the axis near 180 degrees: the largest component q_k (argmax of d_i, so
/// |q_k| >= 1/2) is taken positive and every other q_i gets the sign of K's entry 4 q_k q_i, a
/// large, well-determined number. Then q is canonicalised to w >= 0.
/// Measured <= 1.5 eps rotation error against the nearest rotation and unit to 1 eps, including
/// exactly 180 degrees (docs/accuracy.md: worst 1.22 eps, unit 0.59 eps); the whole-column
/// normalisation of Markley (2008), q = col_k / |col_k|, measured 1.49 eps and unit 1.38 eps on the
/// same inputs (4000 per set), i.e. no margin under 1.5 eps and over the 1-eps unit bound.
/// For a matrix that is not orthonormal the magnitudes
/// are those of a nearby rotation to first order in the defect, and q is unit only to that order:
/// use to_quat_nearest() when M may be far from orthonormal, and checked_to_quat() for untrusted
/// data (reflections, NaN). NaN in gives NaN out.
/// \param m a rotation matrix (orthonormal, det +1)
/// \return the unit quaternion, w >= 0
template <class T> inline quat<T> to_quat(const mat3<T>& m) noexcept {
  const T r00 = m(0, 0), r11 = m(1, 1), r22 = m(2, 2);
  const T wx = m(2, 1) - m(1, 2), wy = m(0, 2) - m(2, 0), wz = m(1, 0) - m(0, 1);  // 4wx, 4wy, 4wz
  const T xy = m(1, 0) + m(0, 1), xz = m(0, 2) + m(2, 0), yz = m(2, 1) + m(1, 2);  // 4xy, 4xz, 4yz
  const T dw = r00 + r11 + r22, dx = r00 - r11 - r22, dy = r11 - r00 - r22, dz = r22 - r00 - r11;
  const auto magnitude = [](T d, T a, T b, T c) {
    return d > T(0) ? T(0.5) * std::sqrt(T(1) + d) : T(0.5) * std::sqrt((a * a + b * b + c * c) / (T(3) - d));
  };
  T w = magnitude(dw, wx, wy, wz), x = magnitude(dx, wx, xy, xz);
  T y = magnitude(dy, wy, xy, yz), z = magnitude(dz, wz, xz, yz);
  // argmax(d_w, d_x, d_y, d_z) is argmax(tr, r00, r11, r22), as in Shepperd's method.
  if (dw >= dx && dw >= dy && dw >= dz) {
    x = std::copysign(x, wx), y = std::copysign(y, wy), z = std::copysign(z, wz);
  } else if (dx >= dy && dx >= dz) {
    w = std::copysign(w, wx), y = std::copysign(y, xy), z = std::copysign(z, xz);
  } else if (dy >= dz) {
    w = std::copysign(w, wy), x = std::copysign(x, xy), z = std::copysign(z, yz);
  } else {
    w = std::copysign(w, wz), x = std::copysign(x, xz), y = std::copysign(y, yz);
  }
  // Canonical sign w >= 0: exact, and keeps q_k > 0 when w == 0.
  const quat<T> q{w, x, y, z};
  return w < T(0) ? -q : q;
}

/// The unit quaternion of the rotation part of a homogeneous matrix (its upper-left 3x3 block,
/// which must be a rotation: no scale or shear; use checked_decompose_trs() otherwise).
/// \param m a homogeneous matrix whose upper-left block is a rotation
/// \return the unit quaternion, w >= 0
template <class T> inline quat<T> to_quat(const mat4<T>& m) noexcept { return to_quat(upper_left(m)); }

/// The orthogonal polar factor of M: the rotation nearest to M in the Frobenius norm when
/// det M > 0 (Higham, "Computing the polar decomposition", SIAM J. Sci. Stat. Comput. 7(4), 1986),
/// by the scaled Newton iteration X <- (g X + X^-T / g) / 2, g = sqrt(|X^-1|_F / |X|_F), which
/// converges quadratically; a nearly orthonormal M needs 2-3 steps. For det M < 0 the result is
/// the nearest orthogonal matrix, itself a reflection; for a singular M it is NaN. Use
/// checked_to_quat_nearest() to have both reported.
/// \param m the matrix (det M > 0 for a rotation)
/// \return the orthogonal polar factor of M
template <class T> inline mat3<T> nearest_rotation(const mat3<T>& m) noexcept;

/// to_quat(nearest_rotation(M)): the quaternion of the rotation nearest to a matrix that is not
/// (or not exactly) orthonormal, e.g.\ a drifted product or a noisy measurement. det M must be > 0.
/// \param m the matrix, det M > 0
/// \return the unit quaternion of the nearest rotation, w >= 0
template <class T> inline quat<T> to_quat_nearest(const mat3<T>& m) noexcept { return to_quat(nearest_rotation(m)); }

/// Validates M as a rotation before converting it: not_finite, singular (|det| below eps times
/// the cube of the matrix's scale), reflection (det < 0), not_orthonormal (max |M^T M - I| above
/// `tolerance`, by default 64 eps, which accepts any product of a few dozen exact rotations).
/// \param m the matrix
/// \param tolerance the largest accepted max |M^T M - I| (default 64 eps)
/// \return to_quat(M) with status::ok, or NaN with not_finite, singular, reflection or not_orthonormal
template <class T>
inline checked<quat<T>> checked_to_quat(const mat3<T>& m, detail::type_identity_t<T> tolerance = T(64) * eps_v<T>) noexcept;

/// Like checked_to_quat(), but accepts any non-singular M with det > 0 and returns the quaternion
/// of the nearest rotation: not_finite, singular and reflection are still reported.
/// \param m the matrix
/// \return to_quat_nearest(M) with status::ok, or NaN with not_finite, singular or reflection
template <class T> inline checked<quat<T>> checked_to_quat_nearest(const mat3<T>& m) noexcept;

namespace detail {

template <class T> inline T frobenius_norm(const mat3<T>& m) noexcept {
  T s = T(0);
  for (std::size_t i = 0; i < 9; ++i) s += m.elements[i] * m.elements[i];
  return std::sqrt(s);
}

template <class T> inline bool all_finite(const mat3<T>& m) noexcept {
  for (std::size_t i = 0; i < 9; ++i)
    if (!is_finite(m.elements[i])) return false;  // bit classification: the same in every fp mode
  return true;
}

/// M times the power of two that brings its largest |element| into [1, 2): exact, and harmless for
/// scale-invariant questions (sign and relative size of det, the polar factor), whose products would
/// otherwise over- or underflow for huge or tiny M (fuzz/fuzz_to_quat: a float matrix of scale 1e-13
/// passed checked_to_quat_nearest with det subnormal and gave NaN). M itself when it is 0 or not finite.
template <class T> inline mat3<T> scaled_by_power_of_two(const mat3<T>& m) noexcept {
  T big = T(0);
  for (std::size_t i = 0; i < 9; ++i) big = std::fmax(big, std::abs(m.elements[i]));
  if (!(big > T(0)) || !is_finite(big)) return m;
  const T f = std::ldexp(T(1), -std::ilogb(big));
  mat3<T> r = m;
  for (std::size_t i = 0; i < 9; ++i) r.elements[i] *= f;
  return r;
}

/// max |(M^T M - I)_ij|, how far M is from orthonormal.
template <class T> inline T orthonormality_defect(const mat3<T>& m) noexcept {
  const mat3<T> g = transpose(m) * m - mat3<T>::identity();
  T worst = T(0);
  for (std::size_t i = 0; i < 9; ++i) worst = std::fmax(worst, std::abs(g.elements[i]));
  return worst;
}

/// Why M cannot be turned into a rotation at all: not_finite, singular (|det| below eps times the
/// cube of the matrix's Frobenius norm, i.e. relative to its scale) or reflection (det < 0).
template <class T> inline status rotation_status(const mat3<T>& m0) noexcept {
  if (!all_finite(m0)) return status::not_finite;
  const mat3<T> m = scaled_by_power_of_two(m0);  // the test is scale-invariant; avoids over/underflow
  const T det = determinant(m);
  const T scale = frobenius_norm(m);
  if (!(std::abs(det) > eps_v<T> * scale * scale * scale)) return status::singular;
  if (det < T(0)) return status::reflection;
  return status::ok;
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T> constexpr mat3<T> to_mat3(const quat<T>& q) noexcept {
  const T ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const T n2 = (ww + xx) + (yy + zz);
  const T h = T(1) / n2 + detail::nan_if_norm2_out_of_range(n2, (std::numeric_limits<T>::min)());
  const T x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;  // exact
  const T xy = x2 * q.y, xz = x2 * q.z, yz = y2 * q.z;     // 2xy, 2xz, 2yz
  const T wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;     // 2wx, 2wy, 2wz
  return mat3<T>::from_rows(((ww + xx) - (yy + zz)) * h, (xy - wz) * h, (xz + wy) * h, (xy + wz) * h, ((ww + yy) - (xx + zz)) * h,
                            (yz - wx) * h, (xz - wy) * h, (yz + wx) * h, ((ww + zz) - (xx + yy)) * h);
}

template <class T> inline mat3<T> nearest_rotation(const mat3<T>& m) noexcept {
  mat3<T> x = detail::scaled_by_power_of_two(m);  // the polar factor does not depend on the scale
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

template <class T> inline checked<quat<T>> checked_to_quat(const mat3<T>& m, detail::type_identity_t<T> tolerance) noexcept {
  status s = detail::rotation_status(m);
  if (s == status::ok && !(detail::orthonormality_defect(m) <= tolerance)) s = status::not_orthonormal;
  return {s == status::ok ? to_quat(m) : detail::nan_quat<T>(), s};
}

template <class T> inline checked<quat<T>> checked_to_quat_nearest(const mat3<T>& m) noexcept {
  const status s = detail::rotation_status(m);
  return {s == status::ok ? to_quat_nearest(m) : detail::nan_quat<T>(), s};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
