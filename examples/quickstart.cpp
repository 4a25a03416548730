// The README's example, compiled and run by ctest (example.quickstart) so it cannot go stale.
#include <orient/orient.hpp>

#include <cstdio>

int main() {
  using namespace orient;
  // A quarter turn about z, applied to the x axis: the active, right-handed convention gives y.
  const quat<double> q = from_axis_angle(vec3<double>{0, 0, 1}, pi_v<double> / 2);
  const vec3<double> v = rotate(q, vec3<double>{1, 0, 0});
  std::printf("rotate(q, x) = (%.3f, %.3f, %.3f)\n", v.x, v.y, v.z);

  // Matrix <-> quaternion is accurate over the whole rotation group, exactly 180 degrees included.
  const quat<double> half_turn = from_axis_angle(normalize(vec3<double>{1, 1, 0}), pi_v<double>);
  const quat<double> back = to_quat(to_mat3(half_turn));
  std::printf("180 degrees through a matrix: error %.2g rad\n", angle_between(half_turn, back));

  // Antipodal directions get an exact half turn, not a zero quaternion.
  const quat<double> flip = from_two_vectors(vec3<double>{0, 0, 1}, vec3<double>{0, 0, -1});
  const vec3<double> down = rotate(flip, vec3<double>{0, 0, 1});
  std::printf("from_two_vectors(z, -z) maps z to (%.3f, %.3f, %.3f)\n", down.x, down.y, down.z);

  // Untrusted matrices are validated: a reflection is reported, not turned into some rotation.
  const mat3<double> mirror = mat3<double>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  const checked<quat<double>> r = checked_to_quat(mirror);
  std::printf("checked_to_quat(mirror): %s\n", to_string(r.error));
  return r.error == status::reflection ? 0 : 1;
}
