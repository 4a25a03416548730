// Benchmarks of orient/kernels.hpp against libm (std::sin, std::cos, std::atan2, std::atan): arrays of 4096
// seeded inputs, one call per element, names <function>/<f32|f64>/<orient|orient_bounded|libm>.
// items_per_second counts elements, so ns/op = 1e9 / items_per_second. main() is orient_bench.cpp's.
//
//   sincos    inputs uniform in [-pi, pi] (rotation angles), both results stored
//   sin, cos  same inputs
//   sinc      inputs uniform in [-pi, pi]; libm variant is x == 0 ? 1 : sin(x)/x
//   atan2     (y, x) independent standard normals
//   atan      inputs normal with sigma 3
// "orient" is the checked function (fallback to libm beyond the domain: one branch per call, which
// keeps GCC from vectorising the loop); "orient_bounded" is the branch-free twin.
#include <benchmark/benchmark.h>

#include <orient/kernels.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace {

constexpr std::size_t kernel_count = 4096;

template <class T> struct kernel_inputs { std::vector<T> angle, x, y, normal3, unit; };

template <class T> const kernel_inputs<T>& kernel_data() {
  static const kernel_inputs<T> in = [] {
    std::mt19937_64 engine(20261213);
    std::uniform_real_distribution<double> angle(-3.14159265358979, 3.14159265358979), unit(-1.0, 1.0);
    std::normal_distribution<double> normal;
    kernel_inputs<T> r;
    for (std::size_t i = 0; i < kernel_count; ++i) {
      r.angle.push_back(static_cast<T>(angle(engine)));
      r.x.push_back(static_cast<T>(normal(engine)));
      r.y.push_back(static_cast<T>(normal(engine)));
      r.normal3.push_back(static_cast<T>(3.0 * normal(engine)));
      r.unit.push_back(static_cast<T>(unit(engine)));
    }
    return r;
  }();
  return in;
}

template <class T, class F> void unary(benchmark::State& state, const std::vector<T>& in, F f) {
  std::vector<T> out(kernel_count);
  const T* src = in.data();
  T* dst = out.data();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kernel_count; ++i) dst[i] = f(src[i]);
    benchmark::DoNotOptimize(dst);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kernel_count));
}

template <class T, class F> void binary(benchmark::State& state, const std::vector<T>& a, const std::vector<T>& b, F f) {
  std::vector<T> out(kernel_count);
  const T* pa = a.data();
  const T* pb = b.data();
  T* dst = out.data();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kernel_count; ++i) dst[i] = f(pa[i], pb[i]);
    benchmark::DoNotOptimize(dst);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kernel_count));
}

/// sincos: both results stored (two output arrays), as slerp and from_euler use them.
template <class T, class F> void both(benchmark::State& state, const std::vector<T>& in, F f) {
  std::vector<T> s(kernel_count), c(kernel_count);
  const T* src = in.data();
  T* ps = s.data();
  T* pc = c.data();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kernel_count; ++i) {
      const auto r = f(src[i]);
      ps[i] = r.first;
      pc[i] = r.second;
    }
    benchmark::DoNotOptimize(ps);
    benchmark::DoNotOptimize(pc);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kernel_count));
}

namespace kn = orient::kernels;

template <class T> void sincos_orient(benchmark::State& s) {
  both<T>(s, kernel_data<T>().angle, [](T x) {
    const auto r = kn::sincos(x);
    return std::pair<T, T>(r.sin, r.cos);
  });
}
template <class T> void sincos_orient_bounded(benchmark::State& s) {
  both<T>(s, kernel_data<T>().angle, [](T x) {
    const auto r = kn::sincos_bounded(x);
    return std::pair<T, T>(r.sin, r.cos);
  });
}
template <class T> void sincos_libm(benchmark::State& s) {
  both<T>(s, kernel_data<T>().angle, [](T x) { return std::pair<T, T>(std::sin(x), std::cos(x)); });
}
template <class T> void sin_orient(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return kn::sin(x); });
}
template <class T> void sin_orient_bounded(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return kn::sin_bounded(x); });
}
template <class T> void sin_libm(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return std::sin(x); });
}
template <class T> void cos_orient(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return kn::cos(x); });
}
template <class T> void cos_orient_bounded(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return kn::cos_bounded(x); });
}
template <class T> void cos_libm(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return std::cos(x); });
}
template <class T> void sinc_orient(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return kn::sinc(x); });
}
template <class T> void sinc_orient_bounded(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return kn::sinc_bounded(x); });
}
template <class T> void sinc_libm(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().angle, [](T x) { return x == T(0) ? T(1) : std::sin(x) / x; });
}
template <class T> void atan2_orient(benchmark::State& s) {
  binary<T>(s, kernel_data<T>().y, kernel_data<T>().x, [](T y, T x) { return kn::atan2(y, x); });
}
template <class T> void atan2_libm(benchmark::State& s) {
  binary<T>(s, kernel_data<T>().y, kernel_data<T>().x, [](T y, T x) { return std::atan2(y, x); });
}
template <class T> void atan_orient(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().normal3, [](T x) { return kn::atan(x); });
}
template <class T> void atan_libm(benchmark::State& s) {
  unary<T>(s, kernel_data<T>().normal3, [](T x) { return std::atan(x); });
}

#define ORIENT_KERNEL_BENCH(fn, lib)                             \
  BENCHMARK_TEMPLATE(fn##_##lib, float)->Name(#fn "/f32/" #lib); \
  BENCHMARK_TEMPLATE(fn##_##lib, double)->Name(#fn "/f64/" #lib)

ORIENT_KERNEL_BENCH(sincos, orient);
ORIENT_KERNEL_BENCH(sincos, orient_bounded);
ORIENT_KERNEL_BENCH(sincos, libm);
ORIENT_KERNEL_BENCH(sin, orient);
ORIENT_KERNEL_BENCH(sin, orient_bounded);
ORIENT_KERNEL_BENCH(sin, libm);
ORIENT_KERNEL_BENCH(cos, orient);
ORIENT_KERNEL_BENCH(cos, orient_bounded);
ORIENT_KERNEL_BENCH(cos, libm);
ORIENT_KERNEL_BENCH(sinc, orient);
ORIENT_KERNEL_BENCH(sinc, orient_bounded);
ORIENT_KERNEL_BENCH(sinc, libm);
ORIENT_KERNEL_BENCH(atan2, orient);
ORIENT_KERNEL_BENCH(atan2, libm);
ORIENT_KERNEL_BENCH(atan, orient);
ORIENT_KERNEL_BENCH(atan, libm);

}  // namespace
