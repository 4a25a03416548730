// The GLM and Eigen interop headers: round trips are exact, and the converted objects mean the
// same rotation in the other library (the storage-order and w-position conventions are handled).
#include <gtest/gtest.h>

#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include "reference/random.hpp"
#include "scalar_names.hpp"

#include <string>

namespace {

template <class T> class Interop : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Interop, Scalars, ft::ScalarNames);

TYPED_TEST(Interop, RoundTripsAreExact) {
  using T = TypeParam;
  ref::rng r(11);
  for (int i = 0; i < 100; ++i) {
    const orient::quat<T> q = r.unit_quat_of<T>();
    const orient::vec3<T> v = r.unit_vec3_of<T>();
    const orient::mat3<T> m = orient::to_mat3(q);
    const orient::mat4<T> m4 = orient::translation(v) * orient::to_mat4(q);
    EXPECT_EQ(orient::from_glm(orient::to_glm(q)), q);
    EXPECT_EQ(orient::from_glm(orient::to_glm(v)), v);
    EXPECT_EQ(orient::from_glm(orient::to_glm(m)), m);
    EXPECT_EQ(orient::from_glm(orient::to_glm(m4)), m4);
    EXPECT_EQ(orient::from_eigen(orient::to_eigen(q)), q);
    EXPECT_EQ(orient::from_eigen(orient::to_eigen(v)), v);
    EXPECT_EQ(orient::from_eigen(orient::to_eigen(m)), m);
    EXPECT_EQ(orient::from_eigen(orient::to_eigen(m4)), m4);
  }
}

TYPED_TEST(Interop, ConvertedQuaternionRotatesTheSameWayInGlmAndEigen) {
  using T = TypeParam;
  ref::rng r(12);
  // Each library rotates with its own formula, so agreement is to a few eps, not exact.
  const T tolerance = T(16) * orient::eps_v<T>;
  for (int i = 0; i < 100; ++i) {
    const orient::quat<T> q = r.unit_quat_of<T>();
    const orient::vec3<T> v = r.unit_vec3_of<T>();
    const orient::vec3<T> ours = orient::rotate(q, v);
    const orient::vec3<T> by_glm = orient::from_glm(orient::to_glm(q) * orient::to_glm(v));
    const orient::vec3<T> by_eigen = orient::from_eigen(Eigen::Matrix<T, 3, 1>(orient::to_eigen(q) * orient::to_eigen(v)));
    EXPECT_LT(orient::norm(ours - by_glm), tolerance);
    EXPECT_LT(orient::norm(ours - by_eigen), tolerance);
  }
}

TYPED_TEST(Interop, ConvertedMatrixIndexesTheSameElement) {
  using T = TypeParam;
  const orient::mat3<T> m = orient::mat3<T>::from_rows(T(1), T(2), T(3), T(4), T(5), T(6), T(7), T(8), T(9));
  const auto g = orient::to_glm(m);
  const auto e = orient::to_eigen(m);
  EXPECT_EQ(g[0][1], T(4));  // GLM: column 0, row 1
  EXPECT_EQ(e(1, 0), T(4));  // Eigen: row 1, column 0
  EXPECT_EQ(m(1, 0), T(4));
}

}  // namespace
