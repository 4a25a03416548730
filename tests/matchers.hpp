// GoogleMock matchers for orient's types: a failed EXPECT_THAT prints the value, the expected value
// and by how much they differ in units of eps, so a failing accuracy check says what failed.
//   EXPECT_THAT(q, ft::IsSameRotation(expected, 4));   // min(|q - e|, |q + e|) <= 4 eps of T
#pragma once

#include <gmock/gmock.h>

#include <limits>
#include <type_traits>

#include "functional_support.hpp"

namespace ft {

/// q and `expected` are the same rotation to n eps of their scalar type: min(|q - e|, |q + e|)
/// <= n eps (q and -q are one rotation). Prints both quaternions and the distance in eps.
MATCHER_P2(IsSameRotation, expected, n,
           "is the rotation " + ::testing::PrintToString(expected) + " to " + ::testing::PrintToString(n) + " eps") {
  using T = typename std::decay_t<decltype(arg)>::value_type;
  const double d = static_cast<double>(rot_dist(arg, expected)) / static_cast<double>(std::numeric_limits<T>::epsilon());
  *result_listener << "differs from it by " << d << " eps as a rotation";
  return d <= static_cast<double>(n);
}

}  // namespace ft
