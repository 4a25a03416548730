// Scalar type names for the tests: the name generator of orient's typed test suites: Suite/float.Case, Suite/double.Case,
// Suite/long_double.Case instead of Suite/0.Case. Passing a generator also keeps
// TYPED_TEST_SUITE's variadic argument non-empty, which clang's -Wpedantic requires.
#pragma once

#include <string>
#include <type_traits>

namespace ft {

/// "float", "double" or "long double", for the accuracy lines the tests print.
template <class T> constexpr const char* type_name() {
  static_assert(std::is_floating_point_v<T>, "typed suites run over the floating-point types");
  if constexpr (std::is_same_v<T, float>)
    return "float";
  else if constexpr (std::is_same_v<T, double>)
    return "double";
  else
    return "long double";
}

struct ScalarNames {
  template <class T> static std::string GetName(int) {
    std::string name = type_name<T>();
    for (char& c : name)
      if (c == ' ') c = '_';
    return name;
  }
};

}  // namespace ft
