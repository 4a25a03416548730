// High-precision reference for orient's accuracy tests and the accuracy-table tool.
//
// Everything here is computed in 113-bit binary floating point (boost::multiprecision's
// cpp_bin_float_quad, portable across g++ and clang++): 2^-112 ~ 1.9e-34, i.e. 49 bits more than
// long double and 60 more than double, so the reference's own error is negligible against the
// errors we measure (we report them to two digits in units of eps of the tested type).
//
// `ref::real` wraps that type behind out-of-line operations compiled once, in mp.cpp (the
// orient_reference library), for two reasons:
// - Build time: Boost.Multiprecision's templates cost about 10 s of g++ -O2 and 25 s of clang-tidy
//   in every translation unit that included them, ~20 test and tool sources; they are now
//   compiled once.
// - Floating-point mode: mp.cpp is always compiled with IEEE semantics (-fno-fast-math), so the
//   reference is the same in a -ffast-math test build as in the default one, and a program that
//   mixes IEEE and fast-math translation units has one definition of each reference operation.
// Conversions from float, double, long double and integers are exact; conversions back round
// once, to nearest (static_cast<T>), as Boost's do.
//
// Conventions are orient's (docs/conventions.md): Hamilton quaternions acting as v' = q v q*,
// column vectors, m[row][col].
#pragma once

#include <orient/orient.hpp>

#include <algorithm>
#include <cstddef>
#include <iosfwd>
#include <limits>
#include <type_traits>

namespace ref {

// The arithmetic lives in its own namespace so that its functions (sin, sqrt, ...) are found for
// `real` arguments by argument-dependent lookup only: an unqualified sin(double) in namespace ref
// must not silently become a 113-bit sin.
namespace mp {

class real {
 public:
  real() noexcept;
  /// Exact from any arithmetic type except bool (every float, double, long double and 64-bit
  /// integer is a 113-bit value).
  /// Implicit, as the wrapped type's is: the reference formulas mix it with literals (1 - 2 * x).
  template <class A, std::enable_if_t<std::is_arithmetic_v<A> && !std::is_same_v<A, bool>, int> = 0>
  // cppcheck-suppress noExplicitConstructor
  real(A value) noexcept : real(from_arithmetic(value)) {}
  /// Parses a decimal string, rounding to nearest.
  explicit real(const char* decimal);
  real(const real& other) noexcept;
  real& operator=(const real& other) noexcept;
  ~real() = default;  // the wrapped type is trivially destructible (checked in mp.cpp)

  /// Rounds once, to nearest.
  explicit operator float() const;
  explicit operator double() const;
  explicit operator long double() const;
  /// Truncates toward zero (the value must fit).
  explicit operator long long() const;
  explicit operator int() const { return static_cast<int>(static_cast<long long>(*this)); }

  real& operator+=(const real& b);
  real& operator-=(const real& b);
  real& operator*=(const real& b);
  real& operator/=(const real& b);

 private:
  friend struct access;
  struct uninitialised {};
  // The storage is constructed by the caller (mp.cpp, access::make), with placement new.
  // cppcheck-suppress uninitMemberVarPrivate
  explicit real(uninitialised /*unused*/) noexcept {}
  template <class A> static real from_arithmetic(A value) {
    if constexpr (std::is_floating_point_v<A>)
      return from_long_double(static_cast<long double>(value));
    else if constexpr (std::is_signed_v<A>)
      return from_long_long(static_cast<long long>(value));
    else
      return from_unsigned_long_long(static_cast<unsigned long long>(value));
  }
  static real from_long_double(long double value) noexcept;
  static real from_long_long(long long value) noexcept;
  static real from_unsigned_long_long(unsigned long long value) noexcept;

  alignas(16) unsigned char storage_[32];  // a cpp_bin_float_quad (size and alignment checked in mp.cpp)
};

real operator+(const real& a, const real& b);
real operator-(const real& a, const real& b);
real operator*(const real& a, const real& b);
real operator/(const real& a, const real& b);
real operator-(const real& a);
inline real operator+(const real& a) { return a; }
bool operator==(const real& a, const real& b);
bool operator<(const real& a, const real& b);
inline bool operator!=(const real& a, const real& b) { return !(a == b); }
inline bool operator>(const real& a, const real& b) { return b < a; }
// NaN compares false with everything, so <= is not !(b < a).
inline bool operator<=(const real& a, const real& b) { return a < b || a == b; }
inline bool operator>=(const real& a, const real& b) { return b < a || a == b; }
/// The value to 36 significant digits (enough to round-trip 113 bits).
std::ostream& operator<<(std::ostream& out, const real& x);

// <cmath>'s functions, correctly rounded or within an ulp or two of 113 bits (Boost's).
real abs(const real& x);
real fabs(const real& x);
real sqrt(const real& x);
real cbrt(const real& x);
real sin(const real& x);
real cos(const real& x);
real tan(const real& x);
real asin(const real& x);
real acos(const real& x);
real atan(const real& x);
real atan2(const real& y, const real& x);
real exp(const real& x);
real log(const real& x);
real log2(const real& x);
real log10(const real& x);
real pow(const real& x, const real& y);
real hypot(const real& x, const real& y);
real floor(const real& x);
real ceil(const real& x);
real trunc(const real& x);
real round(const real& x);
real fmod(const real& x, const real& y);
real ldexp(const real& x, int e);
real frexp(const real& x, int* e);
real copysign(const real& x, const real& y);
bool signbit(const real& x);
bool isnan(const real& x);
bool isinf(const real& x);
bool isfinite(const real& x);

}  // namespace mp

using mp::real;

struct vec3 {
  real x, y, z;
};
struct quat {
  real w, x, y, z;
};
// clang-tidy 14 reports the implicit copy of the array member as a reserved identifier (__i0).
struct mat3 {    // NOLINT(bugprone-reserved-identifier)
  real m[3][3];  // m[row][col]
};

// ---- conversion from / to orient types (exact: every float, double and long double is a real) ----
template <class T> vec3 from(const orient::vec3<T>& v) { return {real(v.x), real(v.y), real(v.z)}; }
template <class T> quat from(const orient::quat<T>& q) { return {real(q.w), real(q.x), real(q.y), real(q.z)}; }
template <class T> mat3 from(const orient::mat3<T>& a) {
  mat3 r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r.m[i][j] = real(a(i, j));
  return r;
}
/// Rounds to T (once per component): for building T-valued inputs that are as exact as T allows.
template <class T> orient::quat<T> to(const quat& q) {
  return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}
template <class T> orient::vec3<T> to(const vec3& v) { return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)}; }
template <class T> orient::mat3<T> to(const mat3& a) {
  orient::mat3<T> r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = static_cast<T>(a.m[i][j]);
  return r;
}

// ---- vector and quaternion arithmetic ------------------------------------------------------------
inline real dot(const vec3& a, const vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline vec3 cross(const vec3& a, const vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline vec3 operator+(const vec3& a, const vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(const vec3& a, const vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(const real& s, const vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline real norm(const vec3& a) { return sqrt(dot(a, a)); }
inline vec3 normalize(const vec3& a) { return (real(1) / norm(a)) * a; }

inline real dot(const quat& a, const quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline real norm(const quat& q) { return sqrt(dot(q, q)); }
inline quat operator*(const real& s, const quat& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
inline quat operator+(const quat& a, const quat& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline quat operator-(const quat& a, const quat& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
inline quat operator-(const quat& a) { return {-a.w, -a.x, -a.y, -a.z}; }
inline quat operator*(const quat& a, const quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline quat conjugate(const quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline quat normalize(const quat& q) { return (real(1) / norm(q)) * q; }

/// The unit quaternion of the rotation by `angle` about the unit `axis`.
inline quat from_axis_angle(const vec3& axis, const real& angle) {
  const vec3 n = normalize(axis);
  const real s = sin(angle / 2);
  return {cos(angle / 2), s * n.x, s * n.y, s * n.z};
}

/// The exact rotation of v by q / |q| (q need not be unit: this is the rotation q represents).
inline vec3 rotate(const quat& q, const vec3& v) {
  const quat u = normalize(q);
  const quat p = u * quat{real(0), v.x, v.y, v.z} * conjugate(u);
  return {p.x, p.y, p.z};
}

/// The exact rotation matrix of q / |q|.
inline mat3 to_mat3(const quat& q) {
  const quat u = normalize(q);
  const real w = u.w, x = u.x, y = u.y, z = u.z;
  mat3 r;
  r.m[0][0] = 1 - 2 * (y * y + z * z);
  r.m[0][1] = 2 * (x * y - w * z);
  r.m[0][2] = 2 * (x * z + w * y);
  r.m[1][0] = 2 * (x * y + w * z);
  r.m[1][1] = 1 - 2 * (x * x + z * z);
  r.m[1][2] = 2 * (y * z - w * x);
  r.m[2][0] = 2 * (x * z - w * y);
  r.m[2][1] = 2 * (y * z + w * x);
  r.m[2][2] = 1 - 2 * (x * x + y * y);
  return r;
}

inline mat3 mul(const mat3& a, const mat3& b) {
  mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}
inline mat3 transpose(const mat3& a) {
  mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}
inline real determinant(const mat3& a) {
  return a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) -
         a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
         a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
}
inline mat3 inverse(const mat3& a) {
  const real d = determinant(a);
  mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      // cofactor of (j, i) / det
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      r.m[i][j] = (a.m[r0][c0] * a.m[r1][c1] - a.m[r0][c1] * a.m[r1][c0]) / d;
    }
  return r;
}

/// The rotation nearest to `a` in the Frobenius norm (orthogonal polar factor; det a > 0), by
/// Newton's iteration X <- (X + X^-T) / 2 carried to full 113-bit precision.
inline mat3 nearest_rotation(const mat3& a) {
  mat3 x = a;
  for (int step = 0; step < 100; ++step) {
    const mat3 xit = transpose(inverse(x));
    real change = 0;
    mat3 next;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        next.m[i][j] = (x.m[i][j] + xit.m[i][j]) / 2;
        change = std::max(change, real(abs(next.m[i][j] - x.m[i][j])));
      }
    x = next;
    if (change < real(1e-32)) break;
  }
  return x;
}

/// The unit quaternion (w >= 0) of an exact rotation matrix, largest-of-four with column
/// normalisation; in 113-bit arithmetic this is exact to ~1e-33.
inline quat to_quat(const mat3& r) {
  const real tr = r.m[0][0] + r.m[1][1] + r.m[2][2];
  quat c;
  if (tr >= r.m[0][0] && tr >= r.m[1][1] && tr >= r.m[2][2])
    c = {1 + tr, r.m[2][1] - r.m[1][2], r.m[0][2] - r.m[2][0], r.m[1][0] - r.m[0][1]};
  else if (r.m[0][0] >= r.m[1][1] && r.m[0][0] >= r.m[2][2])
    c = {r.m[2][1] - r.m[1][2], 1 + r.m[0][0] - r.m[1][1] - r.m[2][2], r.m[1][0] + r.m[0][1], r.m[0][2] + r.m[2][0]};
  else if (r.m[1][1] >= r.m[2][2])
    c = {r.m[0][2] - r.m[2][0], r.m[1][0] + r.m[0][1], 1 - r.m[0][0] + r.m[1][1] - r.m[2][2], r.m[2][1] + r.m[1][2]};
  else
    c = {r.m[1][0] - r.m[0][1], r.m[0][2] + r.m[2][0], r.m[2][1] + r.m[1][2], 1 - r.m[0][0] - r.m[1][1] + r.m[2][2]};
  c = normalize(c);
  return c.w < 0 ? -c : c;
}

/// The rotation angle (radians, in [0, pi]) between the rotations q / |q| and p / |p|, by the
/// chord formula 4 atan2(|u - s v|, |u + s v|) evaluated in 113-bit arithmetic.
inline real rotation_angle(const quat& q, const quat& p) {
  const quat u = normalize(q);
  quat v = normalize(p);
  if (dot(u, v) < 0) v = -v;
  return 4 * atan2(norm(u - v), norm(u + v));
}

/// | |q| - 1 |, how far q is from unit length.
inline real unit_defect(const quat& q) { return abs(norm(q) - 1); }

/// An error expressed in units of T's machine epsilon, as a double for reporting.
template <class T> inline double in_eps(const real& error) {
  return static_cast<double>(error / real(std::numeric_limits<T>::epsilon()));
}

/// pi to 113 bits (mp.cpp).
real pi();

}  // namespace ref
