// orient compiles after <windows.h>-style macros: min and max as function-like macros (windows.h
// without NOMINMAX), small (rpcndr.h), near and far (windef.h), interface (objbase.h). The headers
// parenthesise (std::min)(...) and (std::numeric_limits<T>::max)() and use none of these names.
#define min(a, b) (((a) < (b)) ? (a) : (b))
#define max(a, b) (((a) > (b)) ? (a) : (b))
#define small char
#define near
#define far
#define interface struct
#include <orient/batch.hpp>
#include <orient/orient.hpp>
#undef min
#undef max
#undef small
#undef near
#undef far
#undef interface

#include <gtest/gtest.h>

namespace {

TEST(WindowsMacros, HeadersCompileAndWork) {
  const orient::quat<double> q = orient::from_axis_angle(orient::vec3<double>{0, 0, 1}, 1.0);
  const orient::quat<double> h = orient::slerp(orient::quat<double>::identity(), q, 0.5);
  EXPECT_NEAR(orient::angle_between(h, orient::quat<double>::identity()), 0.5, 1e-15);
}

}  // namespace
