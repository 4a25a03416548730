// Checks of the high-precision reference itself, against identities it must satisfy to far
// better than any tested type's eps: if these fail, every accuracy figure is meaningless.
#include <gtest/gtest.h>

#include "reference/mp.hpp"
#include "reference/random.hpp"

namespace {

TEST(Reference, RotationMatrixRoundTripIsExactTo1e30) {
  ref::rng r(1);
  for (int i = 0; i < 200; ++i) {
    const ref::quat q = r.unit_quat();
    const ref::quat back = ref::to_quat(ref::to_mat3(q));
    EXPECT_LT(ref::rotation_angle(q, back), ref::real(1e-30));
  }
}

TEST(Reference, NearestRotationOfPerturbedRotationIsOrthonormal) {
  ref::rng r(2);
  for (int i = 0; i < 50; ++i) {
    ref::mat3 m = ref::to_mat3(r.unit_quat());
    for (auto& row : m.m)
      for (auto& e : row) e += ref::real(1e-3 * r.normal());
    const ref::mat3 x = ref::nearest_rotation(m);
    const ref::mat3 g = ref::mul(ref::transpose(x), x);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_LT(abs(g.m[a][b] - (a == b ? 1 : 0)), ref::real(1e-30));
    EXPECT_GT(ref::determinant(x), 0);
  }
}

TEST(Reference, RotateAgreesWithMatrix) {
  ref::rng r(3);
  for (int i = 0; i < 100; ++i) {
    const ref::quat q = r.unit_quat();
    const ref::vec3 v = r.unit_vec3();
    const ref::vec3 a = ref::rotate(q, v);
    const ref::mat3 m = ref::to_mat3(q);
    const ref::vec3 b{m.m[0][0] * v.x + m.m[0][1] * v.y + m.m[0][2] * v.z, m.m[1][0] * v.x + m.m[1][1] * v.y + m.m[1][2] * v.z,
                      m.m[2][0] * v.x + m.m[2][1] * v.y + m.m[2][2] * v.z};
    EXPECT_LT(ref::norm(a - b), ref::real(1e-30));
  }
}

TEST(Reference, AngleOfAxisAngleRotationIsRecovered) {
  ref::rng r(4);
  for (const double angle : {1e-12, 1e-6, 0.5, 3.0, 3.141592653589793}) {
    const ref::quat q = ref::rotation_by(r, ref::real(angle));
    const ref::quat id{1, 0, 0, 0};
    EXPECT_LT(abs(ref::rotation_angle(id, q) - ref::real(angle)), ref::real(1e-30) * (1 + ref::real(angle)));
  }
}

}  // namespace
