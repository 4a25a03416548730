// orient: 3x3 and 4x4 matrices.
//
// Storage is column-major (the OpenGL / GLM memory layout: data() can be handed to glUniformMatrix*
// with transpose = GL_FALSE); elements are addressed m(row, col), 0-based. Matrices act on column
// vectors: v' = M v, and (A * B) v = A (B v).
// Bad input (docs/robustness.md): arithmetic propagates NaN and infinity; inverse() of a singular
// matrix gives infinities or NaN (validate with checked_inverse(), mat3 and mat4, which also
// inverts matrices of any scale, from subnormal to huge elements); element indices out of range are
// a debug-asserted precondition and never read or write out of bounds.
/// \file
/// 3x3 and 4x4 matrices: mat3, mat4 and their functions. mat3's page has the overview (column-major
/// storage, column vectors, bad input).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "vector.hpp"

namespace orient {

/// A 3x3 matrix of the floating-point type T, stored column-major: element (row, col), 0-based, is
/// elements[col * 3 + row].
///
/// Column-major is the OpenGL / GLM memory layout: data() can be handed to `glUniformMatrix*` with
/// transpose = GL_FALSE. Matrices act on column vectors: v' = M v, and (A * B) v = A (B v). A
/// rotation matrix (to_mat3() of a quaternion, rotation_matrix.hpp) has the rotated axes as its
/// columns.
///
/// `mat3<T>{}` is the zero matrix (an aggregate of the one array elements: trivially copyable, no
/// constructors); identity(), from_rows() (as the matrix reads on paper) and from_columns() build
/// the others. m(row, col), column() and row() read it. matrix.hpp's free functions: == and !=
/// (exact), the products M * N, M * v and s * M, + and -, transpose(), determinant(), inverse(),
/// checked_inverse(), to_mat4() and `cast<U>(m)`.
///
/// Bad input (docs/robustness.md): arithmetic propagates NaN and infinity; inverse() of a singular
/// matrix gives infinities or NaN (validate with checked_inverse(), which also inverts matrices of
/// any scale, from subnormal to huge elements); element indices out of range are a debug-asserted
/// precondition and never read or write out of bounds.
template <class T> struct mat3 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The element type T (`typename M::value_type` in generic code).
  using value_type = T;
  /// The 9 elements, column-major: element (row, col) is elements[col * 3 + row]. Zero-initialised
  /// by `mat3<T>{}`.
  T elements[9];

  /// Element (row, col). Precondition row, col in 0..2 (debug-asserted); out of range, the index is
  /// clamped to the last element (a wrong element, never an access out of bounds). The same for
  /// column(c) and row(r). With constant or loop-bounded indices the clamp folds away.
  /// \param row the row, 0, 1 or 2
  /// \param col the column, 0, 1 or 2
  /// \return a reference to element (row, col), elements[col * 3 + row]
  ORIENT_FORCE_INLINE constexpr T& operator()(std::size_t row, std::size_t col) noexcept {
    ORIENT_ASSERT(row < 3 && col < 3, "mat3: row and column must be 0, 1 or 2");
    return elements[col * 3 + row < 9 ? col * 3 + row : 8];
  }
  /// Element (row, col), read-only (the index rules of the writable m(row, col)).
  /// \param row the row, 0, 1 or 2
  /// \param col the column, 0, 1 or 2
  /// \return a reference to element (row, col), elements[col * 3 + row]
  ORIENT_FORCE_INLINE constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept {
    ORIENT_ASSERT(row < 3 && col < 3, "mat3: row and column must be 0, 1 or 2");
    return elements[col * 3 + row < 9 ? col * 3 + row : 8];
  }
  /// The 9 elements in column-major order, for APIs that take a pointer (`glUniformMatrix3fv`
  /// with transpose = GL_FALSE).
  /// \return elements
  ORIENT_FORCE_INLINE constexpr T* data() noexcept { return elements; }
  /// The 9 elements in column-major order, read-only.
  /// \return elements
  ORIENT_FORCE_INLINE constexpr const T* data() const noexcept { return elements; }

  /// The identity matrix I.
  /// \return the matrix with ones on the diagonal and zeros elsewhere
  ORIENT_FORCE_INLINE static constexpr mat3 identity() noexcept {
    return {{T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)}};
  }
  /// The matrix whose columns are c0, c1, c2.
  /// \param c0,c1,c2 the columns 0, 1 and 2
  /// \return the matrix [c0 c1 c2]
  ORIENT_FORCE_INLINE static constexpr mat3 from_columns(const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2) noexcept {
    return {{c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z}};
  }
  /// The matrix written row by row, as it reads on paper.
  /// \param m00,m01,m02 row 0: the elements (0, 0), (0, 1), (0, 2)
  /// \param m10,m11,m12 row 1
  /// \param m20,m21,m22 row 2
  /// \return the matrix with element (i, j) = mij
  ORIENT_FORCE_INLINE static constexpr mat3 from_rows(T m00, T m01, T m02, T m10, T m11, T m12, T m20, T m21, T m22) noexcept {
    return {{m00, m10, m20, m01, m11, m21, m02, m12, m22}};
  }
  /// The column c, (m(0, c), m(1, c), m(2, c)), as a copy. c >= 3 is debug-asserted (release builds
  /// return the last column).
  /// \param c the column index, 0, 1 or 2
  /// \return the column c
  ORIENT_FORCE_INLINE constexpr vec3<T> column(std::size_t c) const noexcept {
    ORIENT_ASSERT(c < 3, "mat3::column: index must be 0, 1 or 2");
    const std::size_t b = c < 3 ? c * 3 : 6;
    return {elements[b], elements[b + 1], elements[b + 2]};
  }
  /// The row r, (m(r, 0), m(r, 1), m(r, 2)), as a copy. r >= 3 is debug-asserted (release builds
  /// return the last row).
  /// \param r the row index, 0, 1 or 2
  /// \return the row r
  ORIENT_FORCE_INLINE constexpr vec3<T> row(std::size_t r) const noexcept {
    ORIENT_ASSERT(r < 3, "mat3::row: index must be 0, 1 or 2");
    const std::size_t b = r < 3 ? r : 2;
    return {elements[b], elements[3 + b], elements[6 + b]};
  }
};

/// A 4x4 matrix of the floating-point type T, stored column-major: element (row, col), 0-based, is
/// elements[col * 4 + row].
///
/// The layout and rules of mat3 (column-major as OpenGL and GLM, acting on column vectors, indices
/// out of range debug-asserted and never out of bounds; `mat4<T>{}` is zero). The homogeneous
/// transforms (transform.hpp) are mat4: [R t; 0 1] for points (x, y, z, 1), the rotation or linear
/// part in the upper-left 3x3 block (upper_left(), to_mat4()) and the translation in the last column.
/// matrix.hpp's free functions: == and != (exact), M * N, M * v, transpose(), determinant(),
/// inverse(), checked_inverse(), upper_left() and `cast<U>(m)`.
template <class T> struct mat4 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The element type T (`typename M::value_type` in generic code).
  using value_type = T;
  /// The 16 elements, column-major: element (row, col) is elements[col * 4 + row]. Zero-initialised
  /// by `mat4<T>{}`.
  T elements[16];

  /// Element (row, col). Precondition row, col in 0..3 (debug-asserted); out of range, clamped to
  /// the last element as for mat3 (never an access out of bounds). The same for column(c), row(r).
  /// \param row the row, 0 to 3
  /// \param col the column, 0 to 3
  /// \return a reference to element (row, col), elements[col * 4 + row]
  ORIENT_FORCE_INLINE constexpr T& operator()(std::size_t row, std::size_t col) noexcept {
    ORIENT_ASSERT(row < 4 && col < 4, "mat4: row and column must be 0..3");
    return elements[col * 4 + row < 16 ? col * 4 + row : 15];
  }
  /// Element (row, col), read-only (the index rules of the writable m(row, col)).
  /// \param row the row, 0 to 3
  /// \param col the column, 0 to 3
  /// \return a reference to element (row, col), elements[col * 4 + row]
  ORIENT_FORCE_INLINE constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept {
    ORIENT_ASSERT(row < 4 && col < 4, "mat4: row and column must be 0..3");
    return elements[col * 4 + row < 16 ? col * 4 + row : 15];
  }
  /// The 16 elements in column-major order, for APIs that take a pointer (`glUniformMatrix4fv`
  /// with transpose = GL_FALSE).
  /// \return elements
  ORIENT_FORCE_INLINE constexpr T* data() noexcept { return elements; }
  /// The 16 elements in column-major order, read-only.
  /// \return elements
  ORIENT_FORCE_INLINE constexpr const T* data() const noexcept { return elements; }

  /// The identity matrix I.
  /// \return the matrix with ones on the diagonal and zeros elsewhere
  ORIENT_FORCE_INLINE static constexpr mat4 identity() noexcept {
    return {{T(1), T(0), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0), T(1)}};
  }
  /// The column c, (m(0, c), ..., m(3, c)), as a copy. c >= 4 is debug-asserted (release builds
  /// return the last column).
  /// \param c the column index, 0 to 3
  /// \return the column c
  ORIENT_FORCE_INLINE constexpr vec4<T> column(std::size_t c) const noexcept {
    ORIENT_ASSERT(c < 4, "mat4::column: index must be 0..3");
    const std::size_t b = c < 4 ? c * 4 : 12;
    return {elements[b], elements[b + 1], elements[b + 2], elements[b + 3]};
  }
  /// The row r, (m(r, 0), ..., m(r, 3)), as a copy. r >= 4 is debug-asserted (release builds return
  /// the last row).
  /// \param r the row index, 0 to 3
  /// \return the row r
  ORIENT_FORCE_INLINE constexpr vec4<T> row(std::size_t r) const noexcept {
    ORIENT_ASSERT(r < 4, "mat4::row: index must be 0..3");
    const std::size_t b = r < 4 ? r : 3;
    return {elements[b], elements[4 + b], elements[8 + b], elements[12 + b]};
  }
};

inline namespace ORIENT_ISA_NAMESPACE {

// ---- generic element-wise helpers ---------------------------------------------------------------
/// Exact element-wise comparison (NaN compares unequal).
/// \param a,b the matrices
/// \return true when all 9 pairs of elements are equal
template <class T> constexpr bool operator==(const mat3<T>& a, const mat3<T>& b) noexcept {
  for (std::size_t i = 0; i < 9; ++i)
    if (!(a.elements[i] == b.elements[i])) return false;
  return true;
}
/// The negation of a == b (so true when either has a NaN element).
/// \param a,b the matrices
/// \return !(a == b)
template <class T> constexpr bool operator!=(const mat3<T>& a, const mat3<T>& b) noexcept { return !(a == b); }
/// Exact element-wise comparison (NaN compares unequal).
/// \param a,b the matrices
/// \return true when all 16 pairs of elements are equal
template <class T> constexpr bool operator==(const mat4<T>& a, const mat4<T>& b) noexcept {
  for (std::size_t i = 0; i < 16; ++i)
    if (!(a.elements[i] == b.elements[i])) return false;
  return true;
}
/// The negation of a == b (so true when either has a NaN element).
/// \param a,b the matrices
/// \return !(a == b)
template <class T> constexpr bool operator!=(const mat4<T>& a, const mat4<T>& b) noexcept { return !(a == b); }

// ---- mat3 ----------------------------------------------------------------------------------------
/// The matrix product a b: (a * b) v = a (b v), "apply b, then a".
/// \param a the matrix applied second
/// \param b the matrix applied first
/// \return a b, each element a row of a times a column of b
template <class T> constexpr mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = a(i, 0) * b(0, c) + a(i, 1) * b(1, c) + a(i, 2) * b(2, c);
  return r;
}
/// The matrix-vector product M v: v transformed by m.
/// \param m the matrix
/// \param v the column vector
/// \return m v, component i the row i of m times v
template <class T> constexpr vec3<T> operator*(const mat3<T>& m, const vec3<T>& v) noexcept {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}
/// s M, element-wise; s converts to the matrix's T (not deduced: 2 * m for mat3<float>).
/// s M, element-wise; s converts to the matrix's T (not deduced: 2 * m for `mat3<float>`).
/// \param s the scalar, converted to T
/// \param m the matrix
/// \return the matrix with every element multiplied by s
template <class T> constexpr mat3<T> operator*(detail::type_identity_t<T> s, const mat3<T>& m) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.elements[i] = s * m.elements[i];
  return r;
}
/// The element-wise sum a + b.
/// \param a,b the matrices
/// \return a + b
template <class T> constexpr mat3<T> operator+(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.elements[i] = a.elements[i] + b.elements[i];
  return r;
}
/// The element-wise difference a - b.
/// \param a,b the matrices
/// \return a - b
template <class T> constexpr mat3<T> operator-(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{};
  for (std::size_t i = 0; i < 9; ++i) r.elements[i] = a.elements[i] - b.elements[i];
  return r;
}
/// The transpose M^T (exact): rows become columns; for a rotation matrix, its inverse.
/// \param m the matrix
/// \return the matrix whose element (i, j) is m(j, i)
template <class T> constexpr mat3<T> transpose(const mat3<T>& m) noexcept {
  return mat3<T>::from_rows(m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1), m(0, 2), m(1, 2), m(2, 2));
}
/// det M = c0 .\ (c1 x c2), the signed volume of the columns.
/// \param m the matrix
/// \return det M
template <class T> constexpr T determinant(const mat3<T>& m) noexcept {
  return dot(m.column(0), cross(m.column(1), m.column(2)));
}
/// M^-1 = adj(M) / det(M) by cofactors. A singular M gives infinities or NaN; validate with
/// checked_inverse() when M may be singular.
/// \param m the matrix, non-singular
/// \return M^-1; infinities or NaN for a singular M
template <class T> constexpr mat3<T> inverse(const mat3<T>& m) noexcept {
  // The rows of the inverse are the cross products of pairs of columns, divided by det.
  const vec3<T> c0 = m.column(0), c1 = m.column(1), c2 = m.column(2);
  const vec3<T> r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
  const T inv_det = T(1) / dot(c0, r0);
  return mat3<T>::from_rows(r0.x * inv_det, r0.y * inv_det, r0.z * inv_det, r1.x * inv_det, r1.y * inv_det, r1.z * inv_det,
                            r2.x * inv_det, r2.y * inv_det, r2.z * inv_det);
}

/// inverse(M), refusing a matrix it cannot invert meaningfully:
///   - status::not_finite: a NaN or infinite element, or an inverse with an element beyond the
///     largest finite T (M tiny: float 1e-39 I);
///   - status::singular: |det M| <= eps |M|_F^3 (relative to the matrix's scale, the same test as
///     checked_to_quat: the inverse would then carry relative errors ~ eps / (|det| / |M|_F^3) >= 1);
///     the zero matrix.
///
/// Any scale: when the largest |element| m is outside [2^-32, 2^32] (float; 2^+-321 double, see
/// detail::inverse_exponent_bound), where |M|_F^3, det M or 1 / det would over- or underflow, M is
/// scaled by the power of two 2^-e that puts m in [1/2, 1) (exact), tested and inverted, and the inverse is
/// scaled back by 2^-e. So the test is the same for M and for every power-of-two multiple of it, and
/// the result equals inverse(M) bit for bit whenever inverse(M) itself neither over- nor underflows
/// (inside the range always). An inverse whose elements fall below the normal range (M near the
/// largest finite T) is returned with them rounded to subnormals or zero (absolute error <= half
/// the smallest subnormal).
/// \param m the matrix, untrusted: any elements
/// \return {M^-1, status::ok}, or an all-NaN matrix with status::not_finite or status::singular
template <class T> inline checked<mat3<T>> checked_inverse(const mat3<T>& m) noexcept;

// ---- mat4 ----------------------------------------------------------------------------------------
/// The matrix product a b: (a * b) v = a (b v), "apply b, then a".
/// \param a the matrix applied second
/// \param b the matrix applied first
/// \return a b, each element a row of a times a column of b
template <class T> constexpr mat4<T> operator*(const mat4<T>& a, const mat4<T>& b) noexcept {
  mat4<T> r{};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) r(i, c) = a(i, 0) * b(0, c) + a(i, 1) * b(1, c) + a(i, 2) * b(2, c) + a(i, 3) * b(3, c);
  return r;
}
/// The matrix-vector product M v: v transformed by m (a point (x, y, z, 1) by a homogeneous transform).
/// \param m the matrix
/// \param v the column vector
/// \return m v, component i the row i of m times v
template <class T> constexpr vec4<T> operator*(const mat4<T>& m, const vec4<T>& v) noexcept {
  vec4<T> r{};
  for (std::size_t i = 0; i < 4; ++i) r[i] = m(i, 0) * v.x + m(i, 1) * v.y + m(i, 2) * v.z + m(i, 3) * v.w;
  return r;
}
/// The transpose M^T (exact): rows become columns.
/// \param m the matrix
/// \return the matrix whose element (i, j) is m(j, i)
template <class T> constexpr mat4<T> transpose(const mat4<T>& m) noexcept {
  mat4<T> r{};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) r(i, c) = m(c, i);
  return r;
}
/// Determinant by cofactor expansion over 2x2 minors (Laplace expansion along the first two rows).
/// \param m the matrix
/// \return det M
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
/// \param m the matrix, non-singular
/// \return M^-1; infinities or NaN for a singular M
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

/// inverse(M) for a general 4x4 matrix, refusing what it cannot invert meaningfully:
///   - status::not_finite: a NaN or infinite element, or an inverse with an element beyond the
///     largest finite T;
///   - status::singular: |det M| <= eps |c0| |c1| |c2| |c3| with c_j the columns of M (Hadamard's
///     ratio |det| / prod |c_j| is in [0, 1], and is the determinant of M with unit columns), or a
///     zero column.
///
/// The test is relative to each column's scale, not to |M|_F^4 as mat3's: the translation column of
/// a homogeneous transform has other units than the rotation block, and [I t; 0 1] with |t| = 1e4
/// would have |det| / |M|_F^4 = 1e-16, far below float's eps, although its inverse [I -t; 0 1] is
/// exact; with column norms it is 1 / sqrt(1 + |t|^2), refused only beyond |t| ~ 1 / eps. Since
/// the inverse of M D (D diagonal) is D^-1 M^-1, the test and the inverse's rows are invariant
/// under power-of-two scaling of each column: when a column's largest |element| is outside
/// [2^-24, 2^24] (float; 2^+-240 double, detail::inverse_exponent_bound) that column j is scaled
/// by the power of two 2^-e_j that puts it in [1/2, 1) (exact), the scaled matrix is tested and
/// inverted, and row j of its inverse is scaled by 2^-e_j. The result equals inverse(M) bit for
/// bit whenever inverse(M) itself neither over- nor underflows; elements below the normal range
/// are rounded to subnormals or zero, as for mat3.
/// \param m the matrix, untrusted: any elements
/// \return {M^-1, status::ok}, or an all-NaN matrix with status::not_finite or status::singular
template <class T> inline checked<mat4<T>> checked_inverse(const mat4<T>& m) noexcept;

/// The upper-left 3x3 block of a 4x4 matrix.
/// \param m the 4x4 matrix
/// \return the 3x3 matrix of the elements m(i, j), i, j in 0..2
template <class T> constexpr mat3<T> upper_left(const mat4<T>& m) noexcept {
  return mat3<T>::from_rows(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
/// The homogeneous 4x4 matrix with m in its upper-left block, zero translation and (0 0 0 1) last row.
/// \param m the 3x3 block (a rotation or another linear map)
/// \return [m 0; 0 1]
template <class T> constexpr mat4<T> to_mat4(const mat3<T>& m) noexcept {
  mat4<T> r = mat4<T>::identity();
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = m(i, c);
  return r;
}

/// The matrix with every element converted to U: `orient::cast<float>(md)`. Widening is exact;
/// narrowing rounds each element once, to nearest (relative <= `eps_v<U>` / 2; cast(vec3) in
/// vector.hpp has the rules for range and NaN). A rotation matrix cast to a narrower U stays
/// orthonormal to `eps_v<U>`: max |M^T M - I| <= 2 (eps / 2) plus the source's own defect (measured
/// exactly, tests/ergonomics_test.cpp: 0.80 eps to float, 0.72 to double).
/// \param m the matrix
/// \return the `mat3<U>` with elements U(m.elements[i])
template <class U, class T> constexpr mat3<U> cast(const mat3<T>& m) noexcept {
  mat3<U> r{};
  for (std::size_t i = 0; i < 9; ++i) r.elements[i] = static_cast<U>(m.elements[i]);
  return r;
}
/// The mat4 with every element converted to U, with the rules of the mat3 cast (and of cast(vec3)).
/// \param m the matrix
/// \return the `mat4<U>` with elements U(m.elements[i])
template <class U, class T> constexpr mat4<U> cast(const mat4<T>& m) noexcept {
  mat4<U> r{};
  for (std::size_t i = 0; i < 16; ++i) r.elements[i] = static_cast<U>(m.elements[i]);
  return r;
}

namespace detail {

/// 2^k for k >= 0 as a constant expression (binary powering; every intermediate is a power of two
/// <= 2^k, so nothing overflows).
template <class T> constexpr T exp2_constant(int k) noexcept {
  T r = T(1), b = T(2);
  for (;;) {
    if (k & 1) r *= b;
    k >>= 1;
    if (k == 0) return r;
    b *= b;
  }
}

/// checked_inverse of an n x n matrix computes without scaling when the largest |element| (mat3) or
/// every column's largest |element| (mat4) lies in [2^-L, 2^L], L = (max_exponent - digits - 8) / n
/// (float: 32 for mat3, 24 for mat4; double: 321, 240). There the singularity bound eps |M|^n, the
/// determinant, 1 / det (between 2^-(L n + 8) and 2^(L n + digits)) and every element of the inverse
/// are normal numbers, so the test and the inverse are exactly those of any power-of-two multiple of
/// M. Outside, M is first scaled by powers of two (exact) into that range.
template <class T, int n>
inline constexpr int inverse_exponent_bound = (std::numeric_limits<T>::max_exponent - std::numeric_limits<T>::digits - 8) / n;

/// |det M| > eps |M|_F^3: checked_inverse's regularity test for mat3.
template <class T> inline bool regular_for_inverse(const mat3<T>& m) noexcept {
  T f2 = T(0);
  for (std::size_t i = 0; i < 9; ++i) f2 += m.elements[i] * m.elements[i];
  const T f = std::sqrt(f2);
  return std::abs(determinant(m)) > eps_v<T> * f * f * f;
}

template <class T> inline mat3<T> nan_mat3() noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  return {{nan, nan, nan, nan, nan, nan, nan, nan, nan}};
}

/// |det M| > eps |c0| |c1| |c2| |c3| (c_j the columns): checked_inverse's regularity test for mat4.
template <class T> inline bool regular_for_inverse(const mat4<T>& m) noexcept {
  T bound = eps_v<T>;
  for (std::size_t c = 0; c < 4; ++c) {
    T n2 = T(0);
    for (std::size_t i = 0; i < 4; ++i) n2 += m(i, c) * m(i, c);
    bound *= std::sqrt(n2);
  }
  return std::abs(determinant(m)) > bound;
}

template <class T> inline mat4<T> nan_mat4() noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  mat4<T> r{};
  for (std::size_t i = 0; i < 16; ++i) r.elements[i] = nan;
  return r;
}

/// The 3x3 rotation by an angle with cosine c and sine s about coordinate axis n (0 = x, 1 = y,
/// 2 = z): c and s sit in the plane of the next two axes in cyclic order, so the zeros stay exact.
/// Shared by rotation_x/y/z (transform.hpp) and to_mat3 (euler.hpp).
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

// Definitions of the functions declared above.

template <class T> inline checked<mat3<T>> checked_inverse(const mat3<T>& m) noexcept {
  T big = T(0);
  for (std::size_t i = 0; i < 9; ++i) {
    if (!detail::is_finite(m.elements[i])) return {detail::nan_mat3<T>(), status::not_finite};
    big = (std::max)(big, std::abs(m.elements[i]));
  }
  constexpr T hi = detail::exp2_constant<T>(detail::inverse_exponent_bound<T, 3>), lo = T(1) / hi;
  if (big >= lo && big <= hi) {
    if (!detail::regular_for_inverse(m)) return {detail::nan_mat3<T>(), status::singular};
    return {inverse(m), status::ok};
  }
  // Rare path: huge or tiny elements (or the zero matrix).
  if (!(big > T(0))) return {detail::nan_mat3<T>(), status::singular};
  int e = 0;
  (void)std::frexp(big, &e);  // big = f 2^e, f in [1/2, 1)
  mat3<T> s{};
  for (std::size_t i = 0; i < 9; ++i) s.elements[i] = std::ldexp(m.elements[i], -e);
  if (!detail::regular_for_inverse(s)) return {detail::nan_mat3<T>(), status::singular};
  mat3<T> r = inverse(s);  // inverse(2^-e M) = 2^e inverse(M)
  for (std::size_t i = 0; i < 9; ++i) {
    r.elements[i] = std::ldexp(r.elements[i], -e);
    if (!detail::is_finite(r.elements[i])) return {detail::nan_mat3<T>(), status::not_finite};
  }
  return {r, status::ok};
}

template <class T> inline checked<mat4<T>> checked_inverse(const mat4<T>& m) noexcept {
  T big[4] = {T(0), T(0), T(0), T(0)};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) {
      if (!detail::is_finite(m(i, c))) return {detail::nan_mat4<T>(), status::not_finite};
      big[c] = (std::max)(big[c], std::abs(m(i, c)));
    }
  constexpr T hi = detail::exp2_constant<T>(detail::inverse_exponent_bound<T, 4>), lo = T(1) / hi;
  bool in_range = true;
  for (std::size_t c = 0; c < 4; ++c) in_range = in_range && big[c] >= lo && big[c] <= hi;
  if (in_range) {
    if (!detail::regular_for_inverse(m)) return {detail::nan_mat4<T>(), status::singular};
    return {inverse(m), status::ok};
  }
  // Rare path: a column of huge or tiny elements (or a zero column).
  int e[4] = {0, 0, 0, 0};
  mat4<T> s{};
  for (std::size_t c = 0; c < 4; ++c) {
    if (!(big[c] > T(0))) return {detail::nan_mat4<T>(), status::singular};
    (void)std::frexp(big[c], &e[c]);
    for (std::size_t i = 0; i < 4; ++i) s(i, c) = std::ldexp(m(i, c), -e[c]);
  }
  if (!detail::regular_for_inverse(s)) return {detail::nan_mat4<T>(), status::singular};
  mat4<T> r = inverse(s);  // inverse(M D) = D^-1 inverse(M), D = diag(2^-e_j)
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t c = 0; c < 4; ++c) {
      r(i, c) = std::ldexp(r(i, c), -e[i]);
      if (!detail::is_finite(r(i, c))) return {detail::nan_mat4<T>(), status::not_finite};
    }
  return {r, status::ok};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
