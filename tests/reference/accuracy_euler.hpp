// Euler-angle cases for the accuracy table (tools/accuracy/euler_rows.cpp), over all 24
// conventions: random and gimbal-locked triples for from_euler, random and (nearly) locked
// rotations for to_euler. References from euler_ref.hpp (products of exact elementary rotations).
// Same conventions as accuracy.hpp: inputs rounded once to T, reference computed from them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "euler_ref.hpp"

namespace ref {

/// from_euler(e, order): rotation error against the exact rotation of the rounded angles. A
/// matrix-valued peer result is judged as the rotation nearest to it (matrix_error).
template <class T> struct from_euler_case {
  orient::euler<T> e;
  orient::euler_order order;
  quat expected;
  static from_euler_case make(const orient::euler<T>& e, const orient::euler_order& order) {
    return {e, order, euler_quat(e, order)};
  }
  double error(const orient::quat<T>& q) const { return rotation_error(q, expected); }
  double matrix_error(const orient::mat3<T>& m) const {
    for (std::size_t i = 0; i < 9; ++i)
      if (!orient::detail::is_finite(m.elements[i])) return std::numeric_limits<double>::infinity();
    return eps_error<T>(rotation_angle(to_quat(nearest_rotation(from(m))), expected));
  }
};

/// to_euler(q, order): the error of the rotation the returned angles describe (exactly, in
/// `order`) against the rotation q / |q|. Angles are not compared: near lock they are not unique.
template <class T> struct to_euler_case {
  orient::quat<T> q;
  orient::euler_order order;
  quat expected;
  static to_euler_case make(const orient::quat<T>& q, const orient::euler_order& order) { return {q, order, from(q)}; }
  double error(const orient::euler<T>& e) const {
    if (!orient::detail::is_finite(e.a0) || !orient::detail::is_finite(e.a1) || !orient::detail::is_finite(e.a2))
      return std::numeric_limits<double>::infinity();
    return eps_error<T>(euler_rotation_error(e, order, expected));
  }
};

/// A random middle angle in the canonical range of `order`.
inline real random_middle(rng& r, const orient::euler_order& order) {
  return order.is_tait_bryan() ? real(r.uniform(-1.5707963, 1.5707963)) : real(r.uniform(0.0, 3.1415926));
}

/// from_euler sets: per_order samples for each of the 24 conventions.
template <class T> inline std::vector<case_set<from_euler_case<T>>> from_euler_sets(std::size_t per_order) {
  rng r(131);
  std::vector<case_set<from_euler_case<T>>> out;
  case_set<from_euler_case<T>> random{"random: angles uniform in the canonical ranges, all 24 conventions", {}};
  case_set<from_euler_case<T>> lock{"adversarial: middle angle at the lock values (rounded), all 24 conventions", {}};
  case_set<from_euler_case<T>> wide{"random: angles uniform in [-2 pi, 2 pi], all 24 conventions", {}};
  for (const orient::euler_order& order : orient::euler_orders)
    for (std::size_t i = 0; i < per_order; ++i) {
      const T a0 = static_cast<T>(r.uniform(-3.14159, 3.14159)), a2 = static_cast<T>(r.uniform(-3.14159, 3.14159));
      random.cases.push_back(from_euler_case<T>::make({a0, static_cast<T>(random_middle(r, order)), a2}, order));
      lock.cases.push_back(from_euler_case<T>::make({a0, static_cast<T>(lock_value(order, i % 2 ? 1 : -1)), a2}, order));
      wide.cases.push_back(
          from_euler_case<T>::make({static_cast<T>(r.uniform(-6.28, 6.28)), static_cast<T>(r.uniform(-6.28, 6.28)),
                                    static_cast<T>(r.uniform(-6.28, 6.28))},
                                   order));
    }
  out.push_back(std::move(random));
  out.push_back(std::move(lock));
  out.push_back(std::move(wide));
  return out;
}

/// to_euler sets: uniform rotations; rotations exactly at gimbal lock (the exact quaternion of
/// (a0, lock, a2) rounded to T: the lock survives rounding, its conditions are equalities of
/// component magnitudes); and the middle angle 1e-12 / 1e-6 from lock on both sides.
template <class T> inline std::vector<case_set<to_euler_case<T>>> to_euler_sets(std::size_t per_order) {
  rng r(141);
  std::vector<case_set<to_euler_case<T>>> out;
  case_set<to_euler_case<T>> random{"random: uniform rotations, +-q, all 24 conventions", {}};
  case_set<to_euler_case<T>> lock{"adversarial: exactly at gimbal lock, all 24 conventions", {}};
  case_set<to_euler_case<T>> near{"adversarial: middle angle 1e-12 and 1e-6 from lock (both sides), all 24 conventions", {}};
  for (const orient::euler_order& order : orient::euler_orders)
    for (std::size_t i = 0; i < per_order; ++i) {
      const orient::quat<T> q = r.unit_quat_of<T>();
      random.cases.push_back(to_euler_case<T>::make(i % 2 ? -q : q, order));
      const real a0(r.uniform(-3.14159, 3.14159)), a2(r.uniform(-3.14159, 3.14159));
      const int sign = i % 2 ? 1 : -1;
      lock.cases.push_back(to_euler_case<T>::make(to<T>(euler_quat(a0, lock_value(order, sign), a2, order)), order));
      const real delta = real(i % 4 < 2 ? 1e-12 : 1e-6) * ((i / 4) % 2 ? 1 : -1);
      near.cases.push_back(to_euler_case<T>::make(to<T>(euler_quat(a0, lock_value(order, sign) + delta, a2, order)), order));
    }
  out.push_back(std::move(random));
  out.push_back(std::move(lock));
  out.push_back(std::move(near));
  return out;
}

}  // namespace ref
