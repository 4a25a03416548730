/// \file
/// orient: the shortest-arc rotation between two directions, and orthonormal bases.
/// Bad input: docs/robustness.md (zero / NaN / infinite vectors give NaN; checked_from_two_vectors).
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// A unit vector perpendicular to the unit vector n, continuous except where n.z changes sign.
///
/// It is the first vector of the orthonormal basis of Duff, Burgess, Christensen, Hery, Kensler, Liani,
/// Villemin, "Building an Orthonormal Basis, Revisited" (JCGT 6(1), 2017),
/// (1 - x^2 k, -x y k, -s x) with s = sign(z) (copysign: -0 counts as negative), k = 1 / (1 + |z|),
/// written without its cancellation: on the unit sphere 1 - x^2 k = |z| + y^2 k, so
///
///     p = (|z| + y t, -x t, -s x),  t = y k.
///
/// Then p . n = x |z| + x y t - x y t - x |z| = 0 is an identity for every n, unit or not, and no
/// sum cancels. (Duff's form lost up to 3.4 eps of perpendicularity in 1 - x^2 k near n = +-x,
/// found by fuzz/fuzz_two_vectors, and more for n off unit: its p . n is -x k (|n|^2 - 1).)
/// Rounding, u = eps / 2: p . n = x |z| e1 + x y t (e2 + e1 - e3) for the rounding e1 of the sum,
/// e2 of y t (none with FMA) and e3 of x t (the roundings of t are common to both terms and
/// cancel), so |p . n| <= u (|x| |z| + 3 |x| y^2 k) <= 0.58 eps (at z = 0, x = 1 / sqrt(3));
/// measured 0.43 eps (0.27 with FMA). Length: |p|^2 = |n|^2 + (|n|^2 - 1) y^2 k^2 exactly, so p is
/// unit to rounding for unit n (a priori u (p.x |z| + 4 p.x y^2 k + 3 p.y^2) <= 2 eps, measured
/// 1.0 eps) and, for |n| = 1 + d, off by at most a further d (1 + y^2 k^2) <= 2 d.
/// A NaN component of n gives NaN components.
/// \param n a unit vector (or nearly unit: see above)
/// \return a vector perpendicular to n, unit to rounding for unit n
template <class T> inline vec3<T> any_perpendicular(const vec3<T>& n) noexcept {
  const T s = std::copysign(T(1), n.z);
  const T az = std::abs(n.z);
  const T t = n.y / (T(1) + az);
  return {az + n.y * t, -n.x * t, -s * n.x};
}

/// The shortest-arc unit quaternion taking direction a to direction b (rotate(q, a) is parallel to b).
///
/// With unit a, b and the half-way vector h = a + b, q = (|h|/2, a x h / |h|): its scalar part is
/// cos(angle/2) and its vector part sin(angle/2) times the unit axis. It is computed as
/// q = normalize(|h|^2, 2 a x h) (the same quaternion times 2|h|): one square root and one
/// reciprocal instead of two of each (with |h| and the division by it), 30% faster (g++ 12, -O3
/// -march=native and -O2, both types). Nothing is renormalised when
/// the inputs are unit to 4 eps: renormalising moves each component by ~eps independently, which
/// near antipodal inputs turns into axis errors of eps / |a + b|.
/// Near antipodal h = a + b is exact (Sterbenz), so the axis a x h stays accurate down to
/// |h| = eps; below that (exactly or within rounding of antipodal) the result is the half turn
/// about any_perpendicular(a), whose residual |R a - b| = |h| is then below eps.
/// Inputs of other lengths are normalised first (with scaling, so huge and tiny finite lengths work).
/// A zero or non-finite input gives NaN; validate untrusted input with checked_from_two_vectors().
/// Measured direction residual <= 3 eps, unit to 2 eps (docs/accuracy.md).
/// \param a the direction to rotate from (any finite non-zero length)
/// \param b the direction to rotate to (any finite non-zero length)
/// \return the unit quaternion of the shortest-arc rotation
template <class T> inline quat<T> from_two_vectors(vec3<T> a, vec3<T> b) noexcept {
  const T unit_tolerance = T(4) * eps_v<T>;
  const T a2 = dot(a, a), b2 = dot(b, b);
  // normalize(), not a / sqrt(a2): a2 may overflow (a / inf = 0 would then yield a wrong half turn;
  // found by fuzz/fuzz_two_vectors). normalize scales by the largest component when |v|^2 over- or
  // underflows.
  if (!(std::abs(a2 - T(1)) <= unit_tolerance)) a = normalize(a);
  if (!(std::abs(b2 - T(1)) <= unit_tolerance)) b = normalize(b);
  vec3<T> h = a + b;
  // Beyond 90 degrees, remove h's component along d = a - b (h . d = |a|^2 - |b|^2 in reals: zero
  // for unit inputs). For inputs unit only to the 4-eps tolerance it is their length mismatch, which
  // near antipodal dominates h and tilted the rotation by ~eps / |h| (fuzz/fuzz_two_vectors:
  // 2.7e4 eps); to first order the projection leaves h along the bisector. (|d|^2 > 2 keeps the
  // division tame; for nearly parallel inputs d carries no direction.)
  const vec3<T> d = a - b;
  const T dd = dot(d, d);
  const T c = dd > T(2) ? dot(h, d) / dd : T(0);
  h = h - c * d;
  const T h2 = dot(h, h);
  // |h| <= eps: the fallback. Otherwise the normalize below sees |h|^4 > eps^4, a normal number.
  if (!(h2 > eps_v<T> * eps_v<T>)) {
    // NaN inputs also land here (a zero input becomes NaN when normalised). The fallback axis is
    // computed from a alone, so a NaN that came only from b must be propagated explicitly:
    // otherwise from_two_vectors(x, 0) would return a finite half turn.
    if (detail::is_nan(h2)) return {h2, h2, h2, h2};
    // a may be off unit by the 4-eps tolerance: any_perpendicular(a) is perpendicular to it all the
    // same (to 0.58 eps |a|), but its length is off by up to twice a's, so it is normalised (rare
    // branch, no cost elsewhere).
    return make_quat(T(0), normalize(any_perpendicular(a)));
  }
  // cross_fma_safe: a x h is then exactly 0 for b = a (h = 2a) with FMA contraction too.
  return normalize(make_quat(h2, T(2) * detail::cross_fma_safe(a, h)));
}

/// from_two_vectors(a, b), refusing what it would turn into NaN: not_finite for a NaN or infinite
/// component, zero_norm for a zero vector. Any other lengths, however huge or tiny, are accepted.
/// \param a the direction to rotate from
/// \param b the direction to rotate to
/// \return the unit quaternion with status::ok, or NaN with not_finite or zero_norm
template <class T> inline checked<quat<T>> checked_from_two_vectors(const vec3<T>& a, const vec3<T>& b) noexcept {
  const auto finite = [](const vec3<T>& v) { return detail::is_finite(v.x) && detail::is_finite(v.y) && detail::is_finite(v.z); };
  if (!finite(a) || !finite(b)) return {detail::nan_quat<T>(), status::not_finite};
  const vec3<T> zero{T(0), T(0), T(0)};
  if (a == zero || b == zero) return {detail::nan_quat<T>(), status::zero_norm};
  return {from_two_vectors(a, b), status::ok};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
