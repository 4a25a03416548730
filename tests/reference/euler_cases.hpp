// Typed-test plumbing for the Euler suites: one test body instantiated for every (scalar type,
// convention) pair, so a failure names both (e.g. "EulerAccuracy/37" with TypeParam
// euler_case<double, 13>, the 13th of orient::euler_orders = intrinsic::xzy).
#pragma once

#include <orient/orient.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <tuple>
#include <utility>

#include "../scalar_names.hpp"

namespace ref {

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
