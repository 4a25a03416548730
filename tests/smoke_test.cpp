#include <gtest/gtest.h>
#include <orient/orient.hpp>

TEST(Smoke, IdentityRotatesNothing) {
  const orient::vec3<double> v{1, 2, 3};
  EXPECT_EQ(orient::rotate(orient::quat<double>::identity(), v), v);
}
