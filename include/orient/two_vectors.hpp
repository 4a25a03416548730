// orient: the shortest-arc rotation between two directions, and orthonormal bases.
// Bad input: docs/robustness.md (zero / NaN / infinite vectors give NaN; checked_from_two_vectors).
#pragma once

#include <cmath>
#include <limits>

#include "checked.hpp"
#include "config.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// A unit vector perpendicular to the unit vector n, continuous except where n.z changes sign
/// (Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin, "Building an Orthonormal Basis,
/// Revisited", JCGT 6(1), 2017): with s = sign(n.z), g = -1 / (s + n.z),
///   b = (1 + s n.x^2 g, s n.x n.y g, -s n.x). No division by a small number, no branch on axes.
template <class T> inline vec3<T> any_perpendicular(const vec3<T>& n) noexcept {
  const T s = std::copysign(T(1), n.z);
  const T g = T(-1) / (s + n.z);
  return {T(1) + s * n.x * n.x * g, s * n.x * n.y * g, -s * n.x};
}

/// The shortest-arc unit quaternion taking direction a to direction b (rotate(q, a) is parallel to b).
///
/// With unit a, b and the half-way vector h = a + b, q = (|h|/2, a x h / |h|): its scalar part is
/// cos(angle/2) and its vector part sin(angle/2) times the unit axis. It is computed as
/// q = normalize(|h|^2, 2 a x h) (the same quaternion times 2|h|): one square root and one
/// reciprocal instead of two of each (with |h| and the division by it), 30% faster (g++ 12, -O3
/// -march=native and -O2, both types). Nothing is renormalised when
/// the inputs are unit to 4 eps: renormalising moves each component by ~eps independently, which
/// near antipodal inputs turns into axis errors of eps / |a + b| (ALGORITHMS.md section 5).
/// Near antipodal h = a + b is exact (Sterbenz), so the axis a x h stays accurate down to
/// |h| = eps; below that (exactly or within rounding of antipodal) the result is the half turn
/// about any_perpendicular(a), whose residual |R a - b| = |h| is then below eps.
/// Inputs of other lengths are normalised first (with scaling, so huge and tiny finite lengths work).
/// A zero or non-finite input gives NaN; validate untrusted input with checked_from_two_vectors().
/// Measured direction residual <= 3 eps, unit to 2 eps (docs/accuracy.md).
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
    if (std::isnan(h2)) return {h2, h2, h2, h2};
    // a may be off unit by the 4-eps tolerance, and any_perpendicular's formula is perpendicular
    // only for |a| = 1 exactly: its dot with a was up to 4 eps, a residual of 8 (fuzz/
    // fuzz_two_vectors). One projection step removes that (rare branch, no cost elsewhere).
    vec3<T> p = any_perpendicular(a);
    p = p - dot(p, a) * a;
    return make_quat(T(0), p);
  }
  // cross_fma_safe: a x h is then exactly 0 for b = a (h = 2a) with FMA contraction too.
  return normalize(make_quat(h2, T(2) * detail::cross_fma_safe(a, h)));
}

/// from_two_vectors(a, b), refusing what it would turn into NaN: not_finite for a NaN or infinite
/// component, zero_norm for a zero vector. Any other lengths, however huge or tiny, are accepted.
template <class T> inline checked<quat<T>> checked_from_two_vectors(const vec3<T>& a, const vec3<T>& b) noexcept {
  const auto finite = [](const vec3<T>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(a) || !finite(b)) return {detail::nan_quat<T>(), status::not_finite};
  const vec3<T> zero{T(0), T(0), T(0)};
  if (a == zero || b == zero) return {detail::nan_quat<T>(), status::zero_norm};
  return {from_two_vectors(a, b), status::ok};
}

}  // namespace orient
