// orient: Hamilton quaternions and their algebra.
//
// Convention (docs/conventions.md): q = w + x i + y j + z k with i^2 = j^2 = k^2 = ijk = -1.
// A unit quaternion acts on column vectors as the active rotation v' = q v q*, right-handed, and
// q * p means "apply p, then q", the same order as the matrix product R(q) R(p).
// q and -q are the same rotation: compare rotations with same_rotation() or angle_between(), not ==.
// Bad input (docs/robustness.md): NaN in gives NaN out; a zero quaternion gives NaN wherever a
// direction is needed (normalize, inverse, rotate, angle_between); components whose squares over-
// or underflow: normalize and angle_between rescale them (a rarely taken branch), inverse, rotate
// and to_mat3 (rotation_matrix.hpp) give NaN, never a silently wrong result; validate untrusted
// quaternions with checked_unit() / checked_normalize(), whose refusals classify by bits and so
// hold under -ffast-math too.
// Interop: cast<U>(q) changes the precision (explicit; the aggregate has no converting constructor),
// load_xyzw / store_xyzw read and write the x, y, z, w order of glTF, GPU buffers, GLM, Eigen,
// DirectXMath, Unity and Unreal (load_wxyz / store_wxyz orient's own member order). Scalar
// arguments (q * 2, 0.5 * q, checked_unit's tolerance) convert to q's T (detail::type_identity_t).
/// \file
/// Hamilton quaternions and their algebra: quat and its functions. quat's page has the overview
/// (convention, member order, interop, bad input).
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "vector.hpp"

namespace orient {

/// A quaternion q = w + x i + y j + z k (Hamilton's convention: i^2 = j^2 = k^2 = ijk = -1), stored
/// as the four T w, x, y, z, in that order.
///
/// A unit quaternion is a rotation (docs/conventions.md): it acts on column vectors as the active
/// rotation v' = `q v q*`, right-handed (rotate()), and `q * p` means "apply p, then q", the same
/// order as the matrix product R(q) R(p). q and -q are the same rotation: compare rotations with
/// same_rotation() or angle_between(), not ==.
///
/// `quat<T>{w, x, y, z}` is an aggregate: brace-initialised, trivially copyable, with no
/// constructors (`quat<T>{}` is the zero quaternion; the identity rotation is identity()). The
/// algebra is in quaternion.hpp: + - and scalar * / component-wise, the Hamilton product, exact ==,
/// dot(), norm(), normalize(), renormalize(), conjugate(), inverse(), canonical(), rotate(),
/// angle_between(), same_rotation() and the checked_normalize() / checked_unit() validations.
/// Interop: `cast<U>(q)` changes the precision (explicit; the aggregate has no converting
/// constructor), load_xyzw() / store_xyzw() read and write the x, y, z, w order of glTF, GPU
/// buffers, GLM, Eigen, DirectXMath, Unity and Unreal (load_wxyz() / store_wxyz() orient's own
/// member order). Scalar arguments (`q * 2`, `0.5 * q`, checked_unit()'s tolerance) convert to q's T.
///
/// Bad input (docs/robustness.md): NaN in gives NaN out; a zero quaternion gives NaN wherever a
/// direction is needed (normalize(), inverse(), rotate(), angle_between()); components whose
/// squares over- or underflow: normalize() and angle_between() rescale them (a rarely taken
/// branch), inverse(), rotate() and to_mat3() give NaN, never a silently wrong result; validate
/// untrusted quaternions with checked_unit() / checked_normalize(), whose refusals classify by bits
/// and so hold under -ffast-math too.
template <class T> struct quat {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The component type T (`typename Q::value_type` in generic code).
  using value_type = T;
  /// The scalar (real) part, stored first.
  T w, x, y, z;
  /// \var x
  /// The coefficient of i, the first component of the vector part vec().
  /// \var y
  /// The coefficient of j.
  /// \var z
  /// The coefficient of k.

  /// The identity rotation 1 + 0i + 0j + 0k.
  /// \return `quat{1, 0, 0, 0}`
  ORIENT_FORCE_INLINE static constexpr quat identity() noexcept { return {T(1), T(0), T(0), T(0)}; }
  /// The vector (imaginary) part (x, y, z).
  /// \return `vec3<T>{x, y, z}`
  ORIENT_FORCE_INLINE constexpr vec3<T> vec() const noexcept { return {x, y, z}; }
};

inline namespace ORIENT_ISA_NAMESPACE {

/// Builds w + v from a scalar and a vector part (w converted to v's T: make_quat(1, v)).
/// \param w the scalar part, converted to T
/// \param v the vector part (x, y, z)
/// \return `quat<T>{w, v.x, v.y, v.z}`
template <class T> constexpr quat<T> make_quat(detail::type_identity_t<T> w, const vec3<T>& v) noexcept {
  return {w, v.x, v.y, v.z};
}

/// The component-wise sum a + b.
/// \param a,b the quaternions
/// \return a + b
template <class T> constexpr quat<T> operator+(const quat<T>& a, const quat<T>& b) noexcept {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
/// The component-wise difference a - b.
/// \param a,b the quaternions
/// \return a - b
template <class T> constexpr quat<T> operator-(const quat<T>& a, const quat<T>& b) noexcept {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
/// The negated quaternion -a: the same rotation as a.
/// \param a the quaternion
/// \return (-a.w, -a.x, -a.y, -a.z)
template <class T> constexpr quat<T> operator-(const quat<T>& a) noexcept { return {-a.w, -a.x, -a.y, -a.z}; }
/// The product s a of a scalar and a quaternion. The scalar is not deduced
/// (detail::type_identity_t): it converts to the quaternion's T, so q * 2, 0.5 * q and q / 2 work
/// for `quat<float>` (the result is `quat<float>`).
/// \param s the scalar, converted to T
/// \param a the quaternion
/// \return (s a.w, s a.x, s a.y, s a.z)
template <class T> constexpr quat<T> operator*(detail::type_identity_t<T> s, const quat<T>& a) noexcept {
  return {s * a.w, s * a.x, s * a.y, s * a.z};
}
/// The product a s of a quaternion and a scalar (the scalar converts to T, as for s * a).
/// \param a the quaternion
/// \param s the scalar, converted to T
/// \return (a.w s, a.x s, a.y s, a.z s)
template <class T> constexpr quat<T> operator*(const quat<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.w * s, a.x * s, a.y * s, a.z * s};
}
/// The quotient a / s, component by component (the scalar converts to T, as for s * a).
/// \param a the quaternion
/// \param s the divisor, converted to T
/// \return (a.w / s, a.x / s, a.y / s, a.z / s)
template <class T> constexpr quat<T> operator/(const quat<T>& a, detail::type_identity_t<T> s) noexcept {
  return {a.w / s, a.x / s, a.y / s, a.z / s};
}

/// Hamilton product (a.w + a.v)(b.w + b.v) = (a.w b.w - a.v.b.v) + (a.w b.v + b.w a.v + a.v x b.v):
/// the rotation "b, then a". Not commutative.
/// Each component is four products summed left to right, in one pattern for x, y, z alike, the
/// order of that formula: a.w b_i + a_i b.w + (a.v x b.v)_i. Any order of four products has the
/// same worst-case rounding (measured <= 1.1 eps per component), but one pattern for all three
/// components makes better float code than a mixed order (docs/performance.md has the measurement).
/// \param a the rotation applied second
/// \param b the rotation applied first
/// \return the product a b
template <class T> constexpr quat<T> operator*(const quat<T>& a, const quat<T>& b) noexcept {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z, a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x};
}

/// Adds b to a: a = a + b.
/// \param a the quaternion to update
/// \param b the quaternion to add
/// \return a
template <class T> constexpr quat<T>& operator+=(quat<T>& a, const quat<T>& b) noexcept { return a = a + b; }
/// Subtracts b from a: a = a - b.
/// \param a the quaternion to update
/// \param b the quaternion to subtract
/// \return a
template <class T> constexpr quat<T>& operator-=(quat<T>& a, const quat<T>& b) noexcept { return a = a - b; }
/// Composes in place: a = a * b, the rotation "b, then a" (b is applied first, as in a * b).
/// \param a the quaternion to update
/// \param b the rotation applied before a
/// \return a
template <class T> constexpr quat<T>& operator*=(quat<T>& a, const quat<T>& b) noexcept { return a = a * b; }
/// Scales a: a = a * s.
/// \param a the quaternion to update
/// \param s the scalar, converted to T
/// \return a
template <class T> constexpr quat<T>& operator*=(quat<T>& a, detail::type_identity_t<T> s) noexcept { return a = a * s; }
/// Divides a: a = a / s.
/// \param a the quaternion to update
/// \param s the divisor, converted to T
/// \return a
template <class T> constexpr quat<T>& operator/=(quat<T>& a, detail::type_identity_t<T> s) noexcept { return a = a / s; }

/// Exact component-wise equality. q == -q is false although both are the same rotation: use
/// same_rotation() to compare rotations.
/// \param a,b the quaternions
/// \return true when a.w == b.w, a.x == b.x, a.y == b.y and a.z == b.z (NaN compares unequal)
template <class T> constexpr bool operator==(const quat<T>& a, const quat<T>& b) noexcept {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}
/// The negation of a == b: true for q != -q although both are the same rotation.
/// \param a,b the quaternions
/// \return !(a == b)
template <class T> constexpr bool operator!=(const quat<T>& a, const quat<T>& b) noexcept { return !(a == b); }

/// Four-dimensional dot product a.w b.w + a.x b.x + a.y b.y + a.z b.z; for unit quaternions
/// |dot| = cos of half the rotation angle between them.
/// \param a,b the quaternions
/// \return a . b
template <class T> constexpr T dot(const quat<T>& a, const quat<T>& b) noexcept {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
/// |q|^2 = w^2 + x^2 + y^2 + z^2.
/// \param q the quaternion
/// \return dot(q, q)
template <class T> constexpr T norm_squared(const quat<T>& q) noexcept { return dot(q, q); }
/// |q| = sqrt(w^2 + x^2 + y^2 + z^2). Not overflow-protected: components must stay below sqrt(max of T)/2.
/// \param q the quaternion
/// \return |q|
template <class T> inline T norm(const quat<T>& q) noexcept { return std::sqrt(dot(q, q)); }

/// q / |q|. Result unit to 1.5 eps (one rounded reciprocal square root, four products).
/// A zero quaternion gives NaN (0 * inf), never a silent identity; validate with checked_normalize().
/// When |q|^2 over- or underflows (components beyond ~sqrt(max of T) / 2 = 9e18 float, 6.7e153
/// double, or |q|^2 below detail::square_floor = 2^-102 float, 2^-969 double), q is scaled by its
/// largest component first (detail::normalize_scaled, a rarely taken branch, also taken for
/// |q|^2 in (max / 2, max]), so every finite non-zero q gives a unit result, never 0 (overflow) or
/// infinity (underflow), in every floating-point mode, also where FTZ flushes subnormal squares
/// (detail::norm2_within, detail::square_floor).
/// tests/robustness_core_test.cpp.
/// \param q the quaternion, any value
/// \return the unit quaternion q / |q|; NaN for a zero q or a NaN or infinite component
template <class T> inline quat<T> normalize(const quat<T>& q) noexcept;

/// One cheap Newton step towards unit length, for long chains of products (`q = q * dq`) that drift:
///
///     renormalize(q) = q (3 - |q|^2) / 2  when ||q|^2 - 1| > 2 eps,  else q itself (bit for bit).
///
/// With |q|^2 = 1 + d the result has |.|^2 = (1 + d)(1 - d/2)^2 = 1 - 3 d^2 / 4 + d^3 / 4: the defect
/// is squared, so one step suffices for |d| up to ~sqrt(eps), plus ~2 eps of rounding. No square root,
/// no division. For |d| >= 1 it does not converge (|q|^2 >= 3 gives a zero or negated q): use
/// normalize() for quaternions that are not already nearly unit. Measured in tests/drift_test.cpp:
/// applied after every one of 10^6 products |q| - 1 stays within 2 eps (docs/robustness.md).
/// \param q a quaternion near unit length (it does not converge for ||q|^2 - 1| >= 1)
/// \return q moved one Newton step towards unit length, or q itself when it is unit to 2 eps
template <class T> constexpr quat<T> renormalize(const quat<T>& q) noexcept {
  const T n2 = dot(q, q);
  const T d = n2 - T(1);
  if (d <= T(2) * eps_v<T> && d >= -T(2) * eps_v<T>) return q;
  return q * ((T(3) - n2) / T(2));
}

/// q* = w - xi - yj - zk; the inverse rotation for a unit q. Exact.
/// \param q the quaternion
/// \return (q.w, -q.x, -q.y, -q.z)
template <class T> constexpr quat<T> conjugate(const quat<T>& q) noexcept { return {q.w, -q.x, -q.y, -q.z}; }

/// q^-1 = q* / |q|^2, for any non-zero q (a zero q gives NaN). For unit q prefer conjugate(), which is exact.
/// |q|^2 must be in the normal range, [min, max / 2] of T (components below ~9e18 float, 6.7e153
/// double, and not all below ~1.1e-19 float, 1.5e-154 double): outside it the result is NaN
/// (detail::nan_if_norm2_out_of_range; before, float (1e20, 0, 0, 0) gave the zero quaternion). normalize()
/// rescales such a q (q^-1 = normalize(q)* / |q| up to the scale). Under -ffinite-math-only NaN
/// results are unspecified (tests/fp_mode.hpp).
/// \param q a non-zero quaternion
/// \return q^-1, so that q * q^-1 is the identity; NaN when |q|^2 is outside [min, max / 2]
template <class T> constexpr quat<T> inverse(const quat<T>& q) noexcept;

/// The representative of q's rotation with w >= 0 (and, when w == 0, with the first nonzero of
/// x, y, z positive), so that q and -q map to one quaternion. Exact.
/// \param q the quaternion
/// \return q or -q, whichever has w > 0 (or, for w == 0, the first nonzero of x, y, z positive)
template <class T> constexpr quat<T> canonical(const quat<T>& q) noexcept {
  const T lead = q.w != T(0) ? q.w : (q.x != T(0) ? q.x : (q.y != T(0) ? q.y : q.z));
  return lead < T(0) ? -q : q;
}

/// Rotates v by the unit quaternion q without building a matrix:
///
///     t = s (u x v),  v' = v + w t + u x t,   with u = (x, y, z) and s = 2 / |q|^2,
///
/// which is q v q^-1 exactly in real arithmetic for any non-zero q (the 2/|q|^2 factor corrects a
/// q a few eps off unit length at no extra cost). Measured error <= 5 eps relative to |v| for q unit
/// to 2 eps (docs/accuracy.md).
///
/// s is applied to u x v first, not last: the form v + s (w c + u x c), c = u x v, measured 5-10%
/// faster (the division overlaps the cross products), but for a tiny non-unit q and a subnormal v
/// the second cross product underflows to 0 and s = 2 / |q|^2 cannot restore it: q = (0, 1.3e-10,
/// 0, 0), v = (0, 6.9e-310, 0) gave v instead of -v (fuzz/fuzz_rotate). Here t = s (u x v) ~ |v| / |q|
/// keeps the second product above the underflow threshold.
///
/// |q|^2 must be in the normal range, [min, max / 2] of T: outside it (components beyond ~9e18
/// float, where |q|^2 overflowed and s = 0 returned v unrotated; or all below ~1.1e-19 float, e.g.
/// subnormal, where s overflows) the result is NaN (detail::nan_if_norm2_out_of_range, no branch:
/// loops over rotate vectorise); normalize() rescales such a q first. A zero q, or NaN or infinity in q,
/// gives NaN. Under -ffinite-math-only NaN results are unspecified (tests/fp_mode.hpp).
/// \param q the rotation, unit or a few eps off (any non-zero q rotates, without scaling v)
/// \param v the vector
/// \return the rotated vector q v q^-1; NaN when |q|^2 is outside [min, max / 2] of T
template <class T> constexpr vec3<T> rotate(const quat<T>& q, const vec3<T>& v) noexcept;

/// The rotation angle of q^-1 p, in [0, pi]: the angle between the rotations q / |q| and p / |p|
/// represent (any non-zero scale of either, as Eigen's angularDistance). Computed by Kahan's chord
/// formula
///
///     angle = 4 atan2(|q - s p|, |q + s p|),  s = sign(q . p),
///
/// which is well conditioned at every angle, unlike 2 acos(|q . p|) (error ~sqrt(eps) near 0).
///
/// Inputs of different lengths make |q - s p| pick up the length mismatch
/// (|q|^2 - |p|^2) / |q + s p| along q + s p; below angles of ~sqrt(eps) that radial part swamps
/// the chord (in float it is ~1e-7 next to a chord of 5e-9 at 1e-8 rad). It is removed by
/// projecting the difference d onto the complement of the sum s, d - (d.s / s.s) s, whose length
/// is 2 |q||p| sin(theta) / |s| for the 4D angle theta between q and p; tan(theta / 2) is that
/// times k / |s|, k = 1 + (|q| - |p|)^2 / (2 (|q||p| + q.sp)) (exactly 1 in double when the
/// lengths agree to a few eps, so unit inputs get the plain chord formula bit for bit). Without k,
/// angle_between(2 q, identity) for a 90-degree q was 1.387 instead of pi/2. The projection's own
/// rounding is eps |d| absolute, i.e. relative eps * (length mismatch / angle): negligible for double
/// at 1e-8 and unit inputs, but not for float, which is therefore computed in double (float inputs
/// are exact in double). Lengths that differ by more than a factor sqrt 2, over- or underflow
/// (|q|^2 outside the normal range), are first brought within sqrt 2 of each other by exact powers
/// of two (a rarely taken branch), so the mismatch, and with it the projection's rounding, stays
/// below 0.42 |q| (q scaled by 2 or 1/2 gives exactly the result for q).
///
/// Accuracy: for q, p unit to a few eps: <= 4 eps relative error for angles 1e-8 .. pi
/// (docs/accuracy.md). For q, p of different lengths: float as for unit inputs (double arithmetic);
/// double and long double add ~2 eps absolute (the projection's rounding, from which relative
/// accuracy at tiny angles cannot be recovered without wider arithmetic): measured in
/// tests/quaternion_test.cpp (AngleBetweenIsScaleInvariant).
///
/// A zero quaternion is no rotation: angle NaN, so same_rotation(0, p) is false (the chord formula
/// alone would give 0 against any p; found by fuzz/fuzz_quaternion). NaN or infinity in: NaN.
/// \param q,p the rotations, any non-zero scale
/// \return the angle of the rotation from one to the other, in [0, pi] radians; NaN for a zero, NaN
///         or infinite q or p
template <class T> inline T angle_between(const quat<T>& q, const quat<T>& p) noexcept;

/// True when q and p describe the same rotation to within `tolerance` radians of rotation angle
/// (q and -q are the same rotation). The default tolerance, 8 eps, covers two results each
/// within the library's 4-eps contract.
/// \param q,p the rotations
/// \param tolerance the largest rotation angle still counted as the same, in radians (converted
///        to T)
/// \return angle_between(q, p) <= tolerance (false for a zero or NaN q or p)
template <class T>
inline bool same_rotation(const quat<T>& q, const quat<T>& p, detail::type_identity_t<T> tolerance = T(8) * eps_v<T>) noexcept {
  return angle_between(q, p) <= tolerance;
}

/// q / |q|, refusing what normalize() would turn into NaN: not_finite for a NaN or infinite
/// component, zero_norm for the zero quaternion. A q whose |q|^2 overflows or underflows is first
/// scaled by its largest component, so every other finite, non-zero q is normalised accurately.
/// \param q the quaternion, untrusted
/// \return {q / |q|, status::ok}, or an all-NaN value with status::not_finite or status::zero_norm
template <class T> inline checked<quat<T>> checked_normalize(const quat<T>& q) noexcept;

/// Validates q as a unit quaternion without changing it. It refuses: not_finite for a NaN or infinite
/// component, zero_norm for the zero quaternion (|q|^2 == 0, also when the squares underflow),
/// not_unit when ||q|^2 - 1| > tolerance. The default tolerance, 64 eps of |q|^2 (32 eps of |q|),
/// accepts every output of orient (each unit to <= 4 eps) and products of a few dozen of them, and
/// refuses data that was never normalised. On success value is q itself (bit for bit).
/// \param q the quaternion, untrusted
/// \param tolerance the largest accepted ||q|^2 - 1| (converted to T)
/// \return {q, status::ok}, or an all-NaN value with status::not_finite, status::zero_norm or
///         status::not_unit
template <class T>
inline checked<quat<T>> checked_unit(const quat<T>& q, detail::type_identity_t<T> tolerance = T(64) * eps_v<T>) noexcept;

// ---- precision conversion and arrays -------------------------------------------------------------

/// The quaternion with every component converted to U: `orient::cast<float>(qd)`,
/// `cast<double>(qf)` (the aggregate has no converting constructor; see cast(vec3) in vector.hpp).
/// Widening is exact. Narrowing rounds each component once, to nearest: relative error <=
/// `eps_v<U>` / 2 per component, absolute <= `eps_v<U>` / 4 for the components of a unit
/// quaternion (|c| < 1; 1 itself is exact); so a unit quaternion of a wider type becomes a
/// quaternion unit to `eps_v<U>` / 2 (plus its own defect) and the same rotation to `eps_v<U>`
/// (rotation angle ~2 |q' - q| <= 2 sqrt(4) eps / 4). Measured against the 113-bit reference
/// (tests/ergonomics_test.cpp, 2e4 random rotations): per component 0.498 eps relative, 0.250
/// absolute; unit 0.39 (to float) / 0.41 (long double to double); rotation 0.76 / 0.79 eps. Beyond
/// U's range +-inf, NaN stays NaN (cast(vec3) has the details).
/// \param q the quaternion
/// \return `quat<U>{U(q.w), U(q.x), U(q.y), U(q.z)}`
template <class U, class T> constexpr quat<U> cast(const quat<T>& q) noexcept {
  return {static_cast<U>(q.w), static_cast<U>(q.x), static_cast<U>(q.y), static_cast<U>(q.z)};
}

/// The quaternion stored as x, y, z, w (p[0] = x, ..., p[3] = w). That is glTF's rotation, GPU buffers, and
/// the memory order of GLM's quat (0.9.9 and later, without GLM_FORCE_QUAT_DATA_WXYZ), Eigen's
/// Quaternion coeffs(), DirectXMath's XMFLOAT4, Unity's and Unreal's quaternions. orient's own
/// order (quat<T>'s members) is w, x, y, z: load_wxyz. p must point to 4 readable T (a null p is
/// debug-asserted). Exact (component copies; nothing is normalised or validated: checked_unit).
/// \param p a pointer to 4 consecutive T: x, y, z, w
/// \return `quat<T>{p[3], p[0], p[1], p[2]}`
template <class T> constexpr quat<T> load_xyzw(const T* p) noexcept {
  ORIENT_ASSERT(p != nullptr, "load_xyzw: null pointer");
  return {p[3], p[0], p[1], p[2]};
}
/// Writes q as x, y, z, w to p[0] .. p[3] (p must point to 4 writable T). Exact.
/// \param q the quaternion
/// \param p a pointer to 4 consecutive writable T
template <class T> constexpr void store_xyzw(const quat<T>& q, T* p) noexcept {
  ORIENT_ASSERT(p != nullptr, "store_xyzw: null pointer");
  p[0] = q.x;
  p[1] = q.y;
  p[2] = q.z;
  p[3] = q.w;
}
/// The quaternion stored as w, x, y, z (p[0] = w): orient's member order, Boost's and Ogre's. Exact.
/// \param p a pointer to 4 consecutive T: w, x, y, z
/// \return `quat<T>{p[0], p[1], p[2], p[3]}`
template <class T> constexpr quat<T> load_wxyz(const T* p) noexcept {
  ORIENT_ASSERT(p != nullptr, "load_wxyz: null pointer");
  return {p[0], p[1], p[2], p[3]};
}
/// Writes q as w, x, y, z to p[0] .. p[3]. Exact.
/// \param q the quaternion
/// \param p a pointer to 4 consecutive writable T
template <class T> constexpr void store_wxyz(const quat<T>& q, T* p) noexcept {
  ORIENT_ASSERT(p != nullptr, "store_wxyz: null pointer");
  p[0] = q.w;
  p[1] = q.x;
  p[2] = q.y;
  p[3] = q.z;
}

namespace detail {
/// The all-NaN quaternion: what functions return for input they cannot give a meaningful result
/// for (never a zero quaternion or an identity that could pass for a valid rotation).
template <class T> constexpr quat<T> nan_quat() noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  return {nan, nan, nan, nan};
}

/// normalize() for |q|^2 outside the normal range [min, max] of T: q is first divided by its largest
/// |component| m (exact for m a power of two, else one rounding per component), so that |q/m|^2 is in
/// [1, 4]. A zero q gives 0/0 = NaN, an infinite component inf/inf = NaN, NaN stays NaN (fmax
/// ignores NaN, but NaN / m is NaN and so is the norm).
/// Out of line (ORIENT_NOINLINE): a call keeps this rarely taken branch a branch. Inlined, GCC's
/// -ffast-math if-converts it and computes it for every input: normalize 2.3x slower.
template <class T> ORIENT_NOINLINE quat<T> normalize_scaled(const quat<T>& q) noexcept {
  const T m = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
  const quat<T> p = q / m;
  return p * (T(1) / std::sqrt(dot(p, p)));
}

/// Whether n2 = |q|^2 is in [lower, max / 2], the range where a function's plain formula is
/// accurate; outside it normalize and angle_between take a rarely taken rescaling branch, rotate,
/// inverse and to_mat3 give NaN. Only comparisons with finite bounds, no infinity or NaN test:
/// constexpr, false for NaN and for an overflowed n2 = inf (|q|^2 overflows for finite q), and not
/// foldable under -ffinite-math-only, where the compiler may assume n2 <= max but not n2 <= max / 2.
template <class T> constexpr bool norm2_within(T n2, T lower) noexcept {
  return n2 >= lower && n2 <= (std::numeric_limits<T>::max)() / T(2);
}

/// Whether every component of q is finite (bit classification: the same in every floating-point mode).
template <class T> inline bool all_finite(const quat<T>& q) noexcept {
  return is_finite(q.w) && is_finite(q.x) && is_finite(q.y) && is_finite(q.z);
}

/// The exponent e = ilogb(max |q_i|), so that 2^-e q has its largest |component| in [1, 2) and
/// |2^-e q|^2 in [1, 16); 0 for a zero quaternion or one with a NaN or infinite component (those are
/// left as they are: their formulas give NaN). Bit classification (detail::is_finite), so the same in
/// every floating-point mode.
template <class T> inline int scale_exponent(const quat<T>& q) noexcept {
  const T m = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
  if (!(m > T(0)) || !all_finite(q)) return 0;
  return std::ilogb(m);
}

/// 2^k q, exact unless a component over- or underflows (ldexp rounds once then; a component that
/// becomes subnormal after q was scaled to [1, 2) is below eps of the largest and does not matter).
template <class T> inline quat<T> times_power_of_two(const quat<T>& q, int k) noexcept {
  return {std::ldexp(q.w, k), std::ldexp(q.x, k), std::ldexp(q.y, k), std::ldexp(q.z, k)};
}

/// The debug-assertion test of a unit-quaternion precondition: true unless ||q|^2 - 1| exceeds
/// assert_unit_tolerance (config.hpp, by default 2^-10); NaN passes (NaN in, NaN out is documented, not a violation).
template <class T> constexpr bool unit_or_nan(const quat<T>& q) noexcept {
  const T d = dot(q, q) - T(1);
  return !(d > assert_unit_tolerance<T> || d < -assert_unit_tolerance<T>);
}

/// 0 where n2 = |q|^2 is in [lower, max / 2], else NaN. rotate, inverse and to_mat3 add it to
/// |q|^2 or to 1 / |q|^2, both positive (so unchanged, bit for bit), so that a |q|^2 that over- or
/// underflowed gives NaN, not a silently wrong result. A select between the constants +0 and NaN:
/// GCC 12 if-converts it, and loops over those functions (batch::rotate and batch::to_mat3 among
/// them) still vectorise; a branch to a rescaling path, a select of a computed value, or -0 for +0
/// stay control flow and stopped that (batch::rotate then took twice as long per element).
/// constexpr.
template <class T> constexpr T nan_if_norm2_out_of_range(T n2, T lower) noexcept {
  const bool in = (n2 >= lower) & (n2 <= (std::numeric_limits<T>::max)() / T(2));
  return in ? T(0) : std::numeric_limits<T>::quiet_NaN();
}

/// The type angle_between computes in: double for float (at no cost in accuracy bookkeeping, see
/// there), else T itself.
template <class T> struct angle_work { using type = T; };
template <> struct angle_work<float> { using type = double; };
}  // namespace detail

// Definitions of the functions declared above.

template <class T> inline quat<T> normalize(const quat<T>& q) noexcept {
  const T n2 = dot(q, q);
  if (!detail::norm2_within(n2, detail::square_floor<T>)) return detail::normalize_scaled(q);
  return q * (T(1) / std::sqrt(n2));
}

template <class T> constexpr quat<T> inverse(const quat<T>& q) noexcept {
  const T n2 = norm_squared(q);
  return conjugate(q) / (n2 + detail::nan_if_norm2_out_of_range(n2, (std::numeric_limits<T>::min)()));
}

template <class T> constexpr vec3<T> rotate(const quat<T>& q, const vec3<T>& v) noexcept {
  const vec3<T> u{q.x, q.y, q.z};
  const T n2 = norm_squared(q);
  const T s = T(2) / n2 + detail::nan_if_norm2_out_of_range(n2, (std::numeric_limits<T>::min)());
  const vec3<T> t = s * cross(u, v);
  return v + q.w * t + cross(u, t);
}

template <class T> inline T angle_between(const quat<T>& q, const quat<T>& p) noexcept {
  using W = typename detail::angle_work<T>::type;
  if (q == quat<T>{} || p == quat<T>{}) return std::numeric_limits<T>::quiet_NaN();
  quat<W> a{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  quat<W> b{static_cast<W>(p.w), static_cast<W>(p.x), static_cast<W>(p.y), static_cast<W>(p.z)};
  W na = dot(a, a), nb = dot(b, b);
  const W lower = detail::square_floor<W>;  // FTZ-proof (vector.hpp)
  if (!(detail::norm2_within(na, lower) && detail::norm2_within(nb, lower) && na <= W(2) * nb && nb <= W(2) * na)) {
    // Rare: lengths far apart, or |q|^2 over- or underflows. Each to [1, 16) by a power of two,
    // then one of them by 2 at a time (at most twice) until na / nb is in [1/2, 2]. All exact.
    if (!detail::all_finite(q) || !detail::all_finite(p)) return std::numeric_limits<T>::quiet_NaN();
    a = detail::times_power_of_two(a, -detail::scale_exponent(a));
    b = detail::times_power_of_two(b, -detail::scale_exponent(b));
    na = dot(a, a), nb = dot(b, b);
    while (na > W(2) * nb) b = W(2) * b, nb = W(4) * nb;
    while (nb > W(2) * na) a = W(2) * a, na = W(4) * na;
  }
  const W ab0 = dot(a, b);
  const W sign = ab0 < W(0) ? W(-1) : W(1);
  b = sign * b;
  const quat<W> d = a - b, s = a + b;
  const W s2 = dot(s, s);
  const quat<W> chord = d - (dot(d, s) / s2) * s;
  const W ra = std::sqrt(na), rb = std::sqrt(nb), dr = ra - rb;
  const W k = W(1) + dr * dr / (W(2) * (ra * rb + sign * ab0));
  return static_cast<T>(W(4) * std::atan2(norm(chord) * k, std::sqrt(s2)));
}

template <class T> inline checked<quat<T>> checked_normalize(const quat<T>& q) noexcept {
  const quat<T> bad = detail::nan_quat<T>();
  if (!detail::all_finite(q)) return {bad, status::not_finite};
  const T n2 = norm_squared(q);
  if (detail::is_finite(n2) && n2 >= (std::numeric_limits<T>::min)()) return {normalize(q), status::ok};
  const T m = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
  if (m == T(0)) return {bad, status::zero_norm};
  return {normalize(q / m), status::ok};
}

template <class T> inline checked<quat<T>> checked_unit(const quat<T>& q, detail::type_identity_t<T> tolerance) noexcept {
  if (!detail::all_finite(q)) return {detail::nan_quat<T>(), status::not_finite};
  const T n2 = norm_squared(q);
  if (n2 == T(0)) return {detail::nan_quat<T>(), status::zero_norm};
  if (!(std::abs(n2 - T(1)) <= tolerance)) return {detail::nan_quat<T>(), status::not_unit};
  return {q, status::ok};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
