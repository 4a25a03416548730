// Typed-test plumbing for the Euler suites: one test body instantiated for every (scalar type,
// convention) pair, so a failure names both (e.g. "EulerAccuracy/37" with TypeParam
// euler_case<double, 13>, the 13th of orient::euler_orders = intrinsic::xzy).
#pragma once

#include <orient/orient.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

namespace ref {

/// A test parameter: scalar T and the convention orient::euler_orders[I].
template <class T, std::size_t I>
struct euler_case {
  using scalar = T;
  static constexpr std::size_t index = I;
  static constexpr orient::euler_order order = orient::euler_orders[I];
};

/// Readable names in the test list: "double_XZY", "float_zxz".
struct euler_case_names {
  template <class C>
  static std::string GetName(int) {
    using T = typename C::scalar;
    const char* t = std::is_same<T, float>::value ? "float" : (std::is_same<T, double>::value ? "double" : "long_double");
    return std::string(t) + "_" + C::order.name();
  }
};

}  // namespace ref

#define ORIENT_EULER_CASES_12(T, base)                                                                   \
  ref::euler_case<T, base + 0>, ref::euler_case<T, base + 1>, ref::euler_case<T, base + 2>,            \
      ref::euler_case<T, base + 3>, ref::euler_case<T, base + 4>, ref::euler_case<T, base + 5>,        \
      ref::euler_case<T, base + 6>, ref::euler_case<T, base + 7>, ref::euler_case<T, base + 8>,        \
      ref::euler_case<T, base + 9>, ref::euler_case<T, base + 10>, ref::euler_case<T, base + 11>
/// The 24 conventions for scalar T.
#define ORIENT_EULER_CASES_24(T) ORIENT_EULER_CASES_12(T, 0), ORIENT_EULER_CASES_12(T, 12)
