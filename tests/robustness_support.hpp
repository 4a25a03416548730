// Shared inputs of the bad-input contract tests (tests/robustness_*_test.cpp, docs/robustness.md):
// NaN, infinity, subnormals, and magnitudes whose squares over- or underflow, per scalar type.
#pragma once

#include <cmath>
#include <limits>

#include "functional_support.hpp"

namespace rb {

template <class T> inline const T nan = std::numeric_limits<T>::quiet_NaN();
template <class T> inline const T inf = std::numeric_limits<T>::infinity();
/// The smallest positive subnormal.
template <class T> inline const T subnormal = std::numeric_limits<T>::denorm_min();
/// 4 sqrt(max of T): its square overflows (float ~7e19, double ~5e154).
template <class T> inline const T huge = T(4) * std::sqrt(std::numeric_limits<T>::max());
/// sqrt(min of T) / 4: its square is subnormal, below the normal range (float ~2.7e-20).
template <class T> inline const T tiny = std::sqrt(std::numeric_limits<T>::min()) / T(4);

using ft::all_nan;
using ft::any_nan;

/// | |q| - 1 | in eps, computed in long double (enough for float and double; for long double the
/// check is against a few eps, which long double's own rounding of |q|^2 resolves).
template <class T> long double unit_defect_eps(const orient::quat<T>& q) {
  const long double n2 = static_cast<long double>(q.w) * static_cast<long double>(q.w) +
                         static_cast<long double>(q.x) * static_cast<long double>(q.x) +
                         static_cast<long double>(q.y) * static_cast<long double>(q.y) +
                         static_cast<long double>(q.z) * static_cast<long double>(q.z);
  return std::fabs(std::sqrt(n2) - 1.0L) / static_cast<long double>(std::numeric_limits<T>::epsilon());
}

}  // namespace rb
