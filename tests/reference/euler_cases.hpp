// Plumbing for the Euler suites. The suites are typed over the scalar type and run each body for
// all 24 conventions at run time (for_each_convention), with the convention in every failure
// message: one instantiation per scalar type instead of one per (type, convention) pair, which
// made euler_test and euler_accuracy_test the two slowest translation units of every build
// (instantiated 72 times, the convention a compile-time constant folded into each copy; under
// ASan+UBSan euler_test alone took over 8 minutes and 6 GB to compile). The compile-time path is
// not lost: euler_test's ConstantConventionEqualsRunTimeConvention is typed over euler_cases (every
// (type, convention) pair as a compile-time constant) and checks it gives the run-time path's bits.
#pragma once

#include <orient/orient.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <tuple>
#include <utility>

#include "../scalar_names.hpp"

namespace ref {

/// body(order, index) for index = 0 .. 23 and order = orient::euler_orders[index]; a failure inside
/// names the convention (SCOPED_TRACE). An ASSERT_* in body ends that convention's run only.
template <class F> void for_each_convention(F&& body) {
  for (std::size_t index = 0; index < orient::euler_orders.size(); ++index) {
    const orient::euler_order order = orient::euler_orders[index];
    SCOPED_TRACE(std::string("convention ") + order.name() + (order.is_intrinsic() ? " (intrinsic)" : " (extrinsic)"));
    body(order, index);
  }
}

/// A test parameter: scalar T and the convention orient::euler_orders[I].
template <class T, std::size_t I> struct euler_case {
  using scalar = T;
  static constexpr std::size_t index = I;
  static constexpr orient::euler_order order = orient::euler_orders[I];
};

/// Readable names in the test list: "double_XZY", "float_zxz".
struct euler_case_names {
  template <class C> static std::string GetName(int) {
    using T = typename C::scalar;
    return ft::ScalarNames::GetName<T>(0) + "_" + C::order.name();
  }
};

namespace detail {
template <class Indices, class... Scalars> struct euler_case_list;
template <std::size_t... I, class... Scalars> struct euler_case_list<std::index_sequence<I...>, Scalars...> {
  static constexpr std::size_t per_scalar = orient::euler_orders.size();
  using scalars = std::tuple<Scalars...>;
  using type = ::testing::Types<euler_case<std::tuple_element_t<I / per_scalar, scalars>, I % per_scalar>...>;
};
}  // namespace detail

/// The typed-test list of the 24 conventions for each scalar, in the order Scalars... then
/// orient::euler_orders: euler_cases<float, double> = Types<case<float, 0..23>, case<double, 0..23>>.
template <class... Scalars>
using euler_cases = typename detail::euler_case_list<std::make_index_sequence<orient::euler_orders.size() * sizeof...(Scalars)>,
                                                     Scalars...>::type;

}  // namespace ref
