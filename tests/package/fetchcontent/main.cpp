// The program of the README's FetchContent example (CMakeLists.txt here, which is the README's
// text): a quarter turn about z maps x to y. tools/release/check_fetchcontent.sh builds and runs it.
#include <orient/orient.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace orient;
  const quat<double> q = from_axis_angle(vec3<double>{0, 0, 1}, pi_v<double> / 2);
  const vec3<double> v = rotate(q, vec3<double>{1, 0, 0});
  std::printf("orient %s: rotate(q, x) = (%.3f, %.3f, %.3f)\n", version_string, v.x, v.y, v.z);
  return std::abs(v.y - 1) < 1e-12 ? 0 : 1;
}
