// 113-bit reference slerp and nlerp (additive companion of mp.hpp), reusable by the accuracy tool.
//
// The inputs are taken as the rotations they represent (normalised in 113-bit arithmetic), so the
// reference is the exact slerp of exactly those rotations: orient's result is compared with it by
// ref::rotation_angle (rotation-angle error) and ref::unit_defect.
#pragma once

#include "mp.hpp"

namespace ref {

/// Exact slerp along the 4D arc from a to b as given (no sign flip), for any real t:
///   A = 2 atan2(|a - b|, |a + b|),  result = sin((1-t)A)/sin A a + sin(tA)/sin A b.
inline quat slerp_as_given(const quat& a0, const quat& b0, const real& t) {
  quat a = normalize(a0), b = normalize(b0);  // not const: `return a` moves
  const real angle = 2 * atan2(norm(a - b), norm(a + b));
  if (angle == 0) return a;
  const real s = sin(angle);
  return (sin((1 - t) * angle) / s) * a + (sin(t * angle) / s) * b;
}

/// Exact shortest-arc slerp: b is replaced by -b when a . b < 0.
inline quat slerp(const quat& a, const quat& b, const real& t) {
  return dot(a, b) < 0 ? slerp_as_given(a, -b, t) : slerp_as_given(a, b, t);
}

/// normalize((1-t) a + t b) exactly, b used as given.
inline quat nlerp_as_given(const quat& a, const quat& b, const real& t) { return normalize((1 - t) * a + t * b); }

/// normalize((1-t) a + t b') with b' the shortest-arc sign of b, exactly (inputs used as given,
/// not normalised: this is the formula orient::nlerp evaluates).
inline quat nlerp(const quat& a, const quat& b, const real& t) {
  const quat bb = dot(a, b) < 0 ? -b : b;
  return normalize((1 - t) * a + t * bb);
}

}  // namespace ref
