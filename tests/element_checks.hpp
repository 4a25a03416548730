// Element-wise NaN / finiteness checks of orient's value types, shared by the gtest suites
// (functional_support.hpp, robustness_support.hpp, batch_test.cpp) and the fuzzers (fuzz/): plain
// C++, no test framework. Classified by bit pattern (orient::detail::is_nan / is_finite), so the
// checks stay right under -ffast-math, where std::isnan and std::isfinite fold to constants.
#pragma once

#include <orient/orient.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace ft {

/// The scalar components of a value, in storage order.
template <class T> std::array<T, 4> components(const orient::quat<T>& q) { return {q.w, q.x, q.y, q.z}; }
template <class T> std::array<T, 3> components(const orient::vec3<T>& v) { return {v.x, v.y, v.z}; }
template <class T> std::array<T, 3> components(const orient::euler<T>& e) { return {e.a0, e.a1, e.a2}; }
template <class T> std::array<T, 9> components(const orient::mat3<T>& m) {
  std::array<T, 9> c{};
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = m.data()[i];
  return c;
}
template <class T> std::array<T, 16> components(const orient::mat4<T>& m) {
  std::array<T, 16> c{};
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = m.data()[i];
  return c;
}

template <class V> bool all_nan(const V& value) {
  const auto c = components(value);
  return std::all_of(c.begin(), c.end(), [](auto x) { return orient::detail::is_nan(x); });
}
template <class V> bool any_nan(const V& value) {
  const auto c = components(value);
  return std::any_of(c.begin(), c.end(), [](auto x) { return orient::detail::is_nan(x); });
}
template <class V> bool all_finite(const V& value) {
  const auto c = components(value);
  return std::all_of(c.begin(), c.end(), [](auto x) { return orient::detail::is_finite(x); });
}

}  // namespace ft
