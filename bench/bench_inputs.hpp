// Shared setup of the benchmarks (orient_bench.cpp, batch_bench.cpp): the seeded inputs (arrays of
// 4096), conversions to the peers' types, the timing loop and benchmark registration. Moved out of
// orient_bench.cpp unchanged so that every benchmark measures the same data.
#pragma once

#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>

#include <Eigen/Geometry>

#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../tests/mocap_clip.hpp"

namespace bench_support {

inline constexpr std::size_t count = 4096;

template <class T> struct inputs {
  std::vector<orient::quat<T>> q, p;
  std::vector<orient::vec3<T>> a, b;
  std::vector<orient::mat3<T>> m;
  std::vector<T> t;
  std::vector<orient::euler<T>> e;  // a0, a2 uniform in [-pi, pi], a1 in [-pi/2, pi/2]
};

template <class T> inputs<T> make_inputs() {
  std::mt19937_64 engine(20261213);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto unit_quat = [&] {
    return orient::normalize(orient::quat<T>{T(normal(engine)), T(normal(engine)), T(normal(engine)), T(normal(engine))});
  };
  auto unit_vec = [&] { return orient::normalize(orient::vec3<T>{T(normal(engine)), T(normal(engine)), T(normal(engine))}); };
  inputs<T> in;
  for (std::size_t i = 0; i < count; ++i) {
    in.q.push_back(unit_quat());
    in.p.push_back(unit_quat());
    in.a.push_back(unit_vec());
    in.b.push_back(unit_vec());
    in.m.push_back(orient::to_mat3(in.q.back()));
    in.t.push_back(T(uniform(engine)));
    const double pi = 3.14159265358979323846;
    in.e.push_back(
        {T(pi * (2 * uniform(engine) - 1)), T(0.5 * pi * (2 * uniform(engine) - 1)), T(pi * (2 * uniform(engine) - 1))});
  }
  return in;
}

template <class T> const inputs<T>& shared_inputs() {
  static const inputs<T> in = make_inputs<T>();
  return in;
}

/// Motion-capture style keys for the curve-fitting benchmarks (tests/mocap_clip.hpp, 1e-3 rad normal
/// noise from a fixed seed): deterministic.
template <class T> using mocap_clip = orient_clip::mocap_clip<T>;
template <class T> mocap_clip<T> make_mocap_clip(std::size_t n) {
  std::mt19937_64 engine(20261225);
  std::normal_distribution<double> noise(0.0, 1e-3);
  return orient_clip::make_mocap_clip<T>(n, [&] { return noise(engine); });
}

template <class To, class From, class Convert> std::vector<To> convert_all(const std::vector<From>& from, Convert convert) {
  std::vector<To> to;
  to.reserve(from.size());
  for (const From& x : from) to.push_back(convert(x));
  return to;
}

/// The inputs in GLM's and Eigen's types, converted once, outside any timed region.
template <class T> struct glm_inputs {
  std::vector<glm::qua<T>> q, p;
  std::vector<glm::vec<3, T>> a, b;
  std::vector<glm::mat<3, 3, T>> m;
};
template <class T> struct eigen_inputs {
  std::vector<Eigen::Quaternion<T>> q, p;
  std::vector<Eigen::Matrix<T, 3, 1>> a, b;
  std::vector<Eigen::Matrix<T, 3, 3>> m;
};

template <class T> const glm_inputs<T>& shared_glm_inputs() {
  static const glm_inputs<T> g = [] {
    const inputs<T>& in = shared_inputs<T>();
    const auto to = [](auto x) { return orient::to_glm(x); };
    return glm_inputs<T>{convert_all<glm::qua<T>>(in.q, to), convert_all<glm::qua<T>>(in.p, to),
                         convert_all<glm::vec<3, T>>(in.a, to), convert_all<glm::vec<3, T>>(in.b, to),
                         convert_all<glm::mat<3, 3, T>>(in.m, to)};
  }();
  return g;
}

template <class T> const eigen_inputs<T>& shared_eigen_inputs() {
  static const eigen_inputs<T> e = [] {
    const inputs<T>& in = shared_inputs<T>();
    const auto to = [](auto x) { return orient::to_eigen(x); };
    return eigen_inputs<T>{convert_all<Eigen::Quaternion<T>>(in.q, to), convert_all<Eigen::Quaternion<T>>(in.p, to),
                           convert_all<Eigen::Matrix<T, 3, 1>>(in.a, to), convert_all<Eigen::Matrix<T, 3, 1>>(in.b, to),
                           convert_all<Eigen::Matrix<T, 3, 3>>(in.m, to)};
  }();
  return e;
}

/// Times `kernel(i)` over i in [0, count) and reports elements per second.
template <class Kernel, class Out> void run(benchmark::State& state, std::vector<Out>& out, Kernel kernel) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = kernel(i);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(count));
}

template <class T> const char* type_name() { return sizeof(T) == 4 ? "f32" : "f64"; }

template <class F> void add(const std::string& op, const char* type, const char* lib, F f) {
  benchmark::RegisterBenchmark((op + "/" + type + "/" + lib).c_str(), f);
}

}  // namespace bench_support
