/// \file
/// Rotations in the plane: vec2, mat2 and the rotation rot2 (a unit complex number).
///
///     vec2<T>{x, y}        2-vector: + - * /, ==, dot, cross (the scalar a.x b.y - a.y b.x), norm, normalize
///     mat2<T>              2x2 matrix, column-major like mat3 (elements, m(row, col), identity,
///                          from_columns, from_rows, column, row; *, +, -, transpose, determinant)
///     rot2<T>{c, s}        the rotation by the angle theta with c = cos theta, s = sin theta: the unit
///                          complex number c + i s (as Magnum's Complex, Box2D's b2Rot), acting on column
///                          vectors as v' = R v, R = [[c, -s], [s, c]]: counter-clockwise for theta > 0
///                          (x axis towards y axis, the rotation_z of the 3D library restricted to the plane)
///
///     from_angle(theta)      (cos theta, sin theta)            angle(r)           atan2(s, c) in (-pi, pi]
///     a * b                  a after b (complex product)       conjugate(r), inverse(r)
///     rotate(r, v)           the rotation r / |r| applied to v normalize(r)
///     slerp(a, b, t)         shortest arc, constant speed      angle_between(a, b)  in [0, pi]
///     to_mat2(r), to_mat3(r, t = {0, 0})   [[c, -s], [s, c]] / the homogeneous [[c, -s, tx], [s, c, ty], [0, 0, 1]]
///     to_rot2(m)             the rotation nearest to any mat2  checked_to_rot2(m)  with a status
///
/// Conventions (docs/conventions.md, restricted to the plane): radians, active rotations of column
/// vectors, a * b means "apply b, then a" (in the plane rotations commute, so a * b == b * a up to
/// rounding). rot2 is a value type like vec3 and quat (in namespace orient, an aggregate of two T);
/// mat2 is stored column-major, element (row, col) at elements[col * 2 + row].
///
/// Multiples of pi/2. from_angle reduces theta by quadrants (n = round(theta / (pi/2)), r = theta -
/// n pi/2 with pi/2 to more than twice T's precision: orient::kernels::sincos; long double: std::sin
/// and std::cos, which reduce the same way) and evaluates sin and cos of the remainder, so:
///   - theta = 0 gives exactly (1, 0), theta = -0 gives (1, -0);
///   - k pi/2 is not a T for k != 0. At theta = the T nearest to k pi/2 the remainder is the
///     representation error e = theta - k pi/2 (|e| <= ulp(theta) / 2), cos e rounds to exactly 1, and
///     the result is exactly (0, 1), (-1, 0), (0, -1) or (1, 0) but for the component that is 0 at
///     the exact multiple, which is +-sin e: the exact rotation of the theta given (not a rounding of
///     the multiple's rotation, which would be a different rotation, by that same e). That component
///     is at most ulp(theta) / 2 in size, so within 1 eps of the exact multiple's (0, 1) ... for
///     |theta| <= 4 (ulp(theta) <= 2 eps); measured in eps for |k| = 1, 2, 3, 4: float 0.37 0.73 0.10
///     1.47, double 0.28 0.55 0.83 1.10, long double 0.23 0.46 1.69 0.93, i.e. within 1 eps for
///     |k| <= 3 (float, double) and |k| <= 2 (long double), and ulp(theta) / 2 beyond (checked for
///     |k| <= 64). Float and double give sin e to 0.5 ulp of itself (the kernels reduce relative-
///     accurately); long double's std::sin and std::cos (glibc's sinl and cosl on x87) to ~|theta|
///     2^-118 absolute only (up to 25000 ulp of the tiny value near 37 pi/2), far below an eps.
///   - symmetry is exact: from_angle(-theta) == conjugate(from_angle(theta)) bit for bit.
///
/// Accuracy (tests/rotation2d_test.cpp, against the 113-bit reference of the rounded inputs, angle
/// reduction of huge arguments included; bounds derived in the tests, measured worst float / double /
/// long double with g++ 12 -O2; "rotation" = |angle(conjugate(exact) * result)|, absolute):
///
///     from_angle       components <= 1 eps absolute (float and double also <= 1 ulp of themselves:
///                      kernels 0.5004 / 0.83 ulp), unit to 1 eps, for every finite theta (|theta| up
///                      to 1e4, near k pi/2, 1e-30, 1e30 and max / 3: beyond the kernels' domain they
///                      call std::sin / std::cos). Measured: component 0.26 / 0.37 / 0.26 eps (0.54 /
///                      0.73 ulp), rotation 0.35 / 0.37 / 0.34, unit 0.34 / 0.42 / 0.33
///     angle            <= 1.6 eps relative (kernels::atan2 0.5004 / 1.52 ulp, std::atan2); any |r|;
///                      measured 0.49 / 0.87 / 0.50 (unit r), 0.48 / 0.75 / 0.50 (|r| 1e-30 .. 1e30)
///     rotate           <= 3.5 eps relative to |v| (r / |r| 1.5 ulp per component, then two products
///                      and a difference), unit and non-unit r; measured 0.48 / 1.16 / 1.20 (unit r),
///                      0.48 / 1.41 / 1.31 (non-unit)
///     a * b            rotation <= 1.5 eps, length to 1.5 eps beyond the inputs' (measured 0.61 / 0.61 /
///                      0.58, unit 0.96 / 1.00 / 0.95 for from_angle inputs)
///     normalize        unit to 1.5 eps (|r|^2, root, reciprocal, product; measured 1.05 / 1.07 / 1.07)
///     slerp            rotation <= (2 + 5 |t delta|) eps for every t, <= 4.5 eps for t in [0, 1]
///                      (delta to 4.3 eps absolute, halved from the nearer end; t delta, sincos, the
///                      product); length |a| or |b| to 2.9 eps. Measured, t in [0, 1]: 0.34 / 1.23 /
///                      1.30, unit 0.63 / 0.98 / 0.98; opposite rotations 0.35 / 1.09 / 0.91; |t| up to
///                      1e6: 0.12 / 0.27 / 0.32 times (2 + 5 |t delta|)
///     angle_between    <= 4 eps relative at every angle, 1e-30 included (the sine from error-free
///                      products, 1 ulp; the cosine 1.5 ulp; atan2 1.52 ulp); angles below T's normal
///                      range: + 2 denorm_min. Measured 0.49 / 1.16 / 1.11 (random), 0.48 / 1.23 / 1.26
///                      (below 1e-6 rad); fuzz/fuzz_rotation2d found 2.14 (double, 0.067 rad)
///     to_rot2          det M >= 0: <= 2 eps rotation, unit to 1.5 eps (measured 0.34 / 0.67 / 0.70,
///                      unit 0.35 / 1.16 / 1.04); det M < 0: <= 2 eps times the condition number
///                      |M|_F / |(m00 + m11, m10 - m01)| (measured 0.34 / 0.62 / 0.59 times it)
///     to_mat2, to_mat3 elements <= 1.5 eps (measured 0.25 / 0.79 / 0.84); the homogeneous matrix is
///                      within 0.50 eps of GLM's translate * rotate (gtx/matrix_transform_2d), rotate
///                      within 1.03 / 1.77 eps of glm::rotate(vec2, angle) (gtx/rotate_vector)
///
/// Float computes from_angle, angle, rotate, slerp, angle_between, to_rot2, to_mat2 and to_mat3 in
/// double (products of floats are exact there) and rounds once: ~0.5 eps.
/// -ffast-math (docs/robustness.md, "Build flags"; the suite passes with its bounds times 4 under
/// g++ -O2 -ffast-math and clang++ -O3 -march=native -ffast-math): as there, with two limits of
/// that mode. g++ reassociates Dekker's product away (double without FMA, long double; clang keeps
/// it under ORIENT_EXACT_ARITHMETIC, float needs none), so angle_between and slerp's delta are then
/// accurate to ~2 eps absolute, not relative (measured 1.00 / 0.85 eps absolute). And g++ compiles
/// long double std::sin / std::cos to the x87 fsin / fcos (a 66-bit pi: ~|theta| 2^-66 absolute,
/// wrong beyond 2^63), which from_angle, like from_axis_angle, then inherits.
///
/// Bad input (docs/robustness.md): NaN in gives NaN out. A zero rot2 is no rotation: angle, rotate,
/// normalize, slerp, angle_between, to_mat2, to_mat3 and inverse give NaN, never the identity; so do
/// infinite components (angle, slerp and angle_between classify them by bits, also under
/// -ffast-math; the others propagate them). from_angle of +-inf is NaN. rotate, to_mat2 and to_mat3
/// are the rotation r / |r| for any non-zero r: float every finite r (computed in double); double
/// and long double |r|^2 in [min 2^p, max / 2], p the significand bits (double: |r| from 1.4e-146 to
/// 9.4e153), else NaN, as rotate(q, v) for quaternions (normalize() rescales such an r first; the
/// lower bound min 2^p rather than min keeps a subnormal square negligible, also where FTZ flushes
/// it). slerp expects unit a and b (debug-asserted, ||r|^2 - 1| <= 2^-10, config.hpp); for non-unit
/// a, b the direction is still that of the unit rotations' slerp and the length that of a (t <= 1/2)
/// or b (t > 1/2). to_rot2 of the matrices with m00 + m11 == 0 and m10 - m01 == 0 (a [[c, s], [s,
/// -c]], a reflection scaled by a >= 0, the zero matrix included) is NaN: every rotation is equally
/// near to them; checked_to_rot2 reports them (reflection, singular).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "checked.hpp"
#include "config.hpp"
#include "detail/lanes.hpp"
#include "kernels.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// A 2-component vector: the components x, y of the floating-point type T, in that order.
///
/// `vec2<T>{x, y}` is an aggregate like vec3 (brace-initialised, `vec2<T>{}` is the zero vector,
/// trivially copyable, no constructors), with v[i] indexing, component-wise + and -, unary -,
/// products and quotients by a scalar (converted to T: `2 * v`), += -= *= /=, exact == and !=,
/// dot(), cross() (the scalar a.x b.y - a.y b.x), norm(), normalize() (vec3's rules) and
/// `cast<U>(v)`. rotate() turns it by a rot2; a mat2 multiplies it.
template <class T> struct vec2 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The component type T (`typename V::value_type` in generic code).
  using value_type = T;
  /// The first component, v[0].
  T x, y;
  /// \var y
  /// The second component, v[1].

  /// The component i, writable: v[0] is x, v[1] is y. i >= 2 is debug-asserted (release builds
  /// return y: never out of bounds).
  /// \param i the index: 0 or 1
  /// \return a reference to that component
  ORIENT_FORCE_INLINE constexpr T& operator[](std::size_t i) noexcept {
    ORIENT_ASSERT(i < 2, "vec2::operator[]: index must be 0 or 1");
    return i == 0 ? x : y;
  }
  /// The component i, read-only: v[0] is x, v[1] is y (i >= 2 as for the writable one).
  /// \param i the index: 0 or 1
  /// \return a reference to that component
  ORIENT_FORCE_INLINE constexpr const T& operator[](std::size_t i) const noexcept {
    ORIENT_ASSERT(i < 2, "vec2::operator[]: index must be 0 or 1");
    return i == 0 ? x : y;
  }
};

/// A 2x2 matrix of the floating-point type T, stored column-major like mat3: element (row, col),
/// 0-based, is elements[col * 2 + row].
///
/// `mat2<T>{}` is the zero matrix (an aggregate of the one array elements: trivially copyable, no
/// constructors); identity(), from_rows() (as the matrix reads on paper) and from_columns() build
/// the others, m(row, col), column() and row() read it. It acts on column vectors, v' = M v. Free
/// functions: == and != (exact), M * N, M * v, s * M, + and -, transpose(), determinant() and
/// `cast<U>(m)`; to_rot2() and checked_to_rot2() give the rotation nearest to it, to_mat2() the
/// matrix of a rot2.
template <class T> struct mat2 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The element type T (`typename M::value_type` in generic code).
  using value_type = T;
  /// The 4 elements, column-major: element (row, col) is elements[col * 2 + row]. Zero-initialised
  /// by `mat2<T>{}`.
  T elements[4];

  /// Element (row, col). Precondition row, col in 0..1 (debug-asserted); out of range, the index is
  /// clamped to the last element (a wrong element, never an access out of bounds), as for mat3. The
  /// same for column(c) and row(r).
  /// \param row the row, 0 or 1
  /// \param col the column, 0 or 1
  /// \return a reference to element (row, col), elements[col * 2 + row]
  ORIENT_FORCE_INLINE constexpr T& operator()(std::size_t row, std::size_t col) noexcept {
    ORIENT_ASSERT(row < 2 && col < 2, "mat2: row and column must be 0 or 1");
    return elements[col * 2 + row < 4 ? col * 2 + row : 3];
  }
  /// Element (row, col), read-only (the index rules of the writable m(row, col)).
  /// \param row the row, 0 or 1
  /// \param col the column, 0 or 1
  /// \return a reference to element (row, col), elements[col * 2 + row]
  ORIENT_FORCE_INLINE constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept {
    ORIENT_ASSERT(row < 2 && col < 2, "mat2: row and column must be 0 or 1");
    return elements[col * 2 + row < 4 ? col * 2 + row : 3];
  }
  /// The 4 elements in column-major order, for APIs that take a pointer.
  /// \return elements
  ORIENT_FORCE_INLINE constexpr T* data() noexcept { return elements; }
  /// The 4 elements in column-major order, read-only.
  /// \return elements
  ORIENT_FORCE_INLINE constexpr const T* data() const noexcept { return elements; }

  /// The identity matrix I.
  /// \return the matrix [[1, 0], [0, 1]]
  ORIENT_FORCE_INLINE static constexpr mat2 identity() noexcept { return {{T(1), T(0), T(0), T(1)}}; }
  /// The matrix whose columns are c0, c1.
  /// \param c0,c1 the columns 0 and 1
  /// \return the matrix [c0 c1]
  ORIENT_FORCE_INLINE static constexpr mat2 from_columns(const vec2<T>& c0, const vec2<T>& c1) noexcept {
    return {{c0.x, c0.y, c1.x, c1.y}};
  }
  /// The matrix written row by row, as it reads on paper.
  /// \param m00,m01 row 0: the elements (0, 0), (0, 1)
  /// \param m10,m11 row 1
  /// \return the matrix [[m00, m01], [m10, m11]]
  ORIENT_FORCE_INLINE static constexpr mat2 from_rows(T m00, T m01, T m10, T m11) noexcept { return {{m00, m10, m01, m11}}; }
  /// The column c, (m(0, c), m(1, c)), as a copy. c >= 2 is debug-asserted (release builds return
  /// the last column).
  /// \param c the column index, 0 or 1
  /// \return the column c
  ORIENT_FORCE_INLINE constexpr vec2<T> column(std::size_t c) const noexcept {
    ORIENT_ASSERT(c < 2, "mat2::column: index must be 0 or 1");
    const std::size_t b = c < 2 ? c * 2 : 2;
    return {elements[b], elements[b + 1]};
  }
  /// The row r, (m(r, 0), m(r, 1)), as a copy. r >= 2 is debug-asserted (release builds return the
  /// last row).
  /// \param r the row index, 0 or 1
  /// \return the row r
  ORIENT_FORCE_INLINE constexpr vec2<T> row(std::size_t r) const noexcept {
    ORIENT_ASSERT(r < 2, "mat2::row: index must be 0 or 1");
    const std::size_t b = r < 2 ? r : 1;
    return {elements[b], elements[2 + b]};
  }
};

/// The rotation of the plane by the angle theta, stored as c = cos theta, s = sin theta (the unit
/// complex number c + i s, as Magnum's Complex, Box2D's b2Rot). `rot2<T>{c, s}` takes the two
/// numbers as they are: build rotations with from_angle(), to_rot2() or normalize(), which make them
/// unit.
///
/// It acts on column vectors as v' = R v, R = [[c, -s], [s, c]]: counter-clockwise for theta > 0 (x
/// axis towards y axis), and `a * b` means "apply b, then a". Unlike quaternions, (c, s) and (-c, -s)
/// are different rotations (by theta and theta + pi). rot2 is an aggregate of two T (trivially
/// copyable, no constructors). Its functions, conventions, accuracy and bad-input rules:
/// rotation2d.hpp.
template <class T> struct rot2 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The component type T (`typename R::value_type` in generic code).
  using value_type = T;
  /// The cosine of the rotation angle (the real part of c + i s).
  T c, s;
  /// \var s
  /// The sine of the rotation angle (the imaginary part).

  /// The identity rotation (1, 0).
  /// \return `rot2{1, 0}`
  ORIENT_FORCE_INLINE static constexpr rot2 identity() noexcept { return {T(1), T(0)}; }
};

inline namespace ORIENT_ISA_NAMESPACE {

// ---- vec2 ----------------------------------------------------------------------------------------
/// The component-wise sum a + b.
/// \param a,b the vectors
/// \return a + b
template <class T> constexpr vec2<T> operator+(const vec2<T>& a, const vec2<T>& b) noexcept { return {a.x + b.x, a.y + b.y}; }
/// The component-wise difference a - b.
/// \param a,b the vectors
/// \return a - b
template <class T> constexpr vec2<T> operator-(const vec2<T>& a, const vec2<T>& b) noexcept { return {a.x - b.x, a.y - b.y}; }
/// The negated vector -a.
/// \param a the vector
/// \return (-a.x, -a.y)
template <class T> constexpr vec2<T> operator-(const vec2<T>& a) noexcept { return {-a.x, -a.y}; }
/// The product s a of a scalar and a vector; the scalar converts to the vector's T (not deduced: 2 * v).
/// \param s the scalar, converted to T
/// \param a the vector
/// \return (s a.x, s a.y)
template <class T> constexpr vec2<T> operator*(detail::type_identity_t<T> s, const vec2<T>& a) noexcept {
  return {s * a.x, s * a.y};
}
/// The product a s of a vector and a scalar (the scalar converts to T, as for s * a).
/// \param a the vector
/// \param s the scalar, converted to T
/// \return (a.x s, a.y s)
template <class T> constexpr vec2<T> operator*(const vec2<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.x * s, a.y * s};
}
/// The quotient a / s, component by component (the scalar converts to T, as for s * a).
/// \param a the vector
/// \param s the divisor, converted to T
/// \return (a.x / s, a.y / s)
template <class T> constexpr vec2<T> operator/(const vec2<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.x / s, a.y / s};
}
/// Adds b to a: a = a + b.
/// \param a the vector to update
/// \param b the vector to add
/// \return a
template <class T> constexpr vec2<T>& operator+=(vec2<T>& a, const vec2<T>& b) noexcept { return a = a + b; }
/// Subtracts b from a: a = a - b.
/// \param a the vector to update
/// \param b the vector to subtract
/// \return a
template <class T> constexpr vec2<T>& operator-=(vec2<T>& a, const vec2<T>& b) noexcept { return a = a - b; }
/// Scales a: a = a * s.
/// \param a the vector to update
/// \param s the scalar, converted to T
/// \return a
template <class T> constexpr vec2<T>& operator*=(vec2<T>& a, detail::type_identity_t<T> s) noexcept { return a = a * s; }
/// Divides a: a = a / s.
/// \param a the vector to update
/// \param s the divisor, converted to T
/// \return a
template <class T> constexpr vec2<T>& operator/=(vec2<T>& a, detail::type_identity_t<T> s) noexcept { return a = a / s; }
/// Exact component-wise comparison (NaN compares unequal).
/// \param a,b the vectors
/// \return true when a.x == b.x and a.y == b.y
template <class T> constexpr bool operator==(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x == b.x && a.y == b.y; }
/// The negation of a == b (so true when either has a NaN component).
/// \param a,b the vectors
/// \return !(a == b)
template <class T> constexpr bool operator!=(const vec2<T>& a, const vec2<T>& b) noexcept { return !(a == b); }

/// The dot product a.x b.x + a.y b.y.
/// \param a,b the vectors
/// \return a . b
template <class T> constexpr T dot(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x * b.x + a.y * b.y; }
/// The 2D cross product a.x b.y - a.y b.x: the z component of (a.x, a.y, 0) x (b.x, b.y, 0), positive
/// when b is counter-clockwise from a (|a| |b| sin of the angle from a to b).
/// \param a,b the vectors
/// \return a.x b.y - a.y b.x
template <class T> constexpr T cross(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x * b.y - a.y * b.x; }
/// Euclidean length sqrt(x^2 + y^2). Not overflow-protected (as norm(vec3)): |v| must stay below sqrt(max of T).
/// \param a the vector
/// \return |a|
template <class T> inline T norm(const vec2<T>& a) noexcept { return std::sqrt(dot(a, a)); }
/// a / |a|, with vec3's rules (vector.hpp). A zero vector gives NaN components (0 * inf), never a
/// default direction; when |a|^2 over- or underflows a is scaled by its largest component first
/// (detail::normalize_scaled, the same out-of-line branch as vec3's), so any finite non-zero a gives
/// a unit vector, also where FTZ flushes subnormal squares (below detail::square_floor). Unit to
/// 1.5 eps.
/// \param a the vector, any value
/// \return the unit vector a / |a|; NaN components for a zero a or a NaN or infinite component
template <class T> inline vec2<T> normalize(const vec2<T>& a) noexcept;

// ---- mat2 ----------------------------------------------------------------------------------------
/// Exact element-wise comparison (NaN compares unequal).
/// \param a,b the matrices
/// \return true when all 4 pairs of elements are equal
template <class T> constexpr bool operator==(const mat2<T>& a, const mat2<T>& b) noexcept {
  return a.elements[0] == b.elements[0] && a.elements[1] == b.elements[1] && a.elements[2] == b.elements[2] &&
         a.elements[3] == b.elements[3];
}
/// The negation of a == b (so true when either has a NaN element).
/// \param a,b the matrices
/// \return !(a == b)
template <class T> constexpr bool operator!=(const mat2<T>& a, const mat2<T>& b) noexcept { return !(a == b); }
/// The matrix product: (A * B) v = A (B v).
/// \param a the matrix applied second
/// \param b the matrix applied first
/// \return a b
template <class T> constexpr mat2<T> operator*(const mat2<T>& a, const mat2<T>& b) noexcept {
  return mat2<T>::from_rows(a(0, 0) * b(0, 0) + a(0, 1) * b(1, 0), a(0, 0) * b(0, 1) + a(0, 1) * b(1, 1),
                            a(1, 0) * b(0, 0) + a(1, 1) * b(1, 0), a(1, 0) * b(0, 1) + a(1, 1) * b(1, 1));
}
/// The matrix-vector product M v: v transformed by m.
/// \param m the matrix
/// \param v the column vector
/// \return (m(0, 0) v.x + m(0, 1) v.y, m(1, 0) v.x + m(1, 1) v.y)
template <class T> constexpr vec2<T> operator*(const mat2<T>& m, const vec2<T>& v) noexcept {
  return {m(0, 0) * v.x + m(0, 1) * v.y, m(1, 0) * v.x + m(1, 1) * v.y};
}
/// s M, element-wise; s converts to the matrix's T (not deduced: 2 * m for `mat2<float>`).
/// \param s the scalar, converted to T
/// \param m the matrix
/// \return the matrix with every element multiplied by s
template <class T> constexpr mat2<T> operator*(detail::type_identity_t<T> s, const mat2<T>& m) noexcept {
  return {{s * m.elements[0], s * m.elements[1], s * m.elements[2], s * m.elements[3]}};
}
/// The element-wise sum a + b.
/// \param a,b the matrices
/// \return a + b
template <class T> constexpr mat2<T> operator+(const mat2<T>& a, const mat2<T>& b) noexcept {
  return {{a.elements[0] + b.elements[0], a.elements[1] + b.elements[1], a.elements[2] + b.elements[2],
           a.elements[3] + b.elements[3]}};
}
/// The element-wise difference a - b.
/// \param a,b the matrices
/// \return a - b
template <class T> constexpr mat2<T> operator-(const mat2<T>& a, const mat2<T>& b) noexcept {
  return {{a.elements[0] - b.elements[0], a.elements[1] - b.elements[1], a.elements[2] - b.elements[2],
           a.elements[3] - b.elements[3]}};
}
/// The transpose M^T (exact): rows become columns.
/// \param m the matrix
/// \return [[m00, m10], [m01, m11]]
template <class T> constexpr mat2<T> transpose(const mat2<T>& m) noexcept {
  return mat2<T>::from_rows(m(0, 0), m(1, 0), m(0, 1), m(1, 1));
}
/// det M = m00 m11 - m01 m10, the signed area of the columns.
/// \param m the matrix
/// \return det M
template <class T> constexpr T determinant(const mat2<T>& m) noexcept { return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0); }

// ---- rot2 ----------------------------------------------------------------------------------------
/// Exact component-wise comparison. Unlike quaternions, c + i s and -(c + i s) are different
/// rotations (by theta and theta + pi).
/// \param a,b the rotations
/// \return true when a.c == b.c and a.s == b.s (NaN compares unequal)
template <class T> constexpr bool operator==(const rot2<T>& a, const rot2<T>& b) noexcept { return a.c == b.c && a.s == b.s; }
/// The negation of a == b.
/// \param a,b the rotations
/// \return !(a == b)
template <class T> constexpr bool operator!=(const rot2<T>& a, const rot2<T>& b) noexcept { return !(a == b); }

/// Composition, the complex product (a.c b.c - a.s b.s, a.s b.c + a.c b.s): the rotation "b, then a",
/// by the sum of the angles; to_mat2(a * b) = to_mat2(a) to_mat2(b). Each component two products and
/// a sum (<= 1.5 eps absolute for unit inputs: |a * b| is off unit by that beyond the inputs' own
/// defects; long chains drift like quaternion products: normalize() now and then). Lengths multiply.
/// \param a the rotation applied second
/// \param b the rotation applied first
/// \return a b, the rotation by the sum of the angles
template <class T> constexpr rot2<T> operator*(const rot2<T>& a, const rot2<T>& b) noexcept {
  return {a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s};
}
/// Composes in place: a = a * b (the rotation "b, then a"; in the plane the order does not matter
/// but for rounding).
/// \param a the rotation to update
/// \param b the other rotation
/// \return a
template <class T> constexpr rot2<T>& operator*=(rot2<T>& a, const rot2<T>& b) noexcept { return a = a * b; }

/// (c, -s): the inverse rotation of a unit r (by -theta). Exact.
/// \param r the rotation
/// \return (r.c, -r.s)
template <class T> constexpr rot2<T> conjugate(const rot2<T>& r) noexcept { return {r.c, -r.s}; }
/// (c, -s) / |r|^2, the inverse of any non-zero r as a complex number (r * inverse(r) = 1). For unit r
/// prefer conjugate(), which is exact. As inverse(quat): |r|^2 must be in [min, max / 2] of T, else
/// NaN (a zero r included); normalize() rescales such an r.
/// \param r a non-zero rotation
/// \return (c, -s) / |r|^2; NaN when |r|^2 is outside [min, max / 2]
template <class T> constexpr rot2<T> inverse(const rot2<T>& r) noexcept;

/// The rotation by theta radians, (cos theta, sin theta): counter-clockwise for theta > 0. Exact at 0,
/// and at the T nearest to each multiple of pi/2 the exact rotation of that T (rotation2d.hpp); unit
/// to 1 eps for every finite theta (1e30 included: beyond the kernels' domain std::sin and std::cos,
/// which reduce exactly). NaN or +-inf gives NaN.
/// \param theta the angle in radians, any finite value
/// \return the unit rotation (cos theta, sin theta); NaN for NaN or infinite theta
template <class T> inline rot2<T> from_angle(T theta) noexcept {
  const kernels::sincos_result<T> sc = kernels::sincos(theta);
  return {sc.cos, sc.sin};
}

/// The angle of r, atan2(s, c), in (-pi, pi] (any |r|: the angle of r / |r|). s = +0 or -0 with c < 0
/// gives +pi (C's atan2 gives -pi for -0); an s < 0 so small that the exact angle rounds to
/// -pi_v<T> still gives -pi_v<T> (float: the exact angle is in (-pi, -pi + 1.2e-7), and float's
/// pi_v is above pi). A zero r, NaN or infinite components give NaN. Accuracy: rotation2d.hpp.
/// \param r the rotation, any non-zero scale
/// \return the angle of r in radians, in (-pi, pi]; NaN for a zero r or NaN or infinite components
template <class T> inline T angle(const rot2<T>& r) noexcept;

/// The rotation r / |r| applied to v: (c x - s y, s x + c y) / |r|. So rotate(r, v) == to_mat2(r) v
/// for any non-zero r, and r a few eps off unit (a product of many rotations) still rotates without
/// scaling. Zero r gives NaN; double and long double need |r|^2 in [min 2^p, max / 2] (p the significand
/// bits: a subnormal square is then negligible, also where it is flushed to zero; else NaN; float is
/// computed in double: any finite r). Exact where r is (1, 0), (0, 1), (-1, 0), (0, -1).
/// \param r the rotation, any non-zero scale
/// \param v the vector
/// \return v rotated by r / |r|; NaN for a zero r (and, double and long double, |r|^2 outside
///         [min 2^p, max / 2])
template <class T> inline vec2<T> rotate(const rot2<T>& r, const vec2<T>& v) noexcept;

/// r / |r|, as normalize(vec2{c, s}): unit to 1.5 eps; zero gives NaN; huge and tiny r are scaled.
/// \param r the rotation, any value
/// \return the unit rotation r / |r|; NaN for a zero r or a NaN or infinite component
template <class T> inline rot2<T> normalize(const rot2<T>& r) noexcept;

/// Spherical linear interpolation on the unit circle, shortest arc, constant angular speed:
///
///     delta = the angle from a to b in [-pi, pi] (of conjugate(a) * b, from error-free products),
///     slerp(a, b, t) = a * from_angle(t delta)             for t <= 1/2,
///                    = b * from_angle(-(1 - t) delta)      for t > 1/2 (the same point, from the nearer end),
///
/// so slerp(a, b, 0) == a and slerp(a, b, 1) == b exactly (== compares; signs of zeros may differ),
/// and slerp(a, a, t) == a for every t.
///
/// Opposite rotations (delta = pi exactly: conjugate(a) * b = (negative, +-0)): both arcs are
/// equally short; the counter-clockwise one is taken (delta = +pi), whichever sign the zero has. An
/// exact angle just short of pi clockwise (conjugate(a) * b = (-1, -tiny)) stays clockwise, so the
/// choice flips only at exactly opposite inputs, inherently to "shortest".
///
/// t outside [0, 1] extrapolates along the same arc at the same speed (t = 2: a turned by 2 delta),
/// with an error growing as |t delta| eps; |t delta| (or |(1 - t) delta|) of 2^(p - 3) or more,
/// p the working precision's significand bits (float and double 2^50, long double 2^61), where the
/// rounding of t delta alone is 1/8 radian, gives NaN, as quaternion slerp does; infinite t NaN.
///
/// a and b must be unit (debug-asserted like slerp(quat): ||r|^2 - 1| <= 2^-10): the direction of
/// the result is that of the unit rotations for any non-zero a, b, its length |a| for t <= 1/2 and
/// |b| beyond. NaN anywhere, infinite or zero a or b: NaN.
/// t converts to the rotations' T (not deduced: slerp(a, b, 0.5) for `rot2<float>`).
/// \param a the rotation at t = 0 (unit)
/// \param b the rotation at t = 1 (unit)
/// \param t the interpolation parameter: 0 to 1 between a and b, beyond extrapolates (converted to T)
/// \return the rotation a turned by t delta; NaN for NaN, infinite or zero a or b, infinite t, or
///         |t delta| of 2^(p - 3) or more
template <class T> inline rot2<T> slerp(const rot2<T>& a, const rot2<T>& b, detail::type_identity_t<T> t) noexcept;

/// The rotation matrix [[c, -s], [s, c]] of r / |r|: to_mat2(r) * v == rotate(r, v) (same rules for
/// zero and out-of-range r: NaN). Elements <= 1.5 eps.
/// \param r the rotation, any non-zero scale
/// \return [[c, -s], [s, c]] for (c, s) = r / |r|; NaN for a zero or out-of-range r
template <class T> inline mat2<T> to_mat2(const rot2<T>& r) noexcept;

/// The 2D homogeneous transform "rotate by r, then translate by t": [[c, -s, tx], [s, c, ty], [0, 0, 1]].
/// It has (c, s) = r / |r| as in to_mat2 and acts on points (x, y, 1) (orient's mat3 storage: column-major,
/// m(row, col); the translation is the last column). GLM's translate(mat3(1), t) * rotate(mat3(1), theta)
/// (gtx/matrix_transform_2d). t is copied as it is.
/// \param r the rotation, any non-zero scale
/// \param t the translation, applied after the rotation (default: none)
/// \return [[c, -s, tx], [s, c, ty], [0, 0, 1]] for (c, s) = r / |r|
template <class T> inline mat3<T> to_mat3(const rot2<T>& r, const vec2<T>& t = vec2<T>{T(0), T(0)}) noexcept;

/// The rotation nearest to m in the Frobenius norm, for any 2x2 matrix: the 2D polar decomposition
/// has a closed form. tr(R^T M) = c (m00 + m11) + s (m10 - m01) is largest for
///
///     (c, s) = (m00 + m11, m10 - m01) / |(m00 + m11, m10 - m01)|,  angle atan2(m10 - m01, m00 + m11),
///
/// and |M - R|_F^2 = |M|_F^2 + 2 - 2 tr(R^T M). For det M >= 0 this is the orthogonal polar factor
/// of M, well conditioned (|(m00 + m11, m10 - m01)|^2 = |M|_F^2 + 2 det M >= |M|_F^2); any scale
/// (the sums are formed from the quartered elements when they would overflow). For det M < 0 it is still the nearest rotation
/// (the polar factor is then a reflection), conditioned by |M|_F / |(m00 + m11, m10 - m01)|.
///
/// The singular case m00 + m11 == 0 and m10 - m01 == 0, the matrices a [[c, s], [s, -c]] (a
/// reflection scaled by a >= 0, the zero matrix included): tr(R^T M) = 0 for every R, so every
/// rotation is equally near; the result is NaN (a documented refusal, never an arbitrary identity).
/// NaN or infinite elements: NaN.
/// \param m the matrix, any scale
/// \return the unit rotation nearest to m; NaN when m00 + m11 == 0 and m10 - m01 == 0, or for NaN
///         or infinite elements
template <class T> inline rot2<T> to_rot2(const mat2<T>& m) noexcept;

/// to_rot2(m) for untrusted matrices, refusing:
///   - status::not_finite: a NaN or infinite element;
///   - status::singular: the zero matrix (all zero; rank-1 matrices have a unique, well-conditioned
///     nearest rotation and are accepted: (m00 + m11, m10 - m01) has the length |M|_F there);
///   - status::reflection: det M < -eps |M|_F^2 (orientation-reversing, as checked_to_quat_nearest
///     refuses det < 0; the threshold is 4x the determinant's own rounding, so a singular matrix is
///     never refused as a reflection), which includes the singular case of to_rot2.
///
/// Scale-invariant (tested on M scaled by a power of two, exact). On success the value is to_rot2(m),
/// within 2 eps of the exact nearest rotation (accepted matrices are well conditioned).
/// \param m the matrix, untrusted: any elements
/// \return {to_rot2(m), status::ok}, or an all-NaN rotation with status::not_finite,
///         status::singular or status::reflection
template <class T> inline checked<rot2<T>> checked_to_rot2(const mat2<T>& m) noexcept;

/// The angle of the rotation from a to b, in [0, pi]. Angles between two rotations are in [0, pi]
/// (docs/conventions.md); the signed angle is angle(conjugate(a) * b), accurate to absolute eps.
/// This is |atan2| of conjugate(a) * b computed with error-free products (float: in double;
/// double: fma or Dekker's product; long double: Dekker's product), so it is relative-accurate (<= 4
/// eps) at every angle, 1e-30 included, and exactly 0 for a == b. Any non-zero scales of a and b (huge and
/// tiny ones are scaled by powers of two first). Zero, NaN or infinite components give NaN.
/// \param a,b the rotations, any non-zero scales
/// \return the angle of conjugate(a) * b's rotation, |angle| in [0, pi] radians; NaN for zero, NaN or
///         infinite components
template <class T> inline T angle_between(const rot2<T>& a, const rot2<T>& b) noexcept;

/// The vec2 with every component converted to U: `orient::cast<float>(v)` (the aggregates have no
/// converting constructors; see cast(vec3) in vector.hpp). Widening exact; narrowing rounds each
/// component once, to nearest (relative <= `eps_v<U>` / 2).
/// \param v the vector
/// \return `vec2<U>{U(v.x), U(v.y)}`
template <class U, class T> constexpr vec2<U> cast(const vec2<T>& v) noexcept {
  return {static_cast<U>(v.x), static_cast<U>(v.y)};
}
/// The mat2 with every element converted to U, with the rules of cast(vec2) (and of cast(vec3)).
/// \param m the matrix
/// \return the `mat2<U>` with elements U(m.elements[i])
template <class U, class T> constexpr mat2<U> cast(const mat2<T>& m) noexcept {
  return {{static_cast<U>(m.elements[0]), static_cast<U>(m.elements[1]), static_cast<U>(m.elements[2]),
           static_cast<U>(m.elements[3])}};
}
/// The rot2 with both components converted to U: `orient::cast<float>(r)`. Widening exact; narrowing
/// rounds each component once, to nearest (relative <= `eps_v<U>` / 2), so a unit rot2 stays unit
/// to `eps_v<U>` / 2 plus its own defect, as a quaternion does.
/// \param r the rotation
/// \return `rot2<U>{U(r.c), U(r.s)}`
template <class U, class T> constexpr rot2<U> cast(const rot2<T>& r) noexcept {
  return {static_cast<U>(r.c), static_cast<U>(r.s)};
}

namespace detail {

/// The all-NaN rotation: what functions return for input that has no rotation.
template <class T> constexpr rot2<T> nan_rot2() noexcept {
  return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
}

/// Both components finite and not both zero (bit classification: the same in every floating-point mode).
template <class T> inline bool rot2_is_rotation(const rot2<T>& r) noexcept {
  return is_finite(r.c) && is_finite(r.s) && !(r.c == T(0) && r.s == T(0));
}

/// The debug-assertion test of slerp's unit precondition (quaternion.hpp's unit_or_nan): true unless
/// ||r|^2 - 1| exceeds assert_unit_tolerance; NaN passes.
template <class T> constexpr bool rot2_unit_or_nan(const rot2<T>& r) noexcept {
  const T d = r.c * r.c + r.s * r.s - T(1);
  return !(d > assert_unit_tolerance<T> || d < -assert_unit_tolerance<T>);
}

/// A rotation's two numbers in the working precision (double for float).
template <class T> struct rot2_work { working_t<T> c, s; };

/// r / |r| in the working precision W: (c, s) / sqrt(c^2 + s^2), NaN when |r|^2 is outside
/// [square_floor, max / 2] of W (quaternion.hpp's nan_if_norm2_out_of_range, a select, no branch; for
/// float, computed in double, that is only the zero r). Two divisions by the root (each element one
/// rounding after the root's, 1.5 ulp in all).
template <class T> inline rot2_work<T> rot2_unit(const rot2<T>& r) noexcept {
  using W = working_t<T>;
  const W c = static_cast<W>(r.c), s = static_cast<W>(r.s);
  const W n2 = c * c + s * s;
  const W h = std::sqrt(n2) + nan_if_norm2_out_of_range(n2, square_floor<W>);
  return {c / h, s / h};
}

/// a b - p exactly, for p = fl(a b) (double with FMA: one fma; otherwise Dekker's product with
/// Veltkamp's split at 2^ceil(p / 2) + 1: valid while |a|, |b| < max / 2^(p/2 + 1) and a b, and its
/// error, stay normal; rot2_relative keeps |a|, |b| below 2).
template <class T> ORIENT_FORCE_INLINE T rot2_product_error(T a, T b, T p) noexcept {
  ORIENT_EXACT_ARITHMETIC
  if constexpr (std::is_same<T, double>::value && ORIENT_HAS_FMA) {
    return std::fma(a, b, -p);
  } else {
    constexpr T split = exp2_constant<T>((std::numeric_limits<T>::digits + 1) / 2) + T(1);
    const T ta = split * a, tb = split * b;
    const T ah = ta - (ta - a), al = a - ah;
    const T bh = tb - (tb - b), bl = b - bh;
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
  }
}

/// 2^-e r with e = ilogb(max(|c|, |s|)): largest component in [1, 2). Out of line (a rarely taken
/// branch stays a branch). r finite and not zero.
template <class T> ORIENT_NOINLINE rot2<T> rot2_scaled(const rot2<T>& r) noexcept {
  const int e = std::ilogb((std::max)(std::abs(r.c), std::abs(r.s)));
  return {std::ldexp(r.c, -e), std::ldexp(r.s, -e)};
}

/// conjugate(a) * b = (a.c b.c + a.s b.s, a.c b.s - a.s b.c) in the working precision, the second
/// component (the sine of the angle from a to b, times |a| |b|) from error-free products, so that it
/// is accurate to ~1.5 ulp of itself however small: float in double (products of floats are exact
/// there: one rounding), double and long double as (p1 - p2) + (e1 - e2) with e the products'
/// exact errors (rot2_product_error), which is exactly 0 for a == b. a and b finite, non-zero.
template <class T> inline rot2_work<T> rot2_relative(const rot2<T>& a0, const rot2<T>& b0) noexcept {
  using W = working_t<T>;
  if constexpr (std::is_same<T, float>::value) {
    const W ac = static_cast<W>(a0.c), as = static_cast<W>(a0.s), bc = static_cast<W>(b0.c), bs = static_cast<W>(b0.s);
    return {ac * bc + as * bs, ac * bs - as * bc};
  } else {
    ORIENT_EXACT_ARITHMETIC
    // |a|^2 and |b|^2 in [1/4, 4] (unit rotations and those a few eps off): the products and their
    // errors are normal down to angles near the normal range of T. Otherwise both are scaled to a
    // largest component in [1, 2) first (exact; found by fuzz/fuzz_rotation2d: a = (9e-17, 0),
    // b = (1, 6.8e-322) gave 0 for the angle 6.8e-322, the product a.c b.s having underflowed).
    rot2<T> a = a0, b = b0;
    const T na = a.c * a.c + a.s * a.s, nb = b.c * b.c + b.s * b.s;
    if (!(na >= T(0.25) && na <= T(4) && nb >= T(0.25) && nb <= T(4))) a = rot2_scaled(a), b = rot2_scaled(b);
    const T p1 = a.c * b.s, p2 = a.s * b.c;
    const T e1 = rot2_product_error(a.c, b.s, p1), e2 = rot2_product_error(a.s, b.c, p2);
    return {a.c * b.c + a.s * b.s, (p1 - p2) + (e1 - e2)};
  }
}

/// slerp's NaN limit for |t delta|: 2^(p - 3), p the significand bits of the working precision
/// (slerp.hpp's slerp_argument_limit: there the rounding of t delta alone reaches 1/8 radian).
template <class W> inline constexpr W rot2_slerp_limit = exp2_constant<W>(std::numeric_limits<W>::digits - 3);

/// to_rot2 when m00 + m11 or m10 - m01 is not finite: NaN for a NaN or infinite element, else the
/// sums of the quartered elements (exact but for subnormal elements, which are then below an ulp of
/// the sum), which cannot overflow. Out of line: rare.
template <class T> ORIENT_NOINLINE rot2<T> rot2_of_huge_matrix(const mat2<T>& m) noexcept {
  for (std::size_t i = 0; i < 4; ++i)
    if (!is_finite(m.elements[i])) return nan_rot2<T>();
  // ldexp, not 0.25 x: -ffast-math would factor 0.25 m00 + 0.25 m11 into 0.25 (m00 + m11), which overflows.
  const vec2<T> u =
      normalize(vec2<T>{std::ldexp(m(0, 0), -2) + std::ldexp(m(1, 1), -2), std::ldexp(m(1, 0), -2) - std::ldexp(m(0, 1), -2)});
  return {u.x, u.y};
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T> inline vec2<T> normalize(const vec2<T>& a) noexcept {
  const T n2 = dot(a, a);
  // vec3's test (by bits under -ffinite-math-only, lower bound detail::square_floor).
  if (!detail::normal_square_length(n2)) return detail::normalize_scaled(a);
  return a * (T(1) / std::sqrt(n2));
}

template <class T> constexpr rot2<T> inverse(const rot2<T>& r) noexcept {
  const T n2 = r.c * r.c + r.s * r.s;
  const T d = n2 + detail::nan_if_norm2_out_of_range(n2, (std::numeric_limits<T>::min)());
  return {r.c / d, -r.s / d};
}

template <class T> inline T angle(const rot2<T>& r) noexcept {
  if (!detail::rot2_is_rotation(r)) return std::numeric_limits<T>::quiet_NaN();
  // +-0 with c < 0: +pi, whichever the zero's sign (and under -fno-signed-zeros, where it is unknown).
  if (r.s == T(0) && r.c < T(0)) return pi_v<T>;
  return kernels::atan2(r.s, r.c);
}

template <class T> inline vec2<T> rotate(const rot2<T>& r, const vec2<T>& v) noexcept {
  using W = detail::working_t<T>;
  const detail::rot2_work<T> u = detail::rot2_unit(r);
  const W x = static_cast<W>(v.x), y = static_cast<W>(v.y);
  return {static_cast<T>(u.c * x - u.s * y), static_cast<T>(u.s * x + u.c * y)};
}

template <class T> inline rot2<T> normalize(const rot2<T>& r) noexcept {
  const vec2<T> u = normalize(vec2<T>{r.c, r.s});
  return {u.x, u.y};
}

template <class T> inline rot2<T> slerp(const rot2<T>& a, const rot2<T>& b, detail::type_identity_t<T> t) noexcept {
  ORIENT_ASSERT(detail::rot2_unit_or_nan(a) && detail::rot2_unit_or_nan(b), "slerp(rot2): a and b must be unit rotations");
  using W = detail::working_t<T>;
  if (!detail::rot2_is_rotation(a) || !detail::rot2_is_rotation(b)) return detail::nan_rot2<T>();
  const detail::rot2_work<T> d = detail::rot2_relative(a, b);
  // Exactly opposite (d.s = +-0, d.c < 0): counter-clockwise, +pi; atan2 would give -pi for -0.
  const W delta = (d.s == W(0) && d.c < W(0)) ? pi_v<W> : kernels::atan2(d.s, d.c);
  // From the nearer end, so that both ends are exact: t = 0 gives a * (1, 0), t = 1 gives b * (1, -+0).
  const bool from_a = t <= T(0.5);  // NaN t: false, and the phase below is NaN
  const W x = from_a ? static_cast<W>(t) * delta : -(W(1) - static_cast<W>(t)) * delta;
  if (!(std::abs(x) < detail::rot2_slerp_limit<W>)) return detail::nan_rot2<T>();
  const kernels::sincos_result<W> e = kernels::sincos(x);
  const rot2<T>& o = from_a ? a : b;
  const W oc = static_cast<W>(o.c), os = static_cast<W>(o.s);
  return {static_cast<T>(oc * e.cos - os * e.sin), static_cast<T>(os * e.cos + oc * e.sin)};
}

template <class T> inline mat2<T> to_mat2(const rot2<T>& r) noexcept {
  const detail::rot2_work<T> u = detail::rot2_unit(r);
  const T c = static_cast<T>(u.c), s = static_cast<T>(u.s);
  return mat2<T>::from_rows(c, -s, s, c);
}

template <class T> inline mat3<T> to_mat3(const rot2<T>& r, const vec2<T>& t) noexcept {
  const detail::rot2_work<T> u = detail::rot2_unit(r);
  const T c = static_cast<T>(u.c), s = static_cast<T>(u.s);
  return mat3<T>::from_rows(c, -s, t.x, s, c, t.y, T(0), T(0), T(1));
}

template <class T> inline rot2<T> to_rot2(const mat2<T>& m) noexcept {
  using W = detail::working_t<T>;
  // Float: the sums in double (exact unless the exponents are 29 apart) and one rounding at the end.
  const W p = static_cast<W>(m(0, 0)) + static_cast<W>(m(1, 1)), q = static_cast<W>(m(1, 0)) - static_cast<W>(m(0, 1));
  if (!(detail::is_finite(p) && detail::is_finite(q))) {
    if constexpr (std::is_same<T, float>::value) {
      return detail::nan_rot2<T>();  // float elements cannot overflow a double sum: an element is NaN or inf
    } else {
      return detail::rot2_of_huge_matrix(m);
    }
  }
  const vec2<W> u = normalize(vec2<W>{p, q});  // (0, 0): NaN, the singular case
  return {static_cast<T>(u.x), static_cast<T>(u.y)};
}

template <class T> inline checked<rot2<T>> checked_to_rot2(const mat2<T>& m) noexcept {
  T big = T(0);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!detail::is_finite(m.elements[i])) return {detail::nan_rot2<T>(), status::not_finite};
    big = (std::max)(big, std::abs(m.elements[i]));
  }
  if (!(big > T(0))) return {detail::nan_rot2<T>(), status::singular};
  // The test on 2^-e M, largest element in [1, 2): exact, and det and |M|_F^2 neither over- nor underflow.
  const int e = std::ilogb(big);
  mat2<T> s{};
  for (std::size_t i = 0; i < 4; ++i) s.elements[i] = std::ldexp(m.elements[i], -e);
  T f2 = T(0);
  for (std::size_t i = 0; i < 4; ++i) f2 += s.elements[i] * s.elements[i];
  // |rounding of det| <= eps/2 (|s00 s11| + |s01 s10|) + eps/2 |det| <= eps |M|_F^2 / 4 (roughly):
  // the threshold eps |M|_F^2 is 4x beyond it.
  if (determinant(s) < -eps_v<T> * f2) return {detail::nan_rot2<T>(), status::reflection};
  return {to_rot2(m), status::ok};
}

template <class T> inline T angle_between(const rot2<T>& a, const rot2<T>& b) noexcept {
  if (!detail::rot2_is_rotation(a) || !detail::rot2_is_rotation(b)) return std::numeric_limits<T>::quiet_NaN();
  const detail::rot2_work<T> d = detail::rot2_relative(a, b);
  return static_cast<T>(std::abs(kernels::atan2(d.s, d.c)));
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
