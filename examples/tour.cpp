// A short tour of orient's main functions. The part between "tour:begin" and "tour:end" is shown in
// README.md ("A short tour", dedented, under #include <orient/orient.hpp>); the ctest
// example.tour_in_readme checks that README.md shows it verbatim, example.tour runs it.
#include <orient/orient.hpp>

#include <cstdio>
#include <vector>

int main() {
  // tour:begin
  using namespace orient;
  using Q = quat<double>;
  using V = vec3<double>;

  // Conversions: rotation_matrix.hpp, exp_log.hpp, two_vectors.hpp
  Q q = from_axis_angle(V{0, 1, 0}, 0.5);
  mat3<double> m = to_mat3(q);
  Q back = to_quat(m);                                 // any rotation matrix, 180 degrees included
  V r = to_rotation_vector(q);                         // axis * angle: (0, 0.5, 0)
  Q flip = from_two_vectors(V{1, 0, 0}, V{-1, 0, 0});  // antipodal: a half turn

  // Euler angles in any of the 24 conventions, gimbal lock reported: euler.hpp
  euler<double> e = to_euler(q, intrinsic::zyx);     // or to_euler(q, "ZYX"), to_euler_deg
  euler<double> locked{0.3, pi_v<double> / 2, 0.2};  // the middle angle at 90 degrees
  euler_decomposition<double> d = to_euler_decomposition(from_euler(locked, intrinsic::zyx), intrinsic::zyx);
  bool lost_a_degree_of_freedom = d.gimbal_lock;  // true
  Q maya = from_euler(e, tools::maya::xyz);       // tools' names: tool_conventions.hpp

  // Interpolation: slerp.hpp, bezier.hpp, squad.hpp, bspline.hpp
  Q mid = slerp(q, Q{1, 0, 0, 0}, 0.5);  // shortest arc, exact ends
  bezier_spline<double> path(std::vector<Q>{Q{1, 0, 0, 0}, q, flip});
  Q at = path.evaluate(1.5);  // keys at t = 0, 1, 2

  // Estimation: mean.hpp, align_vectors.hpp
  Q average = mean(std::vector<Q>{q, mid});
  std::vector<V> seen{{1, 0, 0}, {0, 1, 0}}, model{rotate(q, V{1, 0, 0}), rotate(q, V{0, 1, 0})};
  align_result<double> fit = align_vectors(seen, model);  // rotate(fit.rotation, model[i]) ~ seen[i]
  // tour:end

  std::printf("back same as q: %d, r = (%.3f, %.3f, %.3f), flip angle %.6f\n", same_rotation(back, q) ? 1 : 0, r.x, r.y, r.z,
              angle_between(flip, Q{1, 0, 0, 0}));
  std::printf("e = (%.3f, %.3f, %.3f), lock %d, maya w %.3f\n", e.a0, e.a1, e.a2, lost_a_degree_of_freedom ? 1 : 0, maya.w);
  std::printf("mid w %.6f, at w %.3f, average w %.6f\n", mid.w, at.w, average.w);
  const bool ok =
      same_rotation(back, q) && lost_a_degree_of_freedom && fit.ok() && angle_between(fit.rotation, conjugate(q)) < 1e-12;
  std::printf("tour: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
