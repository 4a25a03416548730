// Rows for interpolation: slerp, nlerp and slerp_fast (include/orient/slerp.hpp), against the
// 113-bit slerp / nlerp of tests/reference/slerp_ref.hpp on the sets of accuracy_interpolation.hpp.
// Peers: GLM 0.9.9.8 `slerp(a, b, t)` (ext/quaternion_common, shortest arc), Eigen
// `a.slerp(t, b)` (shortest arc). Neither has nlerp or a fast slerp.
#include <glm/gtc/quaternion.hpp>

#include <Eigen/Geometry>

#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>
#include <orient/slerp.hpp>

#include "reference/accuracy_interpolation.hpp"
#include "report.hpp"

namespace {

using accuracy::eigen_impl;
using accuracy::glm_impl;
using accuracy::orient_impl;

template <class T> void slerp_family(accuracy::report& r, std::size_t n) {
  auto& sl = r.at("slerp(a, b, t)", "<= 2.5 eps rotation error, unit to 2 eps, t in [0, 1], all angles; slerp(a, a, t) = a",
                  "GLM `slerp(a, b, t)`; Eigen `a.slerp(t, b)`");
  auto& nl = r.at("nlerp(a, b, t)", "<= 2.5 eps from normalize((1-t) a + t b'), b' the shortest-arc sign of b",
                  "neither GLM nor Eigen has nlerp");
  auto& fast = r.at("slerp_fast(a, b, t)", "<= 3 eps rotation error against the exact slerp, unit to 2 eps (slerp.hpp)",
                    "neither GLM nor Eigen has a fast slerp");
  for (const auto& set : ref::slerp_sets<T>(n)) {
    accuracy::trio rot, unit, nrot, nunit, frot, funit;
    rot.present[glm_impl] = rot.present[eigen_impl] = unit.present[glm_impl] = unit.present[eigen_impl] = true;
    for (const auto& c : set.cases) {
      const orient::quat<T> q[3] = {orient::slerp(c.a, c.b, c.t),
                                    orient::from_glm(glm::slerp(orient::to_glm(c.a), orient::to_glm(c.b), c.t)),
                                    orient::from_eigen(orient::to_eigen(c.a).slerp(c.t, orient::to_eigen(c.b)))};
      for (int i = 0; i < 3; ++i) {
        rot.s[i].add(c.slerp_error(q[i]));
        unit.s[i].add(ref::unit_error(q[i]));
      }
      const orient::quat<T> nq = orient::nlerp(c.a, c.b, c.t);
      nrot.s[orient_impl].add(c.nlerp_error(nq));
      nunit.s[orient_impl].add(ref::unit_error(nq));
      const orient::quat<T> fq = orient::slerp_fast(c.a, c.b, c.t);
      frot.s[orient_impl].add(c.slerp_error(fq));
      funit.s[orient_impl].add(ref::unit_error(fq));
    }
    rot.record<T>(sl, set.name, "rotation");
    unit.record<T>(sl, set.name, "unit");
    nrot.record<T>(nl, set.name, "rotation");
    nunit.record<T>(nl, set.name, "unit");
    frot.record<T>(fast, set.name, "rotation");
    funit.record<T>(fast, set.name, "unit");
  }
}

void slerp_rows(accuracy::report& r, std::size_t n) {
  slerp_family<float>(r, n);
  slerp_family<double>(r, n);
}

}  // namespace

ORIENT_ACCURACY_FAMILY(slerp_rows, 20, "Interpolation: slerp, nlerp, slerp_fast");
