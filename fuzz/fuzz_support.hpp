// Shared machinery of orient's libFuzzer targets (fuzz/*.cpp).
//
// Input format (every target): byte 0 selects the scalar type (bit 0: 0 = float, 1 = double) and
// is also available to the target for its own choices (bits 1..7). Then each scalar the target
// asks for is 1 mode byte + sizeof(T) payload bytes (missing bytes read as zero):
//   mode % 4 == 0 or 3  the payload's bit pattern as T: every NaN payload, infinities, subnormals,
//                       huge and tiny values (half of all values, so that raw bits stay common);
//   mode % 4 == 1       special_value(payload byte 0): 0, -0, +-1, +-inf, NaNs, min, denorm_min,
//                       max, eps, pi, pi/2, ... (values a mutator rarely hits by flipping bits);
//   mode % 4 == 2       a moderate value: the payload as a signed integer scaled to [-8, 8).
// The fixed width (1 + sizeof(T) per value) lets fuzz/make_corpus.py write meaningful seeds.
//
// FUZZ_CHECK(cond, fmt, ...) prints the failed condition with the values given and traps, which
// libFuzzer reports as a crash and saves the input (reproduce with ./fuzz_x crash-file).
#pragma once

#include <orient/orient.hpp>

#include "../tests/element_checks.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <type_traits>

#define FUZZ_CHECK(cond, ...)                                                                  \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "\nFUZZ_CHECK failed at %s:%d: %s\n  ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                                       \
      std::fprintf(stderr, "\n");                                                              \
      __builtin_trap();                                                                        \
    }                                                                                          \
  } while (0)

namespace fz {

using LD = long double;  // reference precision: 64-bit significand on x86-64, 11 bits beyond double

template <class T> constexpr T eps = std::numeric_limits<T>::epsilon();

/// For printing: explicit widening (implicit float -> double promotion is a warning, an error here).
template <class T> double d(T x) { return static_cast<double>(x); }

template <class T> const char* type_name() { return std::is_same<T, float>::value ? "float" : "double"; }

/// The special values of the mode-1 table, indexed by a byte (modulo the table size).
template <class T> T special_value(std::uint8_t index) {
  using L = std::numeric_limits<T>;
  const T pi = orient::pi_v<T>;
  const T table[] = {T(0),
                     -T(0),
                     T(1),
                     T(-1),
                     T(0.5),
                     T(-0.5),
                     T(2),
                     L::infinity(),
                     -L::infinity(),
                     L::quiet_NaN(),
                     -L::quiet_NaN(),
                     L::signaling_NaN(),
                     L::min(),
                     -L::min(),
                     L::denorm_min(),
                     -L::denorm_min(),
                     L::max(),
                     -L::max(),
                     L::epsilon(),
                     T(1) + L::epsilon(),
                     T(1) - L::epsilon() / T(2),
                     pi,
                     -pi,
                     pi / T(2),
                     -pi / T(2),
                     pi / T(4),
                     std::sqrt(T(0.5)),
                     -std::sqrt(T(0.5)),
                     T(2) * pi,
                     std::sqrt(L::max()),
                     std::sqrt(L::min()),
                     T(1e-8),
                     T(3),
                     T(1) / T(3),
                     T(1e-4)};
  return table[index % (sizeof(table) / sizeof(table[0]))];
}

/// A cursor over the fuzzer's bytes.
class input {
 public:
  input(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}

  std::uint8_t byte() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  bool empty() const { return n_ == 0; }
  std::size_t remaining() const { return n_; }

  /// sizeof(U) bytes as U (zero-padded when the input runs out).
  template <class U> U raw() {
    unsigned char b[sizeof(U)] = {};
    for (std::size_t i = 0; i < sizeof(U); ++i) b[i] = byte();
    U v;
    std::memcpy(&v, b, sizeof(U));
    return v;
  }

  /// One scalar, in the encoding of the file comment.
  template <class T> T value() {
    using bits_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    using sbits_t = std::make_signed_t<bits_t>;
    const std::uint8_t mode = byte();
    const bits_t payload = raw<bits_t>();
    switch (mode % 4) {
      case 1:
        return special_value<T>(static_cast<std::uint8_t>(payload & 0xffu));
      case 2: {
        sbits_t s;
        std::memcpy(&s, &payload, sizeof s);
        // [-8, 8): the integer divided by 2^(bits - 4), exact in T up to its precision.
        return static_cast<T>(std::ldexp(static_cast<LD>(s), 4 - static_cast<int>(8 * sizeof(T))));
      }
      default: {
        T v;
        std::memcpy(&v, &payload, sizeof v);
        return v;
      }
    }
  }

  template <class T> orient::quat<T> quat() {
    const T w = value<T>(), x = value<T>(), y = value<T>(), z = value<T>();
    return {w, x, y, z};
  }
  template <class T> orient::vec3<T> vec3() {
    const T x = value<T>(), y = value<T>(), z = value<T>();
    return {x, y, z};
  }
  /// A unit quaternion: checked_normalize of four fuzzed values, the identity when it refuses them.
  template <class T> orient::quat<T> unit_quat() {
    const auto c = orient::checked_normalize(quat<T>());
    return c ? c.value : orient::quat<T>::identity();
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

// ---- predicates and long double references ---------------------------------------------------

using ft::all_nan;
using ft::any_nan;
/// Every component finite (ft::all_finite, tests/element_checks.hpp).
template <class V> bool finite(const V& value) { return ft::all_finite(value); }

template <class T> orient::quat<LD> widen(const orient::quat<T>& q) {
  return {static_cast<LD>(q.w), static_cast<LD>(q.x), static_cast<LD>(q.y), static_cast<LD>(q.z)};
}
template <class T> orient::vec3<LD> widen(const orient::vec3<T>& v) {
  return {static_cast<LD>(v.x), static_cast<LD>(v.y), static_cast<LD>(v.z)};
}
template <class T> orient::mat3<LD> widen(const orient::mat3<T>& m) {
  orient::mat3<LD> r{};
  for (std::size_t i = 0; i < 9; ++i) r.data()[i] = static_cast<LD>(m.data()[i]);
  return r;
}
/// max |M^T M - I| of m, computed in long double (absolute, not in eps).
template <class T> LD orthonormality_defect(const orient::mat3<T>& m) {
  const orient::mat3<LD> w = widen(m);
  const orient::mat3<LD> g = transpose(w) * w - orient::mat3<LD>::identity();
  LD worst = 0;
  for (std::size_t i = 0; i < 9; ++i) worst = std::fmax(worst, std::fabs(g.data()[i]));
  return worst;
}

/// | |q| - 1 | in units of T's eps, |q| computed in long double (exact squares of T values).
template <class T> LD unit_error(const orient::quat<T>& q) {
  const orient::quat<LD> w = widen(q);
  return std::fabs(std::sqrt(orient::dot(w, w)) - 1.0L) / static_cast<LD>(eps<T>);
}
template <class T> LD unit_error(const orient::vec3<T>& v) {
  const orient::vec3<LD> w = widen(v);
  return std::fabs(std::sqrt(orient::dot(w, w)) - 1.0L) / static_cast<LD>(eps<T>);
}

/// The rotation angle between q and p (any non-zero lengths), in long double, in units of T's eps.
template <class T, class U> LD angle_error(const orient::quat<T>& q, const orient::quat<U>& p) {
  return orient::angle_between(widen(q), widen(p)) / static_cast<LD>(eps<T>);
}

}  // namespace fz

/// The entry point of every target: byte 0 picks float or double, run<T>(in, selector) does the rest.
#define FUZZ_TARGET_BOTH_TYPES(run)                                                   \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    fz::input in(data, size);                                                         \
    const std::uint8_t selector = in.byte();                                          \
    if (selector & 1u)                                                                \
      run<double>(in, static_cast<std::uint8_t>(selector >> 1));                      \
    else                                                                              \
      run<float>(in, static_cast<std::uint8_t>(selector >> 1));                       \
    return 0;                                                                         \
  }
