// Benchmarks of orient/batch.hpp: ns per element over arrays of 4096 (the seeded inputs of
// bench_inputs.hpp, the same as orient_bench's), named batch_<op>/<f32|f64>/<variant>:
//   orient          the batch op on structure-of-arrays views
//   orient_aos      the batch op on arrays of orient's structs (where it is offered)
//   orient_scalar   a plain loop over the scalar API on arrays of structs
//   glm, eigen      a plain loop over the peer's scalar API on its own types
// plus batch_copy/<f32|f64>/memory, a copy of 8 arrays into 8 others (bytes_per_second counts
// bytes read + written), the memory floor tools/perf/render_performance.py divides by.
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

#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

using namespace bench_support;
namespace batch = orient::batch;

/// The shared inputs as structure-of-arrays.
template <class T>
struct soa_inputs {
  std::vector<T> qw, qx, qy, qz, pw, px, py, pz, ax, ay, az, e0, e1, e2, t;
  std::vector<T> m[9];
  // outputs
  std::vector<T> ow, ox, oy, oz, vx, vy, vz, o0, o1, o2;
  std::vector<T> om[9];
  soa_inputs() {
    const inputs<T>& in = shared_inputs<T>();
    for (std::size_t i = 0; i < count; ++i) {
      qw.push_back(in.q[i].w); qx.push_back(in.q[i].x); qy.push_back(in.q[i].y); qz.push_back(in.q[i].z);
      pw.push_back(in.p[i].w); px.push_back(in.p[i].x); py.push_back(in.p[i].y); pz.push_back(in.p[i].z);
      ax.push_back(in.a[i].x); ay.push_back(in.a[i].y); az.push_back(in.a[i].z);
      e0.push_back(in.e[i].a0); e1.push_back(in.e[i].a1); e2.push_back(in.e[i].a2);
      t.push_back(in.t[i]);
      for (std::size_t k = 0; k < 9; ++k) m[k].push_back(in.m[i].data()[k]);
    }
    for (auto* v : {&ow, &ox, &oy, &oz, &vx, &vy, &vz, &o0, &o1, &o2}) v->resize(count);
    for (auto& v : om) v.resize(count);
  }
  batch::quat_view<const T> q() const { return {qw.data(), qx.data(), qy.data(), qz.data(), count}; }
  batch::quat_view<const T> p() const { return {pw.data(), px.data(), py.data(), pz.data(), count}; }
  batch::vec3_view<const T> a() const { return {ax.data(), ay.data(), az.data(), count}; }
  batch::euler_view<const T> e() const { return {e0.data(), e1.data(), e2.data(), count}; }
  batch::span<const T> ts() const { return {t.data(), count}; }
  batch::mat3_view<const T> mats() const {
    return {{m[0].data(), m[1].data(), m[2].data(), m[3].data(), m[4].data(), m[5].data(), m[6].data(), m[7].data(), m[8].data()}, count};
  }
  batch::quat_view<T> out_q() { return {ow.data(), ox.data(), oy.data(), oz.data(), count}; }
  batch::vec3_view<T> out_v() { return {vx.data(), vy.data(), vz.data(), count}; }
  batch::euler_view<T> out_e() { return {o0.data(), o1.data(), o2.data(), count}; }
  batch::mat3_view<T> out_m() {
    return {{om[0].data(), om[1].data(), om[2].data(), om[3].data(), om[4].data(), om[5].data(), om[6].data(), om[7].data(), om[8].data()}, count};
  }
};

/// Times one call of `op()` over the whole batch per iteration.
template <class Op>
void run_batch(benchmark::State& state, Op op) {
  for (auto _ : state) {
    op();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(count));
}

template <class T>
void register_batch() {
  static soa_inputs<T> s;
  const inputs<T>& in = shared_inputs<T>();
  const char* ty = type_name<T>();
  using gquat = glm::qua<T>;
  using gvec = glm::vec<3, T>;
  using gmat = glm::mat<3, 3, T>;
  using equat = Eigen::Quaternion<T>;
  using evec = Eigen::Matrix<T, 3, 1>;
  using emat = Eigen::Matrix<T, 3, 3>;
  static const auto gq = convert_all<gquat>(in.q, [](auto x) { return orient::to_glm(x); });
  static const auto gp = convert_all<gquat>(in.p, [](auto x) { return orient::to_glm(x); });
  static const auto ga = convert_all<gvec>(in.a, [](auto x) { return orient::to_glm(x); });
  static const auto gm = convert_all<gmat>(in.m, [](auto x) { return orient::to_glm(x); });
  static const auto eq = convert_all<equat>(in.q, [](auto x) { return orient::to_eigen(x); });
  static const auto ep = convert_all<equat>(in.p, [](auto x) { return orient::to_eigen(x); });
  static const auto ea = convert_all<evec>(in.a, [](auto x) { return orient::to_eigen(x); });
  static const auto em = convert_all<emat>(in.m, [](auto x) { return orient::to_eigen(x); });
  static std::vector<orient::quat<T>> aos_q(count);
  static std::vector<orient::vec3<T>> aos_v(count);
  static std::vector<orient::mat3<T>> aos_m(count);
  const batch::span<const orient::quat<T>> in_q{in.q.data(), count}, in_p{in.p.data(), count};
  const batch::span<const orient::vec3<T>> in_a{in.a.data(), count};

  // ---- quaternion product ----
  add("batch_quat_mul", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::multiply(s.q(), s.p(), s.out_q()); }); });
  add("batch_quat_mul", ty, "orient_aos", [=](benchmark::State& st) { run_batch(st, [&] { batch::multiply(in_q, in_p, batch::span<orient::quat<T>>{aos_q.data(), count}); }); });
  add("batch_quat_mul", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::quat<T>> o(count); run(st, o, [&](std::size_t i) { return in.q[i] * in.p[i]; }); });
  add("batch_quat_mul", ty, "glm", [&](benchmark::State& st) { std::vector<gquat> o(count); run(st, o, [&](std::size_t i) { return gq[i] * gp[i]; }); });
  add("batch_quat_mul", ty, "eigen", [&](benchmark::State& st) { std::vector<equat> o(count); run(st, o, [&](std::size_t i) { return equat(eq[i] * ep[i]); }); });

  // ---- rotate, one quaternion per vector ----
  add("batch_rotate", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::rotate(s.q(), s.a(), s.out_v()); }); });
  add("batch_rotate", ty, "orient_aos", [=](benchmark::State& st) { run_batch(st, [&] { batch::rotate(in_q, in_a, batch::span<orient::vec3<T>>{aos_v.data(), count}); }); });
  add("batch_rotate", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::vec3<T>> o(count); run(st, o, [&](std::size_t i) { return orient::rotate(in.q[i], in.a[i]); }); });
  add("batch_rotate", ty, "glm", [&](benchmark::State& st) { std::vector<gvec> o(count); run(st, o, [&](std::size_t i) { return gq[i] * ga[i]; }); });
  add("batch_rotate", ty, "eigen", [&](benchmark::State& st) { std::vector<evec> o(count); run(st, o, [&](std::size_t i) { return evec(eq[i] * ea[i]); }); });

  // ---- rotate many vectors by one quaternion (the peers' natural form: a matrix made once) ----
  add("batch_rotate_one", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::rotate(in.q[0], s.a(), s.out_v()); }); });
  add("batch_rotate_one", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::vec3<T>> o(count); run(st, o, [&](std::size_t i) { return orient::rotate(in.q[0], in.a[i]); }); });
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
  add("batch_quat_to_mat3", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::to_mat3(s.q(), s.out_m()); }); });
  add("batch_quat_to_mat3", ty, "orient_aos", [=](benchmark::State& st) { run_batch(st, [&] { batch::to_mat3(in_q, batch::span<orient::mat3<T>>{aos_m.data(), count}); }); });
  add("batch_quat_to_mat3", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::mat3<T>> o(count); run(st, o, [&](std::size_t i) { return orient::to_mat3(in.q[i]); }); });
  add("batch_quat_to_mat3", ty, "glm", [&](benchmark::State& st) { std::vector<gmat> o(count); run(st, o, [&](std::size_t i) { return glm::mat3_cast(gq[i]); }); });
  add("batch_quat_to_mat3", ty, "eigen", [&](benchmark::State& st) { std::vector<emat> o(count); run(st, o, [&](std::size_t i) { return emat(eq[i].toRotationMatrix()); }); });

  // ---- mat3 -> quat ----
  add("batch_mat3_to_quat", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::to_quat(s.mats(), s.out_q()); }); });
  add("batch_mat3_to_quat", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::quat<T>> o(count); run(st, o, [&](std::size_t i) { return orient::to_quat(in.m[i]); }); });
  add("batch_mat3_to_quat", ty, "glm", [&](benchmark::State& st) { std::vector<gquat> o(count); run(st, o, [&](std::size_t i) { return glm::quat_cast(gm[i]); }); });
  add("batch_mat3_to_quat", ty, "eigen", [&](benchmark::State& st) { std::vector<equat> o(count); run(st, o, [&](std::size_t i) { return equat(em[i]); }); });

  // ---- normalize ----
  add("batch_normalize", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::normalize(s.q(), s.out_q()); }); });
  add("batch_normalize", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::quat<T>> o(count); run(st, o, [&](std::size_t i) { return orient::normalize(in.q[i]); }); });
  add("batch_normalize", ty, "glm", [&](benchmark::State& st) { std::vector<gquat> o(count); run(st, o, [&](std::size_t i) { return glm::normalize(gq[i]); }); });
  add("batch_normalize", ty, "eigen", [&](benchmark::State& st) { std::vector<equat> o(count); run(st, o, [&](std::size_t i) { return eq[i].normalized(); }); });

  // ---- slerp, nlerp with per-element t ----
  add("batch_slerp", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::slerp(s.q(), s.p(), s.ts(), s.out_q()); }); });
  add("batch_slerp", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::quat<T>> o(count); run(st, o, [&](std::size_t i) { return orient::slerp(in.q[i], in.p[i], in.t[i]); }); });
  add("batch_slerp", ty, "glm", [&](benchmark::State& st) { std::vector<gquat> o(count); run(st, o, [&](std::size_t i) { return glm::slerp(gq[i], gp[i], in.t[i]); }); });
  add("batch_slerp", ty, "eigen", [&](benchmark::State& st) { std::vector<equat> o(count); run(st, o, [&](std::size_t i) { return equat(eq[i].slerp(in.t[i], ep[i])); }); });
  add("batch_nlerp", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::nlerp(s.q(), s.p(), s.ts(), s.out_q()); }); });
  add("batch_nlerp", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::quat<T>> o(count); run(st, o, [&](std::size_t i) { return orient::nlerp(in.q[i], in.p[i], in.t[i]); }); });
  add("batch_nlerp", ty, "glm", [&](benchmark::State& st) {
    std::vector<gquat> o(count);
    run(st, o, [&](std::size_t i) { return glm::fastMix(gq[i], glm::dot(gq[i], gp[i]) < T(0) ? -gp[i] : gp[i], in.t[i]); });
  });

  // ---- Euler angles, intrinsic xyz (GLM's eulerAngleXYZ) ----
  add("batch_euler_to_quat_xyz", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::from_euler(s.e(), orient::intrinsic::xyz, s.out_q()); }); });
  add("batch_euler_to_quat_xyz", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::quat<T>> o(count); run(st, o, [&](std::size_t i) { return orient::from_euler(in.e[i], orient::intrinsic::xyz); }); });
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
  add("batch_quat_to_euler_xyz", ty, "orient", [&](benchmark::State& st) { run_batch(st, [&] { batch::to_euler(s.q(), orient::intrinsic::xyz, s.out_e()); }); });
  add("batch_quat_to_euler_xyz", ty, "orient_scalar", [&](benchmark::State& st) { std::vector<orient::euler<T>> o(count); run(st, o, [&](std::size_t i) { return orient::to_euler(in.q[i], orient::intrinsic::xyz); }); });
  add("batch_quat_to_euler_xyz", ty, "glm", [&](benchmark::State& st) {
    std::vector<gvec> o(count);
    run(st, o, [&](std::size_t i) { gvec r; glm::extractEulerAngleXYZ(glm::mat4_cast(gq[i]), r.x, r.y, r.z); return r; });
  });
  add("batch_quat_to_euler_xyz", ty, "eigen", [&](benchmark::State& st) { std::vector<evec> o(count); run(st, o, [&](std::size_t i) { return evec(eq[i].toRotationMatrix().eulerAngles(0, 1, 2)); }); });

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

const bool registered = [] {
  register_batch<float>();
  register_batch<double>();
  return true;
}();

}  // namespace
