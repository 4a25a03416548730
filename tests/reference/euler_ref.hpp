// High-precision reference for Euler angles (113-bit, see mp.hpp): the exact rotation that a
// triple of angles describes in any of orient's 24 conventions, and the error measures the Euler
// tests and the accuracy tool use. Independent of orient's implementation: built from the
// definition (products of elementary rotations), as quaternions and as matrices.
#pragma once

#include <orient/orient.hpp>

#include <cstddef>

#include "mp.hpp"

namespace ref {

/// The unit quaternion cos(angle/2) + sin(angle/2) e_axis (axis 0 = x, 1 = y, 2 = z).
inline quat axis_quat(std::size_t axis, const real& angle) {
  const real c = cos(angle / 2), s = sin(angle / 2);
  quat q{c, real(0), real(0), real(0)};
  (axis == 0 ? q.x : (axis == 1 ? q.y : q.z)) = s;
  return q;
}

/// The 3x3 rotation by `angle` about coordinate axis `axis` (right-handed, active).
inline mat3 axis_matrix(std::size_t axis, const real& angle) {
  const real c = cos(angle), s = sin(angle);
  mat3 m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t k = 0; k < 3; ++k) m.m[r][k] = r == k ? real(1) : real(0);
  const std::size_t i = (axis + 1) % 3, j = (axis + 2) % 3;
  m.m[i][i] = c;
  m.m[i][j] = -s;
  m.m[j][i] = s;
  m.m[j][j] = c;
  return m;
}

/// Exact quaternion of the angles (a0, a1, a2) in `order`, by the definition:
/// extrinsic (i, j, k): q_k(a2) q_j(a1) q_i(a0); intrinsic: q_i(a0) q_j(a1) q_k(a2).
inline quat euler_quat(const real& a0, const real& a1, const real& a2, const orient::euler_order& order) {
  const quat q0 = axis_quat(order.axis(0), a0), q1 = axis_quat(order.axis(1), a1), q2 = axis_quat(order.axis(2), a2);
  return order.is_intrinsic() ? q0 * (q1 * q2) : q2 * (q1 * q0);
}
template <class T> quat euler_quat(const orient::euler<T>& e, const orient::euler_order& order) {
  return euler_quat(real(e.a0), real(e.a1), real(e.a2), order);
}

/// Exact matrix of the angles, as the product of the elementary matrices.
inline mat3 euler_matrix(const real& a0, const real& a1, const real& a2, const orient::euler_order& order) {
  const mat3 r0 = axis_matrix(order.axis(0), a0), r1 = axis_matrix(order.axis(1), a1), r2 = axis_matrix(order.axis(2), a2);
  return order.is_intrinsic() ? mul(r0, mul(r1, r2)) : mul(r2, mul(r1, r0));
}

/// The lock value of the middle angle nearest to the canonical range's ends: for Tait-Bryan
/// sign * pi/2 (sign = +1 or -1), for proper Euler 0 (sign = -1) or pi (sign = +1).
inline real lock_value(const orient::euler_order& order, int sign) {
  if (order.is_tait_bryan()) return sign > 0 ? pi() / 2 : -pi() / 2;
  return sign > 0 ? pi() : real(0);
}

/// The rotation error (radians) of a returned triple: the angle between the exact rotation the
/// angles describe in `order` (evaluated in 113 bits) and the exact rotation `exact` (any scale).
template <class T> real euler_rotation_error(const orient::euler<T>& e, const orient::euler_order& order, const quat& exact) {
  return rotation_angle(euler_quat(e, order), exact);
}

/// max |a(i,j) - b(i,j)| of an orient matrix against an exact one.
template <class T> real max_element_error(const orient::mat3<T>& a, const mat3& b) {
  real worst = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const real d = abs(real(a(i, j)) - b.m[i][j]);
      if (d > worst) worst = d;
    }
  return worst;
}

}  // namespace ref
