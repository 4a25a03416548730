// Included by probe_base.cpp and probe_avx2.cpp with PROBE_NAME defined: the same source,
// compiled with different flags.
#include <array>

#include <orient/batch.hpp>
#include <orient/orient.hpp>

#include "probe.hpp"

namespace mixed_isa {

results PROBE_NAME() {
  using orient::quat;
  using orient::vec3;
  results r{};
  r.isa_namespace = ORIENT_ISA_CONFIGURATION_STRING;
  r.configuration = orient::configuration_name();
  r.has_fma_code = ORIENT_HAS_FMA != 0;
  const vec3<double> a{0.3, -0.5, 0.8}, b{-0.7, 0.1, 0.2};
  const quat<double> s = orient::from_two_vectors(a, a);
  const quat<double> t = orient::from_two_vectors(a, b);
  const double sv[4] = {s.w, s.x, s.y, s.z}, tv[4] = {t.w, t.x, t.y, t.z};
  for (int i = 0; i < 4; ++i) {
    r.two_vectors_same[i] = sv[i];
    r.two_vectors[i] = tv[i];
  }
  const quat<float> fa = orient::normalize(quat<float>{0.9f, 0.1f, -0.3f, 0.2f});
  const quat<float> fb = orient::normalize(quat<float>{-0.2f, 0.7f, 0.4f, -0.1f});
  const quat<float> fs = orient::slerp(fa, fb, 0.3f);
  r.slerp_f[0] = fs.w, r.slerp_f[1] = fs.x, r.slerp_f[2] = fs.y, r.slerp_f[3] = fs.z;
  const quat<double> da = orient::normalize(quat<double>{0.9, 0.1, -0.3, 0.2});
  const quat<double> db = orient::normalize(quat<double>{-0.2, 0.7, 0.4, -0.1});
  const quat<double> ds = orient::slerp(da, db, 0.3);
  r.slerp_d[0] = ds.w, r.slerp_d[1] = ds.x, r.slerp_d[2] = ds.y, r.slerp_d[3] = ds.z;
  const orient::euler<double> e = orient::to_euler(db, orient::intrinsic::zyx);
  r.euler_d[0] = e.a0, r.euler_d[1] = e.a1, r.euler_d[2] = e.a2;
  const quat<double> fe = orient::from_euler(orient::euler<double>{0.4, -1.1, 2.5}, orient::extrinsic::xyz);
  r.from_euler_d[0] = fe.w, r.from_euler_d[1] = fe.x, r.from_euler_d[2] = fe.y, r.from_euler_d[3] = fe.z;
  r.sin_d = orient::kernels::sin(1.0);

  // Batch layer, structure of arrays.
  std::array<float, batch_size> aw, ax, ay, az, bw, bx, by, bz, tt, ow, ox, oy, oz;
  std::array<double, batch_size> qw, qx, qy, qz, e0, e1, e2;
  for (std::size_t i = 0; i < batch_size; ++i) {
    const float u = static_cast<float>(i) / static_cast<float>(batch_size);
    const quat<float> qa = orient::from_axis_angle(vec3<float>{0, 0, 1}, 3.0f * u);
    const quat<float> qb = orient::from_axis_angle(vec3<float>{0.6f, 0.8f, 0}, 1.0f - 2.0f * u);
    aw[i] = qa.w, ax[i] = qa.x, ay[i] = qa.y, az[i] = qa.z;
    bw[i] = qb.w, bx[i] = qb.x, by[i] = qb.y, bz[i] = qb.z;
    tt[i] = u;
    const double du = static_cast<double>(u);
    const quat<double> q = orient::from_euler(orient::euler<double>{3.0 * du, 1.5 * du - 0.7, 1.0 - du}, orient::intrinsic::zyx);
    qw[i] = q.w, qx[i] = q.x, qy[i] = q.y, qz[i] = q.z;
  }
  namespace ob = orient::batch;
  ob::slerp(ob::quat_view<const float>{aw.data(), ax.data(), ay.data(), az.data(), batch_size},
            ob::quat_view<const float>{bw.data(), bx.data(), by.data(), bz.data(), batch_size},
            ob::span<const float>{tt.data(), batch_size},
            ob::quat_view<float>{ow.data(), ox.data(), oy.data(), oz.data(), batch_size});
  ob::to_euler(ob::quat_view<const double>{qw.data(), qx.data(), qy.data(), qz.data(), batch_size}, orient::intrinsic::zyx,
               ob::euler_view<double>{e0.data(), e1.data(), e2.data(), batch_size});
  for (std::size_t i = 0; i < batch_size; ++i) {
    r.batch_slerp_f[4 * i] = ow[i], r.batch_slerp_f[4 * i + 1] = ox[i];
    r.batch_slerp_f[4 * i + 2] = oy[i], r.batch_slerp_f[4 * i + 3] = oz[i];
    r.batch_euler_d[3 * i] = e0[i], r.batch_euler_d[3 * i + 1] = e1[i], r.batch_euler_d[3 * i + 2] = e2[i];
  }
  return r;
}

}  // namespace mixed_isa
