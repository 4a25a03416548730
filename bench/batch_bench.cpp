// Benchmarks of orient/batch.hpp: ns per element over arrays of 4096 (the seeded inputs of
// bench_inputs.hpp, the same as orient_bench's), named batch_<op>/<f32|f64>/<variant>:
//   orient          the batch op on structure-of-arrays views
//   orient_aos      the batch op on arrays of orient's structs (where it is offered)
//   orient_scalar   a plain loop over the scalar API on arrays of structs
//   glm, eigen      a plain loop over the peer's scalar API on its own types
// plus batch_copy/<f32|f64>/memory, a copy of 8 arrays into 8 others (bytes_per_second counts
// bytes read + written), the memory floor tools/perf/render_performance.py divides by; and
// batch_curves_<bezier|squad|bspline>/<f32|f64>/<orient|orient_scalar>: 64 curves (a skeleton) of
// 64 keys each at one time t per iteration (a frame time moving through the domain), ns per curve:
// batch::evaluate against the plain loop out[i] = curves[i].evaluate(t) (docs/batch.md, "Curves").
// main() is orient_bench.cpp's.
#include <benchmark/benchmark.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>

#include <Eigen/Geometry>

#include <orient/batch.hpp>
#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include "bench_inputs.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace bench_support;
namespace batch = orient::batch;

/// The shared inputs as structure-of-arrays. All arrays live in one pool, each starting 4 cache
/// lines further into the 4 KiB page than the previous one: 4096-element arrays
/// allocated one by one start at the same offset within a page, and a loop over a dozen of them
/// then fights over the same L1 sets (measured: quat_mul f64 1.6 ns instead of 0.9).
template <class T> struct soa_inputs {
  static constexpr std::size_t arrays = 15 + 9 + 10 + 9;
  static constexpr std::size_t stride = count + 256 / sizeof(T);  // 4 cache lines further each
  std::vector<T> pool = std::vector<T>(arrays * stride);
  T* arr(std::size_t k) { return pool.data() + k * stride; }
  const T* arr(std::size_t k) const { return pool.data() + k * stride; }
  // 0-3 q, 4-7 p, 8-10 a, 11-13 e, 14 t, 15-23 m, 24-27 out q, 28-30 out v, 31-33 out e, 34-42 out m
  soa_inputs() {
    const inputs<T>& in = shared_inputs<T>();
    for (std::size_t i = 0; i < count; ++i) {
      const T v[15] = {in.q[i].w, in.q[i].x, in.q[i].y, in.q[i].z,  in.p[i].w,  in.p[i].x,  in.p[i].y, in.p[i].z,
                       in.a[i].x, in.a[i].y, in.a[i].z, in.e[i].a0, in.e[i].a1, in.e[i].a2, in.t[i]};
      for (std::size_t k = 0; k < 15; ++k) arr(k)[i] = v[k];
      for (std::size_t k = 0; k < 9; ++k) arr(15 + k)[i] = in.m[i].data()[k];
    }
  }
  batch::quat_view<const T> q() const { return {arr(0), arr(1), arr(2), arr(3), count}; }
  batch::quat_view<const T> p() const { return {arr(4), arr(5), arr(6), arr(7), count}; }
  batch::vec3_view<const T> a() const { return {arr(8), arr(9), arr(10), count}; }
  batch::euler_view<const T> e() const { return {arr(11), arr(12), arr(13), count}; }
  batch::span<const T> ts() const { return {arr(14), count}; }
  batch::mat3_view<const T> mats() const {
    return {{arr(15), arr(16), arr(17), arr(18), arr(19), arr(20), arr(21), arr(22), arr(23)}, count};
  }
  batch::quat_view<T> out_q() { return {arr(24), arr(25), arr(26), arr(27), count}; }
  batch::vec3_view<T> out_v() { return {arr(28), arr(29), arr(30), count}; }
  batch::euler_view<T> out_e() { return {arr(31), arr(32), arr(33), count}; }
  batch::mat3_view<T> out_m() {
    return {{arr(34), arr(35), arr(36), arr(37), arr(38), arr(39), arr(40), arr(41), arr(42)}, count};
  }
};

/// Times one call of `op()` over the whole batch per iteration.
template <class Op> void run_batch(benchmark::State& state, Op op) {
  for (auto _ : state) {
    op();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(count));
}

template <class T> void register_batch() {
  static soa_inputs<T> s;
  const inputs<T>& in = shared_inputs<T>();
  const char* ty = type_name<T>();
  using gquat = glm::qua<T>;
  using gvec = glm::vec<3, T>;
  using gmat = glm::mat<3, 3, T>;
  using equat = Eigen::Quaternion<T>;
  using evec = Eigen::Matrix<T, 3, 1>;
  using emat = Eigen::Matrix<T, 3, 3>;
  static const auto& gq = shared_glm_inputs<T>().q;
  static const auto& gp = shared_glm_inputs<T>().p;
  static const auto& ga = shared_glm_inputs<T>().a;
  static const auto& gm = shared_glm_inputs<T>().m;
  static const auto& eq = shared_eigen_inputs<T>().q;
  static const auto& ep = shared_eigen_inputs<T>().p;
  static const auto& ea = shared_eigen_inputs<T>().a;
  static const auto& em = shared_eigen_inputs<T>().m;
  static std::vector<orient::quat<T>> aos_q(count);
  static std::vector<orient::vec3<T>> aos_v(count);
  static std::vector<orient::mat3<T>> aos_m(count);
  const batch::span<const orient::quat<T>> in_q{in.q.data(), count}, in_p{in.p.data(), count};
  const batch::span<const orient::vec3<T>> in_a{in.a.data(), count};

  // ---- quaternion product ----
  add("batch_quat_mul", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::multiply(s.q(), s.p(), s.out_q()); }); });
  add("batch_quat_mul", ty, "orient_aos", [=](benchmark::State& st) {
    run_batch(st, [&] { batch::multiply(in_q, in_p, batch::span<orient::quat<T>>{aos_q.data(), count}); });
  });
  add("batch_quat_mul", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::quat<T>> o(count);
    run(st, o, [&](std::size_t i) { return in.q[i] * in.p[i]; });
  });
  add("batch_quat_mul", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return gq[i] * gp[i]; });
  });
  add("batch_quat_mul", ty, "eigen", [&](benchmark::State& st) {
    std::vector<equat> o(count);
    run(st, o, [&](std::size_t i) { return equat(eq[i] * ep[i]); });
  });

  // ---- rotate, one quaternion per vector ----
  add("batch_rotate", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::rotate(s.q(), s.a(), s.out_v()); }); });
  add("batch_rotate", ty, "orient_aos", [=](benchmark::State& st) {
    run_batch(st, [&] { batch::rotate(in_q, in_a, batch::span<orient::vec3<T>>{aos_v.data(), count}); });
  });
  add("batch_rotate", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::vec3<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::rotate(in.q[i], in.a[i]); });
  });
  add("batch_rotate", ty, "glm", [&](benchmark::State& st) {
    std::vector<gvec> o(count);
    run(st, o, [&](std::size_t i) { return gq[i] * ga[i]; });
  });
  add("batch_rotate", ty, "eigen", [&](benchmark::State& st) {
    std::vector<evec> o(count);
    run(st, o, [&](std::size_t i) { return evec(eq[i] * ea[i]); });
  });

  // ---- rotate many vectors by one quaternion (the peers' natural form: a matrix made once) ----
  add("batch_rotate_one", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::rotate(in.q[0], s.a(), s.out_v()); }); });
  add("batch_rotate_one", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::vec3<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::rotate(in.q[0], in.a[i]); });
  });
  add("batch_rotate_one", ty, "glm", [&](benchmark::State& st) {
    std::vector<gvec> o(count);
    const gmat r = glm::mat3_cast(gq[0]);
    run(st, o, [&](std::size_t i) { return r * ga[i]; });
  });
  add("batch_rotate_one", ty, "eigen", [&](benchmark::State& st) {
    std::vector<evec> o(count);
    const emat r = eq[0].toRotationMatrix();
    run(st, o, [&](std::size_t i) { return evec(r * ea[i]); });
  });

  // ---- quat -> mat3 ----
  add("batch_quat_to_mat3", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::to_mat3(s.q(), s.out_m()); }); });
  add("batch_quat_to_mat3", ty, "orient_aos", [=](benchmark::State& st) {
    run_batch(st, [&] { batch::to_mat3(in_q, batch::span<orient::mat3<T>>{aos_m.data(), count}); });
  });
  add("batch_quat_to_mat3", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::mat3<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::to_mat3(in.q[i]); });
  });
  add("batch_quat_to_mat3", ty, "glm", [&](benchmark::State& st) {
    std::vector<gmat> o(count);
    run(st, o, [&](std::size_t i) { return glm::mat3_cast(gq[i]); });
  });
  add("batch_quat_to_mat3", ty, "eigen", [&](benchmark::State& st) {
    std::vector<emat> o(count);
    run(st, o, [&](std::size_t i) { return emat(eq[i].toRotationMatrix()); });
  });

  // ---- mat3 -> quat ----
  add("batch_mat3_to_quat", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::to_quat(s.mats(), s.out_q()); }); });
  add("batch_mat3_to_quat", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::quat<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::to_quat(in.m[i]); });
  });
  add("batch_mat3_to_quat", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return glm::quat_cast(gm[i]); });
  });
  add("batch_mat3_to_quat", ty, "eigen", [&](benchmark::State& st) {
    std::vector<equat> o(count);
    run(st, o, [&](std::size_t i) { return equat(em[i]); });
  });

  // ---- normalize ----
  add("batch_normalize", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::normalize(s.q(), s.out_q()); }); });
  add("batch_normalize", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::quat<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::normalize(in.q[i]); });
  });
  add("batch_normalize", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return glm::normalize(gq[i]); });
  });
  add("batch_normalize", ty, "eigen", [&](benchmark::State& st) {
    std::vector<equat> o(count);
    run(st, o, [&](std::size_t i) { return eq[i].normalized(); });
  });

  // ---- slerp, nlerp with per-element t ----
  add("batch_slerp", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::slerp(s.q(), s.p(), s.ts(), s.out_q()); }); });
  add("batch_slerp", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::quat<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::slerp(in.q[i], in.p[i], in.t[i]); });
  });
  add("batch_slerp", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return glm::slerp(gq[i], gp[i], in.t[i]); });
  });
  add("batch_slerp", ty, "eigen", [&](benchmark::State& st) {
    std::vector<equat> o(count);
    run(st, o, [&](std::size_t i) { return equat(eq[i].slerp(in.t[i], ep[i])); });
  });
  add("batch_nlerp", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::nlerp(s.q(), s.p(), s.ts(), s.out_q()); }); });
  add("batch_nlerp", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::quat<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::nlerp(in.q[i], in.p[i], in.t[i]); });
  });
  add("batch_nlerp", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return glm::fastMix(gq[i], glm::dot(gq[i], gp[i]) < T(0) ? -gp[i] : gp[i], in.t[i]); });
  });

  // ---- Euler angles, intrinsic xyz (GLM's eulerAngleXYZ) ----
  add("batch_euler_to_quat_xyz", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::from_euler(s.e(), orient::intrinsic::xyz, s.out_q()); }); });
  add("batch_euler_to_quat_xyz", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::quat<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::from_euler(in.e[i], orient::intrinsic::xyz); });
  });
  add("batch_euler_to_quat_xyz", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return glm::quat_cast(glm::eulerAngleXYZ(in.e[i].a0, in.e[i].a1, in.e[i].a2)); });
  });
  add("batch_euler_to_quat_xyz", ty, "eigen", [&](benchmark::State& st) {
    std::vector<equat> o(count);
    run(st, o, [&](std::size_t i) {
      using aa = Eigen::AngleAxis<T>;
      return equat(aa(in.e[i].a0, evec::UnitX()) * aa(in.e[i].a1, evec::UnitY()) * aa(in.e[i].a2, evec::UnitZ()));
    });
  });
  add("batch_quat_to_euler_xyz", ty, "orient",
      [&](benchmark::State& st) { run_batch(st, [&] { batch::to_euler(s.q(), orient::intrinsic::xyz, s.out_e()); }); });
  add("batch_quat_to_euler_xyz", ty, "orient_scalar", [&](benchmark::State& st) {
    std::vector<orient::euler<T>> o(count);
    run(st, o, [&](std::size_t i) { return orient::to_euler(in.q[i], orient::intrinsic::xyz); });
  });
  add("batch_quat_to_euler_xyz", ty, "glm", [&](benchmark::State& st) {
    std::vector<gvec> o(count);
    run(st, o, [&](std::size_t i) {
      gvec r;
      glm::extractEulerAngleXYZ(glm::mat4_cast(gq[i]), r.x, r.y, r.z);
      return r;
    });
  });
  add("batch_quat_to_euler_xyz", ty, "eigen", [&](benchmark::State& st) {
    std::vector<evec> o(count);
    run(st, o, [&](std::size_t i) { return evec(eq[i].toRotationMatrix().eulerAngles(0, 1, 2)); });
  });

  // ---- memory floor: 8 arrays in, 8 out ----
  add("batch_copy", ty, "memory", [&](benchmark::State& st) {
    static std::vector<T> src(8 * count, T(1)), dst(8 * count);
    for (auto _ : st) {
      const T* a = src.data();
      T* b = dst.data();
      for (std::size_t i = 0; i < 8 * count; ++i) b[i] = a[i];
      benchmark::DoNotOptimize(b);
      benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(count));
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(16 * count * sizeof(T)));
  });
}

/// The skeleton of the curve benchmarks: 64 joints, each a random walk of 64 keys 0.2 .. 1.2 rad
/// apart at times 0, 1, ..., 63 (keys sampled per frame, as exported animation is).
constexpr std::size_t joints = 64, joint_keys = 64;
template <class T> const std::vector<std::vector<orient::quat<T>>>& skeleton_keys() {
  static const std::vector<std::vector<orient::quat<T>>> keys = [] {
    std::mt19937_64 engine(2026);
    const auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
    const auto unit_vec = [&] {
      const double z = 2 * uniform() - 1, a = 6.283185307179586 * uniform(), r = std::sqrt(1 - z * z);
      return orient::vec3<T>{static_cast<T>(r * std::cos(a)), static_cast<T>(r * std::sin(a)), static_cast<T>(z)};
    };
    std::vector<std::vector<orient::quat<T>>> all(joints);
    for (auto& k : all) {
      // Each draw in a statement of its own: the order of a call's arguments is unspecified, and
      // g++ and clang++ take them in opposite orders (the two builds would time other curves).
      const orient::vec3<T> first_axis = unit_vec();
      orient::quat<T> q = orient::from_axis_angle(first_axis, static_cast<T>(3 * uniform()));
      for (std::size_t i = 0; i < joint_keys; ++i) {
        k.push_back(q);
        const orient::vec3<T> axis = unit_vec();
        q = orient::normalize(q * orient::from_axis_angle(axis, static_cast<T>(0.2 + uniform())));
      }
    }
    return all;
  }();
  return keys;
}

/// batch_curves_<name>: batch::evaluate of the 64 curves at one t per iteration against the scalar
/// loop; t advances by a frame (1/30) per iteration and wraps at the domain's end.
template <class C> void register_curves(const char* name, const char* ty, std::vector<C> curves) {
  using T = typename C::value_type;
  static std::vector<orient::quat<T>> out(joints);
  static std::vector<C> storage;  // one call per C: lives as long as the benchmarks
  storage = std::move(curves);
  const std::vector<C>* cs = &storage;
  const T end = cs->front().times().back(), step = T(1) / T(30);
  const std::string op = std::string("batch_curves_") + name;
  add(op, ty, "orient", [=](benchmark::State& st) {
    T t = T(0);
    for (auto _ : st) {
      batch::evaluate(*cs, t, batch::span<orient::quat<T>>{out.data(), out.size()});
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
      t = t + step < end ? t + step : T(0);
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(joints));
  });
  add(op, ty, "orient_scalar", [=](benchmark::State& st) {
    T t = T(0);
    for (auto _ : st) {
      for (std::size_t i = 0; i < cs->size(); ++i) out[i] = (*cs)[i].evaluate(t);
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
      t = t + step < end ? t + step : T(0);
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(joints));
  });
}

template <class T> void register_curve_benchmarks() {
  const char* ty = type_name<T>();
  std::vector<orient::bezier_spline<T>> bz;
  std::vector<orient::squad_spline<T>> sq;
  std::vector<orient::cumulative_bspline<T>> bs;
  for (const auto& k : skeleton_keys<T>()) {
    bz.emplace_back(k);
    sq.emplace_back(k);
    bs.push_back(orient::cumulative_bspline<T>::interpolate(orient::detail::uniform_key_times<T>(k.size()), k));
  }
  register_curves("bezier", ty, std::move(bz));
  register_curves("squad", ty, std::move(sq));
  register_curves("bspline", ty, std::move(bs));
}

const bool registered = [] {
  register_batch<float>();
  register_batch<double>();
  register_curve_benchmarks<float>();
  register_curve_benchmarks<double>();
  return true;
}();

}  // namespace
