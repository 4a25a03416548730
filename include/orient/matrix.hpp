// orient: 3x3 and 4x4 matrices.
//
// Storage is column-major (the OpenGL / GLM memory layout: data() can be handed to glUniformMatrix*
// with transpose = GL_FALSE); elements are addressed m(row, col), 0-based. Matrices act on column
// vectors: v' = M v, and (A * B) v = A (B v).
// Bad input (docs/robustness.md): arithmetic propagates NaN and infinity; inverse() of a singular
// matrix gives infinities or NaN (validate with checked_inverse()).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "vector.hpp"

namespace orient {

template <class T> struct mat3 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using value_type = T;
  /// Column-major: element (row, col) is data_[col * 3 + row]. Zero-initialised by mat3<T>{}.
  T data_[9];

  constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return data_[col * 3 + row]; }
  constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept { return data_[col * 3 + row]; }
  constexpr T* data() noexcept { return data_; }
  constexpr const T* data() const noexcept { return data_; }

  static constexpr mat3 identity() noexcept { return {{T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)}}; }
  /// The matrix whose columns are c0, c1, c2.
  static constexpr mat3 from_columns(const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2) noexcept {
    return {{c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z}};
  }
  /// The matrix written row by row, as it reads on paper.
  static constexpr mat3 from_rows(T m00, T m01, T m02, T m10, T m11, T m12, T m20, T m21, T m22) noexcept {
    return {{m00, m10, m20, m01, m11, m21, m02, m12, m22}};
  }
  constexpr vec3<T> column(std::size_t c) const noexcept { return {data_[c * 3], data_[c * 3 + 1], data_[c * 3 + 2]}; }
  constexpr vec3<T> row(std::size_t r) const noexcept { return {data_[r], data_[3 + r], data_[6 + r]}; }
};

template <class T> struct mat4 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using value_type = T;
  /// Column-major: element (row, col) is data_[col * 4 + row]. Zero-initialised by mat4<T>{}.
  T data_[16];

  constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return data_[col * 4 + row]; }
  constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept { return data_[col * 4 + row]; }
  constexpr T* data() noexcept { return data_; }
  constexpr const T* data() const noexcept { return data_; }

  static constexpr mat4 identity() noexcept {
    return {{T(1), T(0), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0), T(1)}};
  }
  constexpr vec4<T> column(std::size_t c) const noexcept {
    return {data_[c * 4], data_[c * 4 + 1], data_[c * 4 + 2], data_[c * 4 + 3]};
  }
  constexpr vec4<T> row(std::size_t r) const noexcept { return {data_[r], data_[4 + r], data_[8 + r], data_[12 + r]}; }
};

// ---- generic element-wise helpers ---------------------------------------------------------------
template <class T> constexpr bool operator==(const mat3<T>& a, const mat3<T>& b) noexcept {
  for (std::size_t i = 0; i < 9; ++i)
    if (!(a.data_[i] == b.data_[i])) return false;
  return true;
}
template <class T> constexpr bool operator!=(const mat3<T>& a, const mat3<T>& b) noexcept { return !(a == b); }
template <class T> constexpr bool operator==(const mat4<T>& a, const mat4<T>& b) noexcept {
  for (std::size_t i = 0; i < 16; ++i)
    if (!(a.data_[i] == b.data_[i])) return false;
  return true;
}
template <class T> constexpr bool operator!=(const mat4<T>& a, const mat4<T>& b) noexcept { return !(a == b); }

// ---- mat3 ----------------------------------------------------------------------------------------
template <class T> constexpr mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = a(i, 0) * b(0, c) + a(i, 1) * b(1, c) + a(i, 2) * b(2, c);
  return r;
}
template <class T> constexpr vec3<T> operator*(const mat3<T>& m, const vec3<T>& v) noexcept {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}
template <class T> constexpr mat3<T> operator*(T s, const mat3<T>& m) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.data_[i] = s * m.data_[i];
  return r;
}
template <class T> constexpr mat3<T> operator+(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.data_[i] = a.data_[i] + b.data_[i];
  return r;
}
template <class T> constexpr mat3<T> operator-(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.data_[i] = a.data_[i] - b.data_[i];
  return r;
}
template <class T> constexpr mat3<T> transpose(const mat3<T>& m) noexcept {
  return mat3<T>::from_rows(m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1), m(0, 2), m(1, 2), m(2, 2));
}
/// det M = c0 . (c1 x c2), the signed volume of the columns.
template <class T> constexpr T determinant(const mat3<T>& m) noexcept {
  return dot(m.column(0), cross(m.column(1), m.column(2)));
}
/// M^-1 = adj(M) / det(M) by cofactors. A singular M gives infinities or NaN; validate with
/// checked_inverse() when M may be singular.
template <class T> constexpr mat3<T> inverse(const mat3<T>& m) noexcept {
  // The rows of the inverse are the cross products of pairs of columns, divided by det.
  const vec3<T> c0 = m.column(0), c1 = m.column(1), c2 = m.column(2);
  const vec3<T> r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
  const T inv_det = T(1) / dot(c0, r0);
  return mat3<T>::from_rows(r0.x * inv_det, r0.y * inv_det, r0.z * inv_det, r1.x * inv_det, r1.y * inv_det, r1.z * inv_det,
                            r2.x * inv_det, r2.y * inv_det, r2.z * inv_det);
}

/// inverse(M), refusing a matrix it cannot invert meaningfully: not_finite for a NaN or infinite
/// element, singular when |det M| <= eps |M|_F^3 (relative to the matrix's scale, the same test as
/// checked_to_quat: the inverse would then carry relative errors ~ eps / (|det| / |M|_F^3) >= 1).
template <class T> inline checked<mat3<T>> checked_inverse(const mat3<T>& m) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const mat3<T> bad{{nan, nan, nan, nan, nan, nan, nan, nan, nan}};
  T f2 = T(0);
  for (std::size_t i = 0; i < 9; ++i) {
    if (!std::isfinite(m.data_[i])) return {bad, status::not_finite};
    f2 += m.data_[i] * m.data_[i];
  }
  const T f = std::sqrt(f2);
  if (!(std::abs(determinant(m)) > eps_v<T> * f * f * f)) return {bad, status::singular};
  return {inverse(m), status::ok};
}

// ---- mat4 ----------------------------------------------------------------------------------------
template <class T> constexpr mat4<T> operator*(const mat4<T>& a, const mat4<T>& b) noexcept {
  mat4<T> r{};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) r(i, c) = a(i, 0) * b(0, c) + a(i, 1) * b(1, c) + a(i, 2) * b(2, c) + a(i, 3) * b(3, c);
  return r;
}
template <class T> constexpr vec4<T> operator*(const mat4<T>& m, const vec4<T>& v) noexcept {
  vec4<T> r{};
  for (std::size_t i = 0; i < 4; ++i) r[i] = m(i, 0) * v.x + m(i, 1) * v.y + m(i, 2) * v.z + m(i, 3) * v.w;
  return r;
}
template <class T> constexpr mat4<T> transpose(const mat4<T>& m) noexcept {
  mat4<T> r{};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) r(i, c) = m(c, i);
  return r;
}
/// Determinant by cofactor expansion over 2x2 minors (Laplace expansion along the first two rows).
template <class T> constexpr T determinant(const mat4<T>& m) noexcept {
  const T s0 = m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1), s1 = m(0, 0) * m(1, 2) - m(1, 0) * m(0, 2);
  const T s2 = m(0, 0) * m(1, 3) - m(1, 0) * m(0, 3), s3 = m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2);
  const T s4 = m(0, 1) * m(1, 3) - m(1, 1) * m(0, 3), s5 = m(0, 2) * m(1, 3) - m(1, 2) * m(0, 3);
  const T c5 = m(2, 2) * m(3, 3) - m(3, 2) * m(2, 3), c4 = m(2, 1) * m(3, 3) - m(3, 1) * m(2, 3);
  const T c3 = m(2, 1) * m(3, 2) - m(3, 1) * m(2, 2), c2 = m(2, 0) * m(3, 3) - m(3, 0) * m(2, 3);
  const T c1 = m(2, 0) * m(3, 2) - m(3, 0) * m(2, 2), c0 = m(2, 0) * m(3, 1) - m(3, 0) * m(2, 1);
  return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
}
/// General inverse by the 2x2-minor (Laplace) expansion: adj(M) / det(M). A singular M gives
/// infinities or NaN; for rigid transforms rigid_inverse() (transform.hpp) is exact and cheaper.
template <class T> constexpr mat4<T> inverse(const mat4<T>& m) noexcept {
  const T s0 = m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1), s1 = m(0, 0) * m(1, 2) - m(1, 0) * m(0, 2);
  const T s2 = m(0, 0) * m(1, 3) - m(1, 0) * m(0, 3), s3 = m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2);
  const T s4 = m(0, 1) * m(1, 3) - m(1, 1) * m(0, 3), s5 = m(0, 2) * m(1, 3) - m(1, 2) * m(0, 3);
  const T c5 = m(2, 2) * m(3, 3) - m(3, 2) * m(2, 3), c4 = m(2, 1) * m(3, 3) - m(3, 1) * m(2, 3);
  const T c3 = m(2, 1) * m(3, 2) - m(3, 1) * m(2, 2), c2 = m(2, 0) * m(3, 3) - m(3, 0) * m(2, 3);
  const T c1 = m(2, 0) * m(3, 2) - m(3, 0) * m(2, 2), c0 = m(2, 0) * m(3, 1) - m(3, 0) * m(2, 1);
  const T inv_det = T(1) / (s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0);
  mat4<T> r{};
  r(0, 0) = (m(1, 1) * c5 - m(1, 2) * c4 + m(1, 3) * c3) * inv_det;
  r(0, 1) = (-m(0, 1) * c5 + m(0, 2) * c4 - m(0, 3) * c3) * inv_det;
  r(0, 2) = (m(3, 1) * s5 - m(3, 2) * s4 + m(3, 3) * s3) * inv_det;
  r(0, 3) = (-m(2, 1) * s5 + m(2, 2) * s4 - m(2, 3) * s3) * inv_det;
  r(1, 0) = (-m(1, 0) * c5 + m(1, 2) * c2 - m(1, 3) * c1) * inv_det;
  r(1, 1) = (m(0, 0) * c5 - m(0, 2) * c2 + m(0, 3) * c1) * inv_det;
  r(1, 2) = (-m(3, 0) * s5 + m(3, 2) * s2 - m(3, 3) * s1) * inv_det;
  r(1, 3) = (m(2, 0) * s5 - m(2, 2) * s2 + m(2, 3) * s1) * inv_det;
  r(2, 0) = (m(1, 0) * c4 - m(1, 1) * c2 + m(1, 3) * c0) * inv_det;
  r(2, 1) = (-m(0, 0) * c4 + m(0, 1) * c2 - m(0, 3) * c0) * inv_det;
  r(2, 2) = (m(3, 0) * s4 - m(3, 1) * s2 + m(3, 3) * s0) * inv_det;
  r(2, 3) = (-m(2, 0) * s4 + m(2, 1) * s2 - m(2, 3) * s0) * inv_det;
  r(3, 0) = (-m(1, 0) * c3 + m(1, 1) * c1 - m(1, 2) * c0) * inv_det;
  r(3, 1) = (m(0, 0) * c3 - m(0, 1) * c1 + m(0, 2) * c0) * inv_det;
  r(3, 2) = (-m(3, 0) * s3 + m(3, 1) * s1 - m(3, 2) * s0) * inv_det;
  r(3, 3) = (m(2, 0) * s3 - m(2, 1) * s1 + m(2, 2) * s0) * inv_det;
  return r;
}

namespace detail {
/// The 3x3 rotation by an angle with cosine c and sine s about coordinate axis n (0 = x, 1 = y,
/// 2 = z): c and s sit in the plane of the next two axes in cyclic order, so the zeros stay exact.
/// Shared by rotation_x/y/z (transform.hpp) and euler_to_mat3 (euler.hpp).
template <class T> constexpr mat3<T> axis_mat3(std::size_t n, T c, T s) noexcept {
  mat3<T> m = mat3<T>::identity();
  const std::size_t i = (n + 1) % 3, j = (n + 2) % 3;
  m(i, i) = c;
  m(i, j) = -s;
  m(j, i) = s;
  m(j, j) = c;
  return m;
}
}  // namespace detail

/// The upper-left 3x3 block of a 4x4 matrix.
template <class T> constexpr mat3<T> upper_left(const mat4<T>& m) noexcept {
  return mat3<T>::from_rows(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
/// The homogeneous 4x4 matrix with m in its upper-left block, zero translation and (0 0 0 1) last row.
template <class T> constexpr mat4<T> to_mat4(const mat3<T>& m) noexcept {
  mat4<T> r = mat4<T>::identity();
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = m(i, c);
  return r;
}

}  // namespace orient
