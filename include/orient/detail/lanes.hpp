// orient: the helpers of code written to vectorise ("lane" code: one element per SIMD lane once a
// loop over it is vectorised), shared by the kernels, the scalar rotations and the batch layer.
//
//   pick(c, a, b)      c ? a : b as a select on the bits (float, double; a plain ternary for long
//                      double). Ternaries on floating-point values become branches in GCC's scalar
//                      code (mispredicted half the time on random data) and, where GCC threads the
//                      condition into the caller's control flow, stop a loop from vectorising; the
//                      masks cost a few integer operations and stay data flow. NaN-transparent:
//                      the chosen operand's bits are returned unchanged.
//   lane_bits<T>       the unsigned integer of T's width (float: 32 bits, double: 64).
//   to_bits, from_bits T <-> its bits (std::memcpy, which the optimiser turns into a register move).
//   working_t<T>       the working precision of an algorithm whose float version evaluates in
//                      double (the float products of unit quantities are exact there, so the float
//                      result is rounded once): double for float, T itself otherwise. The Euler
//                      extraction, slerp's final combination and the batch Euler loops use it.
//
// The square roots of lane code stay with their users: kernels::sqrt / kernels::detail::loop_sqrt
// (correctly rounded, kernels.hpp) and the batch layer's Newton sqrt and rsqrt
// (batch/elements.hpp), because they depend on the kernels' error-free products.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "fp_bits.hpp"
#include "platform.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace detail {

template <class T> struct lane_bits;
template <> struct lane_bits<float> { using type = std::uint32_t; };
template <> struct lane_bits<double> { using type = std::uint64_t; };

template <class T> ORIENT_FORCE_INLINE typename lane_bits<T>::type to_bits(T v) noexcept { return bits_of_value(v); }
template <class T> ORIENT_FORCE_INLINE T from_bits(typename lane_bits<T>::type b) noexcept {
  T v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

ORIENT_FORCE_INLINE double pick(bool c, double a, double b) noexcept {
  const std::uint64_t m = std::uint64_t{0} - static_cast<std::uint64_t>(c);
  return from_bits<double>((to_bits(a) & m) | (to_bits(b) & ~m));
}
ORIENT_FORCE_INLINE float pick(bool c, float a, float b) noexcept {
  const std::uint32_t m = std::uint32_t{0} - static_cast<std::uint32_t>(c);
  return from_bits<float>((to_bits(a) & m) | (to_bits(b) & ~m));
}
ORIENT_FORCE_INLINE long double pick(bool c, long double a, long double b) noexcept { return c ? a : b; }

template <class T> using working_t = std::conditional_t<std::is_same<T, float>::value, double, T>;

}  // namespace detail
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
