// Key sets for the curve tests (tests/curves_test.cpp, tests/batch_curves_test.cpp): random walks of
// rotations, and adversarial sequences (identical consecutive keys, keys negated and 1e-7 rad apart,
// 180-degree segments, 1e-8 rad segments, long 2 .. 3.1 rad steps), drawn from the reference rng so
// that a seed gives the same keys in every test and type.
#pragma once

#include <orient/orient.hpp>

#include <cstddef>
#include <vector>

#include "reference/mp.hpp"
#include "reference/random.hpp"

namespace curve_keys {

/// Keys at times.
template <class T> struct key_set {
  std::vector<T> times;
  std::vector<orient::quat<T>> keys;
};

/// A random walk of n keys 0.2 .. 1.2 rad apart with random signs, from time `start`, gaps 1
/// (uniform_times) or uniform in [0.4, 2.0].
template <class T> key_set<T> random_keys(ref::rng& r, std::size_t n, bool uniform_times, T start = T(0)) {
  key_set<T> k;
  ref::quat q = r.unit_quat();
  T t = start;
  for (std::size_t i = 0; i < n; ++i) {
    k.keys.push_back(ref::to<T>(r.uniform() < 0.5 ? q : -q));
    k.times.push_back(t);
    q = q * ref::rotation_by(r, ref::real(r.uniform(0.2, 1.2)));
    t += uniform_times ? T(1) : static_cast<T>(r.uniform(0.4, 2.0));
  }
  return k;
}

/// 12 adversarial keys, the step kinds cycling with (i + trial) % 6: identical, negated and 1e-7 rad
/// on (antipodal-ish), 180 degrees, 1e-8 rad, 2 .. 3.1 rad, 0.1 .. 1 rad; gaps 1 for even trials,
/// else uniform in [0.3, 3.0].
template <class T> key_set<T> adversarial_keys(ref::rng& r, int trial) {
  key_set<T> k;
  ref::quat q = r.unit_quat();
  T t = T(0);
  for (int i = 0; i < 12; ++i) {
    k.keys.push_back(ref::to<T>(q));
    k.times.push_back(t);
    t += trial % 2 == 0 ? T(1) : static_cast<T>(r.uniform(0.3, 3.0));
    switch ((i + trial) % 6) {
      case 0:
        break;  // identical key
      case 1:
        q = -(q * ref::rotation_by(r, ref::real(1e-7)));
        break;  // antipodal-ish
      case 2:
        q = q * ref::rotation_by(r, ref::real(3.14159265358979323846));
        break;  // 180 degrees
      case 3:
        q = q * ref::rotation_by(r, ref::real(1e-8));
        break;  // tiny
      case 4:
        q = q * ref::rotation_by(r, ref::real(r.uniform(2.0, 3.1)));
        break;  // long
      default:
        q = q * ref::rotation_by(r, ref::real(r.uniform(0.1, 1.0)));
        break;
    }
  }
  return k;
}

}  // namespace curve_keys
