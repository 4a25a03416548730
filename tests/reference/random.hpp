// Seeded random and adversarial inputs for orient's tests, the same on every run and machine
// (std::mt19937_64 is fully specified; we do our own mapping to floats instead of relying on
// std::uniform_real_distribution, whose algorithm is implementation-defined).
#pragma once

#include <orient/orient.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "mp.hpp"

namespace ref {

class rng {
 public:
  explicit rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller; deterministic).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /// A unit quaternion uniformly distributed over the rotations, in 113-bit precision (so tests
  /// can round it to T once, or keep it exact as a reference).
  quat unit_quat() {
    quat q{real(normal()), real(normal()), real(normal()), real(normal())};
    return normalize(q);
  }
  /// A unit vector uniformly distributed on the sphere, in 113-bit precision.
  vec3 unit_vec3() { return normalize(vec3{real(normal()), real(normal()), real(normal())}); }

  /// A unit quaternion of T: the exact uniform quaternion rounded to T component-wise, so it is
  /// unit to within about one eps of T.
  template <class T> orient::quat<T> unit_quat_of() { return to<T>(unit_quat()); }
  template <class T> orient::vec3<T> unit_vec3_of() { return to<T>(unit_vec3()); }

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

/// The exact rotation by `angle` about a random axis, in 113-bit precision.
inline quat rotation_by(rng& r, const real& angle) { return from_axis_angle(r.unit_vec3(), angle); }

}  // namespace ref
