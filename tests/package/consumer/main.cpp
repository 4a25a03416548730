// Uses a cross-section of orient's API for float and double; exits non-zero if a basic identity
// fails, so the package tests check that the installed headers work, not just that they compile.
#include <orient/orient.hpp>

#include <cmath>
#include <cstdio>
#include <string_view>

// One version everywhere: the macros agree with each other and with the constants, and (when the
// build passes it, tests/package/consumer/CMakeLists.txt) with the version CMake found.
static_assert(ORIENT_VERSION == ORIENT_VERSION_MAJOR * 10000 + ORIENT_VERSION_MINOR * 100 + ORIENT_VERSION_PATCH);
static_assert(orient::version_major == ORIENT_VERSION_MAJOR && orient::version_minor == ORIENT_VERSION_MINOR &&
              orient::version_patch == ORIENT_VERSION_PATCH && orient::version_number == ORIENT_VERSION);
static_assert(std::string_view(orient::version_string) == ORIENT_VERSION_STRING);
#ifdef ORIENT_EXPECTED_VERSION
static_assert(std::string_view(ORIENT_VERSION_STRING) == ORIENT_EXPECTED_VERSION,
              "orient/version.hpp and the version CMake found differ");
#endif

template <class T> static int check() {
  using namespace orient;
  const quat<T> q = from_axis_angle(vec3<T>{T(0), T(0), T(1)}, pi_v<T> / T(2));
  const vec3<T> y = rotate(q, vec3<T>{T(1), T(0), T(0)});
  const quat<T> back = to_quat(to_mat3(q));
  const mat4<T> m = translation(vec3<T>{T(1), T(2), T(3)}) * to_mat4(q);
  const vec3<T> p = transform_point(rigid_inverse(m), transform_point(m, vec3<T>{T(4), T(5), T(6)}));
  const T tol = T(16) * eps_v<T>;
  const bool ok = std::abs(y.x) < tol && std::abs(y.y - T(1)) < tol && same_rotation(q, back) &&
                  std::abs(p.x - T(4)) < T(8) * tol && std::abs(p.z - T(6)) < T(8) * tol;
  return ok ? 0 : 1;
}

int main() {
  const int failures = check<float>() + check<double>();
  std::printf("orient %s consumer: %s\n", orient::version_string, failures == 0 ? "ok" : "FAILED");
  return failures;
}
