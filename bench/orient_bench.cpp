// orient_bench: ns per operation for orient, GLM and Eigen on the same seeded inputs (arrays of
// 4096), named <op>/<f32|f64>/<lib>. items_per_second counts elements: ns/op = 1e9 / items_per_second.
// Inputs are converted to each library's types before timing, so only the operation is measured.
#include <benchmark/benchmark.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>

#include <Eigen/Geometry>

#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include "bench_inputs.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

namespace {
/// Minor page faults of this process so far (getrusage), 0 where it is not available.
long minor_page_faults() {
#if defined(__unix__) || defined(__APPLE__)
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
#else
  return 0;
#endif
}

using namespace bench_support;

// An intrinsic order by name, through a volatile read the optimiser cannot fold: the order is
// known only at run time, as when it comes from a file.
orient::euler_order opaque_order(const char* name) {
  static volatile std::size_t index = 0;
  index = orient::parse_euler_order(std::string(name) == "xyz" ? "XYZ" : "ZYX").value.index();
  return orient::euler_orders[index];
}

// GLM's Euler functions for the intrinsic Tait-Bryan orders, chosen by a run-time order the way an
// engine calling GLM would (GLM's eulerAngleXYZ(a, b, c) = Rx(a) Ry(b) Rz(c), orient's intrinsic xyz).
template <class T> glm::mat<4, 4, T> glm_euler_matrix(const orient::euler_order& order, const orient::euler<T>& e) {
  switch (order.index()) {
    case 12:
      return glm::eulerAngleXYZ(e.a0, e.a1, e.a2);
    case 13:
      return glm::eulerAngleXZY(e.a0, e.a1, e.a2);
    case 14:
      return glm::eulerAngleYXZ(e.a0, e.a1, e.a2);
    case 15:
      return glm::eulerAngleYZX(e.a0, e.a1, e.a2);
    case 16:
      return glm::eulerAngleZXY(e.a0, e.a1, e.a2);
    default:
      return glm::eulerAngleZYX(e.a0, e.a1, e.a2);
  }
}
template <class T> glm::vec<3, T> glm_euler_angles(const orient::euler_order& order, const glm::mat<4, 4, T>& m) {
  glm::vec<3, T> r;
  switch (order.index()) {
    case 12:
      glm::extractEulerAngleXYZ(m, r.x, r.y, r.z);
      break;
    case 13:
      glm::extractEulerAngleXZY(m, r.x, r.y, r.z);
      break;
    case 14:
      glm::extractEulerAngleYXZ(m, r.x, r.y, r.z);
      break;
    case 15:
      glm::extractEulerAngleYZX(m, r.x, r.y, r.z);
      break;
    case 16:
      glm::extractEulerAngleZXY(m, r.x, r.y, r.z);
      break;
    default:
      glm::extractEulerAngleZYX(m, r.x, r.y, r.z);
      break;
  }
  return r;
}

template <class T> void register_all() {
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
  static const auto& gb = shared_glm_inputs<T>().b;
  static const auto& gm = shared_glm_inputs<T>().m;
  static const auto& eq = shared_eigen_inputs<T>().q;
  static const auto& ep = shared_eigen_inputs<T>().p;
  static const auto& ea = shared_eigen_inputs<T>().a;
  static const auto& eb = shared_eigen_inputs<T>().b;
  static const auto& em = shared_eigen_inputs<T>().m;

  add("quat_mul", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return in.q[i] * in.p[i]; });
  });
  add("quat_mul", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return gq[i] * gp[i]; });
  });
  add("quat_mul", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) { return equat(eq[i] * ep[i]); });
  });

  add("rotate", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::vec3<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::rotate(in.q[i], in.a[i]); });
  });
  add("rotate", ty, "glm", [&](benchmark::State& s) {
    std::vector<gvec> o(count);
    run(s, o, [&](std::size_t i) { return gq[i] * ga[i]; });
  });
  add("rotate", ty, "eigen", [&](benchmark::State& s) {
    std::vector<evec> o(count);
    run(s, o, [&](std::size_t i) { return evec(eq[i] * ea[i]); });
  });

  add("quat_to_mat3", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::mat3<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::to_mat3(in.q[i]); });
  });
  add("quat_to_mat3", ty, "glm", [&](benchmark::State& s) {
    std::vector<gmat> o(count);
    run(s, o, [&](std::size_t i) { return glm::mat3_cast(gq[i]); });
  });
  add("quat_to_mat3", ty, "eigen", [&](benchmark::State& s) {
    std::vector<emat> o(count);
    run(s, o, [&](std::size_t i) { return emat(eq[i].toRotationMatrix()); });
  });

  add("mat3_to_quat", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::to_quat(in.m[i]); });
  });
  add("mat3_to_quat", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::quat_cast(gm[i]); });
  });
  add("mat3_to_quat", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) { return equat(em[i]); });
  });

  add("normalize", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::normalize(in.q[i]); });
  });
  add("normalize", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::normalize(gq[i]); });
  });
  add("normalize", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) { return eq[i].normalized(); });
  });

  add("from_two_vectors", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::from_two_vectors(in.a[i], in.b[i]); });
  });
  add("from_two_vectors", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::rotation(ga[i], gb[i]); });
  });
  add("from_two_vectors", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) { return equat(equat::FromTwoVectors(ea[i], eb[i])); });
  });

  add("to_rotation_vector", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::vec3<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::to_rotation_vector(in.q[i]); });
  });
  add("to_rotation_vector", ty, "glm", [&](benchmark::State& s) {
    std::vector<gvec> o(count);
    run(s, o, [&](std::size_t i) { return glm::axis(gq[i]) * glm::angle(gq[i]); });
  });
  add("to_rotation_vector", ty, "eigen", [&](benchmark::State& s) {
    std::vector<evec> o(count);
    run(s, o, [&](std::size_t i) {
      const Eigen::AngleAxis<T> aa(eq[i]);
      return evec(aa.axis() * aa.angle());
    });
  });

  // ---- interpolation: same (q, p, t) triples for every library -------------------------------------
  add("slerp", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::slerp(in.q[i], in.p[i], in.t[i]); });
  });
  add("slerp", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::slerp(gq[i], gp[i], in.t[i]); });
  });
  add("slerp", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) { return equat(eq[i].slerp(in.t[i], ep[i])); });
  });

  // GLM has no shortest-arc nlerp: fastMix (normalised lerp) with the sign choice written out, as a
  // GLM user would. Eigen has no nlerp.
  add("nlerp", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::nlerp(in.q[i], in.p[i], in.t[i]); });
  });
  add("nlerp", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::fastMix(gq[i], glm::dot(gq[i], gp[i]) < T(0) ? -gp[i] : gp[i], in.t[i]); });
  });

  add("slerp_fast", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::slerp_fast(in.q[i], in.p[i], in.t[i]); });
  });

  // ---- Euler angles, intrinsic xyz (R = Rx Ry Rz, GLM's eulerAngleXYZ) and intrinsic zyx --------------
  add("euler_to_quat_xyz", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::from_euler(in.e[i], orient::intrinsic::xyz); });
  });
  add("euler_to_quat_xyz", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::quat_cast(glm::eulerAngleXYZ(in.e[i].a0, in.e[i].a1, in.e[i].a2)); });
  });
  add("euler_to_quat_xyz", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) {
      using aa = Eigen::AngleAxis<T>;
      return equat(aa(in.e[i].a0, evec::UnitX()) * aa(in.e[i].a1, evec::UnitY()) * aa(in.e[i].a2, evec::UnitZ()));
    });
  });
  add("euler_to_quat_zyx", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::from_euler(in.e[i], orient::intrinsic::zyx); });
  });
  add("euler_to_quat_zyx", ty, "glm", [&](benchmark::State& s) {
    std::vector<gquat> o(count);
    run(s, o, [&](std::size_t i) { return glm::quat_cast(glm::eulerAngleZYX(in.e[i].a0, in.e[i].a1, in.e[i].a2)); });
  });
  add("euler_to_quat_zyx", ty, "eigen", [&](benchmark::State& s) {
    std::vector<equat> o(count);
    run(s, o, [&](std::size_t i) {
      using aa = Eigen::AngleAxis<T>;
      return equat(aa(in.e[i].a0, evec::UnitZ()) * aa(in.e[i].a1, evec::UnitY()) * aa(in.e[i].a2, evec::UnitX()));
    });
  });

  add("quat_to_euler_xyz", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::euler<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::to_euler(in.q[i], orient::intrinsic::xyz); });
  });
  add("quat_to_euler_xyz", ty, "glm", [&](benchmark::State& s) {
    std::vector<gvec> o(count);
    run(s, o, [&](std::size_t i) {
      gvec r;
      glm::extractEulerAngleXYZ(glm::mat4_cast(gq[i]), r.x, r.y, r.z);
      return r;
    });
  });
  add("quat_to_euler_xyz", ty, "eigen", [&](benchmark::State& s) {
    std::vector<evec> o(count);
    run(s, o, [&](std::size_t i) { return evec(eq[i].toRotationMatrix().eulerAngles(0, 1, 2)); });
  });
  add("quat_to_euler_zyx", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::euler<T>> o(count);
    run(s, o, [&](std::size_t i) { return orient::to_euler(in.q[i], orient::intrinsic::zyx); });
  });
  add("quat_to_euler_zyx", ty, "glm", [&](benchmark::State& s) {
    std::vector<gvec> o(count);
    run(s, o, [&](std::size_t i) {
      gvec r;
      glm::extractEulerAngleZYX(glm::mat4_cast(gq[i]), r.x, r.y, r.z);
      return r;
    });
  });
  add("quat_to_euler_zyx", ty, "eigen", [&](benchmark::State& s) {
    std::vector<evec> o(count);
    run(s, o, [&](std::size_t i) { return evec(eq[i].toRotationMatrix().eulerAngles(2, 1, 0)); });
  });

  // ---- Euler angles with the order read at run time (as from a BVH or FBX file): intrinsic xyz and zyx
  // again, but the order comes from a variable the compiler cannot see through, loop-invariant like a
  // joint's order over its frames. Eigen takes run-time axes itself (AngleAxis about Unit(i),
  // eulerAngles(i, j, k)); GLM has one function per order, so its caller switches on the order.
  for (const char* name : {"xyz", "zyx"}) {
    const std::string op = std::string("_runtime_") + name;
    add("euler_to_quat" + op, ty, "orient", [&, name](benchmark::State& s) {
      std::vector<orient::quat<T>> o(count);
      const orient::euler_order order = opaque_order(name);
      run(s, o, [&](std::size_t i) { return orient::from_euler(in.e[i], order); });
    });
    add("euler_to_quat" + op, ty, "glm", [&, name](benchmark::State& s) {
      std::vector<gquat> o(count);
      const orient::euler_order order = opaque_order(name);
      run(s, o, [&](std::size_t i) { return glm::quat_cast(glm_euler_matrix(order, in.e[i])); });
    });
    add("euler_to_quat" + op, ty, "eigen", [&, name](benchmark::State& s) {
      std::vector<equat> o(count);
      const orient::euler_order order = opaque_order(name);
      const Eigen::Index i0 = static_cast<Eigen::Index>(order.axis(0)), i1 = static_cast<Eigen::Index>(order.axis(1)),
                         i2 = static_cast<Eigen::Index>(order.axis(2));
      run(s, o, [&](std::size_t i) {
        using aa = Eigen::AngleAxis<T>;
        return equat(aa(in.e[i].a0, evec::Unit(i0)) * aa(in.e[i].a1, evec::Unit(i1)) * aa(in.e[i].a2, evec::Unit(i2)));
      });
    });
    add("quat_to_euler" + op, ty, "orient", [&, name](benchmark::State& s) {
      std::vector<orient::euler<T>> o(count);
      const orient::euler_order order = opaque_order(name);
      run(s, o, [&](std::size_t i) { return orient::to_euler(in.q[i], order); });
    });
    add("quat_to_euler" + op, ty, "glm", [&, name](benchmark::State& s) {
      std::vector<gvec> o(count);
      const orient::euler_order order = opaque_order(name);
      run(s, o, [&](std::size_t i) { return glm_euler_angles(order, glm::mat4_cast(gq[i])); });
    });
    add("quat_to_euler" + op, ty, "eigen", [&, name](benchmark::State& s) {
      std::vector<evec> o(count);
      const orient::euler_order order = opaque_order(name);
      const Eigen::Index i0 = static_cast<Eigen::Index>(order.axis(0)), i1 = static_cast<Eigen::Index>(order.axis(1)),
                         i2 = static_cast<Eigen::Index>(order.axis(2));
      run(s, o, [&](std::size_t i) { return evec(eq[i].toRotationMatrix().eulerAngles(i0, i1, i2)); });
    });
  }

  // ---- curves (orient only: peers have no comparable spline), 64 keys, one evaluation per element ----
  static const std::vector<orient::quat<T>> keys(in.q.begin(), in.q.begin() + 64);
  static const std::vector<T> curve_t = convert_all<T>(in.t, [](T x) { return x * T(63); });
  static const orient::bezier_spline<T> bezier(keys);
  static const orient::squad_spline<T> squad(keys);
  static const orient::cumulative_bspline<T> bspline = orient::cumulative_bspline<T>::uniform(keys, T(0), T(63) / T(61));
  add("bezier_spline", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return bezier.evaluate(curve_t[i]); });
  });
  add("squad_spline", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return squad.evaluate(curve_t[i]); });
  });
  add("cumulative_bspline", ty, "orient", [&](benchmark::State& s) {
    std::vector<orient::quat<T>> o(count);
    run(s, o, [&](std::size_t i) { return bspline.evaluate(curve_t[i]); });
  });

  // ---- curve construction: a 2000-key motion-capture style clip (120 Hz, bench_inputs.hpp), one fit per
  // iteration. newton_iterations = Newton iterations of the B-spline fit, residual_eps = its max key error / eps.
  static const mocap_clip<T> clip = make_mocap_clip<T>(2000);
  add("bspline_interpolate", ty, "orient", [&](benchmark::State& s) {
    int newton = 0;
    T residual = T(0);
    const long faults_before = minor_page_faults();
    for (auto _ : s) {
      const auto c = orient::cumulative_bspline<T>::interpolate(clip.times, clip.keys);
      newton = c.iterations();
      residual = c.residual();
      benchmark::DoNotOptimize(c.control_points().data());
    }
    s.counters["newton_iterations"] = newton;  // not "iterations": Google Benchmark's JSON has that key
    s.counters["residual_eps"] = static_cast<double>(residual / std::numeric_limits<T>::epsilon());
    // First touches of fresh heap pages per fit (the allocator returns the freed heap top to the
    // system between iterations): on a virtual machine each costs microseconds (docs/interpolation.md).
    s.counters["page_faults"] = static_cast<double>(minor_page_faults() - faults_before) / static_cast<double>(s.iterations());
  });
  add("bezier_interpolate", ty, "orient", [&](benchmark::State& s) {
    for (auto _ : s) {
      const orient::bezier_spline<T> c(clip.times, clip.keys);
      benchmark::DoNotOptimize(c.valid());
    }
  });
  add("squad_interpolate", ty, "orient", [&](benchmark::State& s) {
    for (auto _ : s) {
      const orient::squad_spline<T> c(clip.times, clip.keys);
      benchmark::DoNotOptimize(c.valid());
    }
  });
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("flags", ORIENT_BENCH_FLAGS);
  register_all<float>();
  register_all<double>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
