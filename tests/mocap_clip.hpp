// The motion-capture style clip of the B-spline fit's test (tests/bspline_fit_test.cpp, 1000 keys)
// and benchmarks (bench/orient_bench.cpp's *_interpolate, 2000 keys): one generator, each caller
// supplying its own noise source.
#pragma once

#include <orient/orient.hpp>

#include <cstddef>
#include <vector>

namespace orient_clip {

/// Key times and keys.
template <class T> struct mocap_clip {
  std::vector<T> times;
  std::vector<orient::quat<T>> keys;
};

/// n keys at 120 Hz (times i / 120 s): the rotation vector of a smooth joint motion, each component a
/// sum of two sinusoids (amplitudes 0.3 .. 1.5 rad, frequencies 0.2 .. 2.9 Hz), times a small random
/// rotation whose rotation vector is three jitter() samples (the callers: normal, 1e-3 rad):
/// consecutive keys 0.3 .. 4.6 degrees apart. Computed in double, rounded once to T.
template <class T, class Jitter> mocap_clip<T> make_mocap_clip(std::size_t n, Jitter&& jitter) {
  const double two_pi = 6.283185307179586;
  // {amplitude rad, frequency Hz, phase rad} per term, two terms per component.
  const double terms[3][2][3] = {
      {{1.2, 0.3, 0.0}, {0.4, 1.7, 1.0}}, {{0.8, 0.5, 2.0}, {0.3, 2.9, 0.0}}, {{1.5, 0.2, 0.5}, {0.35, 1.1, 3.0}}};
  mocap_clip<T> clip;
  clip.times.reserve(n);
  clip.keys.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / 120.0;
    orient::vec3<double> motion{0, 0, 0};
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 2; ++k) motion[c] += terms[c][k][0] * std::sin(two_pi * terms[c][k][1] * t + terms[c][k][2]);
    const orient::vec3<double> noise{jitter(), jitter(), jitter()};  // braces: evaluated left to right
    clip.times.push_back(static_cast<T>(t));
    clip.keys.push_back(
        orient::cast<T>(orient::normalize(orient::from_rotation_vector(noise) * orient::from_rotation_vector(motion))));
  }
  return clip;
}

}  // namespace orient_clip
