/// \file
/// orient: turning one rotation towards another by a bounded angle (animation: turn rates, aiming).
///
///       rotate_towards(from, to, max_angle)   from turned towards to along the shortest arc by at most
///                                             max_angle radians (rotation angle), never past to
///
/// Semantics (the reference behaviour is Unity's Quaternion.RotateTowards, in radians here, not
/// degrees; the differences are listed below):
///
///       angle = angle_between(from, to)          the rotation angle between them, in [0, pi]
///       angle <= max_angle    ->  to, exactly as given (bit for bit, its sign too: -to gives -to)
///       max_angle <= 0        ->  from, exactly as given: a negative max_angle does not move away from to
///                                 (Unity turns away until the opposite orientation; orient does not: a
///                                 negative step is treated as no step, so a turn rate that went negative
///                                 through a bug cannot spin the object the wrong way)
///       otherwise             ->  slerp(from, to, max_angle / angle): the rotation at angle max_angle
///                                 from `from` on the shortest arc to `to` (orient's slerp replaces to by
///                                 -to when from . to < 0)
///
/// So the result never overshoots: it is on the arc from `from` to `to`, at most max_angle from
/// `from`, and calling it again with the result (q = rotate_towards(q, to, step) per frame) approaches
/// to monotonically and then returns exactly `to`: after ceil(angle / step) calls, or one call more
/// or fewer when angle / step is within rounding of an integer. Intermediate results lie on from's
/// side of the 3-sphere (result . from > 0); the final one is `to` as given, which may be the
/// opposite sign: compare rotations with same_rotation, not ==.
///
/// 180 degrees apart (from . to == 0 in T): both arcs are equally short; slerp's rule picks the one
/// towards canonical(to), i.e. the turn about the axis of conjugate(from) * canonical(to) (in from's
/// frame): deterministic, the same for to and -to. Near it (|from . to| within rounding of 0) the
/// sign of the rounded dot product decides, and the choice flips discontinuously: inherent to
/// "shortest".
///
/// Domain: unit from and to (debug-asserted, as slerp: ||q|^2 - 1| <= 2^-10); any max_angle, +inf
/// meaning "arrive" and -inf "stay". A step far below the resolution of T (max_angle of a few eps,
/// float ~1e-7 rad) may round to `from` itself: it does not accumulate.
/// Bad input (docs/robustness.md): NaN or infinity in from or to, a NaN max_angle, or a zero quaternion,
/// gives NaN (all components), classified by bits, so in every floating-point mode (an infinite
/// max_angle is not bad input: see Domain).
///
/// Accuracy (tests/rotate_towards_test.cpp, against the 113-bit slerp of the rounded inputs at the
/// exact t = max_angle / angle; rotation-angle errors in eps of T):
///
///                                       bound                  measured  float  double  long double
///       position on the arc             3 + 2 max_angle                  1.86   3.72    4.08
///         max_angle < 1                                                  1.03   1.73    2.18
///         from . to == 0 (180 degrees)                                   2.19   2.60    2.82
///       angle(from, result) - max_angle, off the arc: within the position bound (they are parts of it)
///       ||result| - 1|                  2 (slerp's)                      1.24   1.40    0.71
///       arrival                         exact (returns to)
///
/// Why 2 max_angle: t's own error (angle_between's relative ~1 eps, the division's 0.5) moves the point
/// along the arc by that fraction of max_angle. A priori (derived and asserted by
/// fuzz/fuzz_animation.cpp): 8 + 4.5 max_angle. -ffast-math: within the 4x of docs/robustness.md
/// (measured 3.94 long double, clang++ -O3 -march=native -ffast-math).
#pragma once

#include "config.hpp"
#include "quaternion.hpp"
#include "slerp.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// from turned towards to along the shortest arc by at most max_angle radians of rotation angle:
/// to itself (as given) when angle_between(from, to) <= max_angle, from itself when max_angle <= 0,
/// else slerp(from, to, max_angle / angle_between(from, to)). Never overshoots. NaN for NaN or
/// infinite from or to, a NaN max_angle, or a zero quaternion (+-inf max_angle: arrive / stay). See the file comment of rotate_towards.hpp for 180 degrees and
/// the measured error.
/// \param from the rotation to turn, a unit quaternion.
/// \param to the rotation to turn towards, a unit quaternion.
/// \param max_angle the largest turn, radians of rotation angle: <= 0 (or -inf) stays at from, +inf
///   arrives at to, NaN gives NaN; converts to T.
/// \return the rotation at min(max_angle, angle_between(from, to)) from `from` on the shortest arc to `to`
///   (to itself, as given, on arrival).
template <class T>
inline quat<T> rotate_towards(const quat<T>& from, const quat<T>& to, detail::type_identity_t<T> max_angle) noexcept {
  if (!detail::all_finite(from) || !detail::all_finite(to) || detail::is_nan(max_angle) || from == quat<T>{} || to == quat<T>{})
    return detail::nan_quat<T>();  // documented bad input: NaN, not an assertion
  ORIENT_ASSERT(detail::unit_or_nan(from) && detail::unit_or_nan(to), "rotate_towards: from and to must be unit quaternions");
  const T angle = angle_between(from, to);
  if (angle <= max_angle) return to;
  if (!(max_angle > T(0))) return from;
  // max_angle < angle, so t is in (0, 1) (the quotient of two positive numbers of which the first is
  // smaller by at least an ulp of the second is at most 1 - eps / 2 after rounding).
  return slerp(from, to, max_angle / angle);
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
