// orient: Hamilton quaternions and their algebra.
//
// Convention (docs/conventions.md): q = w + x i + y j + z k with i^2 = j^2 = k^2 = ijk = -1.
// A unit quaternion acts on column vectors as the active rotation v' = q v q*, right-handed, and
// q * p means "apply p, then q", the same order as the matrix product R(q) R(p).
// q and -q are the same rotation: compare rotations with same_rotation() or angle_between(), not ==.
// Bad input (docs/robustness.md): NaN in gives NaN out; a zero quaternion gives NaN wherever a
// direction is needed (normalize, inverse, rotate); normalize() rescales components whose squares
// over- or underflow; validate untrusted quaternions with checked_unit() / checked_normalize().
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "vector.hpp"

namespace orient {

template <class T> struct quat {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using value_type = T;
  T w, x, y, z;

  /// The identity rotation 1 + 0i + 0j + 0k.
  static constexpr quat identity() noexcept { return {T(1), T(0), T(0), T(0)}; }
  /// The vector (imaginary) part (x, y, z).
  constexpr vec3<T> vec() const noexcept { return {x, y, z}; }
};

/// Builds w + v from a scalar and a vector part.
template <class T> constexpr quat<T> make_quat(T w, const vec3<T>& v) noexcept { return {w, v.x, v.y, v.z}; }

namespace detail {
/// The all-NaN quaternion: what functions return for input they cannot give a meaningful result
/// for (never a zero quaternion or an identity that could pass for a valid rotation).
template <class T> constexpr quat<T> nan_quat() noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  return {nan, nan, nan, nan};
}
}  // namespace detail

template <class T> constexpr quat<T> operator+(const quat<T>& a, const quat<T>& b) noexcept {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T> constexpr quat<T> operator-(const quat<T>& a, const quat<T>& b) noexcept {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T> constexpr quat<T> operator-(const quat<T>& a) noexcept { return {-a.w, -a.x, -a.y, -a.z}; }
template <class T> constexpr quat<T> operator*(T s, const quat<T>& a) noexcept { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
template <class T> constexpr quat<T> operator*(const quat<T>& a, T s) noexcept { return {a.w * s, a.x * s, a.y * s, a.z * s}; }
template <class T> constexpr quat<T> operator/(const quat<T>& a, T s) noexcept { return {a.w / s, a.x / s, a.y / s, a.z / s}; }

/// Hamilton product (a.w + a.v)(b.w + b.v) = (a.w b.w - a.v.b.v) + (a.w b.v + b.w a.v + a.v x b.v):
/// the rotation "b, then a". Not commutative.
/// Each component is four products summed left to right, in one pattern for x, y, z alike, the
/// order of that formula: a.w b_i + a_i b.w + (a.v x b.v)_i. Any order of four products has the
/// same worst-case rounding, but the order decides the code GCC 12 makes of it: the earlier
/// row-by-row order (signs and operand order mixed per component) gave poor float code. ns/op,
/// A/B in one binary, old -> new: orient_bench's harness f32 0.86 -> 0.53 at -O3 -march=native,
/// 2.35 -> 1.43 at -O2; page-aligned arrays (8 placements of the output, median) f32 0.33 -> 0.30,
/// f64 0.72 -> 0.66 at -O3 -march=native, f32 2.42 -> 1.41 at -O2; f64 at -O2 unchanged (2.4).
template <class T> constexpr quat<T> operator*(const quat<T>& a, const quat<T>& b) noexcept {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z, a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x};
}

template <class T> constexpr quat<T>& operator+=(quat<T>& a, const quat<T>& b) noexcept { return a = a + b; }
template <class T> constexpr quat<T>& operator-=(quat<T>& a, const quat<T>& b) noexcept { return a = a - b; }
template <class T> constexpr quat<T>& operator*=(quat<T>& a, const quat<T>& b) noexcept { return a = a * b; }
template <class T> constexpr quat<T>& operator*=(quat<T>& a, T s) noexcept { return a = a * s; }
template <class T> constexpr quat<T>& operator/=(quat<T>& a, T s) noexcept { return a = a / s; }

/// Exact component-wise equality. q == -q is false although both are the same rotation: use
/// same_rotation() to compare rotations.
template <class T> constexpr bool operator==(const quat<T>& a, const quat<T>& b) noexcept {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}
template <class T> constexpr bool operator!=(const quat<T>& a, const quat<T>& b) noexcept { return !(a == b); }

/// Four-dimensional dot product a.w b.w + a.x b.x + a.y b.y + a.z b.z; for unit quaternions
/// |dot| = cos of half the rotation angle between them.
template <class T> constexpr T dot(const quat<T>& a, const quat<T>& b) noexcept {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
/// |q|^2.
template <class T> constexpr T norm_squared(const quat<T>& q) noexcept { return dot(q, q); }
/// |q| = sqrt(w^2 + x^2 + y^2 + z^2). Not overflow-protected: components must stay below sqrt(max of T)/2.
template <class T> inline T norm(const quat<T>& q) noexcept { return std::sqrt(dot(q, q)); }

namespace detail {
/// normalize() for |q|^2 outside the normal range [min, max] of T: q is first divided by its largest
/// |component| m (exact for m a power of two, else one rounding per component), so that |q/m|^2 is in
/// [1, 4]. A zero q gives 0/0 = NaN, an infinite component inf/inf = NaN, NaN stays NaN (fmax
/// ignores NaN, but NaN / m is NaN and so is the norm).
template <class T> inline quat<T> normalize_scaled(const quat<T>& q) noexcept {
  const T m = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
  const quat<T> p = q / m;
  return p * (T(1) / std::sqrt(dot(p, p)));
}
}  // namespace detail

/// q / |q|. Result unit to 1.5 eps (one rounded reciprocal square root, four products).
/// A zero quaternion gives NaN (0 * inf), never a silent identity; validate with checked_normalize().
/// When |q|^2 over- or underflows (components beyond ~sqrt(max of T) / 2 = 9e18 float, 6.7e153
/// double, or all below ~sqrt(min of T) = 1.1e-19 float, 1.5e-154 double), q is scaled by its
/// largest component first (detail::normalize_scaled, a rarely taken branch), so every finite non-zero q gives a
/// unit result, never 0 (overflow) or infinity (underflow). tests/robustness_quaternion_test.cpp.
template <class T> inline quat<T> normalize(const quat<T>& q) noexcept {
  const T n2 = dot(q, q);
  if (!(n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max())) return detail::normalize_scaled(q);
  return q * (T(1) / std::sqrt(n2));
}

/// One cheap Newton step towards unit length, for long chains of products (q = q * dq) that drift:
///   renormalize(q) = q (3 - |q|^2) / 2  when ||q|^2 - 1| > 2 eps,  else q itself (bit for bit).
/// With |q|^2 = 1 + d the result has |.|^2 = (1 + d)(1 - d/2)^2 = 1 - 3 d^2 / 4 + d^3 / 4: the defect
/// is squared, so one step suffices for |d| up to ~sqrt(eps), plus ~2 eps of rounding. No square root,
/// no division. For |d| >= 1 it does not converge (|q|^2 >= 3 gives a zero or negated q): use
/// normalize() for quaternions that are not already nearly unit. Measured in tests/drift_test.cpp:
/// applied after every one of 10^6 products |q| - 1 stays within 2 eps (docs/robustness.md).
template <class T> constexpr quat<T> renormalize(const quat<T>& q) noexcept {
  const T n2 = dot(q, q);
  const T d = n2 - T(1);
  if (d <= T(2) * eps_v<T> && d >= -T(2) * eps_v<T>) return q;
  return q * ((T(3) - n2) / T(2));
}

namespace detail {
/// The debug-assertion test of a unit-quaternion precondition: true unless ||q|^2 - 1| exceeds
/// assert_unit_tolerance (64 eps); NaN passes (NaN in, NaN out is documented, not a violation).
template <class T> constexpr bool unit_or_nan(const quat<T>& q) noexcept {
  const T d = dot(q, q) - T(1);
  return !(d > assert_unit_tolerance<T> || d < -assert_unit_tolerance<T>);
}
}  // namespace detail

/// q* = w - xi - yj - zk; the inverse rotation for a unit q. Exact.
template <class T> constexpr quat<T> conjugate(const quat<T>& q) noexcept { return {q.w, -q.x, -q.y, -q.z}; }

/// q^-1 = q* / |q|^2, for any non-zero q (a zero q gives NaN). For unit q prefer conjugate(), which is exact.
template <class T> constexpr quat<T> inverse(const quat<T>& q) noexcept { return conjugate(q) / norm_squared(q); }

/// The representative of q's rotation with w >= 0 (and, when w == 0, with the first nonzero of
/// x, y, z positive), so that q and -q map to one quaternion. Exact.
template <class T> constexpr quat<T> canonical(const quat<T>& q) noexcept {
  const T lead = q.w != T(0) ? q.w : (q.x != T(0) ? q.x : (q.y != T(0) ? q.y : q.z));
  return lead < T(0) ? -q : q;
}

/// Rotates v by the unit quaternion q without building a matrix:
///   t = s (u x v),  v' = v + w t + u x t,   with u = (x, y, z) and s = 2 / |q|^2,
/// which is q v q^-1 exactly in real arithmetic for any non-zero q (the 2/|q|^2 factor corrects a
/// q a few eps off unit length at no extra cost). Measured error <= 5 eps relative to |v| for q unit
/// to 2 eps (docs/accuracy.md).
/// s is applied to u x v first, not last: the form v + s (w c + u x c), c = u x v, measured 5-10%
/// faster (the division overlaps the cross products), but for a tiny non-unit q and a subnormal v
/// the second cross product underflows to 0 and s = 2 / |q|^2 cannot restore it: q = (0, 1.3e-10,
/// 0, 0), v = (0, 6.9e-310, 0) gave v instead of -v (fuzz/fuzz_rotate). Here t = s (u x v) ~ |v| / |q|
/// keeps the second product above the underflow threshold.
template <class T> constexpr vec3<T> rotate(const quat<T>& q, const vec3<T>& v) noexcept {
  const vec3<T> u{q.x, q.y, q.z};
  const T s = T(2) / norm_squared(q);
  const vec3<T> t = s * cross(u, v);
  return v + q.w * t + cross(u, t);
}

namespace detail {
/// The type angle_between computes in: double for float (at no cost in accuracy bookkeeping, see
/// there), else T itself.
template <class T> struct angle_work { using type = T; };
template <> struct angle_work<float> { using type = double; };
}  // namespace detail

/// The rotation angle of q^-1 p, in [0, pi], by Kahan's chord formula
///   angle = 4 atan2(|q - s p|, |q + s p|),  s = sign(q . p),
/// which is well conditioned at every angle, unlike 2 acos(|q . p|) (error ~sqrt(eps) near 0).
/// Inputs that are unit only to a few eps make |q - s p| pick up the length mismatch
/// (|q|^2 - |p|^2) / |q + s p| along q + s p; below angles of ~sqrt(eps) that radial part swamps
/// the chord (in float it is ~1e-7 next to a chord of 5e-9 at 1e-8 rad). It is removed by
/// projecting the difference d onto the complement of the sum s, d - (d.s / s.s) s, which leaves
/// the chord of the normalised inputs up to a relative O(eps^2). The projection's own rounding is
/// eps |d| absolute, i.e. relative eps * (length mismatch / angle): negligible for double at 1e-8,
/// but not for float, which is therefore computed in double (float inputs are exact in double).
/// For q, p unit to a few eps: <= 4 eps relative error for angles 1e-8 .. pi (docs/accuracy.md).
/// A zero quaternion is no rotation: angle NaN, so same_rotation(0, p) is false (the chord formula
/// alone would give 0 against any p; found by fuzz/fuzz_quaternion). NaN or infinity in: NaN.
template <class T> inline T angle_between(const quat<T>& q, const quat<T>& p) noexcept {
  using W = typename detail::angle_work<T>::type;
  if (q == quat<T>{} || p == quat<T>{}) return std::numeric_limits<T>::quiet_NaN();
  const quat<W> a{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  const W sign = dot(q, p) < T(0) ? W(-1) : W(1);
  const quat<W> b{sign * static_cast<W>(p.w), sign * static_cast<W>(p.x), sign * static_cast<W>(p.y), sign * static_cast<W>(p.z)};
  const quat<W> d = a - b, s = a + b;
  const W s2 = dot(s, s);
  const quat<W> chord = d - (dot(d, s) / s2) * s;
  return static_cast<T>(W(4) * std::atan2(norm(chord), std::sqrt(s2)));
}

/// True when q and p describe the same rotation to within `tolerance` radians of rotation angle
/// (q and -q are the same rotation). The default tolerance, 8 eps, covers two results each
/// within the library's 4-eps contract.
template <class T> inline bool same_rotation(const quat<T>& q, const quat<T>& p, T tolerance = T(8) * eps_v<T>) noexcept {
  return angle_between(q, p) <= tolerance;
}

/// q / |q|, refusing what normalize() would turn into NaN: not_finite for a NaN or infinite
/// component, zero_norm for the zero quaternion. A q whose |q|^2 overflows or underflows is first
/// scaled by its largest component, so every other finite, non-zero q is normalised accurately.
template <class T> inline checked<quat<T>> checked_normalize(const quat<T>& q) noexcept {
  const quat<T> bad = detail::nan_quat<T>();
  if (!(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z))) return {bad, status::not_finite};
  const T n2 = norm_squared(q);
  if (std::isfinite(n2) && n2 >= std::numeric_limits<T>::min()) return {normalize(q), status::ok};
  const T m = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
  if (m == T(0)) return {bad, status::zero_norm};
  return {normalize(q / m), status::ok};
}

/// Validates q as a unit quaternion without changing it: not_finite for a NaN or infinite
/// component, zero_norm for the zero quaternion (|q|^2 == 0, also when the squares underflow),
/// not_unit when ||q|^2 - 1| > tolerance. The default tolerance, 64 eps of |q|^2 (32 eps of |q|),
/// accepts every output of orient (each unit to <= 4 eps) and products of a few dozen of them, and
/// refuses data that was never normalised. On success value is q itself (bit for bit).
template <class T> inline checked<quat<T>> checked_unit(const quat<T>& q, T tolerance = T(64) * eps_v<T>) noexcept {
  if (!(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)))
    return {detail::nan_quat<T>(), status::not_finite};
  const T n2 = norm_squared(q);
  if (n2 == T(0)) return {detail::nan_quat<T>(), status::zero_norm};
  if (!(std::abs(n2 - T(1)) <= tolerance)) return {detail::nan_quat<T>(), status::not_unit};
  return {q, status::ok};
}

}  // namespace orient
