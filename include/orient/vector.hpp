// orient: 3- and 4-component vectors.
//
// vec3<T>{x, y, z} and vec4<T>{x, y, z, w} are aggregates (brace-initialised, trivially copyable)
// with v[i] indexing, component-wise arithmetic, dot, cross, norm and normalize.
// Bad input (docs/robustness.md): NaN in gives NaN out; normalize() of a zero vector is NaN and of a
// vector whose squared length over- or underflows is computed with scaling; norm() is not scaled.
// Fast-math builds: the over- / underflow test reads the bits of |a|^2 (detail::normal_square_length),
// so finite huge and tiny vectors are still scaled; a zero vector's result is unspecified there.
// cast<U>(v) changes the precision; load_xyz / store_xyz read and write 3 T; scalar operands
// convert to the vector's T (2 * v for vec3<float>).
/// \file
/// 3- and 4-component vectors: vec3, vec4 and their functions. vec3's page has the overview
/// (components, aggregate rules, the functions, bad input).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "config.hpp"

namespace orient {

/// A 3-component vector: the components x, y, z of the floating-point type T (float, double or long
/// double), in that order.
///
/// `vec3<T>{x, y, z}` is an aggregate: brace-initialised (`vec3<T>{}` is the zero vector), trivially
/// copyable, with no constructors. It has v[i] indexing, and vector.hpp's free functions:
/// component-wise + and -, unary -, products and quotients by a scalar (`2 * v`, `v * 0.5`, `v / 3`;
/// the scalar converts to the vector's T, so these work for `vec3<float>`), += -= *= /=, exact == and
/// !=, dot(), cross(), norm() and normalize(). `cast<U>(v)` changes the precision (there is no
/// converting constructor); load_xyz() and store_xyz() read and write 3 T (a `float[3]`, a vertex
/// buffer).
///
/// Bad input (docs/robustness.md): NaN in gives NaN out; normalize() of a zero vector is NaN and of a
/// vector whose squared length over- or underflows is computed with scaling; norm() is not scaled.
/// Fast-math builds: the over- / underflow test reads the bits of |a|^2, so finite huge and tiny
/// vectors are still scaled; a zero vector's result is unspecified there.
template <class T> struct vec3 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The component type T (`typename V::value_type` in generic code).
  using value_type = T;
  /// The first component, v[0].
  T x, y, z;
  /// \var y
  /// The second component, v[1].
  /// \var z
  /// The third component, v[2].

  /// The component i, writable: v[0] is x, v[1] is y, v[2] is z. i >= 3 is debug-asserted (release
  /// builds return z: never out of bounds).
  /// \param i the index: 0, 1 or 2
  /// \return a reference to that component
  ORIENT_FORCE_INLINE constexpr T& operator[](std::size_t i) noexcept {
    ORIENT_ASSERT(i < 3, "vec3::operator[]: index must be 0, 1 or 2");
    return i == 0 ? x : (i == 1 ? y : z);
  }
  /// The component i, read-only: v[0] is x, v[1] is y, v[2] is z (i >= 3 as for the writable one).
  /// \param i the index: 0, 1 or 2
  /// \return a reference to that component
  ORIENT_FORCE_INLINE constexpr const T& operator[](std::size_t i) const noexcept {
    ORIENT_ASSERT(i < 3, "vec3::operator[]: index must be 0, 1 or 2");
    return i == 0 ? x : (i == 1 ? y : z);
  }
};

/// A 4-component vector: the components x, y, z, w of the floating-point type T, in that order.
///
/// `vec4<T>{x, y, z, w}` is an aggregate like vec3 (brace-initialised, `vec4<T>{}` is zero,
/// trivially copyable, no constructors): a column or row of a mat4 and the vector mat4 * v
/// multiplies, e.g. a point in homogeneous coordinates (x, y, z, 1). It has v[i] indexing,
/// component-wise + and -, unary -, products and quotients by a scalar (converted to T), exact == and
/// !=, dot(), norm(), normalize() (with vec3's rules) and `cast<U>(v)`.
template <class T> struct vec4 {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The component type T (`typename V::value_type` in generic code).
  using value_type = T;
  /// The first component, v[0].
  T x, y, z, w;
  /// \var y
  /// The second component, v[1].
  /// \var z
  /// The third component, v[2].
  /// \var w
  /// The fourth component, v[3] (1 for a point, 0 for a direction in homogeneous coordinates).

  /// The component i, writable: v[0] is x, v[1] y, v[2] z, v[3] w. i >= 4 is debug-asserted (release
  /// builds return w: never out of bounds).
  /// \param i the index: 0 to 3
  /// \return a reference to that component
  ORIENT_FORCE_INLINE constexpr T& operator[](std::size_t i) noexcept {
    ORIENT_ASSERT(i < 4, "vec4::operator[]: index must be 0 to 3");
    return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
  }
  /// The component i, read-only: v[0] is x, v[1] y, v[2] z, v[3] w (i >= 4 as for the writable one).
  /// \param i the index: 0 to 3
  /// \return a reference to that component
  ORIENT_FORCE_INLINE constexpr const T& operator[](std::size_t i) const noexcept {
    ORIENT_ASSERT(i < 4, "vec4::operator[]: index must be 0 to 3");
    return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
  }
};

inline namespace ORIENT_ISA_NAMESPACE {

// ---- vec3 ----------------------------------------------------------------------------------------
/// The component-wise sum a + b.
/// \param a,b the vectors
/// \return a + b
template <class T> constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
/// The component-wise difference a - b.
/// \param a,b the vectors
/// \return a - b
template <class T> constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
/// The negated vector -a.
/// \param a the vector
/// \return (-a.x, -a.y, -a.z)
template <class T> constexpr vec3<T> operator-(const vec3<T>& a) noexcept { return {-a.x, -a.y, -a.z}; }
/// The product s a of a scalar and a vector. The scalar is not deduced (detail::type_identity_t): it
/// converts to the vector's T, so 2 * v, v * 0.5 and v / 3 work for `vec3<float>` (the result is
/// `vec3<float>`).
/// \param s the scalar, converted to T
/// \param a the vector
/// \return (s a.x, s a.y, s a.z)
template <class T> constexpr vec3<T> operator*(detail::type_identity_t<T> s, const vec3<T>& a) noexcept {
  return {s * a.x, s * a.y, s * a.z};
}
/// The product a s of a vector and a scalar (the scalar converts to T, as for s * a).
/// \param a the vector
/// \param s the scalar, converted to T
/// \return (a.x s, a.y s, a.z s)
template <class T> constexpr vec3<T> operator*(const vec3<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.x * s, a.y * s, a.z * s};
}
/// The quotient a / s, component by component (the scalar converts to T, as for s * a).
/// \param a the vector
/// \param s the divisor, converted to T
/// \return (a.x / s, a.y / s, a.z / s)
template <class T> constexpr vec3<T> operator/(const vec3<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.x / s, a.y / s, a.z / s};
}
/// Adds b to a: a = a + b.
/// \param a the vector to update
/// \param b the vector to add
/// \return a
template <class T> constexpr vec3<T>& operator+=(vec3<T>& a, const vec3<T>& b) noexcept { return a = a + b; }
/// Subtracts b from a: a = a - b.
/// \param a the vector to update
/// \param b the vector to subtract
/// \return a
template <class T> constexpr vec3<T>& operator-=(vec3<T>& a, const vec3<T>& b) noexcept { return a = a - b; }
/// Scales a: a = a * s.
/// \param a the vector to update
/// \param s the scalar, converted to T
/// \return a
template <class T> constexpr vec3<T>& operator*=(vec3<T>& a, detail::type_identity_t<T> s) noexcept { return a = a * s; }
/// Divides a: a = a / s.
/// \param a the vector to update
/// \param s the divisor, converted to T
/// \return a
template <class T> constexpr vec3<T>& operator/=(vec3<T>& a, detail::type_identity_t<T> s) noexcept { return a = a / s; }
/// Exact component-wise comparison (NaN compares unequal).
/// \param a,b the vectors
/// \return true when a.x == b.x, a.y == b.y and a.z == b.z
template <class T> constexpr bool operator==(const vec3<T>& a, const vec3<T>& b) noexcept {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
/// The negation of a == b (so true when either has a NaN component).
/// \param a,b the vectors
/// \return !(a == b)
template <class T> constexpr bool operator!=(const vec3<T>& a, const vec3<T>& b) noexcept { return !(a == b); }

/// The dot product a.x b.x + a.y b.y + a.z b.z.
/// \param a,b the vectors
/// \return a . b
template <class T> constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Right-handed cross product a x b.
/// \param a,b the vectors
/// \return (a.y b.z - a.z b.y, a.z b.x - a.x b.z, a.x b.y - a.y b.x)
template <class T> constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// Euclidean length sqrt(x^2 + y^2 + z^2). Not overflow-protected: |v| must stay below sqrt(max of T).
/// \param a the vector
/// \return |a|
template <class T> inline T norm(const vec3<T>& a) noexcept { return std::sqrt(dot(a, a)); }

/// a / |a|. A zero vector gives NaN components (0 * inf), never a silent default direction. When
/// |a|^2 over- or underflows (components beyond ~sqrt(max of T), or |a|^2 below min 2^p, p the
/// significand bits: 2^-102 float, 2^-969 double, detail::square_floor) a is scaled by its largest
/// component first, so any finite non-zero a gives a unit vector (never 0 or infinity), also where
/// FTZ / DAZ flush subnormal squares to zero (-ffast-math). Tested: tests/vector_test.cpp
/// (`Vector.Normalize*`), tests/robustness_core_test.cpp (RobustCore.VectorNormalizeZeroNaNHugeTiny).
/// \param a the vector, any value
/// \return the unit vector a / |a|; NaN components for a zero a or a NaN or infinite component
template <class T> inline vec3<T> normalize(const vec3<T>& a) noexcept;

// ---- vec4 ----------------------------------------------------------------------------------------
/// The component-wise sum a + b.
/// \param a,b the vectors
/// \return a + b
template <class T> constexpr vec4<T> operator+(const vec4<T>& a, const vec4<T>& b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
/// The component-wise difference a - b.
/// \param a,b the vectors
/// \return a - b
template <class T> constexpr vec4<T> operator-(const vec4<T>& a, const vec4<T>& b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
/// The negated vector -a.
/// \param a the vector
/// \return (-a.x, -a.y, -a.z, -a.w)
template <class T> constexpr vec4<T> operator-(const vec4<T>& a) noexcept { return {-a.x, -a.y, -a.z, -a.w}; }
/// The product s a of a scalar and a vector, the scalar converted to the vector's T (as for vec3).
/// \param s the scalar, converted to T
/// \param a the vector
/// \return (s a.x, s a.y, s a.z, s a.w)
template <class T> constexpr vec4<T> operator*(detail::type_identity_t<T> s, const vec4<T>& a) noexcept {
  return {s * a.x, s * a.y, s * a.z, s * a.w};
}
/// The product a s of a vector and a scalar, the scalar converted to the vector's T.
/// \param a the vector
/// \param s the scalar, converted to T
/// \return (a.x s, a.y s, a.z s, a.w s)
template <class T> constexpr vec4<T> operator*(const vec4<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.x * s, a.y * s, a.z * s, a.w * s};
}
/// The quotient a / s, component by component, the scalar converted to the vector's T.
/// \param a the vector
/// \param s the divisor, converted to T
/// \return (a.x / s, a.y / s, a.z / s, a.w / s)
template <class T> constexpr vec4<T> operator/(const vec4<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.x / s, a.y / s, a.z / s, a.w / s};
}
/// Exact component-wise comparison (NaN compares unequal).
/// \param a,b the vectors
/// \return true when all four pairs of components are equal
template <class T> constexpr bool operator==(const vec4<T>& a, const vec4<T>& b) noexcept {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
/// The negation of a == b (so true when either has a NaN component).
/// \param a,b the vectors
/// \return !(a == b)
template <class T> constexpr bool operator!=(const vec4<T>& a, const vec4<T>& b) noexcept { return !(a == b); }

/// The dot product a.x b.x + a.y b.y + a.z b.z + a.w b.w.
/// \param a,b the vectors
/// \return a . b
template <class T> constexpr T dot(const vec4<T>& a, const vec4<T>& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
/// Euclidean length sqrt(x^2 + y^2 + z^2 + w^2). Not overflow-protected, as norm(vec3).
/// \param a the vector
/// \return |a|
template <class T> inline T norm(const vec4<T>& a) noexcept { return std::sqrt(dot(a, a)); }
/// a / |a|, with the same zero (NaN) and over- / underflow (scaled) behaviour as the vec3 normalize.
/// \param a the vector, any value
/// \return the unit vector a / |a|; NaN components for a zero a or a NaN or infinite component
template <class T> inline vec4<T> normalize(const vec4<T>& a) noexcept;

// ---- precision conversion and arrays -------------------------------------------------------------

/// The vector with every component converted to U: `orient::cast<double>(v)`, `cast<float>(v)`. The
/// aggregates have no converting constructors (one would end their aggregate initialisation), so
/// a change of precision is this explicit function. Widening (float -> double -> long double) is
/// exact. Narrowing rounds each component once, to nearest (IEEE 754 conversion): relative error
/// <= `eps_v<U>` / 2 per component (absolute <= `eps_v<U>` / 4 for |component| < 1); a finite value
/// beyond U's range becomes +-inf, one below it a subnormal or zero (flushed to zero where FTZ is
/// on, -ffast-math); NaN stays NaN. The other value types have the same function (quaternion.hpp,
/// matrix.hpp, euler.hpp, exp_log.hpp, transform.hpp, rotation2d.hpp).
/// \param v the vector
/// \return `vec3<U>{U(v.x), U(v.y), U(v.z)}`
template <class U, class T> constexpr vec3<U> cast(const vec3<T>& v) noexcept {
  return {static_cast<U>(v.x), static_cast<U>(v.y), static_cast<U>(v.z)};
}
/// The vec4 with every component converted to U, with the rules of cast(vec3).
/// \param v the vector
/// \return `vec4<U>{U(v.x), U(v.y), U(v.z), U(v.w)}`
template <class U, class T> constexpr vec4<U> cast(const vec4<T>& v) noexcept {
  return {static_cast<U>(v.x), static_cast<U>(v.y), static_cast<U>(v.z), static_cast<U>(v.w)};
}

/// The vector (p[0], p[1], p[2]): from a `float[3]` / `double[3]`, a vertex buffer, glTF's
/// translation and scale arrays. p must point to 3 readable T (a null p is debug-asserted). Exact.
/// \param p a pointer to 3 consecutive T: x, y, z
/// \return `vec3<T>{p[0], p[1], p[2]}`
template <class T> constexpr vec3<T> load_xyz(const T* p) noexcept {
  ORIENT_ASSERT(p != nullptr, "load_xyz: null pointer");
  return {p[0], p[1], p[2]};
}
/// Writes v.x, v.y, v.z to p[0], p[1], p[2] (p must point to 3 writable T). Exact.
/// \param v the vector
/// \param p a pointer to 3 consecutive writable T
template <class T> constexpr void store_xyz(const vec3<T>& v, T* p) noexcept {
  ORIENT_ASSERT(p != nullptr, "store_xyz: null pointer");
  p[0] = v.x;
  p[1] = v.y;
  p[2] = v.z;
}

namespace detail {
/// The all-NaN vector: what functions return for input they cannot give a meaningful result for.
template <class T> constexpr vec3<T> nan_vec3() noexcept {
  return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
}
/// a x b with each component a b - c d by Kahan's difference of products when the target has FMA
/// (w = c d, e = fma(-c, d, w) its exact rounding error, result fma(a, b, -w) + e; error <= 2 ulp,
/// Jeannerod, Louvet, Muller, "Further analysis of Kahan's algorithm for the accurate computation
/// of 2x2 determinants", Math. Comp. 82, 2013), and the plain formula without FMA. Why: with FMA,
/// GCC contracts the plain a y b z - a z b y into fma(a y, b z, -(a z b y)), which is not zero for
/// parallel a, b (the rounding error of the second product survives); Kahan's form is exactly
/// zero for b = s a with s a power of two, as in the plain formula without FMA.
template <class T> inline vec3<T> cross_fma_safe(const vec3<T>& a, const vec3<T>& b) noexcept {
#if ORIENT_HAS_FMA
  const auto diff = [](T p, T q, T r, T t) {
    const T w = r * t;
    const T e = std::fma(-r, t, w);
    return std::fma(p, q, -w) + e;
  };
  return {diff(a.y, b.z, a.z, b.y), diff(a.z, b.x, a.x, b.z), diff(a.x, b.y, a.y, b.x)};
#else
  return cross(a, b);
#endif
}
/// Whether every component of v is finite (bit classification: the same in every floating-point mode).
template <class T> inline bool all_finite(const vec3<T>& v) noexcept {
  return is_finite(v.x) && is_finite(v.y) && is_finite(v.z);
}

/// The smallest squared length used without rescaling: min 2^p (p the significand bits; float
/// 2^-102, double 2^-969; min / eps * 2, exact). Above it a component's square that is subnormal is
/// below an ulp of the sum, so flushing it to zero (FTZ / DAZ, which -ffast-math start-up code sets)
/// changes nothing; with min itself as the bound, float (2^-63, 2^-64, 0) lost its second square
/// under g++ -ffast-math and normalize gave a vector 1.3e6 eps off unit
/// (RobustCore.NormalizeWhereSquaresFlushToZero).
template <class T> inline constexpr T square_floor = (std::numeric_limits<T>::min)() / std::numeric_limits<T>::epsilon() * T(2);

/// True when a squared length n2 is in [square_floor, inf): the condition for a / sqrt(n2)
/// without scaling (not zero, not subnormal or nearly so, not infinite, not NaN). Where the
/// compiler may assume finite values (-ffinite-math-only) the test is on the bits of |n2| (in
/// [bits(square_floor), bits(inf)) exactly for those numbers): n2 <= max would fold to true, and a |a|^2 that overflowed to infinity
/// for finite a would give 0 instead of the unit vector; and GCC's fast-math rewrites
/// 4 s^2 >= min into s^2 >= min / 4, a subnormal constant that DAZ reads as zero. The IEEE build
/// keeps the comparisons (the same answer).
template <class T> inline bool normal_square_length(T n2) noexcept {
#if ORIENT_FINITE_MATH_ONLY
  if constexpr (std::is_same<T, long double>::value) {  // x87 or binary128: no DAZ there
    return n2 >= square_floor<T> && detail::is_finite(n2);
  } else {
    const auto b = detail::bits_of_value(n2) & (detail::bits_of_value(-T(0)) - 1u);  // |n2|
    return b >= detail::bits_of_value(square_floor<T>) && b < detail::bits_of_value(std::numeric_limits<T>::infinity());
  }
#else
  return n2 >= square_floor<T> && n2 <= (std::numeric_limits<T>::max)();
#endif
}
/// a / |a| computed as (a / m) / |a / m| with m the largest |component|, for |a|^2 outside the
/// normal range of T (over- or underflowing squares). Zero gives 0/0 = NaN, infinity inf/inf = NaN.
/// Out of line (ORIENT_NOINLINE): a call keeps this rarely taken branch a branch. Inlined, GCC's
/// -ffast-math if-converts it and computes it for every input: normalize 2.3x slower.
template <class V> ORIENT_NOINLINE V normalize_scaled(const V& a) noexcept {
  using T = typename V::value_type;
  T m = T(0);
  for (std::size_t i = 0; i < sizeof(V) / sizeof(T); ++i) m = std::fmax(m, std::abs(a[i]));
  const V p = a / m;
  return p * (T(1) / std::sqrt(dot(p, p)));
}
}  // namespace detail

// Definitions of the functions declared above.

template <class T> inline vec3<T> normalize(const vec3<T>& a) noexcept {
  const T n2 = dot(a, a);
  if (!detail::normal_square_length(n2)) return detail::normalize_scaled(a);
  return a * (T(1) / std::sqrt(n2));
}

template <class T> inline vec4<T> normalize(const vec4<T>& a) noexcept {
  const T n2 = dot(a, a);
  if (!detail::normal_square_length(n2)) return detail::normalize_scaled(a);
  return a * (T(1) / std::sqrt(n2));
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
