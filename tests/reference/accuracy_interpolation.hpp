// Interpolation cases for the accuracy table (tools/accuracy/slerp_rows.cpp): pairs of unit
// quaternions and parameters t, with the 113-bit slerp and nlerp of exactly the given (rounded)
// inputs (ref::slerp, ref::nlerp from slerp_ref.hpp). Same conventions as accuracy.hpp.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "slerp_ref.hpp"

namespace ref {

/// slerp / nlerp(a, b, t). When a . b is within rounding of 0 the two arcs are (numerically) equally
/// short and either is correct: the computed dot product of two unit quaternions is off by less than
/// 2.5 eps (four products and three sums, each within 0.5 ulp of a number of magnitude <= 1), so its
/// sign is only determined for |a . b| > 2.5 eps. Below 4 eps the smaller of the two errors counts.
template <class T> struct slerp_case {
  orient::quat<T> a, b;
  T t;
  quat expected[2];  // shortest arc; [1] is the other arc, used only when a . b == 0
  quat expected_nlerp[2];
  bool tie;
  static slerp_case make(const orient::quat<T>& a, const orient::quat<T>& b, T t) {
    const quat ea = from(a), eb = from(b);
    const real tt(t);
    const bool tie = abs(dot(ea, eb)) <= 4 * eps_of<T>();
    // The other arc: ref::slerp / ref::nlerp use -b when a . b < 0, so the alternative is the other sign.
    const quat other = dot(ea, eb) < 0 ? eb : -eb;
    return {a, b, t, {slerp(ea, eb, tt), slerp_as_given(ea, other, tt)}, {nlerp(ea, eb, tt), nlerp_as_given(ea, other, tt)}, tie};
  }
  double slerp_error(const orient::quat<T>& q) const {
    const double e = rotation_error(q, expected[0]);
    return tie ? std::min(e, rotation_error(q, expected[1])) : e;
  }
  double nlerp_error(const orient::quat<T>& q) const {
    const double e = rotation_error(q, expected_nlerp[0]);
    return tie ? std::min(e, rotation_error(q, expected_nlerp[1])) : e;
  }
};

/// Pairs at chosen rotation angles apart, b or -b, t in [0, 1] (uniform, or the exact 0, 1/2, 1).
template <class T> inline std::vector<case_set<slerp_case<T>>> slerp_sets(std::size_t n) {
  rng r(121);
  std::vector<case_set<slerp_case<T>>> out;
  auto add = [&](const std::string& name, auto&& angle_of, bool special_t) {
    case_set<slerp_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const quat a = r.unit_quat();
      const real angle = angle_of(i);
      const orient::quat<T> at = to<T>(a);
      orient::quat<T> bt = angle < 0 ? at : to<T>(a * rotation_by(r, angle));  // angle < 0: b == a exactly
      if ((i / 4) % 2) bt = -bt;
      const double ts[] = {0.0, 0.5, 1.0};
      const T t = static_cast<T>(special_t ? ts[i % 3] : r.uniform());
      s.cases.push_back(slerp_case<T>::make(at, bt, t));
    }
    out.push_back(std::move(s));
  };
  add(
      "random: independent uniform pairs, +-b, t uniform in [0, 1]", [&](std::size_t) { return real(r.uniform(0.0, 3.14159)); },
      false);
  add(
      "adversarial: b == a and +-a, angles 1e-12, 1e-8, 1e-4, t uniform",
      [&](std::size_t i) {
        const double a[] = {-1.0, 1e-12, 1e-8, 1e-4};
        return real(a[i % 4]);
      },
      false);
  add(
      "adversarial: angles pi - 1e-6, pi - 1e-3, pi (rounded), +-b, t uniform",
      [&](std::size_t i) {
        const double d[] = {1e-6, 1e-3, 0.0};
        return pi() - real(d[i % 3]);
      },
      false);
  add(
      "adversarial: random pairs, t = 0, 1/2, 1 exactly", [&](std::size_t) { return real(r.uniform(0.0, 3.14159)); }, true);
  return out;
}

}  // namespace ref
